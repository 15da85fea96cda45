//! Writing output files so that nothing half-written is left behind: every
//! file is written to a temporary file in the same directory and renamed into
//! place (a rename within one file system replaces the target atomically).

use crate::error::{AmdmError, Result};
use std::path::{Path, PathBuf};

/// A temporary path beside `path`, keeping its extension (the PNG encoder
/// picks the format from it): `dir/.name.amdm-tmp-PID.ext`.
fn temporary_beside(path: &Path) -> Result<PathBuf> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| AmdmError::invalid("--output", format!("'{}' is not a file name", path.display())))?;
    let (stem, ext) = match name.rsplit_once('.') {
        Some((s, e)) if !s.is_empty() => (s, format!(".{e}")),
        _ => (name, String::new()),
    };
    let tmp = format!(".{stem}.amdm-tmp-{}{ext}", std::process::id());
    Ok(path.with_file_name(tmp))
}

fn io_error(path: &Path, e: impl std::fmt::Display) -> AmdmError {
    AmdmError::invalid("--output", format!("cannot write '{}': {e}", path.display()))
}

/// Let `write` produce the file at a temporary path, then rename it to
/// `path`. On any error the temporary file is removed and `path` is left as
/// it was.
///
/// ```
/// use amdm::report::files::with_temporary;
/// let dir = std::env::temp_dir().join(format!("amdm-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let out = dir.join("x.txt");
/// with_temporary(&out, |tmp| std::fs::write(tmp, "hi").map_err(|e| amdm::error::AmdmError::invalid("--output", e.to_string()))).unwrap();
/// assert_eq!(std::fs::read_to_string(&out).unwrap(), "hi");
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn with_temporary(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    if path.is_dir() {
        return Err(io_error(path, "it is a directory"));
    }
    let tmp = temporary_beside(path)?;
    match write(&tmp) {
        Ok(()) => std::fs::rename(&tmp, path).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            io_error(path, e)
        }),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// Write `bytes` to `path` through a temporary file and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    with_temporary(path, |tmp| std::fs::write(tmp, bytes).map_err(|e| io_error(path, e)))
}

/// Create `dir` (and its parents) or fail with a `--output` error.
pub fn ensure_directory(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, e))?;
    // probe that the directory takes files before any work is done
    let probe = dir.join(format!(".amdm-probe-{}", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| io_error(dir, e))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// A directory of results that replaces `dir` as a whole: the files are
/// written into a staging directory beside it, which [`DirectoryOutput::commit`]
/// renames into place, so an interrupted or failed run leaves the old set.
#[derive(Debug)]
pub struct DirectoryOutput {
    dir: PathBuf,
    staging: PathBuf,
    committed: bool,
}

/// Check `dir` before any work and create an empty staging directory beside
/// it. An existing `dir` may only hold regular files whose names `ours`
/// accepts (an earlier set of the same results); anything else is refused,
/// so a user's own files are never deleted.
///
/// ```
/// use amdm::report::files::replace_directory;
/// let root = std::env::temp_dir().join(format!("amdm-doc-replace-{}", std::process::id()));
/// let dir = root.join("out");
/// for text in ["old", "new"] {
///     let staging = replace_directory(&dir, &|n| n == "index.md").unwrap();
///     std::fs::write(staging.path().join("index.md"), text).unwrap();
///     staging.commit().unwrap();
/// }
/// assert_eq!(std::fs::read_to_string(dir.join("index.md")).unwrap(), "new");
/// assert_eq!(std::fs::read_dir(&root).unwrap().count(), 1); // no staging left
/// std::fs::remove_dir_all(&root).unwrap();
/// ```
pub fn replace_directory(dir: &Path, ours: &dyn Fn(&str) -> bool) -> Result<DirectoryOutput> {
    let name = dir
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| AmdmError::invalid("--output", format!("'{}' does not name a directory", dir.display())))?;
    match std::fs::symlink_metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(io_error(dir, e)),
        Ok(meta) if !meta.is_dir() => {
            return Err(io_error(
                dir,
                "it exists and is not a directory (or is a symbolic link)",
            ));
        }
        Ok(_) => {
            for entry in std::fs::read_dir(dir).map_err(|e| io_error(dir, e))? {
                let entry = entry.map_err(|e| io_error(dir, e))?;
                let regular = entry.file_type().is_ok_and(|t| t.is_file());
                let file = entry.file_name();
                if !regular || !file.to_str().is_some_and(ours) {
                    return Err(io_error(
                        dir,
                        format!(
                            "it holds '{}', which amdm did not write; give a new or empty directory",
                            file.to_string_lossy()
                        ),
                    ));
                }
            }
        }
    }
    let beside = |tag: &str| dir.with_file_name(format!(".{name}.amdm-{tag}-{}", std::process::id()));
    let staging = beside("tmp");
    if let Some(parent) = staging.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| io_error(dir, e))?;
    }
    let _ = std::fs::remove_dir_all(&staging);
    std::fs::create_dir(&staging).map_err(|e| io_error(dir, e))?;
    Ok(DirectoryOutput {
        dir: dir.to_path_buf(),
        staging,
        committed: false,
    })
}

impl DirectoryOutput {
    /// The staging directory to write the new files into.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// Put the staging directory in place of the target. An existing target
    /// is first renamed aside and removed afterwards (a rename cannot replace
    /// a non-empty directory), so between the two renames the old set is
    /// under `.NAME.amdm-old-PID` beside it.
    pub fn commit(mut self) -> Result<()> {
        let old = self.dir.with_file_name(format!(
            ".{}.amdm-old-{}",
            self.dir.file_name().and_then(|n| n.to_str()).unwrap_or("output"),
            std::process::id()
        ));
        let existed = self.dir.exists();
        if existed {
            let _ = std::fs::remove_dir_all(&old);
            std::fs::rename(&self.dir, &old).map_err(|e| io_error(&self.dir, e))?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.dir) {
            if existed {
                let _ = std::fs::rename(&old, &self.dir);
            }
            return Err(io_error(&self.dir, e));
        }
        self.committed = true;
        if existed {
            let _ = std::fs::remove_dir_all(&old);
        }
        Ok(())
    }
}

impl Drop for DirectoryOutput {
    /// A set that was never committed is discarded; the target is untouched.
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}
