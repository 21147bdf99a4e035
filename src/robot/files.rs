//! A robot as its files describe it: the URDF with its MoveIt companions, found the way
//! MoveIt users keep them (beside the URDF, under its stem) unless named.

use std::path::PathBuf;

use super::limits::JointLimitsFile;
use super::mesh::PackagePaths;
use super::srdf::{Srdf, SrdfError};
use super::{Robot, RobotError};

/// Why a robot's files could not be loaded (the file is named in the sentence).
#[derive(Debug, thiserror::Error)]
pub enum RobotFilesError {
    /// The URDF, its meshes or the joint limits.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// The SRDF.
    #[error(transparent)]
    Srdf(#[from] SrdfError),
}

/// The files of one robot.
#[derive(Debug, Clone, Default)]
pub struct RobotFileSet {
    /// The URDF.
    pub urdf: PathBuf,
    /// Its SRDF (None: `<urdf stem>.srdf` beside it if that exists, else none).
    pub srdf: Option<PathBuf>,
    /// Its joint_limits.yaml (None: `<urdf stem>.joint_limits.yaml` beside it if that
    /// exists, else the URDF's velocity limits alone).
    pub joint_limits: Option<PathBuf>,
    /// Folders in which `package://NAME/...` mesh URIs find NAME.
    pub package_paths: Vec<PathBuf>,
}

impl RobotFileSet {
    /// The robot with its joint limits, and its SRDF (an empty one when there is none).
    pub fn load(&self) -> Result<(Robot, Srdf), RobotFilesError> {
        let packages = PackagePaths::new(self.package_paths.clone());
        let mut robot = Robot::from_urdf_file_with(&self.urdf, &packages)?;
        let limits = match &self.joint_limits {
            Some(p) => Some(p.clone()),
            None => {
                let companion = self.urdf.with_extension("joint_limits.yaml");
                companion.is_file().then_some(companion)
            }
        };
        if let Some(p) = limits {
            let l = JointLimitsFile::load(&robot, &p)?;
            robot = robot.with_joint_limits(&l);
        }
        let srdf = match &self.srdf {
            Some(p) => Srdf::from_file(p, &robot)?,
            None => {
                let companion = self.urdf.with_extension("srdf");
                if companion.is_file() {
                    Srdf::from_file(&companion, &robot)?
                } else {
                    Srdf::empty(&format!("(no SRDF for {})", self.urdf.display()))
                }
            }
        };
        Ok((robot, srdf))
    }
}
