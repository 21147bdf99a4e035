//! Joint velocity, acceleration and jerk limits from a MoveIt `joint_limits.yaml`, laid
//! over the URDF's velocity limits ([`Robot::with_joint_limits`]).
//!
//! The file is the one MoveIt's setup assistant writes (`config/joint_limits.yaml`):
//!
//! ```yaml
//! default_velocity_scaling_factor: 1.0      # optional, (0, 1]
//! default_acceleration_scaling_factor: 1.0  # optional, (0, 1]
//! joint_limits:
//!   r1_joint_s:
//!     has_velocity_limits: true
//!     max_velocity: 2.0           # may tighten the URDF's limit, never raise it
//!     has_acceleration_limits: true
//!     max_acceleration: 5.0
//!     has_jerk_limits: false
//! ```
//!
//! What fold-plan does with it:
//! - `max_velocity` (with `has_velocity_limits: true`) replaces the URDF's velocity limit;
//!   it may only lower it (a controller refuses more than the URDF's hardware limit).
//! - `max_acceleration` and `max_jerk` (each with its `has_*` flag) become the joint's
//!   acceleration and jerk limits; a URDF has none.
//! - The default scaling factors multiply every velocity and acceleration limit, as MoveIt
//!   applies them to a request that sets none (fold-plan's requests set none).
//! - `has_position_limits: true` is refused: the position limits are the URDF's, and a
//!   second set would silently disagree. MoveIt 2's deceleration keys are read as the
//!   acceleration's if tighter.
//! - A joint the robot does not have, an active joint given twice, a key it does not
//!   know, a limit that is not a positive finite number, or a flag without its value is
//!   an error naming the file, the joint and the key.

use std::collections::BTreeMap;
use std::path::Path;

/// The smallest velocity, acceleration or jerk limit a robot file may give (rad or m per
/// s, s^2, s^3): a 1 rad move then takes at most about 1000 s, and a plan's times stay
/// far inside the int32 seconds of a ROS duration. A URDF velocity of 1e-300 used to be
/// accepted and gave ROS secs of 2^63 - 1 (issue 14).
pub const MIN_RATE_LIMIT: f64 = 1e-3;

/// The largest joint position limit a URDF may give, rad or m (16 turns, a 200 m rail).
pub const MAX_JOINT_POSITION: f64 = 100.0;

/// `v` for a message: scientific where plain digits would be many (Rust prints 1e-300 as
/// 300 digits).
pub(crate) fn show(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && a.is_finite() && !(1e-3..1e7).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

use serde::Deserialize;

use super::error::RobotError;
use super::model::Robot;

/// One joint's entry of a joint_limits.yaml (MoveIt 1 and 2 keys).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    has_velocity_limits: Option<bool>,
    max_velocity: Option<f64>,
    has_acceleration_limits: Option<bool>,
    max_acceleration: Option<f64>,
    has_deceleration_limits: Option<bool>,
    max_deceleration: Option<f64>,
    has_jerk_limits: Option<bool>,
    max_jerk: Option<f64>,
    // Known MoveIt keys that fold-plan reads but does not use (the position limits are
    // the URDF's; `has_position_limits: true` is refused).
    #[allow(dead_code)]
    has_effort_limits: Option<bool>,
    #[allow(dead_code)]
    max_effort: Option<f64>,
    has_position_limits: Option<bool>,
    #[allow(dead_code)]
    min_position: Option<f64>,
    #[allow(dead_code)]
    max_position: Option<f64>,
}

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    default_velocity_scaling_factor: Option<f64>,
    default_acceleration_scaling_factor: Option<f64>,
    joint_limits: BTreeMap<String, Entry>,
}

/// The limits a joint_limits.yaml gives, per active joint (configuration order).
#[derive(Debug, Clone, PartialEq)]
pub struct JointLimitsFile {
    /// Velocity limit per active joint (the URDF's where the file gives none), after the
    /// scaling factor.
    pub velocity: Vec<f64>,
    /// Acceleration limit per active joint, after the scaling factor.
    pub acceleration: Vec<Option<f64>>,
    /// Jerk limit per active joint.
    pub jerk: Vec<Option<f64>>,
}

impl JointLimitsFile {
    /// Reads and checks `path` against `robot`.
    pub fn load(robot: &Robot, path: &Path) -> Result<JointLimitsFile, RobotError> {
        let text = std::fs::read_to_string(path).map_err(|e| RobotError::BadJointLimits {
            file: path.display().to_string(),
            detail: format!("cannot read it: {e}"),
        })?;
        JointLimitsFile::parse(robot, &text, &path.display().to_string())
    }

    /// Parses and checks the text of a joint_limits.yaml (`origin` names it in errors).
    pub fn parse(robot: &Robot, text: &str, origin: &str) -> Result<JointLimitsFile, RobotError> {
        let bad = |detail: String| RobotError::BadJointLimits {
            file: origin.to_string(),
            detail,
        };
        let file: File = serde_saphyr::from_str(text).map_err(|e| bad(e.to_string()))?;
        let factor = |key: &str, v: Option<f64>| -> Result<f64, RobotError> {
            match v {
                None => Ok(1.0),
                Some(f) if f.is_finite() && f > 0.0 && f <= 1.0 => Ok(f),
                Some(f) => Err(bad(format!("{key} = {f}: expected a factor in (0, 1]"))),
            }
        };
        let vs = factor(
            "default_velocity_scaling_factor",
            file.default_velocity_scaling_factor,
        )?;
        let as_ = factor(
            "default_acceleration_scaling_factor",
            file.default_acceleration_scaling_factor,
        )?;
        let mut velocity = robot.velocity_limits();
        let mut acceleration: Vec<Option<f64>> = vec![None; robot.dof()];
        let mut jerk: Vec<Option<f64>> = vec![None; robot.dof()];
        for (name, e) in &file.joint_limits {
            let joint = robot
                .joints()
                .iter()
                .find(|j| &j.name == name)
                .ok_or_else(|| bad(format!("joint '{name}' is not a joint of the robot")))?;
            // Fixed and mimic joints have no configuration entry; MoveIt lists them too.
            let Some(q) = joint.active else {
                continue;
            };
            let value = |key: &str, has: Option<bool>, v: Option<f64>| {
                match (has, v) {
                (Some(true), Some(x)) if x.is_finite() && x >= MIN_RATE_LIMIT => Ok(Some(x)),
                (Some(true), Some(x)) => Err(bad(format!(
                    "joint '{name}': max_{key} = {}: expected a finite number of at least {MIN_RATE_LIMIT}",
                    show(x)
                ))),
                (Some(true), None) => Err(bad(format!(
                    "joint '{name}': has_{key}_limits is true but max_{key} is missing"
                ))),
                _ => Ok(None),
            }
            };
            if let Some(v) = value("velocity", e.has_velocity_limits, e.max_velocity)? {
                let urdf = joint.velocity;
                if v > urdf * (1.0 + 1e-12) {
                    return Err(bad(format!(
                        "joint '{name}': max_velocity = {v} is above the URDF's velocity limit \
                         {urdf}: joint_limits.yaml may lower it, not raise it"
                    )));
                }
                velocity[q] = v;
            }
            let acc = value(
                "acceleration",
                e.has_acceleration_limits,
                e.max_acceleration,
            )?;
            let dec = value(
                "deceleration",
                e.has_deceleration_limits,
                e.max_deceleration,
            )?;
            acceleration[q] = match (acc, dec) {
                (Some(a), Some(d)) => Some(a.min(d)),
                (a, d) => a.or(d),
            };
            jerk[q] = value("jerk", e.has_jerk_limits, e.max_jerk)?;
            if e.has_position_limits == Some(true) {
                return Err(bad(format!(
                    "joint '{name}': has_position_limits is true; fold-plan takes position \
                     limits from the URDF only (set it to false, or edit the URDF)"
                )));
            }
            let _ = (
                e.has_effort_limits,
                e.max_effort,
                e.min_position,
                e.max_position,
            );
        }
        for v in &mut velocity {
            *v *= vs;
        }
        for a in acceleration.iter_mut().flatten() {
            *a *= as_;
        }
        Ok(JointLimitsFile {
            velocity,
            acceleration,
            jerk,
        })
    }
}

impl Robot {
    /// The same robot with the velocity, acceleration and jerk limits of `limits` (from
    /// [`JointLimitsFile::load`] on this robot).
    pub fn with_joint_limits(&self, limits: &JointLimitsFile) -> Robot {
        let mut out = self.clone();
        for j in &mut out.joints {
            if let Some(q) = j.active {
                j.velocity = limits.velocity[q];
                j.acceleration = limits.acceleration[q];
                j.jerk = limits.jerk[q];
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const URDF: &str = r#"<robot name="two">
      <link name="a"/><link name="b"/><link name="c"/>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="1"/></joint>
      <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/>
        <axis xyz="1 0 0"/><limit lower="0" upper="0.5" velocity="0.4" effort="1"/></joint>
    </robot>"#;

    fn robot() -> Robot {
        Robot::from_urdf_str(URDF, "two.urdf").unwrap()
    }

    #[test]
    fn limits_lower_velocities_add_accelerations_and_scale() {
        let text = "default_velocity_scaling_factor: 0.5\n\
                    default_acceleration_scaling_factor: 0.5\n\
                    joint_limits:\n  j1:\n    has_velocity_limits: true\n    max_velocity: 1.5\n\
                    \x20   has_acceleration_limits: true\n    max_acceleration: 4.0\n\
                    \x20   has_deceleration_limits: true\n    max_deceleration: 3.0\n\
                    \x20   has_jerk_limits: true\n    max_jerk: 50\n\
                    \x20 j2:\n    has_velocity_limits: false\n    has_acceleration_limits: true\n\
                    \x20   max_acceleration: 1.0\n";
        let r = robot();
        let l = JointLimitsFile::parse(&r, text, "t.yaml").unwrap();
        assert_eq!(l.velocity, vec![0.75, 0.2]);
        assert_eq!(l.acceleration, vec![Some(1.5), Some(0.5)]);
        assert_eq!(l.jerk, vec![Some(50.0), None]);
        let r2 = r.with_joint_limits(&l);
        assert_eq!(r2.velocity_limits(), vec![0.75, 0.2]);
        assert_eq!(r2.acceleration_limits(), vec![Some(1.5), Some(0.5)]);
        assert_eq!(r2.jerk_limits(), vec![Some(50.0), None]);
    }

    #[test]
    fn bad_files_name_the_joint_and_the_key() {
        let r = robot();
        let cases = [
            ("joint_limits:\n  j9:\n    has_velocity_limits: false\n", "j9"),
            (
                "joint_limits:\n  j1:\n    has_velocity_limits: true\n    max_velocity: 3\n",
                "above the URDF",
            ),
            (
                "joint_limits:\n  j1:\n    has_acceleration_limits: true\n",
                "max_acceleration is missing",
            ),
            (
                "joint_limits:\n  j1:\n    has_acceleration_limits: true\n    max_acceleration: -1\n",
                "max_acceleration = -1",
            ),
            (
                "joint_limits:\n  j1:\n    has_acceleration_limits: true\n    max_acceleration: .nan\n",
                "max_acceleration = NaN",
            ),
            ("joint_limits:\n  j1:\n    max_speed: 1\n", "max_speed"),
            (
                "joint_limits:\n  j1:\n    has_position_limits: true\n    min_position: 0\n",
                "has_position_limits",
            ),
            (
                "default_velocity_scaling_factor: 2\njoint_limits: {}\n",
                "default_velocity_scaling_factor = 2",
            ),
            ("joint_limits: [1, 2]\n", "t.yaml"),
        ];
        for (text, needle) in cases {
            let e = JointLimitsFile::parse(&r, text, "t.yaml")
                .expect_err(text)
                .to_string();
            assert!(e.contains("t.yaml"), "{e}");
            assert!(e.contains(needle), "{needle:?} not in: {e}");
        }
    }
}
