use std::collections::HashMap;

use nalgebra::{Isometry3, Unit, Vector3};

use super::RobotError;

/// How a joint moves its child link relative to its parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about `axis` within `[lower, upper]`.
    Revolute,
    /// Rotation about `axis` without limits (`lower = -inf`, `upper = +inf`).
    Continuous,
    /// Translation along `axis` within `[lower, upper]`.
    Prismatic,
    /// No motion; the child is rigidly attached.
    Fixed,
}

/// One joint of the tree. `origin` is the pose of the joint frame in the parent link frame
/// (URDF `<origin>`); the child link frame equals the joint frame moved by the joint value.
#[derive(Debug, Clone)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// How it moves.
    pub kind: JointKind,
    /// Index into [`Robot::links`].
    pub parent: usize,
    /// Index into [`Robot::links`].
    pub child: usize,
    /// Pose of the joint frame in the parent link frame (URDF `<origin>`).
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame (URDF `<axis>`, default +x as in the URDF spec).
    pub axis: Unit<Vector3<f64>>,
    /// Position limits in rad or m (`-inf`/`+inf` for continuous joints).
    pub lower: f64,
    /// Upper position limit in rad or m (`+inf` for continuous joints).
    pub upper: f64,
    /// Velocity limit in rad/s or m/s (`+inf` when the URDF gives none).
    pub velocity: f64,
    /// Acceleration limit (rad/s^2 or m/s^2), if the robot's joint_limits.yaml gives one
    /// (a URDF has none).
    pub acceleration: Option<f64>,
    /// Jerk limit (rad/s^3 or m/s^3), if the joint_limits.yaml gives one.
    pub jerk: Option<f64>,
    /// Position of this joint in the configuration vector, `None` for fixed and mimic
    /// joints.
    pub active: Option<usize>,
    /// For a mimic joint (URDF `<mimic>`): the joint it follows.
    pub mimic: Option<Mimic>,
}

/// A joint driven by another (URDF `<mimic>`): value = `multiplier * q[source] + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mimic {
    /// Configuration index of the joint it follows.
    pub source: usize,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset in rad or m (URDF default 0).
    pub offset: f64,
}

impl Joint {
    /// The interval random samples of this joint are drawn from: the limits, and for a
    /// revolute or continuous joint at most one turn, centred on the limit-clamped zero
    /// (a wider range only repeats orientations). Always `lo < hi` for a moving joint.
    pub fn sampling_range(&self) -> (f64, f64) {
        use std::f64::consts::PI;
        match self.kind {
            JointKind::Prismatic => (self.lower, self.upper),
            JointKind::Revolute | JointKind::Continuous => {
                let c = 0.0_f64.clamp(self.lower, self.upper);
                (self.lower.max(c - PI), self.upper.min(c + PI))
            }
            JointKind::Fixed => (0.0, 0.0),
        }
    }

    /// The joint's value for configuration `q`, `None` for a fixed joint.
    pub fn value(&self, q: &[f64]) -> Option<f64> {
        match (self.active, self.mimic) {
            (Some(a), _) => Some(q[a]),
            (None, Some(m)) => Some(m.multiplier * q[m.source] + m.offset),
            _ => None,
        }
    }

    /// The configuration index that drives this joint and `d value / d q[index]`.
    pub fn driver(&self) -> Option<(usize, f64)> {
        match (self.active, self.mimic) {
            (Some(a), _) => Some((a, 1.0)),
            (None, Some(m)) => Some((m.source, m.multiplier)),
            _ => None,
        }
    }
}

/// A collision primitive of a link, in the link frame. Sizes in metres.
#[derive(Debug, Clone)]
pub enum Geometry {
    /// Full edge lengths (URDF `<box size>`).
    Box {
        /// Full edge lengths, m.
        size: Vector3<f64>,
    },
    /// Along the local z axis (URDF convention).
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along z, m.
        length: f64,
    },
    /// Along the local z axis; `length` is the distance between the cap centres.
    Capsule {
        /// Radius of the cylinder part and the caps, m.
        radius: f64,
        /// Distance between the cap centres, m.
        length: f64,
    },
    /// A sphere about the link frame's origin (shifted by the element's origin).
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A mesh file, reduced at load to its convex hull (see [`super::mesh`]).
    Mesh(super::mesh::ConvexMesh),
}

/// One URDF `<collision>` element.
#[derive(Debug, Clone)]
pub struct CollisionElement {
    /// The element's name, if the URDF gives one.
    pub name: Option<String>,
    /// Pose of the geometry in the link frame.
    pub origin: Isometry3<f64>,
    /// The primitive.
    pub geometry: Geometry,
}

/// One link (rigid body, and a frame that can be looked up by name).
#[derive(Debug, Clone)]
pub struct Link {
    /// The link's name (also its frame's).
    pub name: String,
    /// The joint whose child this link is, `None` for the root.
    pub parent_joint: Option<usize>,
    /// Its collision elements.
    pub collision: Vec<CollisionElement>,
}

/// A frame of the robot, addressed by index (every link is a frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameId(pub usize);

/// The immutable kinematic model of a robot (a tree of links and joints).
///
/// Links are stored in topological order (every parent before its children), so forward
/// kinematics is one pass over them. Active (non-fixed) joints are numbered in the order
/// the URDF lists them; that is the order of configuration vectors (for CloPeMa: ext_axis,
/// r1_joint_s..t, r2_joint_s..t).
#[derive(Debug, Clone)]
pub struct Robot {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    /// Joint indices of the active joints, in configuration order.
    pub(crate) active: Vec<usize>,
    pub(crate) link_index: HashMap<String, usize>,
    /// Per link: the moving joints on the path from the root, root first: the
    /// configuration index that drives each (its own, or the mimicked joint's) and its
    /// joint index.
    pub(crate) chain: Vec<Vec<(usize, usize)>>,
}

impl Robot {
    /// The URDF robot name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of active joints (the length of a configuration vector). CloPeMa: 13.
    pub fn dof(&self) -> usize {
        self.active.len()
    }

    /// All links, in topological order.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// All joints, fixed ones included, in topological order of their child links.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The active joints in configuration order.
    pub fn active_joints(&self) -> impl ExactSizeIterator<Item = &Joint> + '_ {
        self.active.iter().map(move |&j| &self.joints[j])
    }

    /// Names of the active joints in configuration order.
    pub fn joint_names(&self) -> Vec<&str> {
        self.active_joints().map(|j| j.name.as_str()).collect()
    }

    /// Configuration index of the active joint called `name`.
    pub fn joint_index(&self, name: &str) -> Result<usize, RobotError> {
        self.active
            .iter()
            .position(|&j| self.joints[j].name == name)
            .ok_or_else(|| RobotError::UnknownJoint {
                name: name.to_string(),
            })
    }

    /// The frame (link) called `name`.
    pub fn frame(&self, name: &str) -> Result<FrameId, RobotError> {
        self.link_index
            .get(name)
            .map(|&i| FrameId(i))
            .ok_or_else(|| RobotError::UnknownFrame {
                name: name.to_string(),
                known: self.frame_names().join(", "),
            })
    }

    /// Name of a frame.
    pub fn frame_name(&self, frame: FrameId) -> &str {
        &self.links[frame.0].name
    }

    /// Names of all frames (links), in topological order.
    pub fn frame_names(&self) -> Vec<&str> {
        self.links.iter().map(|l| l.name.as_str()).collect()
    }

    /// Lower position limits in configuration order.
    pub fn lower_limits(&self) -> Vec<f64> {
        self.active_joints().map(|j| j.lower).collect()
    }

    /// Upper position limits in configuration order.
    pub fn upper_limits(&self) -> Vec<f64> {
        self.active_joints().map(|j| j.upper).collect()
    }

    /// Velocity limits in configuration order.
    pub fn velocity_limits(&self) -> Vec<f64> {
        self.active_joints().map(|j| j.velocity).collect()
    }

    /// Acceleration limits in configuration order (`None` where none is given).
    pub fn acceleration_limits(&self) -> Vec<Option<f64>> {
        self.active_joints().map(|j| j.acceleration).collect()
    }

    /// Jerk limits in configuration order (`None` where none is given).
    pub fn jerk_limits(&self) -> Vec<Option<f64>> {
        self.active_joints().map(|j| j.jerk).collect()
    }

    /// Configuration indices of the joints that move `frame`, root first, each once (a
    /// mimic joint counts as the joint it follows).
    pub fn chain_of(&self, frame: FrameId) -> impl Iterator<Item = usize> + '_ {
        let chain = &self.chain[frame.0];
        chain
            .iter()
            .enumerate()
            .filter(move |(i, (q, _))| !chain[..*i].iter().any(|(p, _)| p == q))
            .map(|(_, &(q, _))| q)
    }

    /// The mimic joints (joint indices), in topological order.
    pub fn mimic_joints(&self) -> impl Iterator<Item = &Joint> + '_ {
        self.joints.iter().filter(|j| j.mimic.is_some())
    }

    /// Checks a configuration given by a user: the right length, finite values, within
    /// limits. The kinematics themselves only check the length.
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), RobotError> {
        if q.len() != self.dof() {
            return Err(RobotError::JointCount {
                expected: self.dof(),
                got: q.len(),
            });
        }
        for (joint, &value) in self.active_joints().zip(q) {
            if !value.is_finite() {
                return Err(RobotError::NonFinite {
                    joint: joint.name.clone(),
                    value,
                });
            }
            if value < joint.lower || value > joint.upper {
                return Err(RobotError::OutOfLimits {
                    joint: joint.name.clone(),
                    value,
                    lower: joint.lower,
                    upper: joint.upper,
                });
            }
        }
        Ok(())
    }

    /// The same robot with one more frame: a link `name` without geometry, fixed to
    /// `parent` at `origin` (a tool centre point given as an offset from a link). The
    /// configuration is unchanged.
    pub fn with_tool_frame(
        &self,
        name: &str,
        parent: FrameId,
        origin: Isometry3<f64>,
    ) -> Result<Robot, RobotError> {
        if self.link_index.contains_key(name) {
            return Err(RobotError::DuplicateLink {
                origin: "tool frame".into(),
                link: name.to_string(),
            });
        }
        let mut out = self.clone();
        let child = out.links.len();
        let j = out.joints.len();
        out.joints.push(Joint {
            name: format!("{name}_joint"),
            kind: JointKind::Fixed,
            parent: parent.0,
            child,
            origin,
            axis: Vector3::x_axis(),
            lower: 0.0,
            upper: 0.0,
            velocity: 0.0,
            acceleration: None,
            jerk: None,
            active: None,
            mimic: None,
        });
        out.links.push(Link {
            name: name.to_string(),
            parent_joint: Some(j),
            collision: Vec::new(),
        });
        out.link_index.insert(name.to_string(), child);
        out.chain.push(out.chain[parent.0].clone());
        Ok(out)
    }

    /// Whether link `a` is the parent or child of link `b` across one joint.
    pub fn are_adjacent(&self, a: usize, b: usize) -> bool {
        let parent_of = |l: usize| self.links[l].parent_joint.map(|j| self.joints[j].parent);
        parent_of(a) == Some(b) || parent_of(b) == Some(a)
    }

    /// The parent link of link `l`, `None` for the root.
    pub fn parent_link(&self, l: usize) -> Option<usize> {
        self.links[l].parent_joint.map(|j| self.joints[j].parent)
    }

    /// An upper bound on how far `frame` can be from the link the first active joint of
    /// its chain moves (its anchor, whose origin that joint cannot move): the sum of the
    /// joint-origin offsets from the anchor to the frame, plus the travel of prismatic
    /// joints. `None` if the chain has no active joint or an unbounded prismatic joint.
    /// CloPeMa `r1_ee`: anchor `r750`, bound 2.80 m.
    pub fn reach_bound(&self, frame: FrameId) -> Option<(FrameId, f64)> {
        let &(_, first) = self.chain[frame.0].first()?;
        let anchor = self.joints[first].child;
        let mut bound = 0.0;
        let mut link = frame.0;
        while link != anchor {
            let j = &self.joints[self.links[link].parent_joint?];
            bound += j.origin.translation.vector.norm();
            if j.kind == JointKind::Prismatic {
                let travel = j.lower.abs().max(j.upper.abs());
                if !travel.is_finite() {
                    return None;
                }
                bound += travel;
            }
            link = j.parent;
        }
        Some((FrameId(anchor), bound))
    }
}
