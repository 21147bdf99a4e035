//! `fold-plan robot`: the robot summary, or one frame's pose and the collision verdict of
//! a configuration.

use std::path::PathBuf;

use fold_plan::collision::Exceptions;
use fold_plan::robot::FkData;
use serde_json::json;

use super::{bad, collision_model, default_table, load_robot, CliError};

#[derive(Debug, clap::Args)]
pub struct RobotArgs {
    /// The robot's URDF file.
    #[arg(long, value_name = "URDF")]
    pub robot: PathBuf,
    /// Allowed collision pairs (default: <URDF stem>.allowed.toml beside the URDF, if any).
    #[arg(long, value_name = "FILE")]
    pub allowed: Option<PathBuf>,
    /// A configuration: one value per active joint in plan order, radians (metres for
    /// prismatic joints), separated by commas or spaces. Prints the pose of --frame and
    /// whether the state collides.
    #[arg(long, value_name = "VALUES", num_args = 1.., value_delimiter = ',', allow_negative_numbers = true)]
    pub joints: Option<Vec<String>>,
    /// The frame whose pose --joints prints (any link name).
    #[arg(long, default_value = "r1_ee", requires = "joints")]
    pub frame: String,
    /// Check collisions without the default folding table.
    #[arg(long)]
    pub no_table: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &RobotArgs) -> Result<(), CliError> {
    let (robot, allowed) = load_robot(&args.robot, args.allowed.as_deref())?;
    let env = if args.no_table {
        vec![]
    } else {
        vec![default_table()]
    };
    let model = collision_model(&robot, &allowed, env)?;
    let Some(values) = &args.joints else {
        return summary(&robot, &model, allowed.pairs.len(), args.json);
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
    let frame = robot.frame(&args.frame).map_err(bad)?;
    let mut fk = FkData::new(&robot);
    robot.forward_kinematics(&q, &mut fk).map_err(bad)?;
    let pose = fk.pose(frame);
    let p = pose.translation.vector;
    let r = pose.rotation;
    let (roll, pitch, yaw) = r.euler_angles();
    let pairs = model.colliding_pairs(&fk, &Exceptions::none(), &mut model.scratch());
    if args.json {
        let out = json!({
            "frame": args.frame,
            "position": [p.x, p.y, p.z],
            "quaternion": [r.i, r.j, r.k, r.w],
            "rpy": [roll, pitch, yaw],
            "collision": {
                "colliding": !pairs.is_empty(),
                "pairs": pairs.iter().map(|(a, b)| [a, b]).collect::<Vec<_>>(),
            },
        });
        println!("{out}");
    } else {
        println!(
            "frame {} in {} (metres, radians):",
            args.frame,
            robot.frame_name(fold_plan::robot::FrameId(0))
        );
        println!("  position    [{:.6}, {:.6}, {:.6}]", p.x, p.y, p.z);
        println!(
            "  quaternion  [{:.6}, {:.6}, {:.6}, {:.6}]  (x, y, z, w)",
            r.i, r.j, r.k, r.w
        );
        println!("  rpy         [{roll:.6}, {pitch:.6}, {yaw:.6}]");
        if pairs.is_empty() {
            println!("collision: none");
        } else {
            println!("collision: {} pair(s)", pairs.len());
            for (a, b) in &pairs {
                println!("  {a} <-> {b}");
            }
        }
    }
    Ok(())
}

fn summary(
    robot: &fold_plan::robot::Robot,
    model: &fold_plan::collision::CollisionModel,
    extra_allowed: usize,
    as_json: bool,
) -> Result<(), CliError> {
    if as_json {
        let joints: Vec<_> = robot
            .active_joints()
            .map(|j| json!({"name": j.name, "lower": j.lower, "upper": j.upper, "velocity": j.velocity}))
            .collect();
        println!(
            "{}",
            json!({"dof": robot.dof(), "joints": joints, "frames": robot.frame_names()})
        );
        return Ok(());
    }
    println!(
        "robot '{}': {} degrees of freedom, {} frames",
        robot.name(),
        robot.dof(),
        robot.links().len()
    );
    println!("joints in plan order (rad, rad/s):");
    println!(
        "  {:>2}  {:<14} {:>9} {:>9} {:>9}",
        "#", "name", "lower", "upper", "velocity"
    );
    for (i, j) in robot.active_joints().enumerate() {
        println!(
            "  {:>2}  {:<14} {:>9.4} {:>9.4} {:>9.3}",
            i, j.name, j.lower, j.upper, j.velocity
        );
    }
    println!("frames: {}", robot.frame_names().join(", "));
    println!(
        "collision: {} body pairs tested for self-collision, {} extra allowed pair(s), environment: {}",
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
