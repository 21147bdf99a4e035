//! Bounding capsules: the second, tighter pre-test of the broad phase.
//!
//! A bounding sphere is loose around an elongated link (CloPeMa's 0.175 x 0.175 x 0.8 m
//! upper arm: a sphere of radius 0.42 m, a capsule of radius 0.124 m). Where two bodies'
//! spheres overlap, the distance between their capsules' segments minus the two radii is
//! a lower bound of their distance that is far closer to it, and costs a segment-segment
//! distance instead of a GJK run. A capsule is in turn loose around a box's faces (the
//! upper arm's by 0.124 - 0.0875 = 0.037 m): the third pre-test is the gap between the
//! bodies' bounding boxes along their six face normals ([`box_pair_gap`]), which is the
//! distance where two boxes face each other. They only ever skip pairs that cannot touch
//! (or cannot beat the nearest pair so far), so every query answers exactly as without
//! them.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::shape::Shape;

/// A capsule in a body's shape frame: the segment from `a` to `b`, and `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Capsule {
    pub a: Point3<f64>,
    pub b: Point3<f64>,
    pub radius: f64,
}

impl Capsule {
    /// A capsule that contains `shape`: along the longest axis of its local bounding box,
    /// over that box's length, with the radius of the box's cross-section corner.
    pub fn around(shape: &dyn Shape) -> Capsule {
        let aabb = shape.compute_local_aabb();
        let lo = Vector3::new(aabb.mins.x, aabb.mins.y, aabb.mins.z);
        let hi = Vector3::new(aabb.maxs.x, aabb.maxs.y, aabb.maxs.z);
        let centre = (lo + hi) / 2.0;
        let half = (hi - lo) / 2.0;
        let axis = half.imax();
        let mut along = Vector3::zeros();
        along[axis] = half[axis];
        let mut cross = half;
        cross[axis] = 0.0;
        Capsule {
            a: Point3::from(centre - along),
            b: Point3::from(centre + along),
            radius: cross.norm(),
        }
    }

    /// The segment's end points in the world, for a shape at `pose`.
    pub fn world(&self, pose: &Isometry3<f64>) -> (Point3<f64>, Point3<f64>) {
        (pose * self.a, pose * self.b)
    }
}

/// A lower bound of the distance between two shapes whose bounding capsules are `ca` at
/// world segment `(p0, p1)` and `cb` at `(q0, q1)` (negative when the capsules overlap).
pub(crate) fn capsule_gap(
    (p0, p1): (Point3<f64>, Point3<f64>),
    ra: f64,
    (q0, q1): (Point3<f64>, Point3<f64>),
    rb: f64,
) -> f64 {
    segment_distance(&p0, &p1, &q0, &q1) - ra - rb
}

/// A lower bound of the distance between the segment p0-p1 and the box `[lo, hi]` (both in
/// the box's frame): the largest gap between them along one of the box's axes (0 when
/// every axis overlaps).
pub(crate) fn box_gap(
    p0: &Point3<f64>,
    p1: &Point3<f64>,
    (lo, hi): &(Vector3<f64>, Vector3<f64>),
) -> f64 {
    let mut gap = 0.0f64;
    for k in 0..3 {
        let (a, b) = (p0[k].min(p1[k]), p0[k].max(p1[k]));
        gap = gap.max(lo[k] - b).max(a - hi[k]);
    }
    gap
}

/// A lower bound of the distance between two boxes, each given by its pose and its
/// corners in its own frame: the largest gap between their projections onto one of the
/// six face normals (the separating-axis test's face axes; the distance along any unit
/// axis is at most the distance). At or below 0 where every one of those axes overlaps.
/// For the bounding boxes of two bodies it bounds the bodies' distance too.
pub(crate) fn box_pair_gap(
    pa: &Isometry3<f64>,
    (alo, ahi): &(Vector3<f64>, Vector3<f64>),
    pb: &Isometry3<f64>,
    (blo, bhi): &(Vector3<f64>, Vector3<f64>),
) -> f64 {
    let (ha, hb) = ((ahi - alo) * 0.5, (bhi - blo) * 0.5);
    let ca = pa * Point3::from((alo + ahi) * 0.5);
    let cb = pb * Point3::from((blo + bhi) * 0.5);
    // B's axes in A's frame (column k is b_k), and the centres' offset in both frames.
    let r = (pa.rotation.inverse() * pb.rotation).to_rotation_matrix();
    let r = r.matrix();
    let t = pa.rotation.inverse_transform_vector(&(cb - ca));
    let u = r.transpose() * t;
    let mut gap = f64::NEG_INFINITY;
    for i in 0..3 {
        let spread_b = hb[0] * r[(i, 0)].abs() + hb[1] * r[(i, 1)].abs() + hb[2] * r[(i, 2)].abs();
        gap = gap.max(t[i].abs() - ha[i] - spread_b);
        let spread_a = ha[0] * r[(0, i)].abs() + ha[1] * r[(1, i)].abs() + ha[2] * r[(2, i)].abs();
        gap = gap.max(u[i].abs() - hb[i] - spread_a);
    }
    gap
}

/// The distance between the segments p0-p1 and q0-q1 (Ericson, "Real-Time Collision
/// Detection", 2005, section 5.1.9: the closest points by clamped parameters).
pub(crate) fn segment_distance(
    p0: &Point3<f64>,
    p1: &Point3<f64>,
    q0: &Point3<f64>,
    q1: &Point3<f64>,
) -> f64 {
    let d1 = p1 - p0;
    let d2 = q1 - q0;
    let r = p0 - q0;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    const EPS: f64 = 1e-18;
    let (s, t) = if a <= EPS && e <= EPS {
        (0.0, 0.0)
    } else if a <= EPS {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= EPS {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s = if denom > EPS * a * e {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p0 + d1 * s) - (q0 + d2 * t)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d_f64::shape::{Ball, Cuboid, Cylinder};
    use proptest::prelude::*;

    /// The distance between two segments by dense sampling of both (an upper bound that
    /// converges to it from above).
    fn sampled(p0: &Point3<f64>, p1: &Point3<f64>, q0: &Point3<f64>, q1: &Point3<f64>) -> f64 {
        let n = 400;
        let mut best = f64::INFINITY;
        for i in 0..=n {
            let p = p0 + (p1 - p0) * (i as f64 / n as f64);
            // Closest point of the other segment to p, exactly (a point-segment distance).
            let d = q1 - q0;
            let t = if d.norm_squared() > 0.0 {
                ((p - q0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            best = best.min((p - (q0 + d * t)).norm());
        }
        best
    }

    /// A box's pose and corners, and parry's cuboid and pose for the same box.
    fn boxed(
        pose: Isometry3<f64>,
        centre: Vector3<f64>,
        half: Vector3<f64>,
    ) -> (
        (Vector3<f64>, Vector3<f64>),
        Cuboid,
        parry3d_f64::math::Pose,
    ) {
        let shape = Cuboid::new(parry3d_f64::math::Vector::new(half.x, half.y, half.z));
        let at: Isometry3<f64> = pose * nalgebra::Translation3::from(centre);
        ((centre - half, centre + half), shape, at.into())
    }

    fn pose() -> impl Strategy<Value = Isometry3<f64>> {
        (point(), point()).prop_map(|(t, r)| {
            Isometry3::from_parts(
                nalgebra::Translation3::from(t.coords * 0.6),
                nalgebra::UnitQuaternion::from_scaled_axis(r.coords * 3.0),
            )
        })
    }

    fn half() -> impl Strategy<Value = Vector3<f64>> {
        (0.01..0.4f64, 0.01..0.4f64, 0.01..0.4f64).prop_map(|(x, y, z)| Vector3::new(x, y, z))
    }

    /// Boxes side by side along the first axis of both, their other faces overlapping,
    /// turned and moved together: their face-axis gap is their distance (parry's).
    #[test]
    fn box_pair_gap_is_the_distance_of_boxes_face_to_face() {
        use nalgebra::{Translation3, UnitQuaternion};
        let mut rng = 0.37f64;
        let mut next = || {
            rng = (rng * 9301.0 + 49297.0) % 233280.0;
            rng / 233280.0
        };
        for _ in 0..200 {
            let common = Isometry3::from_parts(
                Translation3::new(next(), next(), next()),
                UnitQuaternion::from_scaled_axis(
                    Vector3::new(next() - 0.5, next() - 0.5, next() - 0.5) * 6.0,
                ),
            );
            let ha = Vector3::new(0.1 + next() * 0.3, 0.2, 0.2);
            let hb = Vector3::new(0.1 + next() * 0.3, 0.1, 0.1);
            let gap = 0.01 + next() * 0.5;
            let pa = common;
            let pb = common * Translation3::new(ha.x + hb.x + gap, 0.0, 0.0);
            let (a, sha, wa) = boxed(pa, Vector3::zeros(), ha);
            let (b, shb, wb) = boxed(pb, Vector3::zeros(), hb);
            let truth = parry3d_f64::query::distance(&wa, &sha, &wb, &shb)
                .unwrap()
                .distance;
            assert!((truth - gap).abs() < 1e-9, "parry {truth}, built {gap}");
            let g = box_pair_gap(&pa, &a, &pb, &b);
            assert!((g - truth).abs() < 1e-12, "gap {g}, distance {truth}");
            // And with B's frame on the other side: B's face axes give it.
            let g = box_pair_gap(&pb, &b, &pa, &a);
            assert!((g - truth).abs() < 1e-12, "gap {g}, distance {truth}");
        }
    }

    fn point() -> impl Strategy<Value = Point3<f64>> {
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y, z)| Point3::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 500, failure_persistence: None, ..ProptestConfig::default() })]

        /// Two boxes of any size, offset from their frames, in any poses: the face-axis gap
        /// never exceeds parry's distance of the boxes.
        #[test]
        fn box_pair_gap_bounds_parry_distance(
            pa in pose(), ca in point(), ha in half(),
            pb in pose(), cb in point(), hb in half(),
        ) {
            let (a, sa, wa) = boxed(pa, ca.coords * 0.2, ha);
            let (b, sb, wb) = boxed(pb, cb.coords * 0.2, hb);
            let truth = parry3d_f64::query::distance(&wa, &sa, &wb, &sb).unwrap().distance;
            let g = box_pair_gap(&pa, &a, &pb, &b);
            prop_assert!(g <= truth + 1e-12, "gap {g} above the distance {truth}");
        }

        /// Against the sampled distance: never above it, and within the sampling's error
        /// (a step of at most 2 / 400 along p's segment moves p by at most 0.0087).
        #[test]
        fn segment_distance_matches_sampling(p0 in point(), p1 in point(), q0 in point(), q1 in point()) {
            let exact = segment_distance(&p0, &p1, &q0, &q1);
            let s = sampled(&p0, &p1, &q0, &q1);
            prop_assert!(exact <= s + 1e-12, "exact {exact} above sampled {s}");
            prop_assert!(s - exact <= 0.0087, "exact {exact} far below sampled {s}");
        }

        /// Parallel and degenerate segments (the clamped branches).
        #[test]
        fn parallel_and_point_segments(p0 in point(), q0 in point(), dir in point(), len in 0.0..1.0f64, shift in -2.0..2.0f64) {
            let p1 = p0 + dir.coords * len;
            let q1 = q0 + dir.coords * len * shift;
            let exact = segment_distance(&p0, &p1, &q0, &q1);
            let s = sampled(&p0, &p1, &q0, &q1).min(sampled(&q0, &q1, &p0, &p1));
            prop_assert!(exact <= s + 1e-12);
            prop_assert!(s - exact <= 0.0087 * (1.0 + len * shift.abs()));
        }
    }

    /// The capsule contains its shape: every vertex of a box, and the rim of a cylinder,
    /// lies within the radius of the segment.
    #[test]
    fn capsule_contains_its_shape() {
        let boxed = Cuboid::new(parry3d_f64::math::Vector::new(0.0875, 0.0875, 0.4));
        let c = Capsule::around(&boxed);
        assert!((c.radius - (2.0f64).sqrt() * 0.0875).abs() < 1e-12);
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-1.0, 1.0] {
                    let v = Point3::new(0.0875 * sx, 0.0875 * sy, 0.4 * sz);
                    let d = segment_distance(&v, &v, &c.a, &c.b);
                    assert!(
                        d <= c.radius + 1e-12,
                        "vertex {v:?} at {d} outside {}",
                        c.radius
                    );
                }
            }
        }
        let cyl = Cylinder::new(0.3, 0.05);
        let c = Capsule::around(&cyl);
        for k in 0..64 {
            let a = k as f64 / 64.0 * std::f64::consts::TAU;
            for y in [-0.3, 0.3] {
                let v = Point3::new(0.05 * a.cos(), y, 0.05 * a.sin());
                assert!(segment_distance(&v, &v, &c.a, &c.b) <= c.radius + 1e-12);
            }
        }
        let ball = Ball::new(0.2);
        assert!((Capsule::around(&ball).radius - (0.08f64).sqrt()).abs() < 1e-12);
    }

    /// The box gap is a lower bound of a capsule's distance to a box: against parry's
    /// distance of the capsule itself.
    #[test]
    fn box_gap_bounds_parry_distance() {
        let table = Cuboid::new(parry3d_f64::math::Vector::new(1.2, 0.45, 0.39));
        let lo_hi = (
            Vector3::new(-1.2, -0.45, -0.39),
            Vector3::new(1.2, 0.45, 0.39),
        );
        let mut separated = 0;
        for k in 0..300 {
            let a = k as f64 * 0.61;
            let p0 = Point3::new(1.5 * a.sin(), 0.8 * a.cos(), 0.2 + 0.4 * (0.3 * a).sin());
            let p1 = p0 + Vector3::new(0.3 * a.cos(), 0.2, -0.3 * (0.7 * a).sin());
            let r = 0.05;
            let capsule = parry3d_f64::shape::Capsule::new(
                parry3d_f64::math::Vector::new(p0.x, p0.y, p0.z),
                parry3d_f64::math::Vector::new(p1.x, p1.y, p1.z),
                r,
            );
            let id = parry3d_f64::math::Pose::identity();
            let truth = parry3d_f64::query::distance(&id, &table, &id, &capsule)
                .unwrap()
                .distance;
            let gap = box_gap(&p0, &p1, &lo_hi) - r;
            assert!(gap <= truth + 1e-9, "gap {gap} above the distance {truth}");
            if gap > 0.0 {
                separated += 1;
            }
        }
        assert!(separated > 50, "only {separated} of 300 separated");
    }

    /// The gap is a lower bound of the true distance between two boxes (parry's), and
    /// tighter than the spheres' for long boxes side by side.
    #[test]
    fn gap_bounds_parry_distance() {
        let long = Cuboid::new(parry3d_f64::math::Vector::new(0.0875, 0.0875, 0.4));
        let c = Capsule::around(&long);
        let mut tighter = 0;
        for k in 0..200 {
            let a = k as f64 * 0.37;
            let pa = Isometry3::new(Vector3::zeros(), Vector3::new(0.0, a.sin(), 0.0));
            let pb = Isometry3::new(
                Vector3::new(0.3 + 0.2 * a.cos(), 0.1 * a.sin(), 0.05 * k as f64 % 0.5),
                Vector3::new(a.cos() * 0.7, 0.0, a),
            );
            let truth = parry3d_f64::query::distance(
                &Into::<parry3d_f64::math::Pose>::into(pa),
                &long,
                &Into::<parry3d_f64::math::Pose>::into(pb),
                &long,
            )
            .unwrap()
            .distance;
            let gap = capsule_gap(c.world(&pa), c.radius, c.world(&pb), c.radius);
            assert!(gap <= truth + 1e-9, "gap {gap} above the distance {truth}");
            let sphere = (pa.translation.vector - pb.translation.vector).norm()
                - 2.0 * Vector3::new(0.0875, 0.0875, 0.4).norm();
            if gap > sphere + 0.1 {
                tighter += 1;
            }
        }
        assert!(
            tighter > 100,
            "capsules tighter by 0.1 m in only {tighter} of 200"
        );
    }
}
