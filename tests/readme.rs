//! The README's command transcripts, run against the binary.
//!
//! Every fenced block of README.md that opens with ```` ```text ```` and whose
//! first line starts with `$ amdm ` is a transcript: the rest of that line
//! (continued onto the next lines by a trailing `\`, as a shell would) is the
//! command, split at whitespace (no quoting: a transcript needing quotes is
//! refused by this test), and the lines after it are what the command prints
//! on standard output. The test runs `amdm` (the binary Cargo built for the
//! tests) with those arguments in the crate's directory, stdin closed, and
//! checks:
//!
//! - the exit code is 0 and the standard output matches the block line by
//!   line, trailing whitespace of each line and trailing blank lines ignored
//!   (standard error is not compared: it carries only the terminal's progress
//!   line, which a pipe does not get);
//! - a line of the block that is exactly `...` stands for any number of lines
//!   (none included): that is how a block is shortened on purpose;
//! - a block preceded, on the line just before its opening fence, by the HTML
//!   comment `<!-- readme-test: not run (REASON) -->` is parsed but not run
//!   (for a slow or timing-dependent command; REASON says why). No block is
//!   so marked today.
//!
//! Blocks of other kinds (```` ```sh ````, or ```` ```text ```` not starting
//! with `$ amdm `) are not checked. The exit-141 example of "Limits and
//! errors" is checked by its own test below.

use std::io::Read;
use std::process::{Command, Stdio};

/// README.md, read when the test runs (so the test binary need not be
/// rebuilt to check an edited README).
fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap()
}
const NOT_RUN: &str = "<!-- readme-test: not run";
const ANY_LINES: &str = "...";

/// One transcript: where it starts (1-based line of its `$` line), the
/// arguments, the expected lines, and whether it is run.
struct Transcript {
    line: usize,
    args: Vec<String>,
    expected: Vec<String>,
    run: bool,
}

fn transcripts(text: &str) -> Vec<Transcript> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim_end() != "```text" {
            i += 1;
            continue;
        }
        let run = !(i > 0 && lines[i - 1].trim_start().starts_with(NOT_RUN));
        let start = i + 1;
        let mut end = start;
        while end < lines.len() && !lines[end].starts_with("```") {
            end += 1;
        }
        assert!(end < lines.len(), "README line {}: unclosed ```text block", i + 1);
        let block = &lines[start..end];
        i = end + 1;
        let Some(first) = block.first().and_then(|l| l.strip_prefix("$ amdm ")) else {
            continue;
        };
        // the command, with `\` continuations
        let mut command = String::new();
        let mut k = 0;
        let mut part = first;
        loop {
            match part.trim_end().strip_suffix('\\') {
                Some(head) => {
                    command.push_str(head);
                    command.push(' ');
                    k += 1;
                    part = block
                        .get(k)
                        .unwrap_or_else(|| panic!("README line {}: dangling `\\`", start + 1));
                }
                None => {
                    command.push_str(part);
                    break;
                }
            }
        }
        assert!(
            !command.contains(['\'', '"', '|', '>', '<', '$', '`']),
            "README line {}: the harness runs plain argument lists only: {command}",
            start + 1
        );
        out.push(Transcript {
            line: start + 1,
            args: command.split_whitespace().map(str::to_owned).collect(),
            expected: block[k + 1..].iter().map(|l| l.trim_end().to_owned()).collect(),
            run,
        });
    }
    out
}

/// Drop trailing blank lines.
fn trimmed(mut v: Vec<String>) -> Vec<String> {
    while v.last().is_some_and(|l| l.is_empty()) {
        v.pop();
    }
    v
}

/// Whether `got` matches `want`, where a `...` line of `want` matches any
/// run of lines of `got` (the blocks are short, so plain backtracking).
fn matches(want: &[String], got: &[String]) -> bool {
    match want.split_first() {
        None => got.is_empty(),
        Some((w, rest)) if w == ANY_LINES => (0..=got.len()).any(|skip| matches(rest, &got[skip..])),
        Some((w, rest)) => got.first().is_some_and(|g| g == w) && matches(rest, &got[1..]),
    }
}

#[test]
fn the_matcher_reads_dots_as_any_lines() {
    let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    assert!(matches(&v(&["a", "...", "d"]), &v(&["a", "b", "c", "d"])));
    assert!(matches(&v(&["a", "...", "d"]), &v(&["a", "d"])));
    assert!(matches(&v(&["...", "c"]), &v(&["a", "c", "b", "c"])));
    assert!(!matches(&v(&["a", "...", "d"]), &v(&["a", "b", "c"])));
    assert!(!matches(&v(&["a", "b"]), &v(&["a", "b", "c"])));
    assert!(!matches(&v(&["a", "x"]), &v(&["a", "b"])));
}

#[test]
fn every_readme_transcript_matches_the_binary() {
    let all = transcripts(&readme());
    // the worked example, free–pinned, critical, mode, the sharp tip's mode,
    // dimensional, two-stage: a parser that finds fewer has broken
    assert!(all.len() >= 7, "found only {} transcripts", all.len());
    let mut failures = Vec::new();
    for t in all.iter().filter(|t| t.run) {
        let out = Command::new(env!("CARGO_BIN_EXE_amdm"))
            .args(&t.args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdin(Stdio::null())
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let got = trimmed(stdout.lines().map(|l| l.trim_end().to_owned()).collect());
        let want = trimmed(t.expected.clone());
        if out.status.code() != Some(0) {
            failures.push(format!(
                "README line {}: `amdm {}` exited {:?}: {}",
                t.line,
                t.args.join(" "),
                out.status,
                String::from_utf8_lossy(&out.stderr)
            ));
        } else if !matches(&want, &got) {
            failures.push(format!(
                "README line {}: `amdm {}` printed\n{}\n--- the README has\n{}",
                t.line,
                t.args.join(" "),
                got.join("\n"),
                want.join("\n")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// "Limits and errors": exit code 141 when the reader of standard output
/// goes away, shown with a command whose output is far larger than a pipe's
/// buffer (a short output is written whole before the reader closes, and
/// that run exits 0).
#[test]
fn the_exit_141_example_exits_141() {
    let example = "amdm mode --mode 1 --samples 5000 --export csv | head -c 10";
    assert!(readme().contains(example), "the README no longer shows `{example}`");
    let args: Vec<&str> = example
        .split(" | ")
        .next()
        .unwrap()
        .split_whitespace()
        .skip(1)
        .collect();
    let mut child = Command::new(env!("CARGO_BIN_EXE_amdm"))
        .args(&args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut head = [0u8; 10];
    child.stdout.take().unwrap().read_exact(&mut head).unwrap(); // the pipe closes here
    let out = child.wait_with_output().unwrap();
    assert_eq!(&head, b"eta,phi,dp");
    assert_eq!(out.status.code(), Some(141), "{:?}", out.status);
    assert!(
        out.stderr.is_empty(),
        "not quiet: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}
