//! Queries: is a state free, which pairs collide, how far apart, and straight segments.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::math::Pose;
use parry3d_f64::query::{self, ClosestPoints};

use super::capsule::{box_gap, box_pair_gap, capsule_gap};
use super::model::{CollisionModel, Exceptions};
use crate::planner::motion::{max_abs_diff, segment_parts};
use crate::robot::{FkData, Robot, RobotError};

/// Per-thread scratch of the collision queries (world poses of the bodies).
#[derive(Debug, Clone)]
pub struct CollisionScratch {
    world: Vec<Isometry3<f64>>,
    /// The bodies' capsule segments in the world.
    segments: Vec<(Point3<f64>, Point3<f64>)>,
    /// [`CollisionModel::is_free`]'s kept bounds.
    free: Kept,
    /// [`CollisionModel::nearest`]'s kept bounds, and the pair it last found nearest, by
    /// its place in the order of the pairs.
    near: Kept,
    nearest: Option<usize>,
}

/// Lower bounds of the pairs' distances kept from one query to the next on a scratch:
/// per pair (self pairs, then each environment object against each body), a bound with
/// the bodies at `poses`, and how far any point of each body may have moved since.
#[derive(Debug, Clone, Default)]
struct Kept {
    /// The model whose pairs the bounds are for (0: none yet).
    model: u64,
    bounds: Vec<f64>,
    poses: Vec<Isometry3<f64>>,
    moved: Vec<f64>,
}

impl Kept {
    /// Ready for a query of model `id` with `pairs` pairs and the bodies (of bounding
    /// radii `radii`) at `world`: the bounds dropped if they are not this model's (true
    /// then), and how far each body may have moved since the kept poses.
    fn begin(
        &mut self,
        id: u64,
        pairs: usize,
        world: &[Isometry3<f64>],
        radii: impl Iterator<Item = f64>,
    ) -> bool {
        let fresh =
            self.model != id || self.bounds.len() != pairs || self.poses.len() != world.len();
        if fresh {
            self.model = id;
            self.bounds.clear();
            self.bounds.resize(pairs, f64::NEG_INFINITY);
            self.poses.clear();
            self.poses.extend_from_slice(world);
        }
        self.moved.clear();
        for ((w, k), r) in world.iter().zip(&self.poses).zip(radii) {
            self.moved.push(motion_bound(w, k, r));
        }
        fresh
    }
}

/// A kept bound, less how far its bodies moved, above this (m) means the pair does not
/// touch: far above what a GJK intersection test could resolve either way.
const TRUSTED: f64 = 1e-6;

/// The smallest distance between two bodies that count, and which.
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    /// Metres; 0 when some pair touches or overlaps.
    pub distance: f64,
    /// Names of the two (link or environment object) bodies.
    pub between: (String, String),
}

/// The nearest pair of bodies and its closest points.
#[derive(Debug, Clone, PartialEq)]
pub struct Witness {
    /// Metres; 0 when the pair touches or overlaps.
    pub distance: f64,
    /// Link index of the first body.
    pub link: usize,
    /// Link index of the second body, or `None` for an environment object (fixed).
    pub other_link: Option<usize>,
    /// The closest points of the first and the second body, in the root frame; `None` when
    /// the bodies overlap.
    pub points: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// The other body of a measured pair: a robot body or an environment object.
#[derive(Debug, Clone, Copy)]
enum Body {
    Link(usize),
    Env(usize),
}

/// Outcome of a straight-segment check in joint space.
#[derive(Debug, Clone, PartialEq)]
pub enum SegmentCheck {
    /// Every state at the resolution is free.
    Free {
        /// States checked.
        states: usize,
    },
    /// The first colliding state, at fraction `t` of the segment, and its pairs.
    Collides {
        /// Fraction of the segment at the first colliding state.
        t: f64,
        /// The colliding pairs there, by name.
        pairs: Vec<(String, String)>,
    },
}

/// A capsule gap above this (m) means the two bodies do not touch: far above the
/// rounding of the gap's computation, far below any clearance that matters.
const SEPARATED: f64 = 1e-9;

/// How far any point within `radius` of a body's frame origin can be apart between the
/// frame at `from` and at `to`: the origin's displacement plus the chord of the turn at
/// the radius, 2 r sin(theta / 2), which is at most 2 r |q - q'| for the unit quaternions
/// of the two rotations taken in the same hemisphere.
fn motion_bound(to: &Isometry3<f64>, from: &Isometry3<f64>, radius: f64) -> f64 {
    let (q, r) = (to.rotation.coords, from.rotation.coords);
    let turn = (q - r).norm().min((q + r).norm());
    let shift = (to.translation.vector - from.translation.vector).norm();
    shift + 2.0 * radius * turn
}

fn to_pose(iso: &Isometry3<f64>) -> Pose {
    (*iso).into()
}

impl CollisionModel {
    /// Scratch sized for this model.
    pub fn scratch(&self) -> CollisionScratch {
        CollisionScratch {
            world: vec![Isometry3::identity(); self.bodies.len()],
            segments: vec![(Point3::origin(), Point3::origin()); self.bodies.len()],
            free: Kept::default(),
            near: Kept::default(),
            nearest: None,
        }
    }

    fn update(&self, fk: &FkData, s: &mut CollisionScratch) {
        if s.world.len() != self.bodies.len() {
            s.world.resize(self.bodies.len(), Isometry3::identity());
            s.segments
                .resize(self.bodies.len(), (Point3::origin(), Point3::origin()));
        }
        for ((w, seg), b) in s.world.iter_mut().zip(&mut s.segments).zip(&self.bodies) {
            *w = fk.poses[b.link] * b.pose_link_shape;
            *seg = b.capsule.world(w);
        }
    }

    fn centre(iso: &Isometry3<f64>) -> Vector3<f64> {
        iso.translation.vector
    }

    /// A lower bound of the distance between bodies `i` and `j`: their capsules' gap.
    fn capsule_lower(&self, s: &CollisionScratch, i: usize, j: usize) -> f64 {
        let (a, b) = (&self.bodies[i], &self.bodies[j]);
        capsule_gap(
            s.segments[i],
            a.capsule.radius,
            s.segments[j],
            b.capsule.radius,
        )
    }

    /// A lower bound of the distance between body `i` and environment object `o`: the
    /// gap between the body's capsule and the object's bounding box along the box's axes.
    fn env_lower(&self, s: &CollisionScratch, i: usize, o: usize) -> f64 {
        let e = &self.env[o];
        let (p, q) = s.segments[i];
        let (p, q) = (e.pose_shape_root * p, e.pose_shape_root * q);
        box_gap(&p, &q, &e.local_box) - self.bodies[i].capsule.radius
    }

    /// A lower bound of the distance between bodies `i` and `j`: their bounding boxes' gap
    /// along the boxes' face normals.
    fn box_lower(&self, s: &CollisionScratch, i: usize, j: usize) -> f64 {
        box_pair_gap(
            &s.world[i],
            &self.bodies[i].local_box,
            &s.world[j],
            &self.bodies[j].local_box,
        )
    }

    /// A lower bound of the distance between body `i` and environment object `o`: their
    /// bounding boxes' gap along the boxes' face normals.
    fn env_box_lower(&self, s: &CollisionScratch, i: usize, o: usize) -> f64 {
        let e = &self.env[o];
        box_pair_gap(
            &s.world[i],
            &self.bodies[i].local_box,
            &e.pose_root_shape,
            &e.local_box,
        )
    }

    /// A lower bound of the distance between body `i` and `other`: the bounding spheres'
    /// gap, and while that is below `enough`, the capsules' gap, and while the larger is
    /// still below it, the bounding boxes' (the cheaper bounds first); the largest of them.
    #[inline(always)]
    fn lower_bound(&self, s: &CollisionScratch, i: usize, other: Body, enough: f64) -> f64 {
        let (centre, radius) = match other {
            Body::Link(j) => (Self::centre(&s.world[j]), self.bodies[j].radius),
            Body::Env(o) => (
                self.env[o].pose_root_shape.translation.vector,
                self.env[o].radius,
            ),
        };
        let mut lower =
            (Self::centre(&s.world[i]) - centre).norm() - self.bodies[i].radius - radius;
        if lower < enough {
            lower = lower.max(match other {
                Body::Link(j) => self.capsule_lower(s, i, j),
                Body::Env(o) => self.env_lower(s, i, o),
            });
        }
        if lower < enough {
            lower = lower.max(match other {
                Body::Link(j) => self.box_lower(s, i, j),
                Body::Env(o) => self.env_box_lower(s, i, o),
            });
        }
        lower
    }

    /// Whether bodies `i` and `j` overlap, and a lower bound of their distance: the gap of
    /// their bounding spheres, capsules or boxes, the first of them that proves the pair
    /// apart; else none (-inf), the intersection test deciding.
    fn self_hit(&self, s: &CollisionScratch, i: usize, j: usize) -> (bool, f64) {
        let (a, b) = (&self.bodies[i], &self.bodies[j]);
        let (wa, wb) = (&s.world[i], &s.world[j]);
        let r = a.radius + b.radius;
        let d2 = (Self::centre(wa) - Self::centre(wb)).norm_squared();
        if d2 > r * r {
            return (false, d2.sqrt() - r);
        }
        let gap = self.capsule_lower(s, i, j);
        if gap > SEPARATED {
            return (false, gap);
        }
        let gap = self.box_lower(s, i, j);
        if gap > SEPARATED {
            return (false, gap);
        }
        let hit = query::intersection_test(
            &to_pose(wa),
            a.shape.as_ref(),
            &to_pose(wb),
            b.shape.as_ref(),
        )
        .map(|x| x.intersecting)
        .unwrap_or(true);
        (hit, f64::NEG_INFINITY)
    }

    /// Whether body `i` overlaps environment object `o`, and a lower bound of their
    /// distance (as [`CollisionModel::self_hit`]'s).
    fn env_hit(&self, s: &CollisionScratch, i: usize, o: usize) -> (bool, f64) {
        let (a, e) = (&self.bodies[i], &self.env[o]);
        let wa = &s.world[i];
        let r = a.radius + e.radius;
        let d2 = (Self::centre(wa) - e.pose_root_shape.translation.vector).norm_squared();
        if d2 > r * r {
            return (false, d2.sqrt() - r);
        }
        let gap = self.env_lower(s, i, o);
        if gap > SEPARATED {
            return (false, gap);
        }
        let gap = self.env_box_lower(s, i, o);
        if gap > SEPARATED {
            return (false, gap);
        }
        let hit = query::intersection_test(
            &to_pose(wa),
            a.shape.as_ref(),
            &to_pose(&e.pose_root_shape),
            e.shape.as_ref(),
        )
        .map(|x| x.intersecting)
        .unwrap_or(true);
        (hit, f64::NEG_INFINITY)
    }

    /// Whether the state whose kinematics `fk` holds is free of collision: no body pair
    /// that counts (not adjacent, not allowed) overlaps, and no robot body overlaps an
    /// environment object unless `ex` allows that pair. Stops at the first hit.
    ///
    /// Successive queries on one scratch are usually close (the points of a segment
    /// walk): each pair keeps the gap of its bounding spheres, capsules or boxes (a lower
    /// bound of its distance) from the query that last measured it, less how far its
    /// bodies may have moved since, and a pair whose bound is still above 1e-6 m is free
    /// without being measured again. The answer is the same as without the bounds.
    pub fn is_free(&self, fk: &FkData, ex: &Exceptions, s: &mut CollisionScratch) -> bool {
        self.update(fk, s);
        let np = self.self_pairs.len() + self.env.len() * self.bodies.len();
        s.free
            .begin(self.id, np, &s.world, self.bodies.iter().map(|b| b.radius));
        let free = self.free_pairs(ex, s);
        if !free {
            // The pairs after the hit still hold bounds for the kept poses.
            s.free.bounds.fill(f64::NEG_INFINITY);
        }
        s.free.poses.clone_from(&s.world);
        free
    }

    /// [`CollisionModel::is_free`]'s pairs, their bounds brought to the current poses.
    fn free_pairs(&self, ex: &Exceptions, s: &mut CollisionScratch) -> bool {
        let nb = self.bodies.len();
        let ns = self.self_pairs.len();
        for o in 0..self.env.len() {
            for i in 0..nb {
                let k = ns + o * nb + i;
                let carried = s.free.bounds[k] - s.free.moved[i];
                if carried > TRUSTED {
                    s.free.bounds[k] = carried;
                    continue;
                }
                if ex.ignores(self.bodies[i].link, o) {
                    s.free.bounds[k] = f64::NEG_INFINITY;
                    continue;
                }
                let (hit, bound) = self.env_hit(s, i, o);
                s.free.bounds[k] = bound;
                if hit {
                    return false;
                }
            }
        }
        for (k, &(i, j)) in self.self_pairs.iter().enumerate() {
            let carried = s.free.bounds[k] - s.free.moved[i] - s.free.moved[j];
            if carried > TRUSTED {
                s.free.bounds[k] = carried;
                continue;
            }
            let (hit, bound) = self.self_hit(s, i, j);
            s.free.bounds[k] = bound;
            if hit {
                return false;
            }
        }
        true
    }

    /// Every colliding pair of the state, by name (link names and environment object
    /// names), each pair once.
    pub fn colliding_pairs(
        &self,
        fk: &FkData,
        ex: &Exceptions,
        s: &mut CollisionScratch,
    ) -> Vec<(String, String)> {
        self.update(fk, s);
        let mut out: Vec<(String, String)> = Vec::new();
        let mut push = |a: &str, b: &str| {
            let p = (a.to_string(), b.to_string());
            if !out.contains(&p) {
                out.push(p);
            }
        };
        for &(i, j) in &self.self_pairs {
            if self.self_hit(s, i, j).0 {
                push(
                    &self.link_names[self.bodies[i].link],
                    &self.link_names[self.bodies[j].link],
                );
            }
        }
        for o in 0..self.env.len() {
            for i in 0..self.bodies.len() {
                if !ex.ignores(self.bodies[i].link, o) && self.env_hit(s, i, o).0 {
                    push(&self.link_names[self.bodies[i].link], &self.env[o].name);
                }
            }
        }
        out
    }

    /// The smallest distance between any two bodies that count (0 when colliding), using
    /// the bounding spheres to skip pairs that cannot beat the best so far.
    pub fn clearance(&self, fk: &FkData, ex: &Exceptions, s: &mut CollisionScratch) -> Clearance {
        let (distance, pair) = self.nearest(fk, ex, s, f64::INFINITY);
        let between = match pair {
            Some((a, Body::Link(b), _)) => (
                self.link_names[self.bodies[a].link].clone(),
                self.link_names[self.bodies[b].link].clone(),
            ),
            Some((a, Body::Env(o), _)) => (
                self.link_names[self.bodies[a].link].clone(),
                self.env[o].name.clone(),
            ),
            None => (String::new(), String::new()),
        };
        Clearance { distance, between }
    }

    /// The clearance capped at `cap`: min(clearance, cap), m. Pairs whose bounding spheres
    /// are `cap` or more apart are never measured, so a state with every body beyond the
    /// cap costs only the sphere tests (what an objective that saturates at a margin needs).
    pub fn clearance_within(
        &self,
        fk: &FkData,
        ex: &Exceptions,
        s: &mut CollisionScratch,
        cap: f64,
    ) -> f64 {
        self.nearest(fk, ex, s, cap).0
    }

    /// The nearest pair of bodies closer than `cap`, with its closest points (what the
    /// gradient of the clearance needs); `None` when every pair is `cap` or more apart.
    pub fn nearest_points(
        &self,
        fk: &FkData,
        ex: &Exceptions,
        s: &mut CollisionScratch,
        cap: f64,
    ) -> Option<Witness> {
        let (distance, pair) = self.nearest(fk, ex, s, cap);
        let (a, other, points) = pair?;
        Some(Witness {
            distance,
            link: self.bodies[a].link,
            other_link: match other {
                Body::Link(b) => Some(self.bodies[b].link),
                Body::Env(_) => None,
            },
            points,
        })
    }

    /// The smallest distance below `cap` (else `cap`), the pair at it (a body index and
    /// the other body) and its closest points (world frame; `None` when they overlap).
    ///
    /// The pairs are those of the self pairs, then each environment object against each
    /// body; of pairs at the same distance, the first in that order is reported. The pair
    /// nearest at the scratch's last query is measured first: consecutive queries are
    /// usually of nearby states with the same nearest pair, and with its distance as the
    /// bound from the start the other pairs' bounding volumes rule most of them out. The
    /// result is the same as in order (a pair's closest points do not depend on the bound
    /// it is measured within, when it lies within it). Each pair also keeps the lower bound
    /// of its distance its bounding volumes last gave, less how far its bodies may have
    /// moved since; a pair whose bound is at least the best so far is not looked at again.
    #[allow(clippy::type_complexity)]
    fn nearest(
        &self,
        fk: &FkData,
        ex: &Exceptions,
        s: &mut CollisionScratch,
        cap: f64,
    ) -> (
        f64,
        Option<(usize, Body, Option<(Vector3<f64>, Vector3<f64>)>)>,
    ) {
        self.update(fk, s);
        let pairs = self.self_pairs.len();
        let bodies = self.bodies.len();
        let np = pairs + self.env.len() * bodies;
        if s.near
            .begin(self.id, np, &s.world, self.bodies.iter().map(|b| b.radius))
        {
            s.nearest = None;
        }
        // Out of the scratch while its poses are borrowed by the measurements.
        let mut bounds = std::mem::take(&mut s.near.bounds);
        let moved = std::mem::take(&mut s.near.moved);
        // A pair by its place in the order: self pair k at k, body i against environment
        // object o at pairs + o * bodies + i.
        let resolve = |k: usize| -> Option<(usize, Body)> {
            if k < pairs {
                let (i, j) = self.self_pairs[k];
                Some((i, Body::Link(j)))
            } else {
                let (o, i) = ((k - pairs) / bodies, (k - pairs) % bodies);
                (o < self.env.len()).then_some((i, Body::Env(o)))
            }
        };
        let mut best = cap;
        let mut found: Option<(usize, usize, Body, Option<(Vector3<f64>, Vector3<f64>)>)> = None;
        let first = s.nearest.and_then(|k| {
            let (i, other) = resolve(k)?;
            let ignored = match other {
                Body::Env(o) => ex.ignores(self.bodies[i].link, o),
                Body::Link(_) => false,
            };
            (!ignored).then_some((k, i, other))
        });
        let world = &s.world;
        let mut measure = |k: usize, i: usize, other: Body, best: &mut f64| {
            let (pb, sb) = match other {
                Body::Link(j) => (&world[j], self.bodies[j].shape.as_ref()),
                Body::Env(o) => (&self.env[o].pose_root_shape, self.env[o].shape.as_ref()),
            };
            // Closest points within the best so far: a pair farther away is not measured
            // exactly (Disjoint).
            let (pa, sa) = (&world[i], self.bodies[i].shape.as_ref());
            let (d, points) = match query::closest_points(&to_pose(pa), sa, &to_pose(pb), sb, *best)
            {
                Ok(ClosestPoints::WithinMargin(p, q)) => {
                    let (p, q) = (Vector3::new(p.x, p.y, p.z), Vector3::new(q.x, q.y, q.z));
                    ((q - p).norm(), Some((p, q)))
                }
                Ok(ClosestPoints::Intersecting) | Err(_) => (0.0, None),
                Ok(ClosestPoints::Disjoint) => return,
            };
            // A tie goes to the earlier pair in the order (the one measured first may come
            // later in it).
            let earlier = found.as_ref().is_some_and(|f| k < f.0);
            if d < *best || (d == *best && earlier) {
                *best = d;
                found = Some((k, i, other, points));
            }
        };
        if let Some((k, i, other)) = first {
            measure(k, i, other, &mut best);
        }
        let skip = first.map(|f| f.0);
        for (k, &(i, j)) in self.self_pairs.iter().enumerate() {
            if skip == Some(k) {
                continue;
            }
            let carried = bounds[k] - moved[i] - moved[j];
            bounds[k] = carried;
            if carried >= best {
                continue;
            }
            let lower = self.lower_bound(s, i, Body::Link(j), best);
            bounds[k] = carried.max(lower);
            if lower >= best {
                continue;
            }
            measure(k, i, Body::Link(j), &mut best);
        }
        for o in 0..self.env.len() {
            for (i, a) in self.bodies.iter().enumerate() {
                let k = pairs + o * bodies + i;
                if skip == Some(k) {
                    continue;
                }
                let carried = bounds[k] - moved[i];
                bounds[k] = carried;
                if ex.ignores(a.link, o) || carried >= best {
                    continue;
                }
                let lower = self.lower_bound(s, i, Body::Env(o), best);
                bounds[k] = carried.max(lower);
                if lower >= best {
                    continue;
                }
                measure(k, i, Body::Env(o), &mut best);
            }
        }
        // The first pair's bound, carried (it was measured, not bounded).
        if let Some((k, i, other)) = first {
            bounds[k] -= moved[i]
                + match other {
                    Body::Link(j) => moved[j],
                    Body::Env(_) => 0.0,
                };
        }
        s.near.bounds = bounds;
        s.near.moved = moved;
        s.near.poses.clone_from(&s.world);
        s.nearest = found.as_ref().map(|f| f.0);
        (
            best.max(0.0),
            found.map(|(_, i, other, points)| (i, other, points)),
        )
    }

    /// Checks the straight joint-space segment from `q0` to `q1`: its end states and the
    /// interior points of the one motion rule ([`crate::planner::motion`]): `t = k / n`,
    /// `k = 0..=n`, with `n` the smallest even count, at least 2, such that no joint moves
    /// more than `resolution` (rad or m) between checked states. `fk` is scratch.
    #[allow(clippy::too_many_arguments)]
    pub fn check_segment(
        &self,
        robot: &Robot,
        q0: &[f64],
        q1: &[f64],
        resolution: f64,
        ex: &Exceptions,
        fk: &mut FkData,
        s: &mut CollisionScratch,
    ) -> Result<SegmentCheck, RobotError> {
        if q0.len() != robot.dof() || q1.len() != robot.dof() {
            return Err(RobotError::JointCount {
                expected: robot.dof(),
                got: if q0.len() != robot.dof() {
                    q0.len()
                } else {
                    q1.len()
                },
            });
        }
        let n = segment_parts(max_abs_diff(q0, q1), resolution, 2);
        let mut q = vec![0.0; q0.len()];
        for k in 0..=n {
            let t = k as f64 / n as f64;
            for ((qi, a), b) in q.iter_mut().zip(q0).zip(q1) {
                *qi = a + (b - a) * t;
            }
            robot.forward_kinematics(&q, fk)?;
            if !self.is_free(fk, ex, s) {
                return Ok(SegmentCheck::Collides {
                    t,
                    pairs: self.colliding_pairs(fk, ex, s),
                });
            }
        }
        Ok(SegmentCheck::Free { states: n + 1 })
    }
}

#[cfg(test)]
mod tests {
    use super::motion_bound;
    use nalgebra::{Isometry3, UnitQuaternion, Vector3};
    use rand::{RngExt, SeedableRng};

    /// The bound against the displacement of points on the sphere of the radius (where it
    /// is largest), for small and large turns and for quaternions of either sign.
    #[test]
    fn motion_bound_holds_and_is_tight_for_points_at_the_radius() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut next = || rng.random_range(-0.5..0.5);
        let mut tightest: f64 = 0.0;
        for k in 0..2000 {
            let scale = [1e-3, 0.05, 1.0, 6.0][k % 4];
            let axis = Vector3::new(next(), next(), next());
            let from = Isometry3::from_parts(
                Vector3::new(next(), next(), next()).into(),
                UnitQuaternion::from_scaled_axis(axis * 6.0),
            );
            let turn =
                UnitQuaternion::from_scaled_axis(Vector3::new(next(), next(), next()) * scale);
            let mut to = from;
            to.rotation = turn * from.rotation;
            if k % 2 == 1 {
                // The same rotation by the other quaternion.
                to.rotation = UnitQuaternion::new_unchecked(-to.rotation.into_inner());
            }
            to.translation.vector += Vector3::new(next(), next(), next()) * 0.01;
            let radius = 0.55 + next();
            let bound = motion_bound(&to, &from, radius);
            for _ in 0..20 {
                let v = Vector3::new(next(), next(), next()).normalize() * radius;
                let moved =
                    (to * nalgebra::Point3::from(v) - from * nalgebra::Point3::from(v)).norm();
                assert!(
                    moved <= bound * (1.0 + 1e-12) + 1e-15,
                    "{moved} > {bound} (case {k})"
                );
                tightest = tightest.max(moved / bound);
            }
        }
        assert!(tightest > 0.9, "the bound is loose everywhere: {tightest}");
    }

    /// The lower bounds `self_hit` and `env_hit` give (the bounding spheres' gap, the
    /// capsules' gap) never exceed the distance parry measures, and their verdicts are
    /// parry's intersection tests, for every pair at seeded configurations of CloPeMa by
    /// its table.
    #[test]
    fn pair_bounds_are_below_the_distances() {
        use crate::collision::{AllowedPairs, CollisionModel, EnvObject};
        use crate::robot::{FkData, Robot, Srdf};
        let dir = env!("CARGO_MANIFEST_DIR");
        let robot = Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap();
        let srdf = Srdf::from_file(format!("{dir}/robots/clopema.srdf"), &robot).unwrap();
        let allowed = AllowedPairs::from_srdf(&srdf, &robot);
        let table = EnvObject::table("table", 0.0, -1.2, 0.777, 2.4, 0.9, 0.0).unwrap();
        let model = CollisionModel::new(&robot, &allowed, vec![table]).unwrap();
        let mut s = model.scratch();
        let mut fk = FkData::new(&robot);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (lo, hi) = (robot.lower_limits(), robot.upper_limits());
        let (mut bounded, mut capsules, mut hits) = (0, 0, 0);
        for _ in 0..200 {
            let q: Vec<f64> = lo
                .iter()
                .zip(&hi)
                .map(|(a, b)| rng.random_range(*a..*b))
                .collect();
            robot.forward_kinematics(&q, &mut fk).unwrap();
            model.update(&fk, &mut s);
            let mut check = |(hit, bound): (bool, f64), pa, sa, pb, sb| {
                let pa = super::to_pose(pa);
                let pb = super::to_pose(pb);
                let d = parry3d_f64::query::distance(&pa, sa, &pb, sb)
                    .unwrap()
                    .distance;
                let touching = parry3d_f64::query::intersection_test(&pa, sa, &pb, sb)
                    .unwrap()
                    .intersecting;
                assert!(bound <= d + 1e-12, "bound {bound} above the distance {d}");
                assert_eq!(hit, touching, "bound {bound}, distance {d}");
                hits += usize::from(hit);
                bounded += usize::from(bound > 0.0);
                capsules += usize::from(bound.is_finite() && bound <= super::SEPARATED);
            };
            for &(i, j) in &model.self_pairs {
                let (a, b) = (&model.bodies[i], &model.bodies[j]);
                check(
                    model.self_hit(&s, i, j),
                    &s.world[i],
                    a.shape.as_ref(),
                    &s.world[j],
                    b.shape.as_ref(),
                );
            }
            for (o, e) in model.env.iter().enumerate() {
                for (i, a) in model.bodies.iter().enumerate() {
                    check(
                        model.env_hit(&s, i, o),
                        &s.world[i],
                        a.shape.as_ref(),
                        &e.pose_root_shape,
                        e.shape.as_ref(),
                    );
                }
            }
        }
        assert!(
            bounded > 1000 && hits > 50,
            "{bounded} bounds above zero, {capsules} capsule gaps at most zero, {hits} hits"
        );
    }
}
