//! The one way the integration tests run the built `amdm` binary.

use std::path::Path;
use std::process::{Command, Stdio};

/// Run `amdm` with `args` in the crate's directory (so `data/…` paths
/// resolve), stdin closed; returns (exit code, stdout, stderr), the code −1
/// when a signal ended the process.
pub fn amdm(args: &[&str]) -> (i32, String, String) {
    amdm_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// [`amdm`] run in the directory `dir`.
pub fn amdm_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    run(Command::new(env!("CARGO_BIN_EXE_amdm")).args(args).current_dir(dir))
}

/// Run `command` with stdin closed; returns (exit code, stdout, stderr), the
/// code −1 when a signal ended the process.
pub fn run(command: &mut Command) -> (i32, String, String) {
    let out = command.stdin(Stdio::null()).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Bad input: exit 2, nothing on stdout, and one `amdm: error:` line on
/// stderr that names `argument` (never a panic).  Returns that line.
pub fn refused(args: &[&str], argument: &str) -> String {
    refused_in(Path::new(env!("CARGO_MANIFEST_DIR")), args, argument)
}

/// [`refused`] run in the directory `dir`.
pub fn refused_in(dir: &Path, args: &[&str], argument: &str) -> String {
    let (code, out, err) = amdm_in(dir, args);
    assert_eq!(code, 2, "{args:?}: exit {code}, stdout {out}, stderr {err}");
    assert!(out.is_empty(), "{args:?} printed to stdout: {out}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("amdm: error: "), "{args:?}: {err}");
    assert!(err.contains(argument), "{args:?} should name {argument}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    err
}

/// The JSON a successful run prints on stdout.
pub fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = amdm(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

/// A fresh, empty scratch directory for one test (`amdm-{name}-…` in the
/// temporary directory), removed with everything in it when dropped.
pub fn scratch(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("amdm-{name}-"))
        .tempdir()
        .unwrap()
}

/// The names of the entries of `dir`, sorted.
pub fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// `amdm sweep` of the uniform beam over λ2 from `from` to `to` in `steps`
/// steps, then `rest`.
pub fn uniform_sweep<'a>(from: &'a str, to: &'a str, steps: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let head = [
        "sweep",
        "--taper",
        "uniform",
        "--thrust-from",
        from,
        "--thrust-to",
        to,
        "--steps",
        steps,
    ];
    [&head[..], rest].concat()
}
