//! The binary as a hostile user meets it: output paths that are devices,
//! FIFOs, planted links or impossible names; pipes closed early; requests far
//! beyond the limits; options that do not apply; and a property test over the
//! command-line grammar that allows no exit code but 0, 2 and 3.

mod common;
use common::cli::{amdm_in, refused_in};
use proptest::prelude::*;
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::Path;
use std::process::{Command, Stdio};

/// The runs here start in the temporary directory, so that relative output
/// names land there.
fn amdm(args: &[&str]) -> (i32, String, String) {
    amdm_in(&std::env::temp_dir(), args)
}

/// Exit 2 with one line on stderr that names `argument`.
fn refused(args: &[&str], argument: &str) -> String {
    refused_in(&std::env::temp_dir(), args, argument)
}

/// A mode shape export: the uniform free–free beam's first mode is quick.
const MODE_CSV: [&str; 6] = ["mode", "--taper", "uniform", "--mode", "1", "--output"];

fn mode_csv_to(path: &Path) -> (i32, String, String) {
    let mut args: Vec<&str> = MODE_CSV.to_vec();
    args.push(path.to_str().unwrap());
    args.extend(["--export", "csv"]);
    amdm(&args)
}

// ---------------------------------------------------------------- files

#[test]
fn a_fifo_at_the_output_is_written_not_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("shape.csv");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let reader_path = fifo.clone();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::fs::File::open(&reader_path)
            .unwrap()
            .read_to_string(&mut s)
            .unwrap();
        s
    });
    let (code, _, err) = mode_csv_to(&fifo);
    let still_fifo = std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo();
    assert!(still_fifo, "the FIFO was replaced (exit {code}, {err})");
    assert_eq!(code, 0, "{err}");
    // a reader blocked in open() is released by any writer; the content is in
    let _unblock = std::fs::OpenOptions::new().read(true).write(true).open(&fifo).unwrap();
    drop(_unblock);
    let text = reader.join().unwrap();
    assert!(text.starts_with("eta,phi,dphi_deta,d2phi_deta2\n"), "{text}");
    assert_eq!(text.lines().count(), 102);
}

#[test]
fn a_planted_symlink_at_the_output_is_refused_and_its_target_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "keep me").unwrap();
    let link = dir.path().join("shape.csv");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    let (code, _, err) = mode_csv_to(&link);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--output") && err.contains("symbolic link"), "{err}");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep me");
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
}

#[test]
fn a_replaced_file_keeps_its_permissions_and_nothing_is_left_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shape.csv");
    std::fs::write(&out, "old").unwrap();
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o640)).unwrap();
    let (code, _, err) = mode_csv_to(&out);
    assert_eq!(code, 0, "{err}");
    let meta = std::fs::metadata(&out).unwrap();
    assert_eq!(meta.permissions().mode() & 0o7777, 0o640);
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("eta,"));
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("shape.csv")]);
}

#[test]
fn a_new_file_gets_the_usual_mode() {
    // SAFETY: umask only swaps the process mask; it is put back at once.
    let mask = unsafe { libc::umask(0o022) };
    unsafe { libc::umask(mask) };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shape.csv");
    let (code, _, err) = mode_csv_to(&out);
    assert_eq!(code, 0, "{err}");
    let mode = std::fs::metadata(&out).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o666 & !(mask as u32));
}

#[test]
fn names_that_are_long_or_not_utf8_are_written() {
    use std::os::unix::ffi::OsStrExt;
    let dir = tempfile::tempdir().unwrap();
    // 255 bytes is the longest name; a temporary name built from it would
    // not fit
    let long = dir.path().join(format!("{}.csv", "a".repeat(251)));
    let (code, _, err) = mode_csv_to(&long);
    assert_eq!(code, 0, "{err}");
    assert!(long.is_file());
    let raw = dir.path().join(std::ffi::OsStr::from_bytes(b"shape-\xff.csv"));
    let out = Command::new(env!("CARGO_BIN_EXE_amdm"))
        .args(MODE_CSV)
        .arg(&raw)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read(&raw).unwrap().starts_with(b"eta,"));
    // one byte too long is refused up front
    let too_long = dir.path().join(format!("{}.csv", "a".repeat(252)));
    let (code, _, err) = mode_csv_to(&too_long);
    assert_eq!(code, 2);
    assert!(err.contains("256 bytes"), "{err}");
}

#[test]
fn an_export_that_contradicts_the_extension_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (export, name) in [("png", "x.csv"), ("svg", "x.png"), ("json", "x.svg")] {
        let p = dir.path().join(name);
        let mut args: Vec<&str> = MODE_CSV.to_vec();
        args.push(p.to_str().unwrap());
        args.extend(["--export", export]);
        let err = refused(&args, "--output");
        assert!(err.contains("another format"), "{err}");
        assert!(!p.exists());
    }
}

#[test]
fn a_png_written_to_a_path_without_extension_is_a_png() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("figure");
    let mut args: Vec<&str> = MODE_CSV.to_vec();
    args.push(p.to_str().unwrap());
    args.extend(["--export", "png"]);
    let (code, _, err) = amdm(&args);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read(&p).unwrap().starts_with(b"\x89PNG\r\n\x1a\n"));
}

#[test]
fn reproduce_refuses_a_directory_holding_other_files() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("notes.txt"), "mine").unwrap();
    let err = refused(&["reproduce", "--output", dir.path().to_str().unwrap()], "--output");
    assert!(err.contains("notes.txt"), "{err}");
    assert_eq!(std::fs::read_to_string(dir.path().join("notes.txt")).unwrap(), "mine");
}

#[test]
fn an_interrupted_reproduce_leaves_the_old_set_and_no_temporaries() {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("reproduce");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("index.md"), "the old set").unwrap();
    std::fs::write(out.join("amdm-manifest.txt"), "index.md\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_amdm"))
        .args(["reproduce", "--output", out.to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    // SAFETY: a signal to the child this test started.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "{status:?}");
    let mut names: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(
        names,
        vec![
            std::ffi::OsString::from("amdm-manifest.txt"),
            std::ffi::OsString::from("index.md")
        ]
    );
    assert_eq!(std::fs::read_to_string(out.join("index.md")).unwrap(), "the old set");
    let left: Vec<_> = std::fs::read_dir(root.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("reproduce")],
        "temporaries left beside"
    );
}

#[test]
fn a_reader_that_closes_the_pipe_ends_amdm_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_amdm"))
        .args(["determinant", "--taper", "uniform", "--terms", "60"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(matches!(out.status.code(), Some(0 | 141)), "{:?} {err}", out.status);
    assert!(err.is_empty(), "{err}");
}

#[test]
fn a_closed_stdout_is_an_error_not_a_lost_result() {
    let out = Command::new("sh")
        .args(["-c", "exec \"$0\" determinant --taper uniform --terms 24 >&-"])
        .arg(env!("CARGO_BIN_EXE_amdm"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("standard output"), "{err}");
}

#[test]
fn output_problems_are_found_before_the_work() {
    // a request that would take minutes is refused at once for its path
    let err = refused(
        &[
            "mode",
            "--mode",
            "20",
            "--export",
            "csv",
            "--output",
            "/nonexistent-dir/x.csv",
        ],
        "--output",
    );
    assert!(err.contains("does not exist"), "{err}");
    let sweep: Vec<&str> = "sweep --thrust-from 0 --thrust-to 1 --steps 2 --plot /nonexistent-dir/x.svg"
        .split(' ')
        .collect();
    let err = refused(&sweep, "--plot");
    // one prefix, the argument's own
    assert!(
        err.contains("--plot: cannot write") && !err.contains("--output"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    refused(
        &[
            "mode",
            "--mode",
            "1",
            "--output",
            dir.path().to_str().unwrap(),
            "--export",
            "csv",
        ],
        "directory",
    );
}

// ---------------------------------------------------------------- the third hostile round

/// Run the binary under `sh` with `redirect` applied to it (`1<>/dev/null`),
/// in `dir`; returns (exit code, stderr).
fn amdm_redirected(dir: &Path, redirect: &str, args: &[&str]) -> (i32, String) {
    let (code, _, err) = common::cli::run(
        Command::new("sh")
            .arg("-c")
            .arg(format!("exec \"$0\" \"$@\" {redirect}"))
            .arg(env!("CARGO_BIN_EXE_amdm"))
            .args(args)
            .current_dir(dir),
    );
    (code, err)
}

#[test]
fn stdout_on_dev_null_opened_read_write_is_written_not_refused() {
    // a shell's `1<>/dev/null` and Python's subprocess.DEVNULL open it
    // read-write, as the Rust runtime does for a closed descriptor
    let dir = tempfile::tempdir().unwrap();
    let (code, err) = amdm_redirected(dir.path(), "1<>/dev/null", &["solve", "--modes", "1", "--digits", "5"]);
    assert_eq!((code, err.as_str()), (0, ""));
    let plot = dir.path().join("map.svg");
    let sweep = [
        "sweep",
        "--taper",
        "uniform",
        "--thrust-from",
        "0",
        "--thrust-to",
        "1",
        "--steps",
        "1",
        "--modes",
        "2",
        "--plot",
        plot.to_str().unwrap(),
    ];
    let (code, err) = amdm_redirected(dir.path(), "1<>/dev/null", &sweep);
    assert_eq!((code, err.as_str()), (0, ""));
    assert!(std::fs::read_to_string(&plot).unwrap().starts_with("<svg"));
    // a closed standard output is still an error (exit 1, one line)
    let (code, err) = amdm_redirected(dir.path(), ">&-", &["solve", "--modes", "1", "--digits", "5"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("standard output") && err.lines().count() == 1, "{err}");
}

#[test]
fn reproduce_with_stdout_on_dev_null_writes_its_manifest_and_keeps_users_files() {
    let root = tempfile::tempdir().unwrap();
    let out = root.path().join("rep");
    let (code, err) = amdm_redirected(
        root.path(),
        "1<>/dev/null",
        &["reproduce", "--output", out.to_str().unwrap()],
    );
    assert_eq!((code, err.as_str()), (0, ""));
    let manifest = std::fs::read_to_string(out.join("amdm-manifest.txt")).unwrap();
    let listed: Vec<&str> = manifest.lines().filter(|l| !l.starts_with('#')).collect();
    assert!(
        listed.contains(&"table1.md") && listed.contains(&"index.md"),
        "{manifest}"
    );
    let mut written: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "amdm-manifest.txt")
        .collect();
    written.sort();
    assert_eq!(listed, written);
    // a user's own table beside the set: the directory is not replaced
    std::fs::write(out.join("table9.md"), "mine").unwrap();
    let err = refused(&["reproduce", "--output", out.to_str().unwrap()], "--output");
    assert!(err.contains("table9.md"), "{err}");
    assert_eq!(std::fs::read_to_string(out.join("table9.md")).unwrap(), "mine");
}

#[test]
fn reproduce_never_replaces_a_directory_it_did_not_write() {
    // names like its own, but no manifest: the user's files
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("table1.md"), "my table").unwrap();
    std::fs::write(dir.path().join("figure1.svg"), "my figure").unwrap();
    let err = refused(&["reproduce", "--output", dir.path().to_str().unwrap()], "--output");
    assert!(err.contains("amdm-manifest.txt"), "{err}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("table1.md")).unwrap(),
        "my table"
    );
    // a manifest that does not list a file
    std::fs::write(dir.path().join("amdm-manifest.txt"), "# amdm\ntable1.md\n").unwrap();
    let err = refused(&["reproduce", "--output", dir.path().to_str().unwrap()], "--output");
    assert!(err.contains("figure1.svg"), "{err}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("figure1.svg")).unwrap(),
        "my figure"
    );
}

#[test]
fn errors_name_the_argument_the_user_gave() {
    // the library's β, when the taper was given as α
    let err = refused(&["solve", "--taper", "uniform", "--alpha", "0.5"], "--alpha");
    assert!(!err.contains("--beta"), "{err}");
    let err = refused(&["critical", "--alpha", "0", "--load", "dead"], "--alpha");
    assert!(!err.contains("--beta"), "{err}");
    // the library's beam, on a preset with a dead end load
    for command in [
        &["solve", "--load", "dead", "--terms", "20"][..],
        &["determinant", "--load", "dead", "--terms", "20"],
    ] {
        let err = refused(command, "--load");
        assert!(!err.contains("--beam"), "{err}");
    }
    // a flare the plain series about η = 0 cannot reach: the taper, not
    // --modes, and no "converged" values far from the certified ones
    let flares: [&[&str]; 2] = [
        &["solve", "--alpha", "16", "--uncertified"],
        &["convergence", "--alpha", "2", "--from", "10", "--to", "12"],
    ];
    for command in flares {
        let err = refused(command, "--alpha");
        assert!(err.contains("1/|β|"), "{err}");
    }
    // and its mode shape, which blamed --mode ('only 0 positive roots'), is
    // the piecewise one at the certified Ω1 of `solve --alpha 2`
    let (code, out, err) = amdm(&["mode", "--alpha", "2", "--mode", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("Ω = 34.1586675073236") && out.contains("(certified)"),
        "{out}"
    );
}

#[test]
fn a_fifo_nobody_reads_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("shape.csv");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let start = std::time::Instant::now();
    let mut args: Vec<&str> = MODE_CSV.to_vec();
    args.push(fifo.to_str().unwrap());
    args.extend(["--export", "csv"]);
    let err = refused(&args, "--output");
    assert!(err.contains("nobody reads the FIFO"), "{err}");
    assert!(start.elapsed() < std::time::Duration::from_secs(20));
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
}

/// A nondimensional vehicle file: a uniform beam with `extra` appended.
fn vehicle_file(dir: &Path, extra: &str) -> std::path::PathBuf {
    let path = dir.join("v.toml");
    std::fs::write(
        &path,
        format!(
            "version = 1\nunits = \"nondimensional\"\n{extra}\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 1\nei = 1\nrho_a = 1\n"
        ),
    )
    .unwrap();
    path
}

#[test]
fn thrust_flags_that_would_be_ignored_are_refused() {
    // sweep and critical search over the thrust themselves
    let grid = ["--thrust-from", "0", "--thrust-to", "1", "--steps", "1"];
    for flag in ["--thrust-pl2", "--thrust-newtons"] {
        let sweep = [&["sweep", flag, "3"][..], &grid].concat();
        refused(&sweep, flag);
        refused(&["critical", flag, "3"], flag);
    }
    // a thrust flag of any value clashes with a file that sets a thrust
    let dir = tempfile::tempdir().unwrap();
    let file = vehicle_file(dir.path(), "[load]\nlambda2 = 2\n");
    for (flag, value) in [
        ("--thrust", "0"),
        ("--thrust", "0.0"),
        ("--thrust", "1"),
        ("--thrust-pl2", "0"),
    ] {
        let err = refused(&["solve", "--beam", file.to_str().unwrap(), flag, value], flag);
        assert!(err.contains("in one place only"), "{err}");
    }
}

#[test]
fn control_characters_from_a_file_or_an_argument_are_printed_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let file = vehicle_file(
        dir.path(),
        "name = \"rocket\\n    9  1.0   certified: forged\\u001b[2J\"\n",
    );
    let (code, out, err) = amdm_in(
        dir.path(),
        &[
            "solve",
            "--beam",
            file.to_str().unwrap(),
            "--modes",
            "1",
            "--digits",
            "5",
        ],
    );
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains('\u{1b}'), "{out}");
    assert!(
        !out.lines().any(|l| l.contains("forged") && !l.starts_with("beam: ")),
        "{out}"
    );
    assert!(out.contains("rocket\\n    9"), "{out}");
    let (code, out, err) = amdm_in(
        dir.path(),
        &["mode", "--beam", file.to_str().unwrap(), "--mode", "1", "--digits", "5"],
    );
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains('\u{1b}') && out.contains("rocket\\n"), "{out}");
    // a path or a value with a newline or ESC stays on its one error line
    let odd = dir.path().join("no\nsuch\u{1b}[2J.toml");
    let err = refused(&["solve", "--beam", odd.to_str().unwrap()], "no\\nsuch\\u{1b}[2J.toml");
    assert!(!err.contains('\u{1b}'), "{err}");
    let err = refused(&["solve", "--modes", "1\n\u{1b}[2J"], "--modes");
    assert!(!err.contains('\u{1b}'), "{err}");
}

#[test]
fn outputs_that_name_a_directory_are_refused_before_the_work() {
    let root = tempfile::tempdir().unwrap();
    let started = std::time::Instant::now();
    let rep1 = root.path().join("rep1");
    for tail in ["/.", "/..", "/./."] {
        let path = format!("{}{tail}", rep1.display());
        let err = refused(&["reproduce", "--output", &path], "--output");
        assert!(err.contains("'.' or '..'"), "{err}");
    }
    // a parent that is a file
    let file = root.path().join("plain");
    std::fs::write(&file, "x").unwrap();
    refused(
        &["reproduce", "--output", file.join("rep").to_str().unwrap()],
        "--output",
    );
    for name in ["new/.", "x.csv/", "sub/.."] {
        let path = format!("{}/{name}", root.path().display());
        let mut args: Vec<&str> = MODE_CSV.to_vec();
        args.push(&path);
        args.extend(["--export", "csv"]);
        refused(&args, "--output");
    }
    // all refused at once (a reproduce run takes many seconds)
    assert!(started.elapsed() < std::time::Duration::from_secs(20));
    let mut left: Vec<String> = std::fs::read_dir(root.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, vec!["plain".to_string()]);
}

#[test]
fn samples_times_digits_is_bounded_up_front() {
    let err = refused(
        &[
            "mode",
            "--taper",
            "uniform",
            "--mode",
            "1",
            "--terms",
            "100",
            "--samples",
            "100000",
            "--digits",
            "300",
            "--export",
            "json",
        ],
        "--samples",
    );
    assert!(err.contains("--digits") && err.contains("10000000"), "{err}");
    // a shape's exact series grow with the digits: at most 300
    let err = refused(
        &["mode", "--mode", "1", "--digits", "301", "--samples", "2"],
        "--digits",
    );
    assert!(err.contains("at most 300"), "{err}");
    let (_, out, _) = amdm(&["--help"]);
    assert!(out.contains("--samples × --digits ≤ 10000000"), "{out}");
}

// ---------------------------------------------------------------- panics

#[test]
fn sharp_tips_on_the_plain_series_are_refused_not_panics() {
    // the sharp tip's shape exists only where its eigenvalue is certified
    // (under the nose load the tip is an irregular singular point)
    refused(
        &[
            "mode",
            "--beta",
            "1",
            "--mode",
            "1",
            "--thrust",
            "1",
            "--thrust-at",
            "nose",
        ],
        "--thrust",
    );
    refused(
        &["mode", "--alpha", "0", "--mode", "1", "--right", "clamped"],
        "--right",
    );
    refused(&["critical", "--alpha", "0", "--route", "discriminant"], "--alpha");
    refused(
        &["critical", "--taper", "wedge", "--beta", "1", "--route", "discriminant"],
        "--beta",
    );
}

// ---------------------------------------------------------------- requests that ran for minutes

#[test]
fn requests_beyond_the_limits_are_refused_up_front_with_the_limit() {
    let stiff = format!("spring:kt={},kr=1", "7".repeat(1000));
    let fifty: Vec<String> = (1..=50).map(|k| format!("{k}/100")).collect();
    let fifty = fifty.join(",");
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (vec!["solve", "--alpha", "1e-10000"], "--alpha", "128 bits"),
        (vec!["solve", "--beta", "1e-10000"], "--beta", "128 bits"),
        (vec!["solve", "--thrust", "1e1200"], "--thrust", "128 bits"),
        (vec!["solve", "--thrust", "-10000"], "--thrust", "1000"),
        (vec!["solve", "--modes", "50"], "--modes", "24"),
        (vec!["solve", "--terms", "2000"], "--terms", "1000"),
        (
            vec!["solve", "--uncertified", "--digits", "1000", "--max-terms", "2000"],
            "--max-terms",
            "1000",
        ),
        (vec!["convergence", "--from", "1600", "--to", "2000"], "--to", "1000"),
        (
            vec!["convergence", "--from", "600", "--to", "999"],
            "--to",
            "--time-limit",
        ),
        (vec!["mode", "--mode", "50", "--samples", "100000"], "--mode", "20"),
        (
            vec!["sweep", "--thrust-from", "0", "--thrust-to", "10", "--steps", "10000"],
            "--steps",
            "200",
        ),
        (vec!["critical", "--alphas", &fifty], "--alphas", "10"),
        (vec!["critical", "--digits", "301"], "--digits", "300"),
        (vec!["solve", "--digits", "1001"], "--digits", "1000"),
        (vec!["mode", "--mode", "1", "--digits", "1001"], "--digits", "300"),
        (vec!["mode", "--mode", "1", "--digits", "301"], "--digits", "300"),
        (vec!["solve", "--max-terms", "1401"], "--max-terms", "1400"),
        (vec!["critical", "--max-terms", "1401"], "--max-terms", "1400"),
        (
            "sweep --thrust-from 0 --thrust-to 1 --steps 2 --max-terms 1401"
                .split(' ')
                .collect(),
            "--max-terms",
            "1400",
        ),
        (vec!["critical", "--max-thrust", "1e-10000"], "--max-thrust", "128 bits"),
        (vec!["critical", "--modes", "24"], "--modes", "at most 23 modes"),
        (vec!["critical", "--max-thrust", "1/1000"], "--max-thrust", "1/100"),
        (vec!["solve", "--left", &stiff], "--left", "128 bits"),
    ];
    for (args, argument, limit) in cases {
        let err = refused(&args, argument);
        assert!(err.contains(limit), "{args:?} should state the limit {limit}: {err}");
    }
}

#[test]
fn the_time_limit_stops_a_long_request_with_one_line() {
    let err = refused(
        &["--time-limit", "1", "solve", "--modes", "20", "--digits", "300"],
        "--time-limit",
    );
    assert!(err.contains("1 s"), "{err}");
}

#[test]
fn help_lists_the_limits() {
    let (code, out, _) = amdm(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("Limits"), "{out}");
    let row = |flag: &str, limit: &str| {
        out.lines()
            .any(|l| l.split_whitespace().next() == Some(flag) && l.contains(limit))
    };
    assert!(row("--modes", "≤ 24"), "{out}");
    assert!(row("--mode", "≤ 20"), "{out}");
    for needle in ["|λ2| ≤ 1000", "128 bits", "--time-limit", "default 300 s"] {
        assert!(out.contains(needle), "{needle} missing from --help");
    }
    let (_, out, _) = amdm(&["sweep", "--help"]);
    assert!(out.contains("sweep --steps"));
}

// ---------------------------------------------------------------- options that were ignored

#[test]
fn options_that_do_not_apply_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("x.svg");
    refused(
        &["critical", "--beta", "0.5", "--plot", plot.to_str().unwrap()],
        "--plot",
    );
    assert!(!plot.exists());
    refused(&["critical", "--alphas", "0.5", "--route", "bogus"], "--route");
    refused(&["critical", "--alphas", "0.5", "--route", "discriminant"], "--route");
    for zero in ["0", "0.0", "0/7"] {
        let sweep = format!("sweep --thrust {zero} --thrust-from 0 --thrust-to 1 --steps 1");
        refused(&sweep.split(' ').collect::<Vec<_>>(), "--thrust");
        refused(&["critical", "--thrust", zero], "--thrust");
    }
    refused(&["determinant", "--terms", "4"], "--terms");
    // 8..=408 is 401 rows
    refused(&["convergence", "--from", "8", "--to", "408"], "400 rows");
}

#[test]
fn mode_json_lists_the_samples_asked_for() {
    let (code, out, err) = amdm(&[
        "mode",
        "--taper",
        "uniform",
        "--mode",
        "1",
        "--export",
        "json",
        "--samples",
        "5",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = v["samples"]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[2][0], "0.5");
    // the uniform free–free first mode is symmetric about η = 1/2: φ̄(0) = φ̄(1)
    assert_eq!(rows[0][1], rows[4][1]);
}

#[test]
fn usage_errors_are_one_line_naming_the_argument() {
    refused(&["solve", "--modes", "x"], "--modes");
    refused(&["mode"], "--mode");
    refused(&["solve", "--bogus"], "--bogus");
    refused(&["sweep", "--thrust-from", "0"], "--thrust-to");
    refused(&["solve", "--alpha", "0.5", "--beta", "0.5"], "--beta");
}

#[test]
fn no_proof_means_no_truncation_bound() {
    let (code, out, _) = amdm(&["solve", "--max-terms", "16", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["truncation_bound"].is_null(), "{}", v["truncation_bound"]);
    assert!(v["truncation_bound_reason"].as_str().unwrap().contains("16 terms"));
}

#[test]
fn a_spring_with_both_stiffnesses_zero_is_the_free_end() {
    let run = |left: &str| {
        let (code, out, err) = amdm(&[
            "solve", "--taper", "uniform", "--thrust", "1", "--modes", "2", "--digits", "12", "--json", "--left", left,
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        (
            v["certified"].clone(),
            v["modes"][0]["omega"].clone(),
            v["modes"][1]["omega"].clone(),
        )
    };
    let free = run("free");
    assert_eq!(free.0, true);
    assert_eq!(run("spring:kt=0,kr=0"), free);
}

// ---------------------------------------------------------------- the grammar, fuzzed

/// Values that a hostile user types (`|`-separated; one is empty): out of
/// range, malformed, huge, tiny, or meant for another option.
const VALUES: &str = "0|1|2|3|-1|1/0|0.5|1/4|abc||1e-10000|1e400|-0|nan|99999999999999999999|1e-3|+7|1/3|5|\
spring:kt=0,kr=0|spring:kt=1|clamped|pinned|sliding|wedge|uniform|cone|csv|json|svg|png|scan|discriminant|\
paper-eq18|follower|dead|nose|base|missing.toml|/dev/zero";

const OPTIONS: &str = "--taper --alpha --beta --thrust --left --right --model --modes --digits --terms --max-terms \
--lambda1-degree --from --to --epsilon --thrust-from --thrust-to --steps --max-thrust --route --alphas --mode \
--samples --export --length --density --load --thrust-at --thrust-pl2 --thrust-newtons --beam";

const FLAGS: &[&str] = &["--json", "--csv", "--uncertified", "--bivariate", "--require-certified"];

const COMMANDS: &[&str] = &[
    "solve",
    "convergence",
    "determinant",
    "sweep",
    "critical",
    "mode",
    "reproduce",
    "bogus",
];

fn argument_vector() -> impl Strategy<Value = Vec<String>> {
    let options: Vec<&str> = OPTIONS.split_whitespace().collect();
    let values: Vec<&str> = VALUES.split('|').collect();
    let option = (prop::sample::select(options), prop::sample::select(values))
        .prop_map(|(o, v)| vec![o.to_string(), v.to_string()]);
    let flag = prop::sample::select(FLAGS).prop_map(|f| vec![f.to_string()]);
    let output = prop::sample::select(&["--output", "--plot"][..]).prop_flat_map(|o| {
        prop::sample::select(&["out.csv", "out.svg", "out.png", "out.json", "sub/none.svg", "."][..])
            .prop_map(move |p| vec![o.to_string(), p.to_string()])
    });
    let part = prop_oneof![4 => option, 1 => flag, 1 => output];
    (prop::sample::select(COMMANDS), prop::collection::vec(part, 0..5)).prop_map(|(c, parts)| {
        let mut v = vec![c.to_string()];
        v.extend(parts.into_iter().flatten());
        v
    })
}

/// A small exact rational as a TOML string: mostly positive, sometimes zero,
/// negative or huge (values a file gets wrong).
fn rational() -> impl Strategy<Value = String> {
    prop_oneof![
        24 => (1u32..50, 1u32..20).prop_map(|(n, d)| format!("\"{n}/{d}\"")),
        1 => Just("0".to_string()),
        1 => (1u32..9).prop_map(|n| format!("\"-{n}/3\"")),
        1 => Just("\"1e30\"".to_string()),
    ]
}

/// One `[[segment]]` from `from` to `to`.
fn segment(from: String, to: String) -> impl Strategy<Value = String> {
    let shape = prop::sample::select(&["uniform", "cone", "wedge", "polynomial"][..]);
    (shape, rational(), rational(), rational(), (1u32..9), any::<bool>()).prop_map(
        move |(shape, ei, rho_a, added, ratio, extra)| {
            let mut s = format!("[[segment]]\nshape = \"{shape}\"\nfrom = {from}\nto = {to}\n");
            match shape {
                "polynomial" => s.push_str(&format!("ei = [{ei}, \"1/2\"]\nrho_a = [{rho_a}, \"1/4\"]\n")),
                "cone" | "wedge" => s.push_str(&format!("ei = {ei}\nrho_a = {rho_a}\nratio = \"{ratio}/4\"\n")),
                _ => s.push_str(&format!("ei = {ei}\nrho_a = {rho_a}\n")),
            }
            if extra {
                s.push_str(&format!("added_mass = {added}\n"));
            }
            s
        },
    )
}

/// A nondimensional vehicle file: one to three segments over [0, 1], up to
/// three attachments, random ends and load; most are valid, some not.
fn vehicle_toml() -> impl Strategy<Value = String> {
    let ends = prop::sample::select(&["", "free", "clamped", "pinned", "sliding", "spring:kt=2,kr=0"][..]);
    let first = (1u32..4).prop_map(|k| format!("\"{k}/8\""));
    let second = (4u32..8).prop_map(|k| format!("\"{k}/8\""));
    let segments = (first, second, 1usize..4).prop_flat_map(|(a, b, n)| {
        let points: Vec<String> = match n {
            1 => vec!["0".into(), "1".into()],
            2 => vec!["0".into(), a, "1".into()],
            _ => vec!["0".into(), a, b, "1".into()],
        };
        let strategies: Vec<_> = points.windows(2).map(|w| segment(w[0].clone(), w[1].clone())).collect();
        strategies
    });
    let attachment = (
        (0u32..=8).prop_map(|k| format!("\"{k}/8\"")),
        prop::sample::select(&["mass", "rotary_inertia", "kt", "kr"][..]),
        rational(),
    )
        .prop_map(|(at, what, v)| format!("[[attachment]]\nname = \"a\"\nat = {at}\n{what} = {v}\n"));
    let load = prop_oneof![
        Just(String::new()),
        (
            prop::sample::select(&["inertia-relief", "follower", "dead"][..]),
            prop::sample::select(&["base", "nose", "\"1/2\""][..]),
            (0u32..6),
        )
            .prop_map(|(law, at, l2)| {
                // a station is for inertia relief only: an end force there is
                // refused, and one such file in a few is enough
                let at = match at {
                    "\"1/2\"" if law == "inertia-relief" || l2 == 5 => at.to_string(),
                    "\"1/2\"" => "\"nose\"".to_string(),
                    _ => format!("\"{at}\""),
                };
                format!("[load]\nlaw = \"{law}\"\nat = {at}\nlambda2 = {l2}\n")
            }),
    ];
    (
        ends.clone(),
        ends,
        load,
        segments,
        prop::collection::vec(attachment, 0..4),
    )
        .prop_map(|(left, right, load, segments, attachments)| {
            let mut s = String::from("version = 1\nunits = \"nondimensional\"\nname = \"generated\"\n");
            if !left.is_empty() || !right.is_empty() {
                s.push_str("[ends]\n");
                for (end, v) in [("left", left), ("right", right)] {
                    if !v.is_empty() {
                        s.push_str(&format!("{end} = \"{v}\"\n"));
                    }
                }
            }
            s.push_str(&load);
            s.extend(segments);
            s.extend(attachments);
            s
        })
}

/// A command on a generated file: small requests, so that most finish
/// within the one-second time limit.
fn vehicle_command() -> impl Strategy<Value = Vec<String>> {
    let commands: &[&[&str]] = &[
        &["solve", "--modes", "2", "--digits", "6"],
        &[
            "solve",
            "--modes",
            "1",
            "--digits",
            "6",
            "--json",
            "--require-certified",
        ],
        &["solve", "--thrust", "1", "--modes", "2", "--digits", "6"],
        &["mode", "--mode", "1", "--digits", "6", "--samples", "5"],
        &[
            "mode",
            "--mode",
            "2",
            "--digits",
            "6",
            "--export",
            "csv",
            "--samples",
            "3",
        ],
        &[
            "sweep",
            "--thrust-from",
            "0",
            "--thrust-to",
            "2",
            "--steps",
            "1",
            "--modes",
            "2",
            "--digits",
            "5",
        ],
        &["critical", "--max-thrust", "5", "--modes", "2", "--digits", "5"],
        &["convergence", "--from", "10", "--to", "12", "--modes", "1"],
        &["determinant", "--terms", "10"],
        &["solve", "--left", "clamped", "--modes", "1", "--digits", "6"],
        &[
            "solve",
            "--load",
            "follower",
            "--thrust-at",
            "nose",
            "--thrust",
            "1",
            "--modes",
            "1",
        ],
    ];
    prop::sample::select(commands).prop_map(|c| c.iter().map(|s| s.to_string()).collect())
}

/// The rule every run obeys: exit 0, 2 or 3, no panic, one line on an error.
fn check_run(dir: &Path, args: &[String]) -> Result<(), TestCaseError> {
    let mut all = vec!["--time-limit".to_string(), "1".to_string()];
    all.extend(args.iter().cloned());
    let refs: Vec<&str> = all.iter().map(String::as_str).collect();
    let (code, _, err) = amdm_in(dir, &refs);
    prop_assert!(matches!(code, 0 | 2 | 3), "{args:?}: exit {code}: {err}");
    prop_assert!(!err.contains("panicked"), "{args:?}: {err}");
    if code == 2 {
        prop_assert_eq!(err.lines().count(), 1, "{:?}: {}", args, err);
    }
    Ok(())
}

proptest! {
    // Each case runs the binary with a one-second time limit; the two
    // properties (run side by side by the test harness) take well under a
    // minute together in a release build.
    #![proptest_config(ProptestConfig { cases: 120, failure_persistence: None, max_shrink_iters: 32, ..ProptestConfig::default() })]
    #[test]
    fn no_argument_vector_panics_or_exits_otherwise_than_0_2_3(args in argument_vector()) {
        let dir = tempfile::tempdir().unwrap();
        check_run(dir.path(), &args)?;
    }

    #[test]
    fn no_generated_vehicle_file_panics_or_exits_otherwise_than_0_2_3(
        file in vehicle_toml(),
        command in vehicle_command(),
    ) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("v.toml"), &file).unwrap();
        let mut args = command;
        args.extend(["--beam".to_string(), "v.toml".to_string()]);
        let result = check_run(dir.path(), &args);
        prop_assert!(result.is_ok(), "{:?}\n{}", result, file);
    }
}
