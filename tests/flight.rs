//! Tanks and flight profiles (docs/vehicle-file.md, "Tanks" and "Flight
//! states"), each checked against a reference made independently of the
//! state's construction: plain vehicle files written out by hand
//! (tests/data/), a hand computation of the settled liquid's mass per length
//! and centre of mass, the uniform beam's closed form at the mass left, and
//! every bad state refused in one line naming it.

use amdm::vehicle::flight::FlightState;
use amdm::vehicle::{Format, VehicleFile};
use rug::{Float, Rational};
use serde_json::Value;
mod common;
use common::cli::{amdm, json, refused_in, scratch};
use common::closed_form::{UniformEnds, uniform_omegas};

fn r(a: i64, b: i64) -> Rational {
    Rational::from((a, b))
}

fn read(path: &str) -> VehicleFile {
    VehicleFile::read(std::path::Path::new(&format!("{}/{path}", env!("CARGO_MANIFEST_DIR")))).unwrap()
}

fn state<'a>(file: &'a VehicleFile, name: &str) -> &'a FlightState {
    file.flight().iter().find(|s| s.name.as_deref() == Some(name)).unwrap()
}

/// The two beams are the same model: pieces (p, q, N on each interval) and
/// stations (masses, inertias, springs), the references and the load factor.
fn same_beam(a: &VehicleFile, b: &VehicleFile) {
    assert_eq!(a.beam().pieces(), b.beam().pieces());
    assert_eq!(a.beam().stations(), b.beam().stations());
    assert_eq!(a.reference, b.reference);
    assert_eq!(a.beam().load_factor(), b.beam().load_factor());
}

/// f (Hz) of the modes of `solve --beam FILE --json` with its bounds.
fn solve_hertz(file: &str, modes: usize) -> Vec<[String; 3]> {
    let v = json(&[
        "solve",
        "--beam",
        file,
        "--json",
        "--modes",
        &modes.to_string(),
        "--digits",
        "10",
    ]);
    v["dimensional"]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            [
                m["frequency_hz"].as_str().unwrap().to_string(),
                m["frequency_hz_lower"].as_str().unwrap().to_string(),
                m["frequency_hz_upper"].as_str().unwrap().to_string(),
            ]
        })
        .collect()
}

/// The states of `flight --beam FILE --json`.
fn flight_states(file: &str, modes: usize) -> Vec<Value> {
    let v = json(&[
        "flight",
        "--beam",
        file,
        "--json",
        "--modes",
        &modes.to_string(),
        "--digits",
        "10",
    ]);
    v["states"].as_array().unwrap().clone()
}

fn parse(s: &str) -> f64 {
    s.parse().unwrap()
}

/// Each certified f of the flight's state lies in, and overlaps, the
/// enclosure `solve` proves for the plain file; the printed values agree.
fn same_frequencies(state: &Value, plain: &[[String; 3]]) {
    let modes = state["modes"].as_array().unwrap();
    assert_eq!(modes.len(), plain.len());
    for (m, p) in modes.iter().zip(plain) {
        assert_eq!(m["kind"], "real", "{m}");
        assert_eq!(m["converged"], true, "{m}");
        assert_eq!(m["frequency_hz"].as_str().unwrap(), p[0], "{m} vs {p:?}");
        let (lo, hi) = (
            parse(m["frequency_hz_lower"].as_str().unwrap()),
            parse(m["frequency_hz_upper"].as_str().unwrap()),
        );
        assert!(lo <= parse(&p[2]) && parse(&p[1]) <= hi, "{m} vs {p:?}");
    }
}

#[test]
fn lift_off_is_the_two_stage_file() {
    // two-stage.toml carries the same propellant as added_mass, written
    // separately; the full tanks at 900 kN must be that beam
    let flight = read("data/vehicles/two-stage-flight.toml");
    let plain = read("data/vehicles/two-stage.toml");
    let lift_off = flight.state(state(&flight, "lift-off")).unwrap();
    same_beam(&lift_off, &plain);
    let states = flight_states("data/vehicles/two-stage-flight.toml", 3);
    same_frequencies(&states[0], &solve_hertz("data/vehicles/two-stage.toml", 3));
    assert_eq!(states[0]["thrust_n"], "900000");
}

#[test]
fn max_q_is_its_plain_file() {
    let flight = read("data/vehicles/two-stage-flight.toml");
    let plain = read("tests/data/two-stage-max-q.toml");
    let max_q = flight.state(state(&flight, "max-q")).unwrap();
    same_beam(&max_q, &plain);
    let states = flight_states("data/vehicles/two-stage-flight.toml", 3);
    same_frequencies(&states[1], &solve_hertz("tests/data/two-stage-max-q.toml", 3));
}

#[test]
fn dropped_stage_is_the_upper_stage_file() {
    let flight = read("data/vehicles/two-stage-flight.toml");
    let plain = read("tests/data/two-stage-upper.toml");
    let upper = flight.state(state(&flight, "staging")).unwrap();
    same_beam(&upper, &plain);
    assert_eq!(upper.reference.length, 11);
    let states = flight_states("data/vehicles/two-stage-flight.toml", 3);
    assert_eq!(states[3]["drops"].as_array().unwrap().len(), 4);
    same_frequencies(&states[3], &solve_hertz("tests/data/two-stage-upper.toml", 3));
    // 52.779·6 + 1400·6 structure and propellant, the fairing tube's ∫ρA,
    // the engine and the payload
    let fairing = Rational::from(&r(42223, 1000) * &r(5, 1)) * r(2, 3); // ρA ∝ r, r: 0.6 → 0.2, mean 2/3
    let mass = r(52779, 1000) * 6 + r(1400 * 6, 1) + fairing + 600 + 1800;
    assert_eq!(upper.total_mass_dimensional(), mass);
}

/// A nondimensional uniform beam (EI = ρA = 1 on [0, 10] m in SI) with a
/// tank [2, 8] m of 600 kg (100 kg/m) at fill 1/3.
const SETTLED: &str = r#"
version = 1
units = "si"
[load]
at = "AT"
[[segment]]
shape = "uniform"
from = 0
to = 10
ei = 1e6
rho_a = 10
[[tank]]
name = "t"
from = 2
to = 8
mass = 600
[[flight]]
t = 0
thrust = 0
fill = { t = "1/3" }
"#;

/// ∫ q dη and ∫ q η dη over the state's segments, exactly.
fn moments(v: &VehicleFile) -> (Rational, Rational) {
    let (mut m0, mut m1) = (Rational::new(), Rational::new());
    for s in v.beam().segments() {
        let mut first = vec![Rational::new()];
        first.extend(s.mass.iter().cloned());
        for (k, poly) in [&s.mass, &first].into_iter().enumerate() {
            let integral = amdm::poly::antiderivative(poly);
            let d = amdm::poly::poly_eval(&integral, &s.end) - amdm::poly::poly_eval(&integral, &s.start);
            if k == 0 { m0 += d } else { m1 += d }
        }
    }
    (m0, m1)
}

#[test]
fn settled_liquid_by_hand() {
    // by hand: at fill 1/3 the liquid is a column of (8 − 2)/3 = 2 m at the
    // full 100 kg/m, 200 kg, against the aft wall: x ∈ [2, 4] with the thrust
    // at the base, [6, 8] with it at the nose. Mass per length 110 kg/m in
    // the column, 10 elsewhere; the whole mass 100 + 200 = 300 kg; the centre
    // of mass (100·5 + 200·3)/300 = 11/3 m, or (100·5 + 200·7)/300 = 19/3 m.
    for (at, column, centre) in [("base", (2, 4), r(11, 3)), ("nose", (6, 8), r(19, 3))] {
        let f = VehicleFile::parse(&SETTLED.replace("AT", at), Format::Toml).unwrap();
        let s = f.state(&f.flight()[0]).unwrap();
        let l = r(10, 1);
        // q in ρA_ref = 10 kg/m: 11 in the column, 1 elsewhere
        for seg in s.beam().segments() {
            let (a, b) = (Rational::from(&seg.start * &l), Rational::from(&seg.end * &l));
            let inside = a >= column.0 && b <= column.1;
            assert!(inside || b <= column.0 || a >= column.1, "{a}..{b} straddles the level");
            assert_eq!(seg.mass, vec![Rational::from(if inside { 11 } else { 1 })], "{a}..{b}");
        }
        assert_eq!(s.total_mass_dimensional(), 300);
        let (m0, m1) = moments(&s);
        assert_eq!(m1 / m0 * l, centre, "{at}");
        // the file's own beam has the tank full: 100 + 600 kg
        assert_eq!(f.total_mass_dimensional(), 700);
    }
}

/// A uniform beam whose tank runs its whole length, at fill 1, a partial
/// fill given as propellant left, and empty.
const DRAINING: &str = r#"
version = 1
units = "si"
[[segment]]
shape = "uniform"
from = 0
to = 20
ei = 4e7
rho_a = 30
[[tank]]
name = "all"
from = 0
to = 20
density = 800
area = 0.15
[[flight]]
t = 0
thrust = 0
[[flight]]
t = 10
thrust = 0
propellant = { all = 1200 }
[[flight]]
t = 20
thrust = 0
fill = { all = 0 }
"#;

#[test]
fn uniform_tank_drained_against_the_closed_form() {
    // full: a uniform beam of 30 + 800·0.15 = 150 kg/m; empty: of 30 kg/m.
    // Free–free closed form f_i = Ω_i √(EI/(m l⁴))/2π, Ω_i = (β_i l)², from
    // cos x cosh x = 1 (tests/common/closed_form.rs), no thrust.
    let dir = scratch("flight-uniform");
    let path = dir.path().join("v.toml");
    std::fs::write(&path, DRAINING).unwrap();
    let states = flight_states(path.to_str().unwrap(), 3);
    let omegas = uniform_omegas(UniformEnds::FreeFree, 3, 128);
    let prec = 128;
    for (state, per_length, mass) in [(&states[0], 150, 3000), (&states[2], 30, 600)] {
        assert_eq!(state["mass_kg"], mass.to_string());
        let scale = Float::with_val(prec, 4e7 / f64::from(per_length * 160000)).sqrt();
        for (m, omega) in state["modes"].as_array().unwrap().iter().zip(&omegas) {
            let f = Float::with_val(prec, omega * &scale) / (Float::with_val(prec, rug::float::Constant::Pi) * 2u32);
            let (lo, hi) = (
                parse(m["frequency_hz_lower"].as_str().unwrap()),
                parse(m["frequency_hz_upper"].as_str().unwrap()),
            );
            assert!(
                lo <= f.to_f64() * (1.0 + 1e-12) && f.to_f64() * (1.0 - 1e-12) <= hi,
                "{m}: closed form {f}"
            );
        }
    }
    // 1200 kg left of 2400: half full, the liquid on [0, 10] m
    assert_eq!(states[1]["fills"][0], "1/2");
    assert_eq!(states[1]["mass_kg"], "1800");
}

const BAD_BASE: &str = "data/vehicles/two-stage-flight.toml";

/// The two-stage profile with `from` replaced by `to`, refused in one line
/// naming `state` (and exit 2).
fn refused_edit(from: &str, to: &str, state: &str) -> String {
    let text = std::fs::read_to_string(format!("{}/{BAD_BASE}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    assert!(text.contains(from), "{from}");
    let dir = scratch("flight-bad");
    let path = dir.path().join("v.toml");
    std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
    refused_in(dir.path(), &["flight", "--beam", "v.toml"], state)
}

#[test]
fn bad_states_name_the_state() {
    let e = refused_edit(
        r#"fill = { "stage 1 propellant" = 0.5 }"#,
        r#"fill = { "stage 1 propellant" = 1.5 }"#,
        "flight[2].fill",
    );
    assert!(e.contains("not in [0, 1]"), "{e}");
    let e = refused_edit(
        r#"fill = { "stage 1 propellant" = 0.5 }"#,
        r#"fill = { "lox" = 0.5 }"#,
        "flight[2].fill.lox",
    );
    assert!(e.contains("no tank is named 'lox'"), "{e}");
    let e = refused_edit(
        r#"drop = ["stage 1 engine bay","#,
        r#"drop = ["stage 2 tank", "fairing", "second-stage engine", "payload and adapter", "stage 1 engine bay","#,
        "flight[4].drop",
    );
    assert!(e.contains("no beam is left"), "{e}");
    let e = refused_edit(r#", "first-stage engines"]"#, "]", "flight[4].drop");
    assert!(e.contains("'first-stage engines' lies on the dropped segments"), "{e}");
    // no propellant mass below nothing, none above the full load
    let e = refused_edit(
        r#"fill = { "stage 2 propellant" = 0 }"#,
        r#"propellant = { "stage 2 propellant" = -1 }"#,
        "flight[5].propellant",
    );
    assert!(e.contains("not in [0, 8400]"), "{e}");
    let e = refused_edit("\nt = 60\n", "\nt = 200\n", "flight[3].t");
    assert!(e.contains("time order"), "{e}");
    let e = refused_edit("thrust = 940e3", "lambda2 = 2000", "flight[2]");
    assert!(e.contains("above the limit"), "{e}");
    let e = refused_edit(r#""interstage","#, r#""interstage", "nothing","#, "flight[4].drop[3]");
    assert!(e.contains("no segment or attachment is named 'nothing'"), "{e}");
}

#[test]
fn between_interpolates_fills_and_thrust_linearly() {
    let v = json(&[
        "flight",
        "--beam",
        BAD_BASE,
        "--json",
        "--modes",
        "2",
        "--digits",
        "6",
        "--between",
        "0",
        "120",
        "--steps",
        "4",
    ]);
    let states = v["states"].as_array().unwrap();
    // t = 0, 30, 60, 90 and 120 s, the last twice: burnout and staging
    assert_eq!(states.len(), 6);
    // t = 30 s: between lift-off (900 kN, full) and max-q (940 kN, half)
    assert_eq!(states[1]["t"], "30");
    assert_eq!(states[1]["thrust_n"], "920000");
    assert_eq!(states[1]["fills"][0], "3/4");
    // at t = 120 s both states of that time: burnout, then staging
    assert_eq!(states[4]["name"], "S1 burnout");
    assert_eq!(states[5]["drops"].as_array().unwrap().len(), 4);
    // mass at t = 30: the lift-off mass less a quarter of 40300 kg
    let lift_off_mass = read(BAD_BASE).total_mass_dimensional();
    let m30 = Rational::from(&lift_off_mass - &r(40300, 4));
    assert_eq!(states[1]["mass_kg"], m30.to_string());
    // the load is the file's (its tanks settle at that thrust end)
    common::cli::refused(&["flight", "--beam", BAD_BASE, "--thrust-at", "nose"], "--thrust-at");
    common::cli::refused(&["flight", "--beam", BAD_BASE, "--thrust", "1"], "--thrust");
    // past the profile: one line, exit 2
    let (code, _, err) = amdm(&["flight", "--beam", BAD_BASE, "--between", "0", "400", "--steps", "4"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not inside the profile"), "{err}");
}

#[test]
fn sweep_of_an_si_file_is_drawn_in_newtons_and_hertz() {
    let dir = scratch("flight-sweep");
    let svg = dir.path().join("map.svg");
    let (code, _, err) = amdm(&[
        "sweep",
        "--beam",
        "data/vehicles/two-stage.toml",
        "--thrust-from",
        "0",
        "--thrust-to",
        "1",
        "--steps",
        "2",
        "--modes",
        "2",
        "--digits",
        "6",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("Stability map: two-stage launcher, 30 m, 900 kN at lift-off"),
        "title"
    );
    assert!(text.contains("thrust P [N]") && text.contains("[Hz]"), "axes");
    // λ2 = 1 is P = F λ2 EI_ref/l² = 3 M̄ · 675570000/900 N: the axis reaches it
    let file = read("data/vehicles/two-stage.toml");
    let p = file.thrust_force(&Rational::from(1)).to_f64();
    assert!(p > 1e7 && p < 1e8, "{p}");
}

/// `flight --modal`: each state's modal data set at its own stations. The
/// staging state's, at the IMU (24.6 m on the whole vehicle, 5.6 m above the
/// upper stage's own base), is that of the upper stage's plain file written
/// by hand with the IMU given on the command line: the same enclosures, digit
/// for digit (a second construction of the state's beam); and a station no
/// state has is refused.
#[test]
fn modal_data_of_a_state_are_those_of_its_plain_file() {
    let (code, out, err) = amdm(&[
        "flight",
        "--beam",
        "data/vehicles/two-stage-flight.toml",
        "--modes",
        "2",
        "--digits",
        "8",
        "--modal",
        "--stations",
        "IMU",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("t_s,state,mode,station,side,eta,x_m,f_Hz,")
    );
    let staging: Vec<&str> = lines.filter(|l| l.starts_with("120,staging")).collect();
    assert_eq!(staging.len(), 2, "{out}");
    let (code, plain, err) = amdm(&[
        "modal",
        "--beam",
        "tests/data/two-stage-upper.toml",
        "--modes",
        "2",
        "--digits",
        "8",
        "--station",
        "IMU=5.6",
        "--stations",
        "IMU",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let plain: Vec<&str> = plain.lines().skip(1).collect();
    for (state, row) in staging.iter().zip(&plain) {
        assert_eq!(state.strip_prefix("120,staging (t = 120 s),").unwrap(), *row);
        assert!(row.contains(",IMU,only,") && row.contains(",5.6,"), "{row}");
    }
    let (code, _, err) = amdm(&[
        "flight",
        "--beam",
        "data/vehicles/two-stage-flight.toml",
        "--modal",
        "--stations",
        "gyro",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--stations") && err.contains("gyro"), "{err}");
    // each state's modal data is a proof: a long grid is refused up front
    let (code, _, err) = amdm(&[
        "flight",
        "--beam",
        "data/vehicles/two-stage-flight.toml",
        "--between",
        "0",
        "380",
        "--steps",
        "200",
        "--modal",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--modal") && err.contains("at most 101 states"), "{err}");
}

/// A uniform free–free SI beam (l = 2 m, EI = 8 N·m², ρA = 1 kg/m) flown at
/// 10 N and then 20 N, thrust at the base. By hand (as for `critical --beam`
/// in tests/cli_stability.rs): P = 3 λ2 EI/l² = 6 λ2 N, and Beal's flutter
/// λ2* = 36.5630639862459… (the independent shooting,
/// tests/common/references.rs) gives P_crit = 6 λ2* at both states (the beam
/// is the same) and the margins 6 λ2*/10 and 6 λ2*/20.
const FLOWN: &str = "version = 1\nunits = \"si\"\n[ends]\nleft = \"free\"\nright = \"free\"\n[load]\nlaw = \"inertia-relief\"\nat = \"base\"\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 2\nei = 8\nrho_a = 1\n[[flight]]\nt = 0\nthrust = 10\n[[flight]]\nt = 5\nthrust = 20\n";

#[test]
fn flight_margins_hold_beals_flutter_at_every_state() {
    let dir = scratch("flight-margins");
    let path = dir.path().join("flown.toml");
    std::fs::write(&path, FLOWN).unwrap();
    let file = path.to_str().unwrap();
    let v = json(&[
        "flight",
        "--beam",
        file,
        "--modes",
        "2",
        "--digits",
        "8",
        "--margins",
        "--json",
    ]);
    let reference = common::references::beal_flutter();
    let prec = reference.0.prec();
    let num = |s: &Value| Float::with_val(prec, Float::parse(s.as_str().unwrap_or_else(|| panic!("{s}"))).unwrap());
    let states = v["states"].as_array().unwrap();
    assert_eq!(states.len(), 2);
    for (s, thrust) in states.iter().zip([10u32, 20]) {
        let m = &s["margin"];
        assert_eq!(m["status"], "flutter-proved", "{m}");
        assert_eq!(m["bracket_proved"], true);
        // 6 λ2* (N) and 6 λ2*/P, rounded at the reference's precision inward
        // of nothing: the reference's own bounds times exact integers
        let p = (
            num(&m["critical_thrust_newtons_lower"]),
            num(&m["critical_thrust_newtons_upper"]),
        );
        assert!(
            p.0 <= Float::with_val(prec, &reference.0 * 6u32) && Float::with_val(prec, &reference.1 * 6u32) <= p.1,
            "{m}"
        );
        let r = (num(&m["margin_lower"]), num(&m["margin_upper"]));
        let (lo, hi) = (
            Float::with_val(prec, &reference.0 * 6u32) / thrust,
            Float::with_val(prec, &reference.1 * 6u32) / thrust,
        );
        assert!(r.0 <= lo && hi <= r.1, "{thrust} N: [{}, {}] vs [{lo}, {hi}]", r.0, r.1);
        assert!(Float::with_val(64, &r.1 - &r.0) < 1e-6, "narrow: {m}");
    }
    // a search that stops below λ2* finds nothing: P_crit > 6·30 = 180 N, the
    // margin above 18 and 9, the status says only a lower bound
    let v = json(&[
        "flight",
        "--beam",
        file,
        "--modes",
        "2",
        "--digits",
        "8",
        "--margins",
        "--max-thrust",
        "30",
        "--json",
    ]);
    for (s, bound) in v["states"].as_array().unwrap().iter().zip(["18", "9"]) {
        let m = &s["margin"];
        assert_eq!(m["status"], "none-below-limit", "{m}");
        assert_eq!(m["margin"], Value::Null);
        assert_eq!(
            m["critical_thrust_newtons_lower"]
                .as_str()
                .unwrap()
                .parse::<f64>()
                .unwrap(),
            180.0
        );
        assert_eq!(
            m["margin_lower"].as_str().unwrap().parse::<f64>().unwrap(),
            bound.parse::<f64>().unwrap()
        );
    }
    // the text's column and the CSV's columns
    let (code, out, err) = amdm(&["flight", "--beam", file, "--modes", "2", "--digits", "8", "--margins"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("margins: the first critical thrust of each state's beam"),
        "{out}"
    );
    assert!(
        out.contains("P_crit = 219.37838 N ∈ [219.378383, 219.378384] N, P_crit/P = 21.937838"),
        "{out}"
    );
    let (code, out, err) = amdm(&[
        "flight",
        "--beam",
        file,
        "--modes",
        "2",
        "--digits",
        "8",
        "--margins",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let header = out.lines().next().unwrap();
    assert!(
        header.ends_with(",p_crit_N,p_crit_lower_N,p_crit_upper_N,margin,margin_lower,margin_upper,margin_status"),
        "{header}"
    );
    assert_eq!(
        out.lines().filter(|l| l.ends_with(",flutter-proved")).count(),
        4,
        "{out}"
    );
    // without --margins nothing of it
    let v = json(&["flight", "--beam", file, "--modes", "2", "--digits", "8", "--json"]);
    assert!(v["states"][0].get("margin").is_none());
}

#[test]
fn flight_margins_refuse_too_many_states_before_any_work() {
    let dir = scratch("flight-margins-limit");
    let path = dir.path().join("flown.toml");
    std::fs::write(&path, FLOWN).unwrap();
    let file = path.to_str().unwrap();
    let steps = (amdm::limits::MAX_MARGIN_STATES).to_string();
    let err = refused_in(
        dir.path(),
        &[
            "flight",
            "--beam",
            file,
            "--between",
            "0",
            "5",
            "--steps",
            &steps,
            "--margins",
        ],
        "--margins",
    );
    assert!(
        err.contains(&format!("at most {}", amdm::limits::MAX_MARGIN_STATES)),
        "{err}"
    );
    refused_in(
        dir.path(),
        &["flight", "--beam", file, "--margins", "--max-thrust", "-1"],
        "--max-thrust",
    );
    refused_in(
        dir.path(),
        &["flight", "--beam", file, "--max-thrust", "30"],
        "--margins",
    );
}

/// Past Beal's flutter (P = 240 N, λ2 = 40 > λ2* ≈ 36.563) modes 1–2 of the
/// beam of [`FLOWN`] are a complex pair. `solve` encloses Re Ω and |Im Ω|
/// (docs/method.md §5.12; checked against an independent series root in
/// tests/flutter_pairs.rs); the flight reports them in SI by hand's scale
/// √(EI/(ρA l⁴)) = √(8/16) = 1/√2 per second: Re f = Re Ω/(2π√2) and the
/// growth rate |Im Ω|/√2 in 1/s, each bound holding the scaled solve bound.
#[test]
fn a_flight_states_complex_pair_is_reported_with_its_enclosure_in_si() {
    let dir = scratch("flight-pair");
    let path = dir.path().join("flown.toml");
    std::fs::write(&path, FLOWN.replace("thrust = 20", "thrust = 240")).unwrap();
    let solo = dir.path().join("solo.toml");
    std::fs::write(
        &solo,
        "version = 1\nunits = \"si\"\n[load]\nlaw = \"inertia-relief\"\nat = \"base\"\nnewtons = 240\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 2\nei = 8\nrho_a = 1\n",
    )
    .unwrap();
    let s = json(&[
        "solve",
        "--beam",
        solo.to_str().unwrap(),
        "--modes",
        "3",
        "--digits",
        "8",
        "--json",
    ]);
    let pair = &s["modes"][0];
    assert_eq!(pair["kind"], "complex-pair", "{pair}");
    let prec = 128;
    let num = |v: &Value| Float::with_val(prec, Float::parse(v.as_str().unwrap_or_else(|| panic!("{v}"))).unwrap());
    let root2 = Float::with_val(prec, 2).sqrt();
    let two_pi_root2 = Float::with_val(prec, rug::float::Constant::Pi) * 2u32 * &root2;
    let v = json(&[
        "flight",
        "--beam",
        path.to_str().unwrap(),
        "--modes",
        "3",
        "--digits",
        "8",
        "--json",
    ]);
    let modes = v["states"][1]["modes"].as_array().unwrap();
    for (m, sign) in modes[..2].iter().zip([1i32, -1]) {
        assert_eq!(m["kind"], "complex-pair", "{m}");
        assert_eq!(m["enclosed_by_proof"], true, "{m}");
        let (f_lo, f_hi) = (num(&m["frequency_hz_lower"]), num(&m["frequency_hz_upper"]));
        let (re_lo, re_hi) = (num(&pair["omega_re_lower"]), num(&pair["omega_re_upper"]));
        // the flight's bounds are rounded outward from the same enclosure, so
        // they hold the solve's interval scaled, up to the solve's rounding:
        // the two overlap and both are narrow
        let (a, b) = (
            Float::with_val(prec, &re_lo / &two_pi_root2),
            Float::with_val(prec, &re_hi / &two_pi_root2),
        );
        assert!(f_lo <= b && a <= f_hi, "Re f [{f_lo}, {f_hi}] vs [{a}, {b}]");
        assert!(Float::with_val(prec, &f_hi - &f_lo) < 1e-8, "{m}");
        let (g_lo, g_hi) = (num(&m["growth_rate_per_s_lower"]), num(&m["growth_rate_per_s_upper"]));
        let (ga, gb) = (
            Float::with_val(prec, &num(&pair["growth_rate_lower"]) / &root2) * sign,
            Float::with_val(prec, &num(&pair["growth_rate_upper"]) / &root2) * sign,
        );
        let (ga, gb) = if sign < 0 { (gb, ga) } else { (ga, gb) };
        assert!(g_lo <= gb && ga <= g_hi, "growth [{g_lo}, {g_hi}] vs [{ga}, {gb}]");
        assert!(g_lo < g_hi && Float::with_val(prec, &g_hi - &g_lo) < 1e-8, "{m}");
    }
    // the CSV carries the same bounds
    let (code, out, err) = amdm(&[
        "flight",
        "--beam",
        path.to_str().unwrap(),
        "--modes",
        "3",
        "--digits",
        "8",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let row: Vec<&str> = out
        .lines()
        .find(|l| l.starts_with("5,240,"))
        .unwrap()
        .split(',')
        .collect();
    assert_eq!(row[6], modes[0]["frequency_hz_lower"].as_str().unwrap());
    assert_eq!(row[10], modes[0]["growth_rate_per_s_lower"].as_str().unwrap());
}
