//! `FoldSpec`: a fold problem as read from `problems/*.toml` (serde, unknown keys refused)
//! and checked. The command line's overrides are parsed by the CLI and set as typed
//! values on the same structure.
//!
//! All values are SI (metres, radians, m^-3); degrees appear only at the CLI surface.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::TaskError;

/// Fixed-length arrays of numbers read strictly: the TOML reader fills a fixed-size array
/// from the first elements and drops the rest without a word (a 3-element table size was
/// read as its first two).
mod exact {
    use serde::de::Error;
    use serde::{Deserialize, Deserializer};

    fn of<E: Error, const N: usize>(v: Vec<f64>) -> Result<[f64; N], E> {
        <[f64; N]>::try_from(v.as_slice())
            .map_err(|_| E::invalid_length(v.len(), &format!("an array of {N} numbers").as_str()))
    }

    pub fn array<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
        of(Vec::<f64>::deserialize(d)?)
    }

    pub fn option<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<Option<[f64; N]>, D::Error> {
        Option::<Vec<f64>>::deserialize(d)?.map(of).transpose()
    }
}

/// The folding table: a slab (top, thickness, optional legs) in the robot's root frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    /// (x, y) of the top centre in the robot's root frame, m.
    #[serde(deserialize_with = "exact::array")]
    pub centre: [f64; 2],
    /// Height of the top in the robot's root frame, m (any sign: a pedestal robot's root
    /// may lie above the table).
    pub top_z: f64,
    /// Edge lengths along the table's own x and y, m.
    #[serde(deserialize_with = "exact::array")]
    pub size: [f64; 2],
    /// Rotation of the table about the root's z, rad.
    #[serde(default)]
    pub yaw: f64,
    /// Depth of the top slab, m (default: down to z = 0, a solid block standing on the
    /// root's floor, which needs top_z > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    /// Four square legs under the slab's corners.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub legs: Option<LegsSpec>,
}

/// Table legs: four square posts under the corners of the top.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegsSpec {
    /// Edge length of a leg's square section, m.
    pub width: f64,
    /// Height of the legs' feet in the robot's root frame, m.
    pub floor_z: f64,
    /// Distance of each leg's outer faces from the top's edges, m.
    #[serde(default)]
    pub inset: f64,
}

impl TableSpec {
    /// The slab's depth: `thickness`, or down to z = 0.
    pub fn slab_thickness(&self) -> f64 {
        self.thickness.unwrap_or(self.top_z)
    }

    /// The table as collision objects: the top, named "table" (the object the fingers
    /// may touch), then its legs "table_leg_1".."table_leg_4".
    pub fn objects(
        &self,
    ) -> Result<Vec<crate::collision::EnvObject>, crate::collision::CollisionError> {
        use crate::collision::EnvObject;
        let t = self.slab_thickness();
        let mut out = vec![EnvObject::slab(
            "table",
            self.centre[0],
            self.centre[1],
            self.top_z,
            t,
            self.size[0],
            self.size[1],
            self.yaw,
        )?];
        if let Some(l) = &self.legs {
            let (c, s) = (self.yaw.cos(), self.yaw.sin());
            let hx = self.size[0] / 2.0 - l.inset - l.width / 2.0;
            let hy = self.size[1] / 2.0 - l.inset - l.width / 2.0;
            let bottom = self.top_z - t;
            for (k, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
                .into_iter()
                .enumerate()
            {
                let (lx, ly) = (sx * hx, sy * hy);
                out.push(EnvObject::slab(
                    &format!("table_leg_{}", k + 1),
                    self.centre[0] + c * lx - s * ly,
                    self.centre[1] + s * lx + c * ly,
                    bottom,
                    bottom - l.floor_z,
                    l.width,
                    l.width,
                    self.yaw,
                )?);
            }
        }
        Ok(out)
    }

    /// Whether the point (x, y) of the root frame lies on the top, and by how much it
    /// misses it if not (m, 0 when on it).
    pub fn miss_distance(&self, x: f64, y: f64) -> f64 {
        let (c, s) = (self.yaw.cos(), self.yaw.sin());
        let (dx, dy) = (x - self.centre[0], y - self.centre[1]);
        let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
        let ou = (u.abs() - self.size[0] / 2.0).max(0.0);
        let ov = (v.abs() - self.size[1] / 2.0).max(0.0);
        ou.hypot(ov)
    }
}

/// The garment: a rectangle lying flat, folded across its `length`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GarmentSpec {
    /// Extent along the folding direction, m (0.59 for the towel).
    pub length: f64,
    /// Extent along the folding line, m (the distance between the two grasped corners).
    pub width: f64,
    /// Thickness, m.
    #[serde(default = "default_thickness")]
    pub thickness: f64,
    /// Weight-to-stiffness ratio eta = rho_A b g / K, m^-3 (GARMENT-MODEL.md 4.1).
    pub eta: f64,
    /// Distance of the garment's near side (the side towards the robot) from the torso
    /// axis, measured along the fold frame's -y (towards the far side of the table), m.
    pub near_side: f64,
    /// Largest speed of a tool centre point while it holds the garment, m/s
    /// (default 0.2, `DEFAULT_MAX_TOOL_SPEED` in this module says why).
    #[serde(default = "default_max_tool_speed")]
    pub max_tool_speed: f64,
    /// How the layers of a folded stack bend in a later fold of a sequence: "sliding"
    /// (default: thickness n h, eta unchanged) or "bonded" (eta / n^2); see
    /// `garment::sequence`.
    #[serde(default = "default_layers", skip_serializing_if = "is_sliding")]
    pub layers: crate::garment::LayerModel,
}

fn default_layers() -> crate::garment::LayerModel {
    crate::garment::LayerModel::Sliding
}

fn is_sliding(m: &crate::garment::LayerModel) -> bool {
    *m == crate::garment::LayerModel::Sliding
}

/// A fold after the first of a sequence (`[[fold]]` tables after the first): its folding
/// line through (x_f, y_f) in the robot's base frame, the folding direction at `yaw` from
/// base x (the part of the folded garment behind the line, against that direction, is
/// turned over). The line must be parallel to an edge of the footprint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaterFoldSpec {
    /// A point of the folding line, base x, m.
    pub x_f: f64,
    /// ... base y, m.
    pub y_f: f64,
    /// The folding direction about the table normal, rad.
    pub yaw: f64,
    /// The fold path model (default: the first fold's).
    #[serde(default)]
    pub path: Option<PathKind>,
    /// Solved states of the physics path (default: the first fold's).
    #[serde(default)]
    pub states: Option<usize>,
    /// The corner each gripper holds in this fold, in the order of `[[grippers]]`
    /// (default: the first fold's). "near" is the fold frame's +y side: a fold turned by
    /// 90 degrees may need the corners swapped so that the arms do not cross.
    #[serde(default)]
    pub corners: Option<Vec<Corner>>,
}

fn default_thickness() -> f64 {
    0.001
}

/// The default limit on the tool speed while a gripper holds the garment, m/s. The fold
/// paths are quasi-static (GARMENT-MODEL.md): the strip is in equilibrium at every
/// instant, which holds while the fold is slow next to the hanging part's own motion. A
/// 0.3 m hanging strip swings with a period of about 2 pi sqrt(L / g) = 1.1 s; at 0.2 m/s
/// the towel's 0.59 m fold path takes about 3 s, several such periods, and the gripper's
/// acceleration (bounded by the joints') stays a small fraction of g. A chosen value, not a
/// measured one: a lab that has filmed its garments should set its own.
pub const DEFAULT_MAX_TOOL_SPEED: f64 = 0.2;

fn default_max_tool_speed() -> f64 {
    DEFAULT_MAX_TOOL_SPEED
}

/// Which fold path the gripper follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PathKind {
    /// Gravity fold (GARMENT-MODEL.md 2).
    Linear,
    /// Rigid hinge (GARMENT-MODEL.md 3).
    Circular,
    /// Elastic strip model with the garment's eta (GARMENT-MODEL.md 4).
    Physics,
}

impl std::str::FromStr for PathKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "linear" => Ok(PathKind::Linear),
            "circular" => Ok(PathKind::Circular),
            "physics" => Ok(PathKind::Physics),
            _ => Err(format!(
                "unknown path model '{s}'; expected linear, circular or physics"
            )),
        }
    }
}

impl std::fmt::Display for PathKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PathKind::Linear => "linear",
            PathKind::Circular => "circular",
            PathKind::Physics => "physics",
        })
    }
}

/// The folding line and the fold path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FoldLineSpec {
    /// Position of the folding line along base x, measured from the torso axis, m.
    pub x_f: f64,
    /// Shift of the garment along the folding line (fold frame +y, towards the robot when
    /// the fold yaw is 0), m; beyond the published study.
    #[serde(default)]
    pub offset: f64,
    /// Rotation of the folding direction about the table normal, rad (0: fold towards +x).
    #[serde(default)]
    pub yaw: f64,
    /// Fold path model.
    pub path: PathKind,
    /// Length of the moving part L (grasped edge to folding line), m; default half the
    /// garment length (folded in half).
    #[serde(default)]
    pub moving_length: Option<f64>,
    /// Number of solved states of the physics path (GARMENT-MODEL.md 4.4).
    #[serde(default = "default_states")]
    pub states: usize,
    /// How much higher than the fold path lays it the held edge is laid, m (default 0;
    /// the path rises by it in proportion to its progress p). The physics path lays its
    /// strip onto the strip's own thickness, the linear and circular paths at the grasp's
    /// height. A later fold of a sequence sets it so that the edge lands on the stack's
    /// top: for m layers of thickness h beneath the landing, m h
    /// ([`crate::garment::MovingPart::landing_rise`]) less what its path rises; negative
    /// where fewer layers stay than move.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub landing_height: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn default_states() -> usize {
    60
}

/// Which corner of the grasped edge a gripper holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Corner {
    /// The corner nearer the robot (fold frame +w/2).
    Near,
    /// The corner farther from the robot (fold frame -w/2).
    Far,
    /// The middle of the edge (a narrow strip held by one gripper).
    Middle,
}

/// One gripper, in the robot's own terms: where its tool centre point is (a link, the
/// parent link of an SRDF end effector or the tip of an SRDF chain group, optionally
/// offset), which links may touch the table while it grasps, and its tool alignment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripperSpec {
    /// Name used for the gripper's virtual joints (`<name>_azimuth`, ...), e.g. "r1".
    pub name: String,
    /// Tool frame (a URDF link) whose origin holds the garment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<String>,
    /// An SRDF end effector: the tool frame is its parent link.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_effector: Option<String>,
    /// An SRDF chain group (an arm): the tool frame is its tip link.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// The tool centre point as an offset from that frame (a frame `<name>_tcp` is added).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tcp: Option<TcpSpec>,
    /// Collision link of the finger that touches the table while grasping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub finger_link: Option<String>,
    /// Further links that may touch the table while grasping (both fingers, say).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub table_links: Vec<String>,
    /// This gripper's T_align (default: `tool.align_rpy`), rad.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "exact::option"
    )]
    pub align_rpy: Option<[f64; 3]>,
    /// Grasp mode: the fraction of the held edge's turn the tool follows, in [0, 1]
    /// (default 1: an edge grasp, the tool turns over with the cloth; a pinch grasp from
    /// above follows less, 0 not at all, and the elevation relaxation covers the rest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub follow: Option<f64>,
    /// Which corner of the grasped edge it holds.
    pub corner: Corner,
    /// The gap between its fingers when open, m (optional: a fact of the gripper, from
    /// its datasheet). Given, a grasp needs the garment at its corner to fit: the
    /// garment's thickness for a single fold, the stack's height there (up to an earlier
    /// fold's loop) for a later fold of a sequence, which is otherwise not planned.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub opening: Option<f64>,
}

/// An offset of the tool centre point from a link (URDF `<origin>` convention).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TcpSpec {
    /// Translation in the link frame, m.
    #[serde(deserialize_with = "exact::array")]
    pub xyz: [f64; 3],
    /// Fixed-axis roll, pitch, yaw, rad.
    #[serde(default, deserialize_with = "exact::array")]
    pub rpy: [f64; 3],
}

impl GripperSpec {
    /// How the gripper names its frame, for messages and duplicate checks.
    pub fn frame_source(&self) -> String {
        match (&self.frame, &self.end_effector, &self.group) {
            (Some(f), _, _) => format!("frame '{f}'"),
            (None, Some(e), _) => format!("end effector '{e}'"),
            (None, None, Some(g)) => format!("group '{g}'"),
            _ => "no frame".into(),
        }
    }

    /// Every link the gripper may press on the table while grasping.
    pub fn contact_links(&self) -> impl Iterator<Item = &str> + '_ {
        self.finger_link
            .iter()
            .chain(self.table_links.iter())
            .map(|s| s.as_str())
    }
}

/// The tool convention (FOLD-TASK.md 2) and the grasp slide.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolSpec {
    /// T_align: fixed-axis roll, pitch, yaw of the tool frame in the path frame, rad.
    /// Default (0, pi/2, 0): tool z along the garment towards the folding line, tool x
    /// down into the table.
    #[serde(deserialize_with = "exact::array")]
    pub align_rpy: [f64; 3],
    /// How far the finger tip slides under the garment past its edge, m.
    pub grasp_depth: f64,
    /// How far outside the edge the finger tip starts the grasp slide, m.
    pub approach_gap: f64,
    /// Below this height of the tool centre point above the table the finger may touch
    /// the table (the collision exception of the grasp extends into the fold), m.
    pub table_contact_height: f64,
    /// How far the gripper withdraws (along -tool z) when it releases the garment, m.
    pub release_distance: f64,
}

/// Which relaxations are on, and their ranges (FOLD-TASK.md 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RelaxSpec {
    /// Whether the azimuth (rotation about the tool's approach axis) is relaxed.
    pub azimuth: bool,
    /// Whether the elevation (tilt of the held edge) is relaxed.
    pub elevation: bool,
    /// Whether the torso is relaxed.
    pub torso: bool,
    /// Azimuth range is [-h, h] during the grasp, rad (30 deg for the CloPeMa finger).
    pub azimuth_half_range: f64,
    /// Elevation range is [-h, h] during the fold, rad (depends on the garment).
    pub elevation_half_range: f64,
    /// The torso angle when the torso is not relaxed, rad.
    #[serde(default)]
    pub torso_fixed: f64,
    /// The robot joint the torso relaxation frees (a joint both arms hang from); `None` for a
    /// robot without one, which then cannot relax its torso.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torso_joint: Option<String>,
    /// The azimuth of every gripper when the azimuth is not relaxed, rad (0: the nominal
    /// grasp; a sweep's case 2 searches a grid of fixed values).
    #[serde(default)]
    pub azimuth_fixed: f64,
}

/// What the problem needs of its robot, in the robot's own terms.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// The SRDF group_state every plan starts from (default: "home" if the SRDF has it,
    /// else the all-zero configuration, which must then lie within the joint limits).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home: Option<String>,
    /// Joint values (by joint name, rad or m) set over that state: a home for a robot whose
    /// SRDF has none.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub home_joints: std::collections::BTreeMap<String, f64>,
}

/// Planner settings of the problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerSpec {
    /// Closure tolerance on ||F|| (m and rad).
    pub tolerance: f64,
    /// Largest joint step between consecutive plan states, rad.
    pub max_joint_step: f64,
    /// Joint-space resolution of segment checks, rad.
    pub check_resolution: f64,
    /// Planning time limit per query, s.
    pub time_limit: f64,
    /// Random seed.
    #[serde(default)]
    pub seed: u64,
}

/// A complete fold problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FoldSpec {
    /// The problem's name (in messages and plan files).
    pub name: String,
    /// What the problem needs of its robot.
    #[serde(default, skip_serializing_if = "is_default")]
    pub robot: RobotSpec,
    /// The folding table.
    pub table: TableSpec,
    /// The garment.
    pub garment: GarmentSpec,
    /// The folding line and the fold path (of the first fold, in a sequence).
    pub fold: FoldLineSpec,
    /// The later folds of a sequence (the `[[fold]]` tables after the first); empty for
    /// a single fold.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub later_folds: Vec<LaterFoldSpec>,
    /// One or two grippers.
    pub grippers: Vec<GripperSpec>,
    /// The tool convention and the grasp slide.
    pub tool: ToolSpec,
    /// The relaxations and their ranges.
    pub relax: RelaxSpec,
    /// Planner settings.
    pub planner: PlannerSpec,
}

fn is_default(r: &RobotSpec) -> bool {
    *r == RobotSpec::default()
}

/// The default problem, shipped as `problems/towel.toml` (ROBOT-DATA.md).
pub const TOWEL_TOML: &str = include_str!("../../problems/towel.toml");

impl FoldSpec {
    /// Reads and checks a problem file; errors name the file, and for syntax or unknown
    /// keys the line and column.
    pub fn from_file(path: impl AsRef<Path>) -> Result<FoldSpec, TaskError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| TaskError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        FoldSpec::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses and checks TOML text; `origin` names it in errors.
    ///
    /// A sequence of folds is `[[fold]]` tables: the first is the first fold (a `[fold]`
    /// table's keys), the others [`LaterFoldSpec`]s.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<FoldSpec, TaskError> {
        let parse_error = |e: toml::de::Error| TaskError::Parse {
            origin: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        let mut table: toml::Table = toml::from_str(text).map_err(parse_error)?;
        let spec: FoldSpec = if table.contains_key("later_folds") {
            return Err(TaskError::Parse {
                origin: origin.to_string(),
                message: "unknown key 'later_folds': a sequence is written as [[fold]] tables"
                    .into(),
            });
        } else if let Some(toml::Value::Array(folds)) = table.get("fold") {
            let folds = folds.clone();
            let Some(first) = folds.first() else {
                return Err(TaskError::Parse {
                    origin: origin.to_string(),
                    message: "fold = []: expected at least one [[fold]] table".into(),
                });
            };
            table.insert("fold".into(), first.clone());
            table.insert(
                "later_folds".into(),
                toml::Value::Array(folds[1..].to_vec()),
            );
            table.try_into().map_err(|e: toml::de::Error| TaskError::Parse {
                origin: origin.to_string(),
                message: format!(
                    "{} (in a sequence of [[fold]] tables: the first has the keys of [fold], the others x_f, y_f, yaw, path, states)",
                    e.to_string().trim_end()
                ),
            })?
        } else {
            toml::from_str(text).map_err(parse_error)?
        };
        spec.validate().map_err(|what| TaskError::Invalid {
            origin: origin.to_string(),
            what,
        })?;
        Ok(spec)
    }

    /// The default towel problem.
    pub fn towel() -> FoldSpec {
        FoldSpec::from_toml_str(TOWEL_TOML, "problems/towel.toml")
            .expect("the shipped towel problem is valid")
    }

    /// Length of the moving part L, m.
    pub fn moving_length(&self) -> f64 {
        self.fold.moving_length.unwrap_or(self.garment.length / 2.0)
    }

    /// The first fold's frame in the robot's base frame: the origin on the folding line at
    /// the garment's centre line (shifted by `fold.offset`) on the table top, x along the
    /// folding direction, z up (FOLD-TASK.md 2, T_table * T_fold).
    pub fn fold_frame(&self) -> nalgebra::Isometry3<f64> {
        let g = &self.garment;
        // Garment centre line: the near side lies `near_side` from the torso axis along -y.
        let y_c = -(g.near_side + g.width / 2.0) + self.fold.offset;
        super::chain::TaskGeometry::fold_frame(self.fold.x_f, y_c, self.table.top_z, self.fold.yaw)
    }

    /// Carries the later folds of a sequence with the first: after the first fold's frame
    /// moved from `before` (its line, the garment's near side or the yaw changed, as a
    /// sweep cell changes them), each later folding line is moved by the same rigid motion
    /// of the table plane, so that it keeps its place on the garment.
    pub fn carry_later_folds(&mut self, before: &nalgebra::Isometry3<f64>) {
        let motion = self.fold_frame() * before.inverse();
        let turn = motion.rotation.euler_angles().2;
        for l in &mut self.later_folds {
            let p = motion * nalgebra::Point3::new(l.x_f, l.y_f, 0.0);
            l.x_f = p.x;
            l.y_f = p.y;
            l.yaw += turn;
        }
    }

    /// Turns on the relaxations of `case` and off the others (the fixed values stay).
    pub fn set_case(&mut self, case: RelaxCase) {
        let (a, e, t) = case.relaxations();
        self.relax.azimuth = a;
        self.relax.elevation = e;
        self.relax.torso = t;
    }
}

/// The relaxation cases of FOLD-TASK.md 3 and the published workspace study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum RelaxCase {
    /// 0: nothing relaxed (the rigid gripper orientation of the original procedure).
    None,
    /// 1: elevation and azimuth relaxed, torso fixed.
    ElevationAzimuth,
    /// 2: elevation and torso relaxed, azimuth fixed (a sweep tries a grid of fixed
    /// values).
    ElevationTorso,
    /// 3: elevation, azimuth and torso relaxed.
    All,
}

impl RelaxCase {
    /// The four cases in order 0..=3.
    pub const ALL: [RelaxCase; 4] = [
        RelaxCase::None,
        RelaxCase::ElevationAzimuth,
        RelaxCase::ElevationTorso,
        RelaxCase::All,
    ];

    /// The case's number in FOLD-TASK.md 3 (0..=3).
    pub fn number(self) -> u8 {
        match self {
            RelaxCase::None => 0,
            RelaxCase::ElevationAzimuth => 1,
            RelaxCase::ElevationTorso => 2,
            RelaxCase::All => 3,
        }
    }

    /// The case numbered `n`, if 0..=3.
    pub fn from_number(n: u8) -> Option<RelaxCase> {
        RelaxCase::ALL.get(usize::from(n)).copied()
    }

    /// Which of (azimuth, elevation, torso) the case relaxes.
    pub fn relaxations(self) -> (bool, bool, bool) {
        match self {
            RelaxCase::None => (false, false, false),
            RelaxCase::ElevationAzimuth => (true, true, false),
            RelaxCase::ElevationTorso => (false, true, true),
            RelaxCase::All => (true, true, true),
        }
    }

    /// Whether the azimuth is fixed at a searched value (case 2).
    pub fn fixes_azimuth(self) -> bool {
        self == RelaxCase::ElevationTorso
    }
}

impl std::fmt::Display for RelaxCase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.number())
    }
}
