//! Where a run writes. Every output the user names is checked before any work starts
//! ([`Outputs::check`]) and written through a temporary file beside it, persisted by a
//! rename ([`write_output`], the tempfile crate's `NamedTempFile`), so a failure or an
//! interruption never leaves a partial file. What an output may be:
//! - a new path in an existing folder;
//! - an existing regular file, replaced with its permissions kept;
//! - a symbolic link to an existing regular file: the link stays and its target is
//!   replaced (a note on stderr says so);
//!
//! and never a folder, a device node, a FIFO or a socket (a rename over `/dev/null`
//! replaces the device with a regular file), a dangling link, an input of the run or
//! another output of it. The temporary file has a random name and is created exclusively
//! (O_EXCL), so a link planted beside the target cannot redirect the write.

use std::fs::{FileType, Metadata};
use std::io::Write;
use std::path::{Path, PathBuf};

use super::CliError;

/// The files a run reads and the files it writes, by the flag that names them.
#[derive(Debug, Default)]
pub struct Outputs {
    inputs: Vec<(String, PathBuf)>,
    outputs: Vec<(String, PathBuf)>,
}

impl Outputs {
    pub fn new() -> Self {
        Self::default()
    }

    /// Files the run reads, by flag.
    pub fn inputs(mut self, files: Vec<(String, PathBuf)>) -> Self {
        self.inputs.extend(files);
        self
    }

    /// A file the run writes (named by `flag`), if given.
    pub fn output(mut self, flag: &str, path: Option<&Path>) -> Self {
        if let Some(p) = path {
            self.outputs.push((flag.to_string(), p.to_path_buf()));
        }
        self
    }

    /// Every output may be written ([`target`]), and none is an input or another output
    /// (the same file by device and inode where both exist, else the same absolute path
    /// with links resolved).
    pub fn check(&self) -> Result<(), CliError> {
        for (k, (flag, path)) in self.outputs.iter().enumerate() {
            target(flag, path)?;
            for (in_flag, input) in &self.inputs {
                if same_file(path, input) {
                    return Err(CliError::BadInput(format!(
                        "{flag} {} is the {in_flag} file {}: an output never replaces an input; choose another path",
                        path.display(),
                        input.display()
                    )));
                }
            }
            for (other_flag, other) in &self.outputs[..k] {
                if same_file(path, other) {
                    return Err(CliError::BadInput(format!(
                        "{flag} {} is also {other_flag} {}: each output needs its own file",
                        path.display(),
                        other.display()
                    )));
                }
            }
        }
        Ok(())
    }
}

/// What an output path names now.
#[derive(Debug)]
enum Target {
    /// Nothing yet: the file is created (with the umask's permissions).
    New(PathBuf),
    /// A regular file (a link's target, for a link: `linked`) and its permission bits.
    Regular {
        path: PathBuf,
        mode: Option<u32>,
        linked: bool,
    },
}

fn kind(t: &FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a folder"
    } else {
        "not a regular file"
    }
}

fn mode(m: &Metadata) -> Option<u32> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        Some(m.permissions().mode() & 0o7777)
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        None
    }
}

/// Where `path` (named by `flag`) may be written, or why not (module docs).
fn target(flag: &str, path: &Path) -> Result<Target, CliError> {
    let shown = path.display();
    if path.file_name().is_none() {
        return Err(CliError::BadInput(format!(
            "{flag} {shown}: not a file path"
        )));
    }
    let refuse = |what: &str| {
        Err(CliError::BadInput(format!(
            "{flag} {shown}: {what}; fold-plan writes only new paths and regular files"
        )))
    };
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let dir = parent(path);
            if !dir.is_dir() {
                return Err(CliError::BadInput(format!(
                    "{flag} {shown}: the folder {} does not exist",
                    dir.display()
                )));
            }
            Ok(Target::New(path.to_path_buf()))
        }
        Err(e) => Err(CliError::Io(format!("{flag} {shown}: {e}"))),
        Ok(m) if m.file_type().is_symlink() => match std::fs::metadata(path) {
            Ok(t) if t.is_file() => {
                let resolved = path
                    .canonicalize()
                    .map_err(|e| CliError::Io(format!("{flag} {shown}: {e}")))?;
                Ok(Target::Regular {
                    path: resolved,
                    mode: mode(&t),
                    linked: true,
                })
            }
            Ok(t) => refuse(&format!("a symbolic link to {}", kind(&t.file_type()))),
            Err(_) => refuse("a symbolic link to nothing (dangling)"),
        },
        Ok(m) if m.is_file() => Ok(Target::Regular {
            path: path.to_path_buf(),
            mode: mode(&m),
            linked: false,
        }),
        Ok(m) => refuse(&format!("is {}", kind(&m.file_type()))),
    }
}

fn parent(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// The absolute path `p` names, links resolved: the file's if it exists, else its
/// folder's joined with its name.
fn resolved(p: &Path) -> Option<PathBuf> {
    if let Ok(c) = p.canonicalize() {
        return Some(c);
    }
    Some(parent(p).canonicalize().ok()?.join(p.file_name()?))
}

/// Whether `a` and `b` name the same file: by device and inode where both exist (hard
/// links included), else by resolved path.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    matches!((resolved(a), resolved(b)), (Some(x), Some(y)) if x == y)
}

/// Writes `contents` to the output `path` (named by `flag`) as the module docs say:
/// through a temporary file in the target's folder, with an existing file's permissions
/// kept and a link's target replaced rather than the link.
pub fn write_output(flag: &str, path: &Path, contents: &[u8]) -> Result<(), CliError> {
    let t = target(flag, path)?;
    let (dest, keep) = match &t {
        Target::New(p) => (p.as_path(), None),
        Target::Regular { path, mode, .. } => (path.as_path(), *mode),
    };
    let io =
        |e: std::io::Error| CliError::Io(format!("cannot write {flag} {}: {e}", path.display()));
    let name = dest.file_name().map(|n| n.to_string_lossy().into_owned());
    let mut builder = tempfile::Builder::new();
    let prefix = format!(".{}.", name.unwrap_or_default());
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // As a newly created file would be: 0666 less the umask (tempfile's own default is
        // 0600, which a plan file shared with a controller's user should not get).
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(parent(dest)).map_err(io)?;
    tmp.write_all(contents).map_err(io)?;
    #[cfg(unix)]
    if let Some(m) = keep {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(m))
            .map_err(io)?;
    }
    tmp.as_file().sync_all().map_err(io)?;
    match t {
        // A file that appeared since the check is not replaced.
        Target::New(_) => tmp.persist_noclobber(dest).map_err(|e| io(e.error))?,
        Target::Regular { .. } => tmp.persist(dest).map_err(|e| io(e.error))?,
    };
    if let Target::Regular { linked: true, .. } = t {
        eprintln!(
            "{flag} {} is a symbolic link: wrote its target {}",
            path.display(),
            dest.display()
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_file_and_a_replaced_one_keep_what_they_should() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("plan.json");
        write_output("--out", &p, b"one").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"one");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o640)).unwrap();
            write_output("--out", &p, b"two").unwrap();
            let m = std::fs::metadata(&p).unwrap().permissions().mode() & 0o7777;
            assert_eq!(m, 0o640);
        }
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        // No temporary file left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn an_output_that_is_an_input_or_another_output_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.toml");
        std::fs::write(&a, "x").unwrap();
        let b = dir.path().join("sub").join("..").join("a.toml");
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        let e = Outputs::new()
            .inputs(vec![("--problem".into(), a.clone())])
            .output("--out", Some(&b))
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("--problem"), "{e}");
        let c = dir.path().join("new.csv");
        let e = Outputs::new()
            .output("--out", Some(&c))
            .output("--svg", Some(&c))
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("also --out"), "{e}");
    }
}
