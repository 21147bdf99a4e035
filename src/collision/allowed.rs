//! The companion file of a URDF that lists link pairs allowed to touch (beyond adjacent
//! links, which are always allowed), each with the reason.

use std::path::Path;

use serde::Deserialize;

use super::CollisionError;
use crate::robot::Robot;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    allow: Vec<Pair>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Pair {
    a: String,
    b: String,
    why: String,
}

/// Link pairs (by link index) that never count as colliding, with the reason for each.
#[derive(Debug, Clone, Default)]
pub struct AllowedPairs {
    /// Each allowed pair: (link index, link index, the reason it may touch).
    pub pairs: Vec<(usize, usize, String)>,
}

impl AllowedPairs {
    /// No extra allowed pairs.
    pub fn none() -> AllowedPairs {
        AllowedPairs::default()
    }

    /// Reads a TOML file of `[[allow]] a = "link" b = "link" why = "..."` entries.
    pub fn from_file(
        path: impl AsRef<Path>,
        robot: &Robot,
    ) -> Result<AllowedPairs, CollisionError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| CollisionError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        AllowedPairs::from_toml_str(&text, &path.display().to_string(), robot)
    }

    /// Parses the TOML text; `origin` names it in errors.
    pub fn from_toml_str(
        text: &str,
        origin: &str,
        robot: &Robot,
    ) -> Result<AllowedPairs, CollisionError> {
        let file: File = toml::from_str(text).map_err(|e| CollisionError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        let mut pairs = Vec::with_capacity(file.allow.len());
        for (index, p) in file.allow.iter().enumerate() {
            let find = |name: &str| {
                robot
                    .frame(name)
                    .map(|f| f.0)
                    .map_err(|_| CollisionError::UnknownLink {
                        origin: origin.to_string(),
                        index: index + 1,
                        link: name.to_string(),
                    })
            };
            let (a, b) = (find(&p.a)?, find(&p.b)?);
            if p.why.trim().is_empty() {
                return Err(CollisionError::NoReason {
                    origin: origin.to_string(),
                    index: index + 1,
                    a: p.a.clone(),
                    b: p.b.clone(),
                });
            }
            pairs.push((a, b, p.why.clone()));
        }
        Ok(AllowedPairs { pairs })
    }

    /// The companion file of a URDF: `robots/clopema.urdf` -> `robots/clopema.allowed.toml`.
    pub fn companion_path(urdf: &Path) -> std::path::PathBuf {
        urdf.with_extension("allowed.toml")
    }
}
