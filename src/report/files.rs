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
