//! `amdm sweep` and `amdm critical`: output shapes and bad input.

mod common;
use common::cli::{amdm, refused, scratch, uniform_sweep};

#[test]
fn sweep_csv_and_json() {
    let base = uniform_sweep("36", "37", "2", &["--modes", "3", "--digits", "8"]);
    let (code, out, err) = amdm(&[&base[..], &["--csv"]].concat());
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "no progress bar when stderr is piped: {err}");
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("lambda2_exact,lambda2,mode,kind,omega_re,growth_rate"));
    assert_eq!(lines.len(), 1 + 3 * 3);
    assert!(lines.iter().any(|l| l.starts_with("73/2,") && l.contains(",real,")));
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("37,") && l.contains(",complex-pair,"))
    );
    let (code, out, _) = amdm(&[&base[..], &["--json"]].concat());
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 3);
    assert_eq!(v["points"][2]["modes"][0]["kind"], "complex-pair");
    // past Beal's flutter the pair is enclosed by proof (docs/method.md §5.12)
    assert_eq!(v["points"][2]["modes"][0]["status"], "certified: enclosed by proof");
    let pair = &v["points"][2]["modes"][0];
    let f = |k: &str| pair[k].as_str().unwrap().parse::<f64>().unwrap();
    assert!(f("omega_re_lower") <= f("omega_re") && f("omega_re") <= f("omega_re_upper"));
    assert!(f("growth_rate_lower") > 0.0 && f("growth_rate_lower") <= f("growth_rate_upper"));
    // the decaying member: the same bounds, negated
    let other = &v["points"][2]["modes"][1];
    assert_eq!(
        other["growth_rate_upper"].as_str().unwrap(),
        format!("-{}", pair["growth_rate_lower"].as_str().unwrap())
    );
    assert_eq!(v["points"][2]["modes"][0]["pair"], serde_json::json!([1, 2]));
}

#[test]
fn critical_json_and_none_below_bound() {
    let (code, out, err) = amdm(&["critical", "--taper", "uniform", "--digits", "10", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["kind"], "flutter");
    assert_eq!(v["modes"], serde_json::json!([1, 2]));
    assert_eq!(v["lambda2"], "36.56306399");
    let (code, out, _) = amdm(&["critical", "--taper", "uniform", "--max-thrust", "10", "--digits", "8"]);
    assert_eq!(code, 0);
    assert_eq!(out.trim(), "no critical thrust below 10");
}

/// A term ceiling too small for the proof at λ2 = 0 is named as the cause,
/// not the number of modes.
#[test]
fn a_too_small_term_ceiling_names_max_terms() {
    let err = refused(&["critical", "--max-terms", "16"], "--max-terms");
    assert!(!err.contains("--modes"), "{err}");
    assert!(err.contains("within 16 terms per step"), "{err}");
}

#[test]
fn bad_input_gives_one_line_and_exit_code_2() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["sweep", "--thrust-from", "0", "--thrust-to", "1", "--steps", "0"],
            "--steps",
        ),
        (
            &["sweep", "--thrust-from", "5", "--thrust-to", "1", "--steps", "4"],
            "--thrust-to",
        ),
        (
            &["sweep", "--thrust-from", "1", "--thrust-to", "1", "--steps", "4"],
            "--thrust-to",
        ),
        (
            &["sweep", "--thrust-from", "0", "--thrust-to", "1e9", "--steps", "4"],
            "--thrust-to",
        ),
        (
            &["sweep", "--thrust-from", "x", "--thrust-to", "1", "--steps", "4"],
            "--thrust-from",
        ),
        (
            &[
                "sweep",
                "--thrust-from",
                "0",
                "--thrust-to",
                "1",
                "--steps",
                "4",
                "--thrust",
                "2",
            ],
            "--thrust",
        ),
        (&["critical", "--max-thrust", "-3"], "--max-thrust"),
        (&["critical", "--max-thrust", "0"], "--max-thrust"),
        (&["critical", "--modes", "1"], "--modes"),
        (&["critical", "--digits", "0"], "--digits"),
        (&["critical", "--route", "bisection"], "--route"),
        (&["critical", "--alphas", "0.25,17"], "--alphas"),
        (&["critical", "--alphas", "0.25", "--plot", "map.txt"], "--plot"),
        (
            &["critical", "--alphas", "0.25", "--plot", "/nonexistent/dir/map.svg"],
            "--plot",
        ),
        (&uniform_sweep("0", "1", "2", &["--plot", "map.pdf"]), "--plot"),
    ];
    for (args, name) in cases {
        refused(args, name);
    }
}

#[test]
fn sweep_draws_the_stability_map() {
    let dir = scratch("map");
    let svg = dir.path().join("map.svg");
    let (code, _, err) = amdm(&uniform_sweep(
        "30",
        "40",
        "10",
        &["--modes", "3", "--csv", "--plot", svg.to_str().unwrap()],
    ));
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("<svg") && text.contains("growth rate"));
    // the marked λ2 against the independent shooting (tests/common/references.rs);
    // the digits "36.563064" are a golden regression check
    let marker = "critical thrust λ2 = ";
    let at = text.find(marker).expect("no critical-thrust marker") + marker.len();
    let printed: String = text[at..]
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    let (lo, hi) = common::references::rounding_interval(&printed);
    common::references::assert_within(common::references::beal_flutter(), &lo, &hi);
    assert!(text.contains("critical thrust λ2 = 36.563064"));
    // only the figure is left in the directory (written through a temporary file)
    let names = common::cli::entries(dir.path());
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn critical_free_pinned_under_the_nose_load_proves_the_whole_range_asked() {
    let args = [
        "critical",
        "--taper",
        "uniform",
        "--left",
        "free",
        "--right",
        "pinned",
        "--thrust-at",
        "nose",
        "--digits",
        "8",
    ];
    let (code, out, err) = amdm(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("unstable for every thrust > 0"), "{out}");
    assert!(
        out.contains("certified: a negative eigenvalue λ1 < 0 exists for every λ2 in (0, 100.000] ("),
        "{out}"
    );
    // the onset below the cover's first cell, from the rigid-body root
    assert!(
        out.contains("on (0, 0.00152587]: D(0, λ2)/λ2 and D(−Kλ2, λ2)/λ2 keep opposite signs"),
        "{out}"
    );
    assert!(out.contains("each with two Taylor models in λ2 over the cell"), "{out}");
    assert!(!out.contains("not proved above"), "{out}");
    let (code, out, _) = amdm(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["unstable_for_every_thrust"], true);
    assert_eq!(v["certified_range"][0], "0");
    assert_eq!(v["certified_range"][1], "100");
    assert_eq!(v["certified_range_open_at_zero"], true);
    assert_eq!(v["certified"], true);
}

/// `critical --beam F` for an SI file: the uniform free–free beam, l = 2 m,
/// EI = 8 N·m², ρA = 1 kg/m, thrust 10 N at the base (inertia relief).  By
/// hand: P l²/(EI) = 3 λ2 for the uniform beam under inertia relief, so
/// P = 3 λ2 EI/l² = 6 λ2 N, and Beal's flutter λ2* = 36.5630639862459…
/// (the independent shooting, tests/common/references.rs) is
/// P_crit = 6 λ2* ≈ 219.378 N, the margin P_crit/P = 0.6 λ2* ≈ 21.938; the
/// proved bounds must hold both.
#[test]
fn critical_of_an_si_file_gives_the_thrust_in_newtons_and_the_margin() {
    let dir = scratch("margin");
    let path = dir.path().join("uniform.toml");
    std::fs::write(
        &path,
        "version = 1\nunits = \"si\"\n[ends]\nleft = \"free\"\nright = \"free\"\n[load]\nlaw = \"inertia-relief\"\nat = \"base\"\nnewtons = 10\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 2\nei = 8\nrho_a = 1\n",
    )
    .unwrap();
    let file = path.to_str().unwrap();
    let v = common::cli::json(&["critical", "--beam", file, "--digits", "12", "--json"]);
    let m = &v["margin"];
    assert_eq!(m["proved"], true, "{m}");
    assert_eq!(m["newtons_per_lambda2"], "6");
    assert_eq!(m["thrust_newtons"], "10");
    let reference = common::references::beal_flutter();
    let prec = reference.0.prec();
    let num = |key: &str, at: &serde_json::Value| {
        let s = at[key].as_str().unwrap_or_else(|| panic!("{key}: {at}"));
        rug::Float::with_val(prec, rug::Float::parse(s).unwrap())
    };
    // x·k/5 exactly rounded at the reference's precision (0.6 is not a binary number)
    let scaled = |x: &rug::Float, k: u32| rug::Float::with_val(prec, x * k) / 5u32;
    let (lo, hi) = (
        num("critical_thrust_newtons_lower", m),
        num("critical_thrust_newtons_upper", m),
    );
    assert!(
        lo <= scaled(&reference.0, 30) && scaled(&reference.1, 30) <= hi,
        "[{lo}, {hi}]"
    );
    assert!(rug::Float::with_val(64, &hi - &lo) < 1e-9, "narrow: [{lo}, {hi}]");
    let margin = &m["margin"];
    let (lo, hi) = (num("lower", margin), num("upper", margin));
    assert!(
        lo <= scaled(&reference.0, 3) && scaled(&reference.1, 3) <= hi,
        "[{lo}, {hi}]"
    );
    // the text says the same
    let (code, out, err) = amdm(&["critical", "--beam", file, "--digits", "8"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("critical thrust P_crit = 219.37838 N ∈ [219.378383, 219.378384] N (proved"),
        "{out}"
    );
    assert!(
        out.contains("margin to the file's thrust P = 10.000000 N: P_crit/P = 21.937838 ∈ [21.9378383, 21.9378384]"),
        "{out}"
    );
}

/// Past Beal's flutter (λ2* ≈ 36.563) the uniform beam's modes 1–2 are a
/// complex pair whose enclosure (docs/method.md §5.12, checked against an
/// independent series root in tests/flutter_pairs.rs) the sweep's CSV
/// carries: omega_lower/upper the pair's Re Ω bounds, growth_rate_lower/upper
/// each member's growth rate with its sign, the same decimals as the JSON's,
/// and around the point's estimates; a real mode has no growth bounds.
#[test]
fn the_sweeps_csv_carries_each_enclosed_pairs_bounds() {
    let args = [
        "sweep",
        "--taper",
        "uniform",
        "--thrust-from",
        "38",
        "--thrust-to",
        "40",
        "--steps",
        "1",
        "--modes",
        "3",
        "--digits",
        "8",
    ];
    let (code, out, err) = amdm(&[&args[..], &["--csv"]].concat());
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "lambda2_exact,lambda2,mode,kind,omega_re,growth_rate,omega_lower,omega_upper,growth_rate_lower,growth_rate_upper"
    );
    let rows: Vec<Vec<String>> = lines.map(|l| l.split(',').map(str::to_string).collect()).collect();
    let v = common::cli::json(&[&args[..], &["--json"]].concat());
    let mut pairs = 0;
    for (row, m) in rows.iter().zip(
        v["points"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|p| p["modes"].as_array().unwrap()),
    ) {
        let f = |i: usize| row[i].parse::<f64>().unwrap();
        match row[3].as_str() {
            "complex-pair" => {
                pairs += 1;
                assert_eq!(m["status"], "certified: enclosed by proof", "{m}");
                assert_eq!(row[6], m["omega_re_lower"].as_str().unwrap());
                assert_eq!(row[7], m["omega_re_upper"].as_str().unwrap());
                assert_eq!(row[8], m["growth_rate_lower"].as_str().unwrap());
                assert_eq!(row[9], m["growth_rate_upper"].as_str().unwrap());
                // the estimates are printed to 8 digits: within half a unit of the 8th
                let near = |x: f64, lo: f64, hi: f64| lo - 5e-8 * x.abs() <= x && x <= hi + 5e-8 * x.abs();
                assert!(near(f(4), f(6), f(7)) && f(6) < f(7), "{row:?}");
                assert!(near(f(5), f(8), f(9)) && f(8) < f(9), "{row:?}");
            }
            "real" => assert!(row[8].is_empty() && row[9].is_empty() && f(6) < f(7), "{row:?}"),
            other => panic!("{other}: {row:?}"),
        }
    }
    // two points, one pair of two members each
    assert_eq!(pairs, 4, "{out}");
}
