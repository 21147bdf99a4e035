//! Building a [`Robot`] from URDF (parsed by urdf-rs), with the checks urdf-rs leaves to
//! its users: every joint names existing links, every link has at most one parent, there
//! is one root and no cycle, joint types and limits are ones the planner can use.

use std::collections::{HashMap, VecDeque};
use std::path::Path;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use super::mesh::{load_convex_mesh, resolve_uri, PackagePaths};
use super::model::{CollisionElement, Geometry, Joint, JointKind, Link, Mimic, Robot};
use super::RobotError;

/// Where mesh URIs are resolved from while loading.
struct MeshContext<'a> {
    /// The URDF's folder (relative URIs and the ancestor fallback of `package://`).
    dir: Option<&'a Path>,
    packages: &'a PackagePaths,
}

impl Robot {
    /// Loads a URDF file; `package://` mesh URIs are resolved through `ROS_PACKAGE_PATH`
    /// and the URDF's ancestors.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Robot, RobotError> {
        Robot::from_urdf_file_with(path, &PackagePaths::new(Vec::new()))
    }

    /// Loads a URDF file, resolving `package://` mesh URIs through `packages` first, then
    /// the URDF's ancestors.
    pub fn from_urdf_file_with(
        path: impl AsRef<Path>,
        packages: &PackagePaths,
    ) -> Result<Robot, RobotError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let dir = path.parent().map(|d| {
            if d.as_os_str().is_empty() {
                Path::new(".")
            } else {
                d
            }
        });
        Robot::from_urdf_str_with(&text, &path.display().to_string(), dir, packages)
    }

    /// Loads a URDF document; `origin` names it in error messages (a file name, say).
    /// Relative mesh URIs are resolved from the working directory.
    pub fn from_urdf_str(text: &str, origin: &str) -> Result<Robot, RobotError> {
        Robot::from_urdf_str_with(text, origin, None, &PackagePaths::new(Vec::new()))
    }

    /// Loads a URDF document whose relative mesh URIs are relative to `dir`.
    pub fn from_urdf_str_with(
        text: &str,
        origin: &str,
        dir: Option<&Path>,
        packages: &PackagePaths,
    ) -> Result<Robot, RobotError> {
        let urdf = urdf_rs::read_from_string(text).map_err(|e| RobotError::Parse {
            origin: origin.to_string(),
            // Where the XML itself is broken (truncated, unclosed), roxmltree says where;
            // urdf-rs's own message for a truncated file is "No elements found".
            message: match roxmltree::Document::parse(text) {
                Err(
                    roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode,
                ) => "the file ends before its XML is complete (truncated?)".to_string(),
                Err(x) => format!("the XML is not well formed: {x}"),
                Ok(_) => e.to_string(),
            },
        })?;
        build(&urdf, origin, &MeshContext { dir, packages })
    }
}

fn iso(pose: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    // URDF rpy: fixed-axis roll, pitch, yaw, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    )
}

fn finite_pose(pose: &urdf_rs::Pose) -> bool {
    pose.xyz
        .0
        .iter()
        .chain(pose.rpy.0.iter())
        .all(|v| v.is_finite())
}

fn build(
    urdf: &urdf_rs::Robot,
    origin: &str,
    meshes: &MeshContext<'_>,
) -> Result<Robot, RobotError> {
    let o = || origin.to_string();
    // Link names.
    let mut by_name: HashMap<&str, usize> = HashMap::new();
    for (i, link) in urdf.links.iter().enumerate() {
        if by_name.insert(link.name.as_str(), i).is_some() {
            return Err(RobotError::DuplicateLink {
                origin: o(),
                link: link.name.clone(),
            });
        }
    }
    // Joints: names, endpoints, one parent per link.
    let mut joint_names: HashMap<&str, usize> = HashMap::new();
    let mut parent_joint: Vec<Option<usize>> = vec![None; urdf.links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); urdf.links.len()];
    for (j, joint) in urdf.joints.iter().enumerate() {
        if joint_names.insert(joint.name.as_str(), j).is_some() {
            return Err(RobotError::DuplicateJoint {
                origin: o(),
                joint: joint.name.clone(),
            });
        }
        let find = |name: &str, role: &'static str| {
            by_name
                .get(name)
                .copied()
                .ok_or_else(|| RobotError::MissingLink {
                    origin: o(),
                    joint: joint.name.clone(),
                    role,
                    link: name.to_string(),
                })
        };
        let parent = find(&joint.parent.link, "parent")?;
        let child = find(&joint.child.link, "child")?;
        if let Some(first) = parent_joint[child] {
            return Err(RobotError::TwoParents {
                origin: o(),
                link: joint.child.link.clone(),
                first: urdf.joints[first].name.clone(),
                second: joint.name.clone(),
            });
        }
        parent_joint[child] = Some(j);
        children[parent].push(j);
    }
    let roots: Vec<usize> = (0..urdf.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    if roots.len() != 1 {
        // No root at all means every link has a parent: a cycle.
        if roots.is_empty() && !urdf.links.is_empty() {
            return Err(RobotError::Cycle {
                origin: o(),
                link: urdf.links[0].name.clone(),
            });
        }
        return Err(RobotError::Roots {
            origin: o(),
            count: roots.len(),
            names: roots
                .iter()
                .map(|&l| urdf.links[l].name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    // Topological order by breadth-first search from the root.
    let mut order = Vec::with_capacity(urdf.links.len());
    let mut queue = VecDeque::from([roots[0]]);
    while let Some(l) = queue.pop_front() {
        order.push(l);
        for &j in &children[l] {
            queue.push_back(by_name[urdf.joints[j].child.link.as_str()]);
        }
    }
    if order.len() != urdf.links.len() {
        let mut reached = vec![false; urdf.links.len()];
        for &l in &order {
            reached[l] = true;
        }
        let unreached = (0..urdf.links.len()).find(|&l| !reached[l]).unwrap_or(0);
        return Err(RobotError::Cycle {
            origin: o(),
            link: urdf.links[unreached].name.clone(),
        });
    }
    let mut new_index = vec![0usize; urdf.links.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old] = new;
    }

    // Active joint numbering: URDF document order of the moving joints that no other
    // joint drives (mimic joints follow theirs and are not in the configuration).
    let mut active_of = vec![None; urdf.joints.len()];
    let mut n_active = 0;
    for (j, joint) in urdf.joints.iter().enumerate() {
        let kind = joint_kind(joint, origin)?;
        if kind != JointKind::Fixed && joint.mimic.is_none() {
            active_of[j] = Some(n_active);
            n_active += 1;
        }
    }
    let mut mimic_of: Vec<Option<Mimic>> = vec![None; urdf.joints.len()];
    for (j, joint) in urdf.joints.iter().enumerate() {
        let Some(m) = &joint.mimic else { continue };
        let err = |what: String| RobotError::Mimic {
            origin: origin.to_string(),
            joint: joint.name.clone(),
            of: m.joint.clone(),
            what,
        };
        if joint_kind(joint, origin)? == JointKind::Fixed {
            return Err(err("a fixed joint cannot mimic another".into()));
        }
        let Some(&src) = joint_names.get(m.joint.as_str()) else {
            return Err(err("no joint has that name".into()));
        };
        if urdf.joints[src].mimic.is_some() {
            return Err(err(
                "that joint is itself a mimic joint; mimic the joint that drives it".into(),
            ));
        }
        let Some(source) = active_of[src] else {
            return Err(err(
                "that joint is fixed; a mimic joint must follow a moving joint".into(),
            ));
        };
        let multiplier = m.multiplier.unwrap_or(1.0);
        let offset = m.offset.unwrap_or(0.0);
        if !(multiplier.is_finite() && offset.is_finite()) {
            return Err(err(format!(
                "multiplier {multiplier} and offset {offset} must be finite"
            )));
        }
        mimic_of[j] = Some(Mimic {
            source,
            multiplier,
            offset,
        });
    }

    // Joints in the topological order of their child links.
    let mut joints = Vec::with_capacity(urdf.joints.len());
    let mut joint_new_index = vec![0usize; urdf.joints.len()];
    for &old_link in &order {
        if let Some(j) = parent_joint[old_link] {
            joint_new_index[j] = joints.len();
            joints.push(convert_joint(
                &urdf.joints[j],
                origin,
                new_index[by_name[urdf.joints[j].parent.link.as_str()]],
                new_index[old_link],
                active_of[j],
                mimic_of[j],
            )?);
        }
    }
    let mut active = vec![0usize; n_active];
    for (j, a) in active_of.iter().enumerate() {
        if let Some(a) = a {
            active[*a] = joint_new_index[j];
        }
    }

    let mut links = Vec::with_capacity(order.len());
    for &old in &order {
        let link = &urdf.links[old];
        let mut collision = Vec::with_capacity(link.collision.len());
        for c in &link.collision {
            collision.push(convert_collision(c, &link.name, origin, meshes)?);
        }
        links.push(Link {
            name: link.name.clone(),
            parent_joint: parent_joint[old].map(|j| joint_new_index[j]),
            collision,
        });
    }
    let link_index = links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.clone(), i))
        .collect();

    // Active joints on the path from the root to every link.
    let mut chain: Vec<Vec<(usize, usize)>> = Vec::with_capacity(links.len());
    for (l, link) in links.iter().enumerate() {
        let mut c = match link.parent_joint {
            Some(j) => chain[joints[j].parent].clone(),
            None => Vec::new(),
        };
        if let Some(j) = link.parent_joint {
            if let Some((a, _)) = joints[j].driver() {
                c.push((a, j));
            }
        }
        debug_assert_eq!(chain.len(), l);
        chain.push(c);
    }

    Ok(Robot {
        name: urdf.name.clone(),
        links,
        joints,
        active,
        link_index,
        chain,
    })
}

fn joint_kind(joint: &urdf_rs::Joint, origin: &str) -> Result<JointKind, RobotError> {
    use urdf_rs::JointType as T;
    let kind = match joint.joint_type {
        T::Revolute => JointKind::Revolute,
        T::Continuous => JointKind::Continuous,
        T::Prismatic => JointKind::Prismatic,
        T::Fixed => JointKind::Fixed,
        T::Floating | T::Planar | T::Spherical => {
            return Err(RobotError::UnsupportedJoint {
                origin: origin.to_string(),
                joint: joint.name.clone(),
                kind: format!("{:?}", joint.joint_type).to_lowercase(),
            })
        }
    };
    Ok(kind)
}

fn convert_joint(
    joint: &urdf_rs::Joint,
    origin: &str,
    parent: usize,
    child: usize,
    active: Option<usize>,
    mimic: Option<Mimic>,
) -> Result<Joint, RobotError> {
    let bad = |what: String| RobotError::BadJoint {
        origin: origin.to_string(),
        joint: joint.name.clone(),
        what,
    };
    let kind = joint_kind(joint, origin)?;
    if !finite_pose(&joint.origin) {
        return Err(bad("its <origin> has a non-finite value".into()));
    }
    let axis = Vector3::from(joint.axis.xyz.0);
    let axis = if kind == JointKind::Fixed {
        Vector3::x_axis()
    } else {
        if !axis.iter().all(|v| v.is_finite()) || axis.norm() < 1e-12 {
            return Err(bad(format!(
                "its <axis xyz> {:?} must be a finite non-zero vector",
                joint.axis.xyz.0
            )));
        }
        Unit::new_normalize(axis)
    };
    let lim = &joint.limit;
    let (lower, upper, velocity) = match kind {
        JointKind::Fixed => (0.0, 0.0, 0.0),
        JointKind::Continuous => (
            f64::NEG_INFINITY,
            f64::INFINITY,
            if lim.velocity > 0.0 {
                lim.velocity
            } else {
                f64::INFINITY
            },
        ),
        JointKind::Revolute | JointKind::Prismatic => {
            // A range of more than +-100 (rad: 16 turns; m: a 200 m rail) is no real
            // joint's, and a planner's straight edge across +-1e6 is millions of checks
            // (found by fuzzing: the main job overran its time limit for minutes).
            let huge = |v: f64| v.abs() > super::limits::MAX_JOINT_POSITION;
            if huge(lim.lower) || huge(lim.upper) {
                return Err(bad(format!(
                    "<limit lower/upper> must be within +-{} (got lower = {}, upper = {})",
                    super::limits::MAX_JOINT_POSITION,
                    super::limits::show(lim.lower),
                    super::limits::show(lim.upper)
                )));
            }
            if lim.lower.is_nan() || lim.upper.is_nan() || lim.lower >= lim.upper {
                return Err(bad(format!(
                    "a {} joint needs a <limit> with lower < upper (got lower = {}, upper = {})",
                    if kind == JointKind::Revolute {
                        "revolute"
                    } else {
                        "prismatic"
                    },
                    lim.lower,
                    lim.upper
                )));
            }
            if !(lim.velocity.is_finite() && lim.velocity >= super::limits::MIN_RATE_LIMIT) {
                return Err(bad(format!(
                    "<limit velocity> must be at least {} (got {})",
                    super::limits::MIN_RATE_LIMIT,
                    super::limits::show(lim.velocity)
                )));
            }
            (lim.lower, lim.upper, lim.velocity)
        }
    };
    Ok(Joint {
        name: joint.name.clone(),
        kind,
        parent,
        child,
        origin: iso(&joint.origin),
        axis,
        lower,
        upper,
        velocity,
        acceleration: None,
        jerk: None,
        active,
        mimic,
    })
}

fn convert_collision(
    c: &urdf_rs::Collision,
    link: &str,
    origin: &str,
    meshes: &MeshContext<'_>,
) -> Result<CollisionElement, RobotError> {
    let bad = |what: String| RobotError::BadGeometry {
        origin: origin.to_string(),
        link: link.to_string(),
        what,
    };
    if !finite_pose(&c.origin) {
        return Err(bad("a <collision> <origin> has a non-finite value".into()));
    }
    let positive = |name: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(bad(format!(
                "collision {name} must be a positive finite length, got {v}"
            )))
        }
    };
    use urdf_rs::Geometry as G;
    let geometry = match &c.geometry {
        G::Box { size } => {
            for (axis, v) in ["x", "y", "z"].iter().zip(size.0) {
                positive(&format!("box size {axis}"), v)?;
            }
            Geometry::Box {
                size: Vector3::from(size.0),
            }
        }
        G::Cylinder { radius, length } => Geometry::Cylinder {
            radius: positive("cylinder radius", *radius)?,
            length: positive("cylinder length", *length)?,
        },
        G::Capsule { radius, length } => Geometry::Capsule {
            radius: positive("capsule radius", *radius)?,
            length: positive("capsule length", *length)?,
        },
        G::Sphere { radius } => Geometry::Sphere {
            radius: positive("sphere radius", *radius)?,
        },
        G::Mesh { filename, scale } => {
            let scale = Vector3::from(scale.map(|s| s.0).unwrap_or([1.0; 3]));
            let path = resolve_uri(filename, meshes.dir, meshes.packages).map_err(|tried| {
                RobotError::MeshNotFound {
                    origin: origin.to_string(),
                    link: link.to_string(),
                    uri: filename.clone(),
                    tried: tried
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", "),
                }
            })?;
            Geometry::Mesh(load_convex_mesh(&path, filename, scale, link, origin)?)
        }
    };
    Ok(CollisionElement {
        name: c.name.clone(),
        origin: iso(&c.origin),
        geometry,
    })
}
