//! Writing output files so that an interrupted or failed run leaves the old
//! result or the new one, never half a file, and never writes through a link
//! planted at the output path.
//!
//! Everything about an output path is checked by [`OutputFile::check`] before
//! any work is done; [`OutputFile::write`] then writes the finished bytes:
//!
//! - a missing or regular target is written to a temporary file created in
//!   the same directory with `O_EXCL` and an unpredictable name (the
//!   `tempfile` crate), synced to disk, given the permissions of the file it
//!   replaces (a new file gets the usual mode, 0666 less the umask) and
//!   renamed over the target, which a rename within one file system replaces
//!   atomically; the directory is synced after the rename;
//! - a character device or FIFO (`/dev/null`, `/dev/stdout`, a named pipe) is
//!   written directly, never replaced; a write error such as "no space left
//!   on device" or "broken pipe" is reported; a FIFO is opened when checked
//!   (without blocking, waiting up to [`FIFO_READER_WAIT`] for a reader) and
//!   held open until the write, so a FIFO that nobody reads is refused
//!   before the work instead of blocking amdm after it;
//! - a symbolic link at the path is refused unless it leads to a character
//!   device or FIFO (so `/dev/stdout` works): replacing the link would lose
//!   it, and following it to a regular file would let whoever planted it
//!   choose which file is overwritten;
//! - a directory, a block device or a socket is refused.
//!
//! Ownership of a replaced file is not kept (the new file belongs to the user
//! who ran amdm), nor are hard links to it (they keep the old content).
//!
//! [`replace_directory`] does the same for a whole directory of results.

use crate::error::{AmdmError, Result};
use crate::limits::MAX_FILE_NAME_BYTES;
use std::ffi::OsStr;
use std::fs::{File, Metadata, OpenOptions, Permissions};
use std::io::Write;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};

/// Temporary files and staging directories that exist now: what an
/// interrupted run must remove (see [`remove_temporaries`]).
static TEMPORARIES: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

fn register(path: &Path) {
    if let Ok(mut t) = TEMPORARIES.lock() {
        t.push(path.to_path_buf());
    }
}

fn unregister(path: &Path) {
    if let Ok(mut t) = TEMPORARIES.lock() {
        t.retain(|p| p != path);
    }
}

/// Remove every temporary file and staging directory this process has
/// open, for a clean stop on an interrupt (the targets are left as they
/// were: a rename either happened or did not).
pub fn remove_temporaries() {
    if let Ok(t) = TEMPORARIES.lock() {
        for p in t.iter() {
            if p.is_dir() {
                let _ = std::fs::remove_dir_all(p);
            } else {
                let _ = std::fs::remove_file(p);
            }
        }
    }
}

/// What is at an output path when it is checked.
#[derive(Clone, Debug)]
enum Target {
    /// Nothing: a new file is created (by a rename).
    Absent,
    /// A regular file, replaced by a rename; its permissions are kept.
    Regular(Permissions),
    /// A character device or FIFO, written directly.
    Special,
}

/// How long [`OutputFile::check`] waits for a process to open a FIFO for
/// reading (a reader started beside amdm may come a moment later).
pub const FIFO_READER_WAIT: std::time::Duration = std::time::Duration::from_secs(2);

/// Open the FIFO at `path` for writing without blocking: `O_NONBLOCK` makes
/// the open fail with `ENXIO` while nobody has it open for reading, which is
/// retried for [`FIFO_READER_WAIT`]; the descriptor returned blocks again.
fn open_fifo(path: &Path) -> Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    use std::os::unix::io::AsRawFd;
    let deadline = std::time::Instant::now() + FIFO_READER_WAIT;
    loop {
        match OpenOptions::new().write(true).custom_flags(libc::O_NONBLOCK).open(path) {
            Ok(f) => {
                let fd = f.as_raw_fd();
                // SAFETY: fcntl on a descriptor this function owns.
                let ok = unsafe {
                    let flags = libc::fcntl(fd, libc::F_GETFL);
                    flags != -1 && libc::fcntl(fd, libc::F_SETFL, flags & !libc::O_NONBLOCK) != -1
                };
                if !ok {
                    return Err(refused(path, describe(&std::io::Error::last_os_error())));
                }
                return Ok(f);
            }
            Err(e) if e.raw_os_error() == Some(libc::ENXIO) => {
                if std::time::Instant::now() >= deadline {
                    return Err(refused(
                        path,
                        format!(
                            "nobody reads the FIFO (no process opened it for reading within {} s); start its reader first",
                            FIFO_READER_WAIT.as_secs()
                        ),
                    ));
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            Err(e) => return Err(refused(path, describe(&e))),
        }
    }
}

/// An output path that has passed every check that can be made before the
/// work is done.
///
/// ```
/// use amdm::report::files::OutputFile;
/// let dir = tempfile::tempdir().unwrap();
/// let out = OutputFile::check(&dir.path().join("x.csv")).unwrap();
/// out.write(b"a,b\n").unwrap();
/// assert_eq!(std::fs::read(dir.path().join("x.csv")).unwrap(), b"a,b\n");
/// ```
#[derive(Clone, Debug)]
pub struct OutputFile {
    path: PathBuf,
    target: Target,
    /// A FIFO, opened with its reader there when checked.
    fifo: Option<std::sync::Arc<File>>,
}

fn refused(path: &Path, message: impl Into<String>) -> AmdmError {
    AmdmError::output_refused(&path.display().to_string(), message)
}

fn failed(path: &Path, e: &std::io::Error) -> AmdmError {
    AmdmError::output_failed(&path.display().to_string(), describe(e))
}

/// The OS's reason without Rust's "(os error N)" suffix.
fn describe(e: &std::io::Error) -> String {
    let s = e.to_string();
    match s.find(" (os error") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}

/// Whether `path` as written ends in `.` or `..` (`rep1/.`, `x/..`), which
/// `Path` drops from its file name (`rep1/.` has the file name `rep1`) but a
/// rename to it refuses, after the work.
fn ends_in_dot(path: &Path) -> bool {
    use std::os::unix::ffi::OsStrExt;
    let b = path.as_os_str().as_bytes();
    b == b"." || b == b".." || b.ends_with(b"/.") || b.ends_with(b"/..")
}

/// `path` without trailing slashes (`out/` is the directory `out`; `/`
/// stays).
fn without_trailing_slashes(path: &Path) -> PathBuf {
    use std::os::unix::ffi::OsStrExt;
    let mut b = path.as_os_str().as_bytes();
    while b.len() > 1 && b.ends_with(b"/") {
        b = &b[..b.len() - 1];
    }
    PathBuf::from(std::ffi::OsStr::from_bytes(b))
}

/// The directory a path's file lives in (`.` for a bare name).
fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A temporary file beside the target: created with `O_EXCL` under a random
/// name, so a link planted in advance can neither be followed nor guessed.
fn temporary_in(dir: &Path, suffix: &OsStr) -> std::io::Result<tempfile::NamedTempFile> {
    tempfile::Builder::new()
        .prefix(".amdm-")
        .suffix(suffix)
        .permissions(Permissions::from_mode(0o666))
        .tempfile_in(dir)
}

fn is_special(meta: &Metadata) -> bool {
    let t = meta.file_type();
    t.is_char_device() || t.is_fifo()
}

impl OutputFile {
    /// Check `path` before any work: its name, what is there now, and that
    /// its directory exists and takes new files (probed with a temporary
    /// file that is removed again).
    pub fn check(path: &Path) -> Result<OutputFile> {
        use std::os::unix::ffi::OsStrExt;
        if ends_in_dot(path) || path.as_os_str().as_bytes().ends_with(b"/") {
            return Err(refused(
                path,
                "it ends in '/', '.' or '..', which names a directory; give the file's own name",
            ));
        }
        let Some(name) = path.file_name() else {
            return Err(refused(path, "it does not name a file"));
        };
        if name.len() > MAX_FILE_NAME_BYTES {
            return Err(refused(
                path,
                format!(
                    "the file name is {} bytes long; file systems allow {MAX_FILE_NAME_BYTES}",
                    name.len()
                ),
            ));
        }
        let target = match std::fs::symlink_metadata(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Target::Absent,
            Err(e) => return Err(refused(path, describe(&e))),
            Ok(meta) if meta.file_type().is_symlink() => match std::fs::metadata(path) {
                Ok(real) if is_special(&real) => Target::Special,
                _ => {
                    return Err(refused(
                        path,
                        "it is a symbolic link; amdm does not write through links to files (give the link's target)",
                    ));
                }
            },
            Ok(meta) if meta.is_dir() => return Err(refused(path, "it is a directory")),
            Ok(meta) if meta.is_file() => {
                if meta.permissions().readonly() {
                    return Err(refused(path, "it is read-only"));
                }
                Target::Regular(meta.permissions())
            }
            Ok(meta) if is_special(&meta) => Target::Special,
            Ok(_) => return Err(refused(path, "it is a block device or a socket")),
        };
        let mut out = OutputFile {
            path: path.to_path_buf(),
            target,
            fifo: None,
        };
        match out.target {
            Target::Special => {
                // a device is opened now to check the permission; a FIFO is
                // opened once its reader is there, and kept open
                if std::fs::metadata(path).is_ok_and(|m| m.file_type().is_fifo()) {
                    out.fifo = Some(std::sync::Arc::new(open_fifo(path)?));
                } else {
                    OpenOptions::new()
                        .write(true)
                        .open(path)
                        .map_err(|e| refused(path, describe(&e)))?;
                }
            }
            Target::Absent | Target::Regular(_) => {
                let dir = parent_of(path);
                if !dir.is_dir() {
                    return Err(refused(path, format!("directory '{}' does not exist", dir.display())));
                }
                temporary_in(&dir, OsStr::new("")).map_err(|e| refused(path, describe(&e)))?;
            }
        }
        Ok(out)
    }

    /// The path as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Write `bytes` as the whole content of the output (see the module
    /// documentation for how each kind of target is written).
    pub fn write(&self, bytes: &[u8]) -> Result<()> {
        let path = &self.path;
        if let Some(fifo) = &self.fifo {
            // opened by the check, its reader there then
            let mut f: &File = fifo;
            return f
                .write_all(bytes)
                .and_then(|()| f.flush())
                .map_err(|e| failed(path, &e));
        }
        match &self.target {
            Target::Special => {
                let mut f = OpenOptions::new()
                    .write(true)
                    .open(path)
                    .map_err(|e| failed(path, &e))?;
                // the path was a device or FIFO when checked; if it has been
                // replaced by a regular file since, do not overwrite that
                let meta = f.metadata().map_err(|e| failed(path, &e))?;
                if !is_special(&meta) {
                    return Err(AmdmError::output_failed(
                        &path.display().to_string(),
                        "it was replaced by a regular file while amdm ran",
                    ));
                }
                f.write_all(bytes)
                    .and_then(|()| f.flush())
                    .map_err(|e| failed(path, &e))
            }
            Target::Absent | Target::Regular(_) => {
                let dir = parent_of(path);
                let suffix = path.extension().map(|e| {
                    let mut s = std::ffi::OsString::from(".");
                    s.push(e);
                    s
                });
                let mut tmp =
                    temporary_in(&dir, suffix.as_deref().unwrap_or(OsStr::new(""))).map_err(|e| failed(path, &e))?;
                let tmp_path = tmp.path().to_path_buf();
                register(&tmp_path);
                let result = Self::fill(tmp.as_file_mut(), &self.target, bytes)
                    .map_err(|e| failed(path, &e))
                    .and_then(|()| tmp.persist(path).map(|_| ()).map_err(|e| failed(path, &e.error)));
                unregister(&tmp_path);
                result?;
                sync_directory(&dir);
                Ok(())
            }
        }
    }

    /// The new file's content, permissions and sync to disk.
    fn fill(file: &mut File, target: &Target, bytes: &[u8]) -> std::io::Result<()> {
        if let Target::Regular(perms) = target {
            file.set_permissions(perms.clone())?;
        }
        file.write_all(bytes)?;
        file.sync_all()
    }
}

/// Make a rename in `dir` durable; a file system that cannot sync a
/// directory has already made the rename as durable as it can.
fn sync_directory(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Write `bytes` to `path` after [`OutputFile::check`].
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    OutputFile::check(path)?.write(bytes)
}

/// A directory of results that replaces `dir` as a whole: the files are
/// written into a temporary sibling directory, which is then exchanged with
/// `dir` in one step, so `dir` holds either the old set or the new one.
/// The new set holds a [`MANIFEST`] naming its files.
#[derive(Debug)]
pub struct DirectoryOutput {
    dir: PathBuf,
    staging: tempfile::TempDir,
}

/// The file in a directory written by [`replace_directory`] that lists the
/// files of the set, one name a line (lines starting with `#` are comments):
/// a later run replaces the directory only if it holds nothing else.
pub const MANIFEST: &str = "amdm-manifest.txt";

/// The longest manifest read (bytes); a longer one is not amdm's.
const MAX_MANIFEST_BYTES: u64 = 1 << 16;

/// The names a manifest lists.
fn manifest_names(text: &str) -> std::collections::HashSet<&str> {
    text.lines().filter(|l| !l.is_empty() && !l.starts_with('#')).collect()
}

/// Check `dir` before any work and open a staging directory beside it.
///
/// `dir` may be missing or empty; an existing one is replaced only when it
/// holds a [`MANIFEST`] and every other entry in it is a regular file that
/// the manifest names (an earlier set written here); anything else is
/// refused, so a user's own files are never deleted. A path ending in `.` or
/// `..` is refused (trailing slashes are dropped).
///
/// ```
/// use amdm::report::files::{MANIFEST, replace_directory};
/// let root = tempfile::tempdir().unwrap();
/// let dir = root.path().join("out");
/// let staging = replace_directory(&dir).unwrap();
/// std::fs::write(staging.path().join("index.md"), "new").unwrap();
/// staging.commit().unwrap();
/// assert_eq!(std::fs::read_to_string(dir.join("index.md")).unwrap(), "new");
/// assert!(std::fs::read_to_string(dir.join(MANIFEST)).unwrap().contains("\nindex.md\n"));
/// // the set amdm wrote is replaced; a file of the user's is not
/// replace_directory(&dir).unwrap();
/// std::fs::write(dir.join("table1.md"), "mine").unwrap();
/// assert!(replace_directory(&dir).is_err());
/// ```
pub fn replace_directory(dir: &Path) -> Result<DirectoryOutput> {
    if ends_in_dot(dir) {
        return Err(refused(dir, "it ends in '.' or '..'; give the directory's own name"));
    }
    let dir = &without_trailing_slashes(dir);
    if dir.file_name().is_none() {
        return Err(refused(dir, "it does not name a directory"));
    }
    let mut permissions = Permissions::from_mode(0o777);
    match std::fs::symlink_metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(refused(dir, describe(&e))),
        Ok(meta) if !meta.is_dir() => {
            return Err(refused(dir, "it exists and is not a directory (or is a symbolic link)"));
        }
        Ok(meta) => {
            permissions = meta.permissions();
            check_earlier_set(dir)?;
        }
    }
    let parent = parent_of(dir);
    if !parent.is_dir() {
        std::fs::create_dir_all(&parent).map_err(|e| refused(dir, describe(&e)))?;
    }
    let staging = tempfile::Builder::new()
        .prefix(".amdm-")
        .permissions(Permissions::from_mode(0o777))
        .tempdir_in(&parent)
        .map_err(|e| refused(dir, describe(&e)))?;
    if std::fs::symlink_metadata(dir).is_ok() {
        std::fs::set_permissions(staging.path(), permissions).map_err(|e| refused(dir, describe(&e)))?;
    }
    register(staging.path());
    Ok(DirectoryOutput {
        dir: dir.to_path_buf(),
        staging,
    })
}

/// An existing `dir` is empty, or an earlier set: its [`MANIFEST`] names
/// every other entry, each a regular file.
fn check_earlier_set(dir: &Path) -> Result<()> {
    let mut entries = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| refused(dir, describe(&e)))? {
        let entry = entry.map_err(|e| refused(dir, describe(&e)))?;
        let regular = entry.file_type().is_ok_and(|t| t.is_file());
        entries.push((entry.file_name(), regular));
    }
    if entries.is_empty() {
        return Ok(());
    }
    entries.sort();
    let manifest = entries
        .iter()
        .any(|(n, regular)| *regular && n == MANIFEST)
        .then(|| {
            let path = dir.join(MANIFEST);
            std::fs::metadata(&path)
                .ok()
                .filter(|m| m.len() <= MAX_MANIFEST_BYTES)
                .and_then(|_| std::fs::read_to_string(&path).ok())
        })
        .flatten();
    let Some(manifest) = manifest else {
        let (first, _) = &entries[0];
        return Err(refused(
            dir,
            format!(
                "it holds '{}' and no {MANIFEST} of an earlier set; amdm replaces only a directory it wrote: give a new or empty directory",
                first.to_string_lossy()
            ),
        ));
    };
    let names = manifest_names(&manifest);
    for (name, regular) in &entries {
        if name == MANIFEST {
            continue;
        }
        if !regular || !name.to_str().is_some_and(|n| names.contains(n)) {
            return Err(refused(
                dir,
                format!(
                    "it holds '{}', which amdm did not write (its {MANIFEST} does not list it); give a new or empty directory",
                    name.to_string_lossy()
                ),
            ));
        }
    }
    Ok(())
}

impl DirectoryOutput {
    /// The staging directory to write the new files into.
    pub fn path(&self) -> &Path {
        self.staging.path()
    }

    /// Write the [`MANIFEST`] of the new files, sync them and put the
    /// staging directory in place of the target; the old set, if any, is
    /// removed after the exchange.
    pub fn commit(self) -> Result<()> {
        let staging = self.staging.keep();
        let result = Self::put_in_place(&staging, &self.dir);
        unregister(&staging);
        result
    }

    fn put_in_place(staging: &Path, dir: &Path) -> Result<()> {
        let staging = staging.to_path_buf();
        let fail = |e: &std::io::Error| failed(dir, e);
        let mut names: Vec<String> = Vec::new();
        for entry in std::fs::read_dir(&staging).map_err(|e| fail(&e))? {
            let name = entry.map_err(|e| fail(&e))?.file_name();
            if name != MANIFEST {
                names.push(name.to_string_lossy().into_owned());
            }
        }
        names.sort();
        let mut manifest = String::from(
            "# The files amdm wrote here; a later run replaces this directory only if it holds nothing else.\n",
        );
        for n in &names {
            manifest.push_str(n);
            manifest.push('\n');
        }
        std::fs::write(staging.join(MANIFEST), manifest).map_err(|e| fail(&e))?;
        for entry in std::fs::read_dir(&staging).map_err(|e| fail(&e))? {
            let entry = entry.map_err(|e| fail(&e))?;
            File::open(entry.path())
                .and_then(|f| f.sync_all())
                .map_err(|e| fail(&e))?;
        }
        sync_directory(&staging);
        let result = if std::fs::symlink_metadata(dir).is_ok() {
            exchange(&staging, dir).map(|()| {
                // `staging` now holds the old set
                let _ = std::fs::remove_dir_all(&staging);
            })
        } else {
            std::fs::rename(&staging, dir)
        };
        if let Err(e) = result {
            let _ = std::fs::remove_dir_all(&staging);
            return Err(fail(&e));
        }
        sync_directory(&parent_of(dir));
        Ok(())
    }
}

/// Exchange two directories in one step (Linux `renameat2` with
/// `RENAME_EXCHANGE`); where that is not available, the old directory is
/// first moved aside, which leaves a short window without `b`.
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::ffi::OsStrExt;
        let ca = std::ffi::CString::new(a.as_os_str().as_bytes())?;
        let cb = std::ffi::CString::new(b.as_os_str().as_bytes())?;
        // SAFETY: both arguments are NUL-terminated paths that live across
        // the call; AT_FDCWD resolves them as relative paths would be.
        let r = unsafe {
            libc::renameat2(
                libc::AT_FDCWD,
                ca.as_ptr(),
                libc::AT_FDCWD,
                cb.as_ptr(),
                libc::RENAME_EXCHANGE,
            )
        };
        if r == 0 {
            return Ok(());
        }
        let e = std::io::Error::last_os_error();
        if !matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS)) {
            return Err(e);
        }
    }
    let aside = tempfile::Builder::new()
        .prefix(".amdm-old-")
        .tempdir_in(parent_of(b))?
        .keep();
    std::fs::remove_dir(&aside)?;
    std::fs::rename(b, &aside)?;
    std::fs::rename(a, b)?;
    std::fs::rename(&aside, a)
}
