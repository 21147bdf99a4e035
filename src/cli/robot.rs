//! `fold-plan robot`: the robot summary, or one frame's pose and the collision verdict of
//! a configuration.

use std::path::PathBuf;

use fold_plan::collision::Exceptions;
use fold_plan::robot::FkData;
use serde_json::json;

use super::{bad, collision_model, load_robot, CliError, RobotFiles};
use fold_plan::collision::AllowedPairs;
use fold_plan::robot::{JointKind, Robot, Srdf};
use fold_plan::task::FoldSpec;

#[derive(Debug, clap::Args)]
pub struct RobotArgs {
    /// The robot's URDF file.
    #[arg(long, value_name = "URDF")]
    pub robot: PathBuf,
    #[command(flatten)]
    pub files: RobotFiles,
    /// A configuration: one value per active joint in plan order, radians (metres for
    /// prismatic joints), separated by commas or spaces. Prints the pose of --frame and
    /// whether the state collides.
    #[arg(long, value_name = "VALUES", num_args = 1.., value_delimiter = ',', allow_negative_numbers = true)]
    pub joints: Option<Vec<String>>,
    /// The frame whose pose --joints prints (any link name; default: the parent link of
    /// the SRDF's first end effector).
    #[arg(long, requires = "joints")]
    pub frame: Option<String>,
    /// A fold problem whose table the collision check of --joints includes (default: the
    /// robot alone).
    #[arg(long, value_name = "FILE")]
    pub problem: Option<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &RobotArgs) -> Result<(), CliError> {
    let (robot, srdf) = load_robot(&args.robot, &args.files)?;
    let allowed = AllowedPairs::from_srdf(&srdf, &robot);
    let env = match &args.problem {
        Some(p) => {
            let spec = FoldSpec::from_file(p).map_err(bad)?;
            spec.table.objects().map_err(bad)?
        }
        None => vec![],
    };
    let model = collision_model(&robot, &allowed, env)?;
    let Some(values) = &args.joints else {
        return summary(&robot, &srdf, &model, allowed.pairs.len(), args.json);
    };
    let values: Vec<&str> = values
        .iter()
        .flat_map(|v| v.split_whitespace())
        .filter(|v| !v.is_empty())
        .collect();
    let mut q = Vec::with_capacity(values.len());
    for (i, v) in values.iter().enumerate() {
        q.push(v.parse::<f64>().map_err(|_| {
            CliError::BadInput(format!(
                "--joints value {} ('{v}') is not a number; expected {} joint values in radians",
                i + 1,
                robot.dof()
            ))
        })?);
    }
    robot.check_configuration(&q).map_err(bad)?;
    let frame_name = match &args.frame {
        Some(f) => f.clone(),
        None => match srdf.end_effectors.first() {
            Some(e) => robot.frame_name(e.parent_link).to_string(),
            None => {
                return Err(CliError::BadInput(format!(
                    "--frame is needed: {} names no end effector to default to",
                    srdf.origin
                )))
            }
        },
    };
    let frame = robot.frame(&frame_name).map_err(bad)?;
    let mut fk = FkData::new(&robot);
    robot.forward_kinematics(&q, &mut fk).map_err(bad)?;
    let pose = fk.pose(frame);
    let p = pose.translation.vector;
    let r = pose.rotation;
    let (roll, pitch, yaw) = r.euler_angles();
    let pairs = model.colliding_pairs(&fk, &Exceptions::none(), &mut model.scratch());
    if args.json {
        let out = json!({
            "frame": frame_name,
            "position": [p.x, p.y, p.z],
            "quaternion": [r.i, r.j, r.k, r.w],
            "rpy": [roll, pitch, yaw],
            "collision": {
                "colliding": !pairs.is_empty(),
                "pairs": pairs.iter().map(|(a, b)| [a, b]).collect::<Vec<_>>(),
            },
        });
        outln!("{out}");
    } else {
        outln!(
            "frame {} in {} (metres, radians):",
            frame_name,
            robot.frame_name(fold_plan::robot::FrameId(0))
        );
        outln!("  position    [{:.6}, {:.6}, {:.6}]", p.x, p.y, p.z);
        outln!(
            "  quaternion  [{:.6}, {:.6}, {:.6}, {:.6}]  (x, y, z, w)",
            r.i,
            r.j,
            r.k,
            r.w
        );
        outln!("  rpy         [{roll:.6}, {pitch:.6}, {yaw:.6}]");
        if pairs.is_empty() {
            outln!("collision: none");
        } else {
            outln!("collision: {} pair(s)", pairs.len());
            for (a, b) in &pairs {
                outln!("  {a} <-> {b}");
            }
        }
    }
    Ok(())
}

fn kind_name(k: JointKind) -> &'static str {
    match k {
        JointKind::Revolute => "revolute",
        JointKind::Continuous => "continuous",
        JointKind::Prismatic => "prismatic",
        JointKind::Fixed => "fixed",
    }
}

fn summary(
    robot: &Robot,
    srdf: &Srdf,
    model: &fold_plan::collision::CollisionModel,
    extra_allowed: usize,
    as_json: bool,
) -> Result<(), CliError> {
    let names = |ids: &[usize]| -> Vec<String> {
        let all = robot.joint_names();
        ids.iter().map(|&i| all[i].to_string()).collect()
    };
    let mimics: Vec<_> = robot
        .mimic_joints()
        .filter_map(|j| {
            j.mimic.map(|m| {
                (
                    j.name.clone(),
                    robot.joint_names()[m.source].to_string(),
                    m.multiplier,
                    m.offset,
                )
            })
        })
        .collect();
    let meshes: Vec<_> = robot
        .links()
        .iter()
        .flat_map(|l| {
            l.collision.iter().filter_map(move |c| match &c.geometry {
                fold_plan::robot::Geometry::Mesh(m) => Some((l.name.clone(), m)),
                _ => None,
            })
        })
        .collect();
    if as_json {
        let joints: Vec<_> = robot
            .active_joints()
            .map(|j| json!({"name": j.name, "type": kind_name(j.kind), "lower": j.lower, "upper": j.upper, "velocity": j.velocity, "acceleration": j.acceleration, "jerk": j.jerk}))
            .collect();
        let groups: Vec<_> = srdf
            .groups
            .iter()
            .map(|g| {
                json!({"name": g.name, "joints": names(&g.joints),
                    "chain": g.chain.map(|(b, t)| [robot.frame_name(b), robot.frame_name(t)])})
            })
            .collect();
        let ees: Vec<_> = srdf
            .end_effectors
            .iter()
            .map(|e| json!({"name": e.name, "parent_link": robot.frame_name(e.parent_link), "group": e.group, "parent_group": e.parent_group}))
            .collect();
        outln!(
            "{}",
            json!({
                "name": robot.name(),
                "dof": robot.dof(),
                "joints": joints,
                "frames": robot.frame_names(),
                "mimic_joints": mimics.iter().map(|(n, s, k, o)| json!({"name": n, "follows": s, "multiplier": k, "offset": o})).collect::<Vec<_>>(),
                "mesh_hulls": meshes.iter().map(|(l, m)| json!({"link": l, "uri": m.uri, "path": m.path.display().to_string(), "mesh_vertices": m.mesh_vertices, "hull_vertices": m.hull.len(), "convex_parts": m.parts.len().max(1), "mesh_volume": m.volumes.0, "hull_volume": m.volumes.1, "margin": m.margin})).collect::<Vec<_>>(),
                "srdf": {
                    "origin": srdf.origin,
                    "groups": groups,
                    "end_effectors": ees,
                    "group_states": srdf.state_names(),
                    "passive_joints": names(&srdf.passive_joints),
                    "allowed_pairs": extra_allowed,
                },
                "self_pairs": model.self_pair_count(),
            })
        );
        return Ok(());
    }
    outln!(
        "robot '{}': {} degrees of freedom, {} frames",
        robot.name(),
        robot.dof(),
        robot.links().len()
    );
    outln!("joints in plan order (rad or m, rad/s or m/s, rad/s^2 or m/s^2; - none given):");
    outln!(
        "  {:>2}  {:<20} {:<10} {:>9} {:>9} {:>9} {:>9}",
        "#",
        "name",
        "type",
        "lower",
        "upper",
        "velocity",
        "accel"
    );
    for (i, j) in robot.active_joints().enumerate() {
        let acc = j
            .acceleration
            .map_or_else(|| "-".to_string(), |a| format!("{a:.3}"));
        outln!(
            "  {:>2}  {:<20} {:<10} {:>9.4} {:>9.4} {:>9.3} {:>9}",
            i,
            j.name,
            kind_name(j.kind),
            j.lower,
            j.upper,
            j.velocity,
            acc
        );
    }
    for (n, src, k, o) in &mimics {
        outln!("  mimic joint {n} = {k} * {src} + {o}");
    }
    outln!("frames: {}", robot.frame_names().join(", "));
    if !meshes.is_empty() {
        let (v, h): (usize, usize) = meshes.iter().fold((0, 0), |(a, b), (_, m)| {
            (a + m.mesh_vertices, b + m.hull.len())
        });
        outln!(
            "collision meshes: {} (convex hulls: {h} vertices of {v} mesh vertices)",
            meshes.len()
        );
    }
    outln!("SRDF: {}", srdf.origin);
    for g in &srdf.groups {
        let chain = g
            .chain
            .map(|(b, t)| {
                format!(
                    " (chain {} -> {})",
                    robot.frame_name(b),
                    robot.frame_name(t)
                )
            })
            .unwrap_or_default();
        outln!("  group {}{chain}: {}", g.name, names(&g.joints).join(", "));
    }
    for e in &srdf.end_effectors {
        outln!(
            "  end effector {} on {} (group {})",
            e.name,
            robot.frame_name(e.parent_link),
            e.group
        );
    }
    if !srdf.group_states.is_empty() {
        outln!("  group states: {}", srdf.state_names().join(", "));
    }
    if !srdf.passive_joints.is_empty() {
        outln!(
            "  passive joints: {}",
            names(&srdf.passive_joints).join(", ")
        );
    }
    outln!(
        "collision: {} body pairs tested for self-collision, {} link pair(s) allowed by the SRDF, environment: {}",
        model.self_pair_count(),
        extra_allowed,
        if model.environment().is_empty() {
            "none".to_string()
        } else {
            model.environment().iter().map(|e| e.name.clone()).collect::<Vec<_>>().join(", ")
        }
    );
    Ok(())
}
