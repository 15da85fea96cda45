//! `amdm mode` and the dimensional flags through the binary: the exports,
//! and bad input (one `amdm: error:` line on stderr, exit code 2, nothing
//! half-written left behind).

mod common;
use common::cli::{amdm, entries, json, refused, scratch};

/// The uniform cantilever (clamped at η = 0, free at η = 1).
const CANTILEVER: [&str; 6] = ["--taper", "uniform", "--left", "clamped", "--right", "free"];

#[test]
fn json_export_has_the_exact_lambda1_and_the_normalisation() {
    let (code, out, err) = amdm(&["mode", "--mode", "1", "--export", "json", "--digits", "12"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["mode"]["index"], 1);
    assert_eq!(v["mode"]["omega"], "15.1266096080");
    let l1 = v["lambda1_exact"].as_str().unwrap();
    assert!(l1.contains('/'), "{l1}");
    assert!(v["normalisation_constant"].as_str().is_some());
    assert!(v["sign_convention"].as_str().unwrap().contains("positive"));
    let c = v["coefficients"].as_array().unwrap();
    assert_eq!(c.len(), v["terms"].as_u64().unwrap() as usize);
    // free base: φ''(0) = φ'''(0) = 0 exactly (docs/paper-errata.md §3), and φ(0) > 0
    assert_eq!(c[2], "0");
    assert_eq!(c[3], "0");
    assert!(!c[0].as_str().unwrap().starts_with('-'));
}

#[test]
fn csv_export_is_the_grid() {
    let (code, out, err) = amdm(
        &[
            &["mode"][..],
            &CANTILEVER,
            &["--mode", "1", "--export", "csv", "--samples", "5"],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "eta,phi,dphi_deta,d2phi_deta2");
    assert_eq!(lines.len(), 6);
    assert!(lines[1].starts_with("0,0,0,"), "{}", lines[1]);
    // the normalised clamped–free first mode has φ̄(1) = 2 (classical result)
    let tip: Vec<&str> = lines[5].split(',').collect();
    assert_eq!(tip[0], "1");
    assert!(tip[1].starts_with("2.0000000000000"), "{}", lines[5]);
}

#[test]
fn figures_are_written_through_a_temporary_file() {
    let dir = scratch("figures");
    let d = dir.path();
    let svg = d.join("m.svg");
    let png = d.join("m.png");
    let (code, _, err) = amdm(&["mode", "--mode", "2", "--output", svg.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = amdm(&[
        "mode",
        "--mode",
        "2",
        "--export",
        "png",
        "--output",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // only the two files: no temporary left over
    assert_eq!(entries(d), vec!["m.png", "m.svg"]);
}

#[test]
fn solve_prints_dimensional_frequencies_with_units() {
    let args = [
        &["solve"][..],
        &CANTILEVER,
        &[
            "--modes",
            "2",
            "--digits",
            "10",
            "--length",
            "3",
            "--youngs-modulus",
            "70e9",
            "--density",
            "2700",
            "--area",
            "0.03",
            "--second-moment",
            "7.5e-5",
        ],
    ]
    .concat();
    let (code, out, err) = amdm(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("ω [rad/s]") && out.contains("f [Hz]"), "{out}");
    let mut json_args = args.to_vec();
    json_args.push("--json");
    let (code, out, _) = amdm(&json_args);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let d = &v["dimensional"];
    assert_eq!(d["units"]["frequency"], "Hz");
    assert_eq!(d["beam"]["inertia_over_area_m2"], "1/400");
    // f1 = 1.8751040687² / (2π l²) · √(E I / ρA) = 15.829439… Hz
    assert!(
        d["modes"][0]["frequency_hz"].as_str().unwrap().starts_with("15.82943"),
        "{d}"
    );
}

#[test]
fn bad_input_gives_one_line_and_exit_code_2() {
    let dir = scratch("bad");
    let d = dir.path();
    // l, E and ρ without a section
    let material = ["--length", "3", "--youngs-modulus", "1", "--density", "1"];
    let mode_with_material = [&["mode", "--mode", "1"][..], &material].concat();
    let two_sections = [&["solve"][..], &material, &["--side", "1", "--diameter", "1"]].concat();
    let missing_dir = d.join("no/such/dir/x.json");
    let missing = missing_dir.to_str().unwrap();
    let is_dir = d.to_str().unwrap();
    let unknown_ext = d.join("x.pdf");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["mode", "--mode", "1", "--export", "pdf"], "--export"),
        (
            vec!["mode", "--mode", "1", "--export", "json", "--output", missing],
            "--output",
        ),
        (
            vec!["mode", "--mode", "1", "--export", "json", "--output", is_dir],
            "--output",
        ),
        (
            vec!["mode", "--mode", "1", "--output", unknown_ext.to_str().unwrap()],
            "--output",
        ),
        (vec!["mode", "--mode", "1", "--export", "png"], "--output"),
        (vec!["mode", "--mode", "1", "--samples", "0"], "--samples"),
        (vec!["mode", "--mode", "1", "--samples", "1"], "--samples"),
        (vec!["mode", "--mode", "1", "--samples", "100000000"], "--samples"),
        (vec!["mode", "--mode", "0"], "--mode"),
        (vec!["mode", "--mode", "51"], "--mode"),
        (vec!["mode", "--mode", "9", "--terms", "12"], "--mode"),
        (vec!["mode", "--mode", "1", "--length", "3"], "--youngs-modulus"),
        (mode_with_material, "--area"),
        (
            vec![
                "solve",
                "--length",
                "-3",
                "--youngs-modulus",
                "1",
                "--density",
                "1",
                "--side",
                "1",
            ],
            "--length",
        ),
        (two_sections, "--area"),
        (
            vec!["reproduce", "--output", "/proc/amdm-cannot-write-here"],
            "--output",
        ),
    ];
    for (args, name) in &cases {
        refused(args, name);
    }
    // nothing was left in the scratch directory by the failed runs
    assert!(entries(d).is_empty(), "{:?}", entries(d));
}

/// A decimal `d.ddd[e±x]` as an exact rational, read here independently of
/// the library's parser.
fn exact_decimal(text: &str) -> rug::Rational {
    let (mantissa, exponent) = match text.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap()),
        None => (text, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = rug::Integer::from_str_radix(&format!("{int}{frac}"), 10).unwrap();
    let scale = exponent - frac.len() as i32;
    let factor = if scale >= 0 {
        rug::Rational::from(rug::ops::Pow::pow(rug::Integer::from(10), scale as u32))
    } else {
        rug::Rational::from(1) / rug::Rational::from(rug::ops::Pow::pow(rug::Integer::from(10), (-scale) as u32))
    };
    rug::Rational::from(digits) * factor
}

#[test]
fn exported_coefficients_carry_their_own_bounds() {
    // mode 2 of the default cone at 30 digits: tiny coefficients (≈ 1e-37)
    // used to be read back as 0, so the reported |∫φ̄² − 1| (1.4e-10) was that
    // of another polynomial; it must be the exported polynomial's own.
    let (code, out, err) = amdm(&["mode", "--mode", "2", "--export", "json", "--digits", "30"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let c: Vec<rug::Rational> = v["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| exact_decimal(x.as_str().unwrap()))
        .collect();
    // ∫₀¹ φ̄² dη = Σ_ij c_i c_j / (i + j + 1), exactly
    let mut integral = rug::Rational::new();
    for (i, a) in c.iter().enumerate() {
        for (j, b) in c.iter().enumerate() {
            integral += rug::Rational::from(a * b) / rug::Rational::from((i + j + 1) as u32);
        }
    }
    let actual = rug::Float::with_val(64, (integral - 1u32).abs());
    let reported = rug::Float::with_val(
        64,
        rug::Float::parse(v["normalisation_error"].as_str().unwrap()).unwrap(),
    );
    assert!(actual <= reported, "{actual} > {reported}");
    assert!(
        reported <= actual.clone() * 1.01f64 + 1e-60f64,
        "{reported} vs {actual}"
    );
    assert!(reported < 1e-30f64, "{reported}");
    let ode = rug::Float::with_val(
        64,
        rug::Float::parse(v["residuals"]["ode_sup_bound"].as_str().unwrap()).unwrap(),
    );
    let before = rug::Float::with_val(
        64,
        rug::Float::parse(v["residuals_before_rounding"]["ode_sup_bound"].as_str().unwrap()).unwrap(),
    );
    assert!(ode <= before.clone() * 2u32, "{ode} vs {before}");
    assert!(v["coefficient_digits"].as_u64().unwrap() >= 30);
}

/// `mode --export json` carries the shape normalised at the nose with a
/// proved distance on each piece (docs/method.md §5.11.1): the uniform
/// free–free mode 1 against its closed form cosh/cos, value and slope, in
/// f64 at 101 points (its rounding, about 1e-13 here, is added to δ); a
/// near-sharp tip says `distance_proved: false` with the reason and no δ.
#[test]
fn mode_json_carries_a_proved_distance_to_the_true_shape() {
    let v = json(&[
        "mode", "--taper", "uniform", "--left", "free", "--right", "free", "--mode", "1", "--export", "json",
        "--digits", "12",
    ]);
    let d = &v["true_distance"];
    assert_eq!(d["distance_proved"], true, "{d}");
    assert!(d["normalisation"].as_str().unwrap().starts_with("nose"));
    let numbers = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap().parse().unwrap())
            .collect()
    };
    let piece = &d["pieces"][0];
    let c = numbers(&piece["coefficients"]);
    let delta = numbers(&piece["delta"]);
    // cos x cosh x = 1
    let x: f64 = 4.730_040_744_862_704;
    let sigma = (x.cosh() - x.cos()) / (x.sinh() - x.sin());
    let w = |e: f64| (x * e).cosh() + (x * e).cos() - sigma * ((x * e).sinh() + (x * e).sin());
    let dw = |e: f64| x * ((x * e).sinh() - (x * e).sin() - sigma * ((x * e).cosh() + (x * e).cos()));
    let nose = w(1.0);
    for j in 0..=100 {
        let e = f64::from(j) / 100.0;
        let p = c.iter().rev().fold(0.0, |acc, a| acc * e + a);
        let dp = c
            .iter()
            .enumerate()
            .skip(1)
            .rev()
            .fold(0.0, |acc, (m, a)| acc * e + m as f64 * a);
        assert!(
            (p - w(e) / nose).abs() <= delta[0] + 1e-12,
            "η = {e}: {p} against {}",
            w(e) / nose
        );
        assert!(
            (dp - dw(e) / nose).abs() <= delta[1] + 1e-11,
            "η = {e}: {dp} against {}",
            dw(e) / nose
        );
    }
    assert!(delta.iter().all(|d| *d < 1e-8), "{delta:?}");
    let v = json(&[
        "mode", "--taper", "cone", "--beta", "0.99", "--mode", "1", "--export", "json", "--digits", "10",
    ]);
    let d = &v["true_distance"];
    assert_eq!(d["distance_proved"], false);
    assert!(d["reason"].as_str().unwrap().contains("tip"), "{d}");
    assert!(d["pieces"].as_array().unwrap().iter().all(|p| p.get("delta").is_none()));
}
