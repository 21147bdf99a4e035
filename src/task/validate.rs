//! The checks of a fold problem ([`FoldSpec::validate`]): every value finite and of the
//! right sign, and within the sane ranges below, so that no value makes a run hang,
//! overflow or silently mean something else (docs/user-guide.md lists them). A range is
//! generous: it excludes what no real fold has, not what is merely unusual.

use std::f64::consts::PI;

use super::spec::FoldSpec;

/// Largest distance of a table, garment or fold line from the robot's root, m: a cell is
/// a few metres across.
pub const MAX_DISTANCE: f64 = 100.0;

/// Largest table edge or slab depth, m.
pub const MAX_SIZE: f64 = 20.0;

/// Garment extents (length, width), m: from a 1 cm strip to 10 m (the garment must lie
/// on the table as well).
pub const GARMENT_SIZE: (f64, f64) = (0.01, 10.0);

/// eta, m^-3: from 1 to 1e8. The top is a hundred times the most pliable published
/// material (typical fabrics 5e4 to 5e5, GARMENT-MODEL.md 4.1); the folded state's BVP
/// takes 1.5 s at 1e8 and 6.9 s at 1e9 and fails at 1e10 (`garment path --model physics
/// --eta`, this machine). At the bottom the fold loop alone is 7.2 m long at eta = 1,
/// longer than most garments (a stiffer material for its strip is refused by the model,
/// "strip length is too short for eta").
pub const ETA_RANGE: (f64, f64) = (1.0, 1e8);

/// Angles about the table normal (fold.yaw, table.yaw), rad: one turn, [-pi, pi].
pub const HALF_TURN: (f64, f64) = (-PI, PI);

/// Largest tool speed while holding, m/s (industrial arms reach a few m/s).
pub const MAX_TOOL_SPEED: f64 = 10.0;

/// Largest grasp slide, approach gap, contact height or release distance, m.
pub const MAX_TOOL_DISTANCE: f64 = 1.0;

/// Most solved states of the physics path: each is a BVP solve (about 0.4 ms on the
/// towel), and 2000 is 30 times the default.
pub const MAX_FOLD_STATES: usize = 2000;

/// Closure tolerance, m and rad: Newton reaches about 1e-14, and 1 mm is already a
/// visibly wrong fold.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 1e-3);

/// Joint step between plan states, rad.
pub const JOINT_STEP_RANGE: (f64, f64) = (1e-3, 0.5);

/// Smallest collision check resolution, rad: a 0.05 rad joint step is then 500 checks of
/// about 3 us each. At 1e-9 rad one segment was 5e7 checks, and a run ignored its time
/// limit for minutes (issue 14).
pub const MIN_CHECK_RESOLUTION: f64 = 1e-4;

/// Longest time limit, s (a day).
pub const MAX_TIME_LIMIT: f64 = 86_400.0;

/// `v` for a message: as written where that is short and of moderate size, else in
/// scientific notation (Rust prints 1e-300 as 300 digits otherwise).
pub fn num(v: f64) -> String {
    let plain = format!("{v}");
    let a = v.abs();
    // 1e-3 and below as the docs write them (1e-3, 1e-6), 0.005 as digits.
    if !v.is_finite() || a == 0.0 || (a > 1e-3 && a < 1e7 && plain.len() <= 12) {
        plain
    } else {
        let s = format!("{v:.4e}");
        // 1.0000e-9 -> 1e-9, 2.5000e3 -> 2.5e3
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    }
}

/// `key = v` within `[lo, hi]` (and finite), else an error naming both.
pub fn within(key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> Result<(), String> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        // A flag reads "--eta 1e300", a key "garment.eta = 1e300".
        let sep = if key.starts_with("--") { " " } else { " = " };
        Err(format!(
            "{key}{sep}{}: expected {unit} in [{}, {}]",
            num(v),
            num(lo),
            num(hi)
        ))
    }
}

impl FoldSpec {
    /// Checks every value; the error says which key is wrong and what was expected.
    pub fn validate(&self) -> Result<(), String> {
        fn positive(key: &str, v: f64) -> Result<(), String> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!(
                    "{key} = {}: expected a positive finite number",
                    num(v)
                ))
            }
        }
        fn non_negative(key: &str, v: f64) -> Result<(), String> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{key} = {}: expected a finite number >= 0", num(v)))
            }
        }
        fn finite(key: &str, v: f64) -> Result<(), String> {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{key} = {}: expected a finite number", num(v)))
            }
        }
        let t = &self.table;
        let far = (-MAX_DISTANCE, MAX_DISTANCE);
        within("table.centre[0]", t.centre[0], far, "m")?;
        within("table.centre[1]", t.centre[1], far, "m")?;
        within("table.top_z", t.top_z, far, "m")?;
        positive("table.size[0]", t.size[0])?;
        positive("table.size[1]", t.size[1])?;
        within("table.size[0]", t.size[0], (0.0, MAX_SIZE), "m")?;
        within("table.size[1]", t.size[1], (0.0, MAX_SIZE), "m")?;
        if let Some(d) = t.thickness {
            within("table.thickness", d, (0.0, MAX_SIZE), "m")?;
        }
        match t.thickness {
            Some(d) => positive("table.thickness", d)?,
            None if t.top_z > 0.0 => {}
            None => {
                return Err(format!(
                    "table.top_z = {}: a top at or below z = 0 needs table.thickness (the slab's depth, m)",
                    t.top_z
                ))
            }
        }
        if let Some(l) = &t.legs {
            positive("table.legs.width", l.width)?;
            finite("table.legs.floor_z", l.floor_z)?;
            non_negative("table.legs.inset", l.inset)?;
            let bottom = t.top_z - t.slab_thickness();
            if l.floor_z >= bottom {
                return Err(format!(
                    "table.legs.floor_z = {}: expected below the slab's underside at z = {bottom}",
                    l.floor_z
                ));
            }
            if 2.0 * l.inset + l.width > t.size[0].min(t.size[1]) / 2.0 {
                return Err(format!(
                    "table.legs: width {} and inset {} do not fit under a {} x {} m top",
                    l.width, l.inset, t.size[0], t.size[1]
                ));
            }
        }
        within("table.yaw", t.yaw, HALF_TURN, "rad")?;
        let g = &self.garment;
        within("garment.length", g.length, GARMENT_SIZE, "m")?;
        within("garment.width", g.width, GARMENT_SIZE, "m")?;
        positive("garment.eta", g.eta)?;
        within("garment.eta", g.eta, ETA_RANGE, "m^-3")?;
        non_negative("garment.thickness", g.thickness)?;
        if g.thickness > g.length / 20.0 {
            return Err(format!(
                "garment.thickness = {}: expected much smaller than garment.length = {} (at most 1/20 of it)",
                g.thickness, g.length
            ));
        }
        within("garment.near_side", g.near_side, far, "m")?;
        positive("garment.max_tool_speed", g.max_tool_speed)?;
        within(
            "garment.max_tool_speed",
            g.max_tool_speed,
            (0.0, MAX_TOOL_SPEED),
            "m/s",
        )?;
        let f = &self.fold;
        within("fold.x_f", f.x_f, far, "m")?;
        within("fold.offset", f.offset, far, "m")?;
        within("fold.yaw", f.yaw, HALF_TURN, "rad")?;
        if let Some(l) = f.moving_length {
            positive("fold.moving_length", l)?;
            if l > g.length {
                return Err(format!(
                    "fold.moving_length = {l}: must not exceed garment.length = {}",
                    g.length
                ));
            }
        }
        within("fold.landing_height", f.landing_height, (-0.1, 0.1), "m")?;
        if !(2..=MAX_FOLD_STATES).contains(&f.states) {
            return Err(format!(
                "fold.states = {}: expected 2 to {MAX_FOLD_STATES}",
                f.states
            ));
        }
        for (k, l) in self.later_folds.iter().enumerate() {
            let n = k + 2;
            within(&format!("fold {n}: x_f"), l.x_f, far, "m")?;
            within(&format!("fold {n}: y_f"), l.y_f, far, "m")?;
            finite(&format!("fold {n}: yaw"), l.yaw)?;
            if let Some(s) = l.states {
                if !(2..=MAX_FOLD_STATES).contains(&s) {
                    return Err(format!(
                        "fold {n}: states = {s}: expected 2 to {MAX_FOLD_STATES}"
                    ));
                }
            }
        }
        if self.grippers.is_empty() || self.grippers.len() > 2 {
            return Err(format!(
                "grippers: {} given; expected one or two [[grippers]] entries",
                self.grippers.len()
            ));
        }
        if self.grippers.len() == 2 {
            let (a, b) = (&self.grippers[0], &self.grippers[1]);
            if a.corner == b.corner {
                return Err(format!(
                    "grippers '{}' and '{}' both hold the {:?} corner; expected one near and one far",
                    a.name, b.name, a.corner
                ));
            }
            if a.name == b.name || (a.frame_source() == b.frame_source() && a.tcp == b.tcp) {
                return Err(format!(
                    "grippers '{}' and '{}' share a name or frame; each gripper needs its own",
                    a.name, b.name
                ));
            }
        }
        for gr in &self.grippers {
            let named = [&gr.frame, &gr.end_effector, &gr.group]
                .iter()
                .filter(|o| o.is_some())
                .count();
            if named != 1 {
                return Err(format!(
                    "gripper '{}': give exactly one of frame, end_effector or group (got {named})",
                    gr.name
                ));
            }
            if let Some(t) = &gr.tcp {
                for (i, v) in t.xyz.iter().chain(t.rpy.iter()).enumerate() {
                    finite(&format!("grippers.tcp[{i}] of '{}'", gr.name), *v)?;
                }
            }
            if let Some(f) = gr.follow {
                if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
                    return Err(format!(
                        "gripper '{}': follow = {f}: expected a fraction in [0, 1]",
                        gr.name
                    ));
                }
            }
            if let Some(a) = &gr.align_rpy {
                for (i, v) in a.iter().enumerate() {
                    finite(&format!("grippers.align_rpy[{i}] of '{}'", gr.name), *v)?;
                }
            }
            if let Some(o) = gr.opening {
                within(
                    &format!("grippers.opening of '{}'", gr.name),
                    o,
                    (0.0, 0.5),
                    "m",
                )?;
                if o <= self.garment.thickness {
                    return Err(format!(
                        "gripper '{}': opening = {o} m is no wider than the garment (garment.thickness = {} m): its fingers cannot take the edge",
                        gr.name, self.garment.thickness
                    ));
                }
            }
            if gr.name.is_empty()
                || !gr
                    .name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_')
            {
                return Err(format!(
                    "grippers.name = '{}': expected letters, digits or '_'",
                    gr.name
                ));
            }
        }
        let tool = &self.tool;
        for (i, v) in tool.align_rpy.iter().enumerate() {
            finite(&format!("tool.align_rpy[{i}]"), *v)?;
        }
        for (key, v) in [
            ("tool.grasp_depth", tool.grasp_depth),
            ("tool.approach_gap", tool.approach_gap),
            ("tool.table_contact_height", tool.table_contact_height),
            ("tool.release_distance", tool.release_distance),
        ] {
            non_negative(key, v)?;
            within(key, v, (0.0, MAX_TOOL_DISTANCE), "m")?;
        }
        if tool.grasp_depth + tool.approach_gap <= 0.0 {
            return Err(
                "tool.grasp_depth + tool.approach_gap = 0: the grasp slide needs a length".into(),
            );
        }
        non_negative("tool.table_contact_height", tool.table_contact_height)?;
        non_negative("tool.release_distance", tool.release_distance)?;
        let r = &self.relax;
        let v = r.azimuth_half_range;
        if !(v.is_finite() && (0.0..std::f64::consts::FRAC_PI_2).contains(&v)) {
            return Err(format!(
                "relax.azimuth_half_range = {v}: expected radians in [0, pi/2)"
            ));
        }
        // An edge grasp turns the tool with the cloth, so the elevation only corrects it
        // (below pi/2); a pinch grasp holds the tool while the held edge turns over by up
        // to pi, and the elevation takes up what the tool does not follow.
        let pinch = self
            .grippers
            .iter()
            .any(|g| g.follow.is_some_and(|f| f < 1.0));
        let (cap, cap_name) = if pinch {
            (std::f64::consts::PI, "pi (a pinch grasp)")
        } else {
            (
                std::f64::consts::FRAC_PI_2,
                "pi/2 (an edge grasp; a pinch grasp, follow < 1, allows up to pi)",
            )
        };
        let v = r.elevation_half_range;
        if !(v.is_finite() && (0.0..cap).contains(&v)) {
            return Err(format!(
                "relax.elevation_half_range = {v}: expected radians in [0, {cap_name})"
            ));
        }
        finite("relax.torso_fixed", r.torso_fixed)?;
        if r.torso && r.torso_joint.is_none() {
            return Err(
                "relax.torso = true but relax.torso_joint is not given: name the robot's torso joint, or relax only azimuth and elevation".into(),
            );
        }
        finite("relax.azimuth_fixed", r.azimuth_fixed)?;
        if r.azimuth_fixed.abs() > r.azimuth_half_range + 1e-12 {
            return Err(format!(
                "relax.azimuth_fixed = {}: expected within relax.azimuth_half_range = {} of 0 (rad)",
                r.azimuth_fixed, r.azimuth_half_range
            ));
        }
        let p = &self.planner;
        within("planner.tolerance", p.tolerance, TOLERANCE_RANGE, "m, rad")?;
        within(
            "planner.max_joint_step",
            p.max_joint_step,
            JOINT_STEP_RANGE,
            "rad",
        )?;
        within(
            "planner.check_resolution",
            p.check_resolution,
            (MIN_CHECK_RESOLUTION, p.max_joint_step),
            "rad (at most planner.max_joint_step)",
        )?;
        positive("planner.time_limit", p.time_limit)?;
        within(
            "planner.time_limit",
            p.time_limit,
            (0.0, MAX_TIME_LIMIT),
            "s",
        )?;
        Ok(())
    }
}
