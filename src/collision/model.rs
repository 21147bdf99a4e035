//! The collision model: one body per URDF collision element, the environment, and the
//! list of body pairs that must be tested.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::shape::SharedShape;

use super::capsule::Capsule;
use super::{AllowedPairs, CollisionError, PaddingError};
use crate::robot::{Geometry, JointKind, Robot};

/// One collision shape attached to a robot link.
#[derive(Clone)]
pub(crate) struct Body {
    /// Robot link index.
    pub link: usize,
    /// Pose of the shape in the link frame.
    pub pose_link_shape: Isometry3<f64>,
    pub shape: SharedShape,
    /// Radius of a sphere about the shape origin that contains the shape.
    pub radius: f64,
    /// A capsule that contains the shape, in the shape frame.
    pub capsule: Capsule,
    /// The shape's bounding box in its own frame (lower and upper corner).
    pub local_box: (Vector3<f64>, Vector3<f64>),
}

/// A fixed obstacle of the environment, in the robot's root frame.
#[derive(Clone)]
pub struct EnvObject {
    /// The object's name (collision reports and exceptions use it).
    pub name: String,
    /// Pose of the shape in the robot's root frame.
    pub pose_root_shape: Isometry3<f64>,
    pub(crate) shape: SharedShape,
    pub(crate) radius: f64,
    /// The shape's bounding box in its own frame (lower and upper corner).
    pub(crate) local_box: (Vector3<f64>, Vector3<f64>),
    /// The inverse of `pose_root_shape`.
    pub(crate) pose_shape_root: Isometry3<f64>,
}

impl std::fmt::Debug for EnvObject {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EnvObject")
            .field("name", &self.name)
            .field("pose_root_shape", &self.pose_root_shape)
            .finish()
    }
}

impl EnvObject {
    /// A box with the given centre pose and full edge lengths.
    pub fn cuboid(
        name: &str,
        pose_root_centre: Isometry3<f64>,
        size: Vector3<f64>,
    ) -> Result<EnvObject, CollisionError> {
        if !size.iter().all(|v| v.is_finite() && *v > 0.0) {
            return Err(CollisionError::BadEnvironment {
                name: name.to_string(),
                what: format!(
                    "box size must be positive and finite, got [{}, {}, {}]",
                    size.x, size.y, size.z
                ),
            });
        }
        if !pose_root_centre
            .translation
            .vector
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(CollisionError::BadEnvironment {
                name: name.to_string(),
                what: "box centre must be finite".into(),
            });
        }
        let half = size / 2.0;
        let shape = SharedShape::cuboid(half.x, half.y, half.z);
        Ok(EnvObject {
            name: name.to_string(),
            pose_root_shape: pose_root_centre,
            local_box: local_box(shape.as_ref()),
            pose_shape_root: pose_root_centre.inverse(),
            shape,
            radius: half.norm(),
        })
    }

    /// A horizontal slab: its top face at height `top_z` (any sign: the robot's root frame
    /// may lie above or below the table), `thickness` deep, centred at (`centre_x`,
    /// `centre_y`), `size_x` by `size_y`, turned by `yaw` about z.
    #[allow(clippy::too_many_arguments)]
    pub fn slab(
        name: &str,
        centre_x: f64,
        centre_y: f64,
        top_z: f64,
        thickness: f64,
        size_x: f64,
        size_y: f64,
        yaw: f64,
    ) -> Result<EnvObject, CollisionError> {
        if !(top_z.is_finite() && yaw.is_finite()) {
            return Err(CollisionError::BadEnvironment {
                name: name.to_string(),
                what: format!("top height {top_z} and yaw {yaw} must be finite"),
            });
        }
        EnvObject::cuboid(
            name,
            Isometry3::from_parts(
                Translation3::new(centre_x, centre_y, top_z - thickness / 2.0),
                UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            ),
            Vector3::new(size_x, size_y, thickness),
        )
    }

    /// A table: a solid box from the floor (z = 0) up to `top_z`, centred at
    /// (`centre_x`, `centre_y`), `size_x` by `size_y`, turned by `yaw` about z.
    pub fn table(
        name: &str,
        centre_x: f64,
        centre_y: f64,
        top_z: f64,
        size_x: f64,
        size_y: f64,
        yaw: f64,
    ) -> Result<EnvObject, CollisionError> {
        if !(top_z.is_finite() && top_z > 0.0) {
            return Err(CollisionError::BadEnvironment {
                name: name.to_string(),
                what: format!("table top height must be positive and finite, got {top_z}"),
            });
        }
        EnvObject::cuboid(
            name,
            Isometry3::from_parts(
                Translation3::new(centre_x, centre_y, top_z / 2.0),
                UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
            ),
            Vector3::new(size_x, size_y, top_z),
        )
    }
}

/// Pairs of (robot link, environment object) that a task step allows to touch, e.g. the
/// gripper finger that slides on the table while grasping.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Exceptions {
    /// (link index, environment object index).
    pub ignore: Vec<(usize, usize)>,
}

impl Exceptions {
    /// No exceptions.
    pub fn none() -> Exceptions {
        Exceptions::default()
    }

    /// Adds the exception `link` may touch `object` (both by name).
    pub fn allow(
        mut self,
        model: &CollisionModel,
        link: &str,
        object: &str,
    ) -> Result<Exceptions, CollisionError> {
        let l = model
            .link_names
            .iter()
            .position(|n| n == link)
            .ok_or_else(|| CollisionError::UnknownLink2 {
                name: link.to_string(),
            })?;
        let o = model
            .env
            .iter()
            .position(|e| e.name == object)
            .ok_or_else(|| CollisionError::UnknownObject {
                name: object.to_string(),
            })?;
        self.ignore.push((l, o));
        Ok(self)
    }

    pub(crate) fn ignores(&self, link: usize, object: usize) -> bool {
        self.ignore.iter().any(|&(l, o)| l == link && o == object)
    }
}

/// Collision geometry of a robot and its environment. Immutable and shared between
/// threads; queries take a per-thread [`super::CollisionScratch`].
#[derive(Clone)]
pub struct CollisionModel {
    pub(crate) bodies: Vec<Body>,
    pub(crate) link_names: Vec<String>,
    /// allowed[a * n + b]: links a and b never count as colliding.
    pub(crate) allowed: Vec<bool>,
    pub(crate) n_links: usize,
    /// Body index pairs tested for self-collision.
    pub(crate) self_pairs: Vec<(usize, usize)>,
    pub(crate) env: Vec<EnvObject>,
    /// This geometry's identity (its clones share it; a padded model has its own): a
    /// scratch keeps the separation bounds of one model's pairs only.
    pub(crate) id: u64,
}

/// The next model identity.
fn next_id() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl std::fmt::Debug for CollisionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CollisionModel")
            .field("bodies", &self.bodies.len())
            .field("self_pairs", &self.self_pairs.len())
            .field("env", &self.env)
            .finish()
    }
}

/// The bounding box of `shape` in its own frame, as nalgebra vectors.
fn local_box(shape: &dyn parry3d_f64::shape::Shape) -> (Vector3<f64>, Vector3<f64>) {
    let b = shape.compute_local_aabb();
    (
        Vector3::new(b.mins.x, b.mins.y, b.mins.z),
        Vector3::new(b.maxs.x, b.maxs.y, b.maxs.z),
    )
}

fn shape_of(
    geometry: &Geometry,
    link: &str,
) -> Result<(SharedShape, Isometry3<f64>, f64), CollisionError> {
    Ok(match geometry {
        Geometry::Box { size } => {
            let h = size / 2.0;
            (
                SharedShape::cuboid(h.x, h.y, h.z),
                Isometry3::identity(),
                h.norm(),
            )
        }
        // parry's cylinder runs along its local y axis, URDF's along z: turn y onto z.
        Geometry::Cylinder { radius, length } => (
            SharedShape::cylinder(length / 2.0, *radius),
            Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2),
            (radius * radius + length * length / 4.0).sqrt(),
        ),
        Geometry::Capsule { radius, length } => (
            SharedShape::capsule_z(length / 2.0, *radius),
            Isometry3::identity(),
            radius + length / 2.0,
        ),
        Geometry::Sphere { radius } => (SharedShape::ball(*radius), Isometry3::identity(), *radius),
        Geometry::Mesh(mesh) => {
            // Built once per loaded robot and shared by every model made from it.
            let shape = match mesh.shape.get() {
                Some(s) => s.clone(),
                None => {
                    let built = mesh_shape(mesh, link)?;
                    mesh.shape.get_or_init(|| built).clone()
                }
            };
            let radius = mesh
                .hull
                .iter()
                .map(|p| p.coords.norm())
                .fold(0.0, f64::max)
                + mesh.margin;
            (shape, Isometry3::identity(), radius)
        }
    })
}

/// The collision shape of a mesh: its hull, or the union of the parts of a concave mesh,
/// grown by its margin, which contains every mesh vertex (robot::mesh).
fn mesh_shape(mesh: &crate::robot::ConvexMesh, link: &str) -> Result<SharedShape, CollisionError> {
    let hull = |pts: &[Point3<f64>]| {
        let pts: Vec<parry3d_f64::math::Vector> = pts
            .iter()
            .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
            .collect();
        if mesh.margin > 0.0 {
            SharedShape::round_convex_hull(&pts, mesh.margin)
        } else {
            SharedShape::convex_hull(&pts)
        }
        .ok_or_else(|| CollisionError::Mesh {
            link: link.to_string(),
            filename: mesh.uri.clone(),
        })
    };
    if mesh.parts.is_empty() {
        return hull(&mesh.hull);
    }
    let mut parts = Vec::with_capacity(mesh.parts.len());
    for part in mesh.parts.iter() {
        parts.push((parry3d_f64::math::Pose::identity(), hull(part)?));
    }
    Ok(SharedShape::compound(parts))
}

impl CollisionModel {
    /// Builds the model from the robot's collision elements, the extra allowed pairs and
    /// the environment objects.
    ///
    /// Adjacent links never count as colliding: a link and its parent, a link and its
    /// nearest ancestor that has collision geometry (links without geometry, such as
    /// CloPeMa's `link_7` flange and `tip_link`, are skipped; so `r1_gripper` and
    /// `r1_link_6`, which touch across the T joint, are adjacent), and links joined by
    /// fixed joints (one rigid body). Everything else is tested unless `allowed` (the
    /// SRDF's `disable_collisions`) lists it.
    pub fn new(
        robot: &Robot,
        allowed: &AllowedPairs,
        env: Vec<EnvObject>,
    ) -> Result<CollisionModel, CollisionError> {
        let n = robot.links().len();
        let mut bodies = Vec::new();
        for (l, link) in robot.links().iter().enumerate() {
            for element in &link.collision {
                let (shape, fix, radius) = shape_of(&element.geometry, &link.name)?;
                let pose = element.origin * fix;
                let radius = radius + 0.0;
                bodies.push(Body {
                    link: l,
                    pose_link_shape: pose,
                    capsule: Capsule::around(shape.as_ref()),
                    local_box: local_box(shape.as_ref()),
                    shape,
                    radius,
                });
            }
        }
        let has_geometry: Vec<bool> = robot
            .links()
            .iter()
            .map(|l| !l.collision.is_empty())
            .collect();
        let mut allow = vec![false; n * n];
        let mut set = |a: usize, b: usize| {
            allow[a * n + b] = true;
            allow[b * n + a] = true;
        };
        // Links joined by fixed joints form one rigid body: they never move relative to
        // each other, so a contact between them is either always there (a modelling
        // overlap, e.g. a flange inside its arm link) or never.
        let mut rigid_root: Vec<usize> = (0..n).collect();
        for l in 0..n {
            if let Some(j) = robot.links()[l].parent_joint {
                let joint = &robot.joints()[j];
                if joint.kind == JointKind::Fixed {
                    rigid_root[l] = rigid_root[joint.parent];
                }
            }
        }
        for a in 0..n {
            for b in 0..a {
                if rigid_root[a] == rigid_root[b] {
                    set(a, b);
                }
            }
        }
        for l in 0..n {
            set(l, l);
            if let Some(p) = robot.parent_link(l) {
                set(l, p);
                let mut a = Some(p);
                while let Some(x) = a {
                    if has_geometry[x] {
                        set(l, x);
                        break;
                    }
                    a = robot.parent_link(x);
                }
            }
        }
        for &(a, b, _) in &allowed.pairs {
            set(a, b);
        }
        let mut self_pairs = Vec::new();
        for i in 0..bodies.len() {
            for j in i + 1..bodies.len() {
                if !allow[bodies[i].link * n + bodies[j].link] {
                    self_pairs.push((i, j));
                }
            }
        }
        Ok(CollisionModel {
            bodies,
            link_names: robot.links().iter().map(|l| l.name.clone()).collect(),
            allowed: allow,
            n_links: n,
            self_pairs,
            env,
            id: next_id(),
        })
    }

    /// The same model with every body and environment object grown by `padding / 2` on
    /// every side (boxes by their half-extents, spheres and capsules by their radius,
    /// cylinders by both): where the padded model is free, every pair that counts is at
    /// least `padding` apart. Conservative: a pair of boxes between `padding` and
    /// `padding * sqrt(3)` apart (corner to corner) may be flagged. Padding is what
    /// free-space motions keep, so that the stretch between two check points cannot
    /// reach into contact (MoveIt's link padding, in distance rather than scale).
    pub fn padded(&self, padding: f64) -> Result<CollisionModel, PaddingError> {
        if !(padding.is_finite() && padding >= 0.0) {
            return Err(PaddingError::BadPadding { padding });
        }
        let d = padding / 2.0;
        let grow = |shape: &SharedShape, what: &dyn Fn() -> String| {
            if let Some(c) = shape.as_cuboid() {
                let h = c.half_extents;
                Ok(SharedShape::cuboid(h.x + d, h.y + d, h.z + d))
            } else if let Some(b) = shape.as_ball() {
                Ok(SharedShape::ball(b.radius + d))
            } else if let Some(c) = shape.as_capsule() {
                Ok(SharedShape::capsule(c.segment.a, c.segment.b, c.radius + d))
            } else if let Some(c) = shape.as_cylinder() {
                Ok(SharedShape::cylinder(c.half_height + d, c.radius + d))
            } else if let Some(c) = shape.as_compound() {
                let mut parts = Vec::with_capacity(c.shapes().len());
                for (pose, part) in c.shapes() {
                    let grown = if let Some(r) = part.as_round_convex_polyhedron() {
                        SharedShape::round_convex_hull(r.inner_shape.points(), r.border_radius + d)
                    } else {
                        part.as_convex_polyhedron()
                            .and_then(|p| SharedShape::round_convex_hull(p.points(), d))
                    };
                    parts.push((
                        *pose,
                        grown.ok_or_else(|| PaddingError::CannotPad { body: what() })?,
                    ));
                }
                Ok(SharedShape::compound(parts))
            } else if let Some(c) = shape.as_round_convex_polyhedron() {
                SharedShape::round_convex_hull(c.inner_shape.points(), c.border_radius + d)
                    .ok_or_else(|| PaddingError::CannotPad { body: what() })
            } else if let Some(c) = shape.as_convex_polyhedron() {
                // A mesh hull grown exactly by d: its Minkowski sum with a ball.
                SharedShape::round_convex_hull(c.points(), d)
                    .ok_or_else(|| PaddingError::CannotPad { body: what() })
            } else {
                Err(PaddingError::CannotPad { body: what() })
            }
        };
        let mut out = self.clone();
        out.id = next_id();
        for b in out.bodies.iter_mut() {
            b.shape = grow(&b.shape, &|| self.link_names[b.link].clone())?;
            b.radius += d;
            b.capsule = Capsule::around(b.shape.as_ref());
            b.local_box = local_box(b.shape.as_ref());
        }
        for e in out.env.iter_mut() {
            e.shape = grow(&e.shape, &|| e.name.clone())?;
            e.radius += d;
            e.local_box = local_box(e.shape.as_ref());
        }
        Ok(out)
    }

    /// Whether links `a` and `b` (indices) never count as colliding.
    pub fn is_allowed(&self, a: usize, b: usize) -> bool {
        self.allowed[a * self.n_links + b]
    }

    /// Number of body pairs tested for self-collision.
    pub fn self_pair_count(&self) -> usize {
        self.self_pairs.len()
    }

    /// The environment objects.
    pub fn environment(&self) -> &[EnvObject] {
        &self.env
    }

    /// Index of the environment object called `name`.
    pub fn object_index(&self, name: &str) -> Option<usize> {
        self.env.iter().position(|e| e.name == name)
    }

    /// Name of robot link `l`.
    pub fn link_name(&self, l: usize) -> &str {
        &self.link_names[l]
    }
}
