//! Sprung attachments (docs/method.md §7.6): a mass on a spring and a body on
//! a rotational spring at a station of the uniform beam, certified against
//! references computed here: the closed-form transfer matrices of the
//! uniform beam (φ'''' = λ1 φ) with the attachment eliminated into its
//! dynamic stiffness (a rank-one term over q(λ1) = k − λ1 m or k_r − λ1 J_p,
//! multiplied by q once), bisected in MPFR.  That route is not the engine's
//! (a bordered determinant with the attachment's own unknown, continued by
//! Taylor models), so agreement checks the derivation as well as the code.

mod common;

use amdm::boundary::{EndCondition, Problem};
use amdm::certify::{Certificate, CertifyOptions, certify};
use amdm::model::{Attachment, Beam, LoadLaw, Segment, SprungAttachment, SprungKind, ThrustModel};
use common::cli::{amdm, refused};
use common::closed_form::scan_roots;
use common::engine::assert_encloses;
use rug::Float;
use rug::Rational;

const PREC: u32 = 256;

fn f(x: f64) -> Float {
    Float::with_val(PREC, x)
}

fn fq(x: &Rational) -> Float {
    Float::with_val(PREC, x)
}

fn r(s: &str) -> Rational {
    amdm::exact::parse_rational(s, amdm::error::Parameter::Thrust).unwrap()
}

/// What sits at a station in the reference, in the units of the beam.
#[derive(Clone)]
enum Part {
    /// A rigid body: mass m, first moment m c about the station, inertia J
    /// about the station: [S] = λ1 (m φ + m c φ′), [M] = −λ1 (m c φ + J φ′).
    Rigid { m: Rational, mc: Rational, j: Rational },
    /// A mass m on a spring k: [S] = λ1 m k φ/(k − λ1 m).
    Spring { m: Rational, k: Rational },
    /// A body on a rotational spring k_r at its pivot, cg offset c, J_cg.
    Pivot {
        m: Rational,
        kr: Rational,
        c: Rational,
        jcg: Rational,
    },
}

/// The state (φ, φ′, φ″, φ‴) carried over a length h of the uniform beam.
fn carry(state: &[Float; 4], lambda: &Float, h: &Float) -> [Float; 4] {
    let b = Float::with_val(PREC, lambda.root_ref(4));
    let x = Float::with_val(PREC, &b * h);
    let (ch, sh, c, s) = (
        Float::with_val(PREC, x.cosh_ref()),
        Float::with_val(PREC, x.sinh_ref()),
        Float::with_val(PREC, x.cos_ref()),
        Float::with_val(PREC, x.sin_ref()),
    );
    let b2 = Float::with_val(PREC, b.square_ref());
    let b3 = Float::with_val(PREC, &b2 * &b);
    let bs = Float::with_val(PREC, &ch + &c) / 2u32;
    let bt = Float::with_val(PREC, &sh + &s) / Float::with_val(PREC, &b * 2u32);
    let bu = Float::with_val(PREC, &ch - &c) / Float::with_val(PREC, &b2 * 2u32);
    let bv = Float::with_val(PREC, &sh - &s) / Float::with_val(PREC, &b3 * 2u32);
    let l = lambda;
    let [p0, p1, p2, p3] = state;
    let lv = Float::with_val(PREC, l * &bv);
    let lu = Float::with_val(PREC, l * &bu);
    let lt = Float::with_val(PREC, l * &bt);
    let sum = |terms: [(&Float, &Float); 4]| -> Float {
        let mut acc = Float::new(PREC);
        for (a, b) in terms {
            acc += Float::with_val(PREC, a * b);
        }
        acc
    };
    [
        sum([(&bs, p0), (&bt, p1), (&bu, p2), (&bv, p3)]),
        sum([(&lv, p0), (&bs, p1), (&bt, p2), (&bu, p3)]),
        sum([(&lu, p0), (&lv, p1), (&bs, p2), (&bt, p3)]),
        sum([(&lt, p0), (&lu, p1), (&lv, p2), (&bs, p3)]),
    ]
}

/// q(λ1) of a part (1 for a rigid one) and its jump: Q_w and Q_w′ (the
/// force and moment it puts on the beam) from (φ, φ′), times q.
fn part_jump(part: &Part, lambda: &Float, state: &[Float; 4]) -> (Float, [Float; 2]) {
    let l = lambda;
    let (w, dw) = (&state[0], &state[1]);
    match part {
        Part::Rigid { m, mc, j } => {
            let qw = Float::with_val(PREC, l * (fq(m) * w + fq(mc) * dw));
            let qm = Float::with_val(PREC, l * (fq(mc) * w + fq(j) * dw));
            (f(1.0), [qw, qm])
        }
        Part::Spring { m, k } => {
            // z = k w/(k − λ1 m): Q_w = k (z − w) = λ1 m k w/q
            let q = Float::with_val(PREC, fq(k) - Float::with_val(PREC, l * fq(m)));
            let qw = Float::with_val(PREC, l * fq(m) * fq(k) * w);
            (q, [qw, f(0.0)])
        }
        Part::Pivot { m, kr, c, jcg } => {
            // θ = (k_r w′ + λ1 m c w)/q, q = k_r − λ1 J_p: the rank-one part
            // g gᵀ/q with g = (λ1 m c, k_r) beside λ1 diag(m, 0) − diag(0, k_r)
            let jp = Rational::from(c.square_ref()) * m + jcg;
            let q = Float::with_val(PREC, fq(kr) - Float::with_val(PREC, l * fq(&jp)));
            let mc = Float::with_val(PREC, l * fq(&Rational::from(m * c)));
            let g_dot = Float::with_val(PREC, &mc * w) + Float::with_val(PREC, fq(kr) * dw);
            let qw = Float::with_val(PREC, l * fq(m) * w) * &q + Float::with_val(PREC, &mc * &g_dot);
            let qm = Float::with_val(PREC, fq(kr) * &g_dot) - Float::with_val(PREC, fq(kr) * dw) * &q;
            (q, [qw, qm])
        }
    }
}

/// q·D(λ1) of the uniform beam with `parts` at their stations: the 2×2
/// determinant of the far end's rows on the two basis solutions, each jump
/// taken at the common q of its station (an entire function).
fn reference_det(lambda: &Float, parts: &[(Rational, Part)], left: &str, right: &str) -> Float {
    let basis: [[f64; 4]; 2] = match left {
        "free" => [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]],
        _ => [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
    };
    let mut stations: Vec<Rational> = parts.iter().map(|(a, _)| a.clone()).collect();
    stations.sort();
    stations.dedup();
    let mut states: Vec<[Float; 4]> = basis.iter().map(|b| b.map(f)).collect();
    let mut scale = f(1.0);
    let mut at = Rational::new();
    for s in &stations {
        let h = fq(&Rational::from(s - &at));
        states = states.iter().map(|st| carry(st, lambda, &h)).collect();
        at = s.clone();
        // every part here: ψ⁺ = ψ⁻ + (its jump)/q, the eliminated
        // coordinates' dynamic stiffness (rational in λ1)
        let here: Vec<&Part> = parts.iter().filter(|(a, _)| a == s).map(|(_, p)| p).collect();
        states = states
            .iter()
            .map(|st| {
                let mut out = st.clone();
                for p in &here {
                    let (q, [qw, qm]) = part_jump(p, lambda, st);
                    // p = 1: φ‴ += Q_w, φ″ −= Q_w′
                    out[3] += Float::with_val(PREC, &qw / &q);
                    out[2] -= Float::with_val(PREC, &qm / &q);
                }
                out
            })
            .collect();
        for p in &here {
            scale *= part_jump(p, lambda, &states[0]).0;
        }
    }
    let h = fq(&(Rational::from(1) - &at));
    states = states.iter().map(|st| carry(st, lambda, &h)).collect();
    let rows: [usize; 2] = if right == "free" { [2, 3] } else { [0, 1] };
    let a = Float::with_val(PREC, &states[0][rows[0]] * &states[1][rows[1]]);
    let b = Float::with_val(PREC, &states[1][rows[0]] * &states[0][rows[1]]);
    // the 2×2 determinant is affine in each 1/q (each jump is of rank one
    // in its pole part), so one factor q per attachment makes it entire; q
    // on both columns would add a spurious root at every pole
    (a - b) * scale
}

/// The first `count` positive Ω = √λ1 where the reference changes sign,
/// scanned in Ω from `start` by `step` and bisected.
fn reference_omegas(parts: &[(Rational, Part)], left: &str, right: &str, count: usize, start: f64) -> Vec<Float> {
    let d = |omega: &Float| reference_det(&Float::with_val(PREC, omega.square_ref()), parts, left, right);
    scan_roots(d, start, 0.005, 400.0, count, PREC)
}

fn options(modes: usize, digits: u32) -> CertifyOptions {
    CertifyOptions {
        modes,
        digits,
        ..Default::default()
    }
}

fn uniform(left: EndCondition, right: EndCondition, rigid: Vec<Attachment>, sprung: Vec<SprungAttachment>) -> Problem {
    let seg = Segment {
        start: Rational::new(),
        end: Rational::from(1),
        stiffness: vec![Rational::from(1)],
        mass: vec![Rational::from(1)],
        added_mass: vec![],
    };
    let beam = Beam::from_segments(vec![seg], rigid, LoadLaw::default())
        .unwrap()
        .with_sprung(sprung)
        .unwrap();
    Problem::new(beam, ThrustModel::Eq17, left, right)
}

fn free_free(rigid: Vec<Attachment>, sprung: Vec<SprungAttachment>) -> Problem {
    uniform(EndCondition::Free, EndCondition::Free, rigid, sprung)
}

fn run(p: &Problem, modes: usize, digits: u32) -> Certificate {
    certify(p, &Rational::new(), &options(modes, digits)).unwrap()
}

fn mass_on_spring(at: &str, m: &str, k: &str) -> SprungAttachment {
    SprungAttachment {
        at: r(at),
        mass: r(m),
        kind: SprungKind::Translational { k: r(k) },
    }
}

fn spring_part(at: &str, m: &str, k: &str) -> (Rational, Part) {
    (r(at), Part::Spring { m: r(m), k: r(k) })
}

#[test]
fn a_sprung_mass_at_the_free_end_matches_the_closed_form() {
    let p = free_free(vec![], vec![mass_on_spring("1", "1/5", "100")]);
    let exact = reference_omegas(&[spring_part("1", "1/5", "100")], "free", "free", 5, 0.5);
    assert_encloses(&run(&p, 5, 12), &exact, 12, "end mass on k = 100");
}

#[test]
fn a_sprung_mass_inside_matches_the_closed_form() {
    let p = free_free(vec![], vec![mass_on_spring("3/10", "1/2", "400")]);
    let exact = reference_omegas(&[spring_part("3/10", "1/2", "400")], "free", "free", 5, 0.5);
    assert_encloses(&run(&p, 5, 12), &exact, 12, "interior mass on k = 400");
}

#[test]
fn two_sprung_masses_and_a_rigid_one_match_the_closed_form() {
    let rigid = vec![Attachment {
        at: r("3/5"),
        mass: r("1/4"),
        ..Attachment::default()
    }];
    let p = free_free(
        rigid,
        vec![mass_on_spring("3/5", "1/10", "50"), mass_on_spring("1/5", "1/3", "900")],
    );
    let parts = [
        (
            r("3/5"),
            Part::Rigid {
                m: r("1/4"),
                mc: r("0"),
                j: r("0"),
            },
        ),
        spring_part("3/5", "1/10", "50"),
        spring_part("1/5", "1/3", "900"),
    ];
    let exact = reference_omegas(&parts, "free", "free", 6, 0.5);
    assert_encloses(&run(&p, 6, 10), &exact, 10, "two sprung masses");
}

#[test]
fn a_stiff_spring_approaches_the_rigid_point_mass() {
    // λ1 m/k ≈ 10⁻⁶ at the modes asked: each moves by about that much
    let stiff = run(&free_free(vec![], vec![mass_on_spring("1", "1/2", "100000000")]), 3, 12);
    let rigid_mass = vec![Attachment {
        at: r("1"),
        mass: r("1/2"),
        ..Attachment::default()
    }];
    let rigid = run(&free_free(rigid_mass, vec![]), 3, 12);
    for (a, b) in stiff.modes.iter().zip(&rigid.modes) {
        let (x, y) = (a.bounds.omega_lo.to_f64(), b.bounds.omega_lo.to_f64());
        let rel = (x - y).abs() / y;
        assert!(rel < 1e-4 && rel > 1e-9, "mode {}: sprung {x}, rigid {y}", a.index);
        // softer than the rigid mass: the spring only lowers the frequencies
        assert!(x < y, "mode {}: sprung {x} above rigid {y}", a.index);
    }
}

#[test]
fn a_soft_spring_leaves_the_bare_beam_and_a_free_mass() {
    // k → 0: the mass hangs free; its own mode goes to λ1 = k (1/m + 1/m_eff)
    // with m_eff = 1/4 the free–free beam's rigid mass at its end
    // (1/(1/M + (l/2)²/I), M = 1, I = 1/12), and the beam's modes are bare
    let k: f64 = 1e-4;
    let c = run(&free_free(vec![], vec![mass_on_spring("1", "1/2", "1/10000")]), 3, 10);
    let first = c.modes[0].bounds.omega_lo.to_f64();
    let predicted = (k * (2.0 + 4.0)).sqrt();
    assert!(((first - predicted) / predicted).abs() < 1e-3, "{first} vs {predicted}");
    let bare = reference_omegas(&[], "free", "free", 2, 0.5);
    for (m, e) in c.modes[1..].iter().zip(&bare) {
        let rel = (m.bounds.omega_lo.to_f64() - e.to_f64()).abs() / e.to_f64();
        assert!(rel < 1e-4, "mode {}: {} vs bare {e}", m.index, m.bounds.omega_lo);
    }
}

#[test]
fn a_pivoting_body_matches_the_closed_form() {
    let body = SprungAttachment {
        at: r("1/10"),
        mass: r("3/10"),
        kind: SprungKind::Pivoting {
            kr: r("20"),
            cg_offset: r("-1/20"),
            inertia_cg: r("1/1000"),
        },
    };
    let part = (
        r("1/10"),
        Part::Pivot {
            m: r("3/10"),
            kr: r("20"),
            c: r("-1/20"),
            jcg: r("1/1000"),
        },
    );
    let exact = reference_omegas(&[part], "free", "free", 5, 0.5);
    assert_encloses(
        &run(&free_free(vec![], vec![body]), 5, 12),
        &exact,
        12,
        "engine on its gimbal",
    );
}

#[test]
fn a_stiff_pivot_is_the_rigid_body_with_its_first_moment() {
    // k_r → ∞: θ = φ′, the body is rigid at the station with mass m, first
    // moment m c and inertia J_p = J_cg + m c² about the station; with c = 0
    // that is the point mass with rotary_inertia J_cg
    let body = |c: &str| SprungAttachment {
        at: r("1"),
        mass: r("1/5"),
        kind: SprungKind::Pivoting {
            kr: r("1000000000"),
            cg_offset: r(c),
            inertia_cg: r("1/500"),
        },
    };
    let on_axis = run(&free_free(vec![], vec![body("0")]), 3, 12);
    let point = vec![Attachment {
        at: r("1"),
        mass: r("1/5"),
        rotary_inertia: r("1/500"),
        ..Attachment::default()
    }];
    let rigid = run(&free_free(point, vec![]), 3, 12);
    for (a, b) in on_axis.modes.iter().zip(&rigid.modes) {
        let (x, y) = (a.bounds.omega_lo.to_f64(), b.bounds.omega_lo.to_f64());
        assert!((x - y).abs() / y < 1e-5, "mode {}: pivot {x}, point mass {y}", a.index);
    }
    // off the axis (cg 1/10 aft of a pivot at the nose... here the body
    // hangs inside the beam's span): the rigid limit has the coupling m c
    let rigid_body = (
        r("1"),
        Part::Rigid {
            m: r("1/5"),
            mc: r("1/5") * r("-1/10"),
            j: r("1/500") + r("1/5") * r("1/100"),
        },
    );
    let exact = reference_omegas(&[rigid_body], "free", "free", 3, 0.5);
    let off_axis = run(&free_free(vec![], vec![body("-1/10")]), 3, 12);
    for (m, e) in off_axis.modes.iter().zip(&exact) {
        let rel = (m.bounds.omega_lo.to_f64() - e.to_f64()).abs() / e.to_f64();
        assert!(rel < 1e-5, "mode {}: {} vs rigid body {e}", m.index, m.bounds.omega_lo);
    }
    // and not the point mass with J_p alone: the first moment m c matters
    let jp_alone = vec![Attachment {
        at: r("1"),
        mass: r("1/5"),
        rotary_inertia: r("1/500") + r("1/5") * r("1/100"),
        ..Attachment::default()
    }];
    let without = run(&free_free(jp_alone, vec![]), 3, 12);
    let gap = (without.modes[0].bounds.omega_lo.to_f64() - off_axis.modes[0].bounds.omega_lo.to_f64()).abs();
    assert!(gap > 1e-3, "the first moment m c changed nothing: {gap}");
}

#[test]
fn the_attachments_own_mode_at_a_clamped_station_is_counted_once() {
    // at the clamp φ = φ′ = 0: the mass's own mode λ1 = k/m = 100 is an
    // eigenvalue of the coupled system, the pole of the eliminated jump; it
    // must appear once between the cantilever's first two modes
    let p = uniform(
        EndCondition::Clamped,
        EndCondition::Free,
        vec![],
        vec![mass_on_spring("0", "1/4", "25")],
    );
    let c = run(&p, 3, 15);
    let cantilever = reference_omegas(&[], "clamped", "free", 2, 0.5);
    let exact = vec![cantilever[0].clone(), f(10.0), cantilever[1].clone()];
    assert_encloses(&c, &exact, 15, "clamped-end sprung mass");
}

#[test]
fn a_sprung_mass_at_a_node_tuned_to_that_mode_keeps_every_eigenvalue() {
    // η = 1/2 is a node of every antisymmetric free–free mode; tuning k/m to
    // the first (Ω ≈ 61.67, λ1 ≈ 3803.54) puts the eliminated jump's pole on
    // a genuine eigenvalue, which the bordered determinant keeps simple and
    // the count keeps in its place
    let bare = reference_omegas(&[], "free", "free", 2, 0.5);
    let lambda2 = Float::with_val(PREC, bare[1].square_ref());
    let tuned = Rational::from_f64(lambda2.to_f64()).unwrap() / 10u32;
    let k = tuned.to_string();
    let sprung = mass_on_spring("1/2", "1/10", &k);
    let exact = reference_omegas(&[spring_part("1/2", "1/10", &k)], "free", "free", 5, 0.5);
    let c = run(&free_free(vec![], vec![sprung]), 5, 10);
    assert_encloses(&c, &exact, 10, "mass at the node, tuned");
    // the antisymmetric mode is untouched: the bare beam's second mode
    let hit = exact
        .iter()
        .filter(|e| (e.to_f64() - bare[1].to_f64()).abs() < 1e-9)
        .count();
    assert_eq!(hit, 1, "{exact:?} vs {}", bare[1]);
}

// --- vehicle files and the command line ---

fn scratch_file(name: &str, attachment: &str) -> (tempfile::TempDir, String) {
    let dir = common::cli::scratch(name);
    let path = dir.path().join("v.toml");
    let text = format!(
        "version = 1\nunits = \"nondimensional\"\n[ends]\nleft = \"free\"\nright = \"free\"\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 1\nei = 1\nrho_a = 1\n[[attachment]]\n{attachment}"
    );
    std::fs::write(&path, text).unwrap();
    let p = path.to_string_lossy().into_owned();
    (dir, p)
}

#[test]
fn a_file_s_sprung_mass_is_the_library_s() {
    let (_d, path) = scratch_file("sprung-solve", "at = 1\nmass = 0.2\nspring_kt = 100\n");
    let (code, out, err) = amdm(&["solve", "--beam", &path, "--modes", "3", "--digits", "10"]);
    assert_eq!(code, 0, "{err}");
    let exact = reference_omegas(&[spring_part("1", "1/5", "100")], "free", "free", 3, 0.5);
    for e in &exact {
        let shown = format!("{:.6}", e.to_f64());
        assert!(out.contains(&shown[..shown.len() - 1]), "{shown} not in {out}");
    }
    assert!(out.contains("certified"), "{out}");
}

#[test]
fn bad_sprung_attachments_are_refused_naming_the_field() {
    let cases = [
        ("at = 0.5\nmass = 1\ncg_offset = 0.1\n", "attachment[1].pivot_kr"),
        ("at = 0.5\nmass = 1\ninertia_cg = 0.1\n", "attachment[1].pivot_kr"),
        ("at = 0.5\nspring_kt = 10\n", "attachment[1].mass"),
        ("at = 0.5\nmass = -1\nspring_kt = 10\n", "attachment[1].mass"),
        ("at = 0.5\nmass = 0\nspring_kt = 10\n", "attachment[1].mass"),
        ("at = 0.5\nmass = 1\nspring_kt = -10\n", "attachment[1].spring_kt"),
        ("at = 0.5\nmass = 1\nspring_kt = 0\n", "attachment[1].spring_kt"),
        ("at = 0.5\nmass = 1\npivot_kr = -3\n", "attachment[1].pivot_kr"),
        (
            "at = 0.5\nmass = 1\npivot_kr = 3\ninertia_cg = -1\n",
            "attachment[1].inertia_cg",
        ),
        (
            "at = 0.1\nmass = 1\npivot_kr = 3\ncg_offset = -0.2\n",
            "attachment[1].cg_offset",
        ),
        (
            "at = 0.9\nmass = 1\npivot_kr = 3\ncg_offset = 0.2\n",
            "attachment[1].cg_offset",
        ),
        (
            "at = 0.5\nmass = 1\nspring_kt = 3\npivot_kr = 3\n",
            "attachment[1].pivot_kr",
        ),
        ("at = 0.5\nmass = 1\nspring_kt = 3\nkt = 3\n", "attachment[1].kt"),
        (
            "at = 0.5\nmass = 1\nspring_kt = 3\ncg_offset = 0.1\n",
            "attachment[1].cg_offset",
        ),
    ];
    for (i, (att, field)) in cases.iter().enumerate() {
        let (_d, path) = scratch_file(&format!("sprung-bad-{i}"), att);
        refused(&["solve", "--beam", &path], field);
    }
}

#[test]
fn paths_without_the_attachments_unknowns_refuse_them() {
    let (_d, path) = scratch_file("sprung-refuse", "at = 1\nmass = 0.2\nspring_kt = 100\n");
    for args in [
        vec!["mode", "--beam", &path, "--mode", "1"],
        vec!["modal", "--beam", &path, "--modes", "2"],
        vec!["solve", "--beam", &path, "--thrust", "1"],
        vec![
            "sweep",
            "--beam",
            &path,
            "--thrust-from",
            "0",
            "--thrust-to",
            "1",
            "--steps",
            "2",
        ],
        vec!["critical", "--beam", &path],
    ] {
        refused(&args, "sprung attachment");
    }
    // the plain series never covered a beam with stations
    refused(&["solve", "--beam", &path, "--uncertified"], "certified path");
    refused(&["determinant", "--beam", &path, "--terms", "20"], "certified path");
}

// Axial motion (docs/method.md §8.5): the uniform bar p u″ + λ1 u = 0 (EA = p,
// ρA = 1), carried by its closed-form transfer matrix, with the sprung mass
// eliminated into its dynamic stiffness −λ1 m k/(k − λ1 m) and the pole
// cleared by one factor q = k − λ1 m.

/// (u, u′) carried over a length h of the uniform bar of wave number `omega`
/// (√(λ1/p)).
fn carry_bar([u, du]: [Float; 2], omega: &Float, h: &Float) -> [Float; 2] {
    let x = Float::with_val(PREC, omega * h);
    let (c, s) = (Float::with_val(PREC, x.cos_ref()), Float::with_val(PREC, x.sin_ref()));
    let v = Float::with_val(PREC, &u * &c) + Float::with_val(PREC, &du * &s) / omega;
    let dv = Float::with_val(PREC, &du * &c) - Float::with_val(PREC, &u * &s) * omega;
    [v, dv]
}

/// q·u′(1) of the free–free bar of stiffness `p` with sprung masses (at, m,
/// k), from u = 1, u′ = 0 at η = 0: zero exactly at the coupled system's
/// eigenvalues λ1 = Ω².
fn bar_reference_det(omega: &Float, p: &Rational, parts: &[(Rational, Rational, Rational)]) -> Float {
    let lambda = Float::with_val(PREC, omega.square_ref());
    let p = fq(p);
    let wave = Float::with_val(PREC, omega / Float::with_val(PREC, p.sqrt_ref()));
    let omega = &wave;
    let mut state = [f(1.0), f(0.0)];
    let mut at = Rational::new();
    for (x, m, k) in parts {
        state = carry_bar(state, omega, &fq(&Rational::from(x - &at)));
        at = x.clone();
        let (m, k) = (fq(m), fq(k));
        let q = Float::with_val(PREC, &k - Float::with_val(PREC, &lambda * &m));
        // q u′⁺ = q u′⁻ − λ1 m k u/p: the state times q, entire in λ1
        let [u, du] = state;
        let lmk = Float::with_val(PREC, &lambda * &m) * &k / &p;
        let du = Float::with_val(PREC, &du * &q) - Float::with_val(PREC, &lmk * &u);
        state = [Float::with_val(PREC, &u * &q), du];
    }
    let [_, du] = carry_bar(state, omega, &fq(&(1 - at)));
    // u′(1) = 0 at the free end; divide the rigid root's Ω out
    du / omega
}

fn bar_reference_omegas(p: &Rational, parts: &[(Rational, Rational, Rational)], count: usize) -> Vec<Float> {
    scan_roots(
        |omega: &Float| bar_reference_det(omega, p, parts),
        0.01,
        0.001,
        100.0,
        count,
        PREC,
    )
}

fn axial_bar(p: &Rational, sprung: Vec<SprungAttachment>) -> Problem {
    let seg = Segment {
        start: Rational::new(),
        end: Rational::from(1),
        stiffness: vec![p.clone()],
        mass: vec![Rational::from(1)],
        added_mass: vec![],
    };
    let beam = Beam::from_segments(vec![seg], vec![], LoadLaw::default())
        .unwrap()
        .for_motion(amdm::model::Motion::Axial)
        .unwrap()
        .with_sprung(sprung)
        .unwrap();
    Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free)
}

#[test]
fn an_axially_sprung_mass_matches_the_bars_transfer_matrices() {
    let q3 = |a: &str, m: &str, k: &str| (r(a), r(m), r(k));
    // a stiffness p ≠ 1 makes the unit z's start −k/p⁺ differ from −k·p⁺
    for (stiffness, parts) in [
        ("1", vec![q3("1", "1/5", "30")]),
        ("1", vec![q3("1/2", "1/2", "7")]),
        ("1", vec![q3("1/3", "1/4", "12"), q3("1", "1/10", "200")]),
        ("4", vec![q3("1/3", "1/4", "12"), q3("1", "1/10", "200")]),
    ] {
        let stiffness = r(stiffness);
        let sprung = parts.iter().map(|(a, m, k)| SprungAttachment {
            at: a.clone(),
            mass: m.clone(),
            kind: SprungKind::Translational { k: k.clone() },
        });
        let p = axial_bar(&stiffness, sprung.collect());
        let exact = bar_reference_omegas(&stiffness, &parts, 4);
        assert_encloses(&run(&p, 4, 14), &exact, 14, "axial bar with sprung masses");
    }
}

#[test]
fn a_stiff_axial_spring_approaches_the_rigid_tip_mass() {
    // tan Ω = −m Ω, the free–free bar with a rigid tip mass m = 1/5 (its
    // first root in (π/2, π)); with k = 10^8 the sprung mass's own mode is
    // near Ω = √(k/m) and the first mode within about m Ω²/k of the rigid one
    let p = axial_bar(&Rational::from(1), vec![mass_on_spring("1", "1/5", "100000000")]);
    let g = |x: &Float| Float::with_val(PREC, x.tan_ref()) + Float::with_val(PREC, x * 0.2f64);
    let (mut a, mut b) = (f(1.6), f(3.1));
    for _ in 0..200 {
        let mid = Float::with_val(PREC, &a + &b) / 2u32;
        if g(&mid).is_sign_negative() == g(&a).is_sign_negative() {
            a = mid;
        } else {
            b = mid;
        }
    }
    let c = run(&p, 1, 12);
    let m = &c.modes[0];
    assert!(m.certified, "{:?}", m.reason);
    let gap = Float::with_val(PREC, &m.bounds.omega_lo - &a).abs();
    assert!(gap < 1e-6, "rigid tip mass {a}, sprung {}", m.bounds.omega_lo);
}

#[test]
fn a_files_sprung_mass_rides_its_axial_spring_or_its_station() {
    let seg = "ea = 1\n";
    let file = |name: &str, att: &str| {
        let dir = common::cli::scratch(name);
        let path = dir.path().join("v.toml");
        let text = format!(
            "version = 1\nunits = \"nondimensional\"\n[ends]\nleft = \"free\"\nright = \"free\"\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 1\nei = 1\nrho_a = 1\n{seg}[[attachment]]\n{att}"
        );
        std::fs::write(&path, text).unwrap();
        let p = path.to_string_lossy().into_owned();
        (dir, p)
    };
    let solve = |path: &str| {
        let (code, out, err) = amdm(&[
            "solve", "--beam", path, "--motion", "axial", "--modes", "3", "--digits", "10",
        ]);
        assert_eq!(code, 0, "{err}");
        out
    };
    let (_a, sprung) = file("axial-sprung", "at = 1\nmass = 0.2\nspring_kt = 100\nspring_ka = 30\n");
    let out = solve(&sprung);
    for e in bar_reference_omegas(&Rational::from(1), &[(r("1"), r("1/5"), r("30"))], 3) {
        let shown = format!("{:.6}", e.to_f64());
        assert!(out.contains(&shown[..shown.len() - 1]), "{shown} not in {out}");
    }
    // without spring_ka the mass moves axially with its station: the rigid
    // tip mass, as a plain attachment's mass
    let (_b, riding) = file("axial-riding", "at = 1\nmass = 0.2\nspring_kt = 100\n");
    let (_c, plain) = file("axial-plain", "at = 1\nmass = 0.2\n");
    let table = |s: &str| {
        s.lines()
            .filter(|l| l.contains("certified"))
            .map(str::to_owned)
            .collect::<Vec<_>>()
    };
    assert_eq!(table(&solve(&riding)), table(&solve(&plain)));
    // spring_ka alone, or not positive, is refused naming it
    let (_d, alone) = file("axial-alone", "at = 1\nmass = 0.2\nspring_ka = 30\n");
    refused(&["solve", "--beam", &alone], "attachment[1].spring_ka");
    let (_e, negative) = file(
        "axial-negative",
        "at = 1\nmass = 0.2\nspring_kt = 100\nspring_ka = -3\n",
    );
    refused(&["solve", "--beam", &negative], "attachment[1].spring_ka");
    // a body on its pivot has no axial own coordinate: it rides its pivot
    let (_f, body) = file("axial-body", "at = 1\nmass = 0.2\npivot_kr = 100\n");
    assert_eq!(table(&solve(&body)), table(&solve(&plain)));
}
