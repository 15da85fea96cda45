//! The modal data set (docs/method.md §5.11): proved enclosures of the
//! normalised eigenfunction at stations, of the generalised mass and of the
//! participations, each against a reference computed here by another method:
//! the uniform beam's closed-form shapes (cosh/cos, in MPFR), its closed-form
//! generalised mass and effective masses, and a cantilever with a tip mass
//! (its frequency equation solved here, its ∫φ² by Gauss–Legendre in MPFR).

mod common;
use amdm::boundary::{EndCondition, Problem};
use amdm::certify::{
    CertifyOptions, EigenfunctionEnclosure, EigenfunctionRequest, EigenfunctionStop, Enclosure, Normalisation, Side,
    certify, enclose_eigenfunction,
};
use amdm::model::{Attachment, Beam, NamedStation, Segment, Taper, ThrustModel};
use amdm::modes::{LeftEigenvectors, ModalRequest, ModalStop, modal_data};
use common::closed_form::{UniformEnds, bisect, uniform_roots, uniform_shape, uniform_shape_sigma};
use rug::{Float, Rational};

const PREC: u32 = 256;

fn q(s: &str) -> Rational {
    s.parse().unwrap()
}

fn uniform(left: EndCondition, right: EndCondition) -> Problem {
    let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
    Problem::new(beam, ThrustModel::Eq17, left, right)
}

/// `e` holds `x` and is at most `rel` × `scale` wide.
fn assert_holds(e: &Enclosure, x: &Float, scale: &Float, rel: f64, what: &str) {
    assert!(e.lo <= *x && *x <= e.hi, "{what}: {x} outside [{}, {}]", e.lo, e.hi);
    let w = e.width();
    let limit = Float::with_val(64, &*scale.as_abs()) * rel;
    assert!(w <= limit, "{what}: width {w} above {limit}");
}

fn request(stations: &[&str], normalisation: Normalisation) -> ModalRequest {
    ModalRequest {
        stations: stations.iter().map(|s| NamedStation::new(*s, q(s))).collect(),
        normalisation,
        digits: 20,
    }
}

fn data(set: &amdm::modes::ModalSet, i: usize) -> &EigenfunctionEnclosure {
    set.modes[i].data.as_ref().expect("proved modal data")
}

/// The free–free and clamped–free uniform beams: w, w', w'', w''' at six
/// stations against the closed-form shapes, normalised at the nose; the
/// generalised mass against its closed form 1/4 (∫φ² = φ(1)²/4 for every
/// elastic mode of both, from the Rayleigh identity for these ends); the
/// effective mass in translation against 0 (free–free: the elastic modes are
/// orthogonal to the rigid translation) and 4σ²/x² (clamped–free,
/// ∫φ = 2σ/x), each to 20 digits.
#[test]
fn uniform_beams_match_their_closed_form_shapes_and_masses() {
    let digits = 20;
    let rel = 1e-18;
    let stations = ["0", "1/10", "1/4", "1/2", "4/5", "1"];
    for (free_base, ends) in [(true, UniformEnds::FreeFree), (false, UniformEnds::ClampedFree)] {
        let left = if free_base {
            EndCondition::Free
        } else {
            EndCondition::Clamped
        };
        let p = uniform(left, EndCondition::Free);
        let o = CertifyOptions {
            modes: 4,
            digits,
            ..CertifyOptions::default()
        };
        let cert = certify(&p, &Rational::new(), &o).unwrap();
        let set = modal_data(&p, &Rational::new(), &cert, &request(&stations, Normalisation::Nose));
        assert_eq!(set.left, LeftEigenvectors::EqualToRight);
        let roots = uniform_roots(ends, 4, PREC);
        for (i, x) in roots.iter().enumerate() {
            let d = data(&set, i);
            let sigma = uniform_shape_sigma(free_base, x);
            let nose = uniform_shape(free_base, x, &sigma, &Float::with_val(PREC, 1))[0].clone();
            for (st, s) in d.stations.iter().zip(&stations) {
                assert_eq!(st.side, Side::Only);
                let eta = Float::with_val(PREC, &q(s));
                let exact = uniform_shape(free_base, x, &sigma, &eta);
                for (k, (exact_k, enclosed)) in exact.iter().zip(&st.values).enumerate() {
                    let value = Float::with_val(PREC, exact_k / &nose);
                    let scale = Float::with_val(PREC, rug::ops::Pow::pow(x, k as u32)) * 2u32;
                    assert_holds(
                        enclosed,
                        &value,
                        &scale,
                        rel,
                        &format!("{ends:?} mode {} w^({k})({s})", i + 1),
                    );
                }
                // p = 1: the moment is w''; no thrust: the shear is w'''
                assert_eq!(st.moment, st.values[2]);
            }
            let one = Float::with_val(PREC, 1);
            assert_holds(&d.generalised_mass, &Float::with_val(PREC, 0.25), &one, rel, "M = 1/4");
            let effective = if free_base {
                Float::new(PREC)
            } else {
                Float::with_val(PREC, &sigma * &sigma) * 4u32 / Float::with_val(PREC, x * x)
            };
            assert_holds(&d.effective_mass_translation, &effective, &one, rel, "effective mass");
            if free_base {
                // orthogonal to the rigid rotation too
                assert_holds(&d.effective_mass_rotation, &Float::new(PREC), &one, rel, "rotation");
            }
        }
    }
}

/// The cantilever's first effective-mass fraction is the textbook 0.6131.
#[test]
fn cantilever_first_mode_carries_sixty_one_percent_of_the_mass() {
    let p = uniform(EndCondition::Clamped, EndCondition::Free);
    let o = CertifyOptions {
        modes: 1,
        digits: 12,
        ..CertifyOptions::default()
    };
    let cert = certify(&p, &Rational::new(), &o).unwrap();
    let set = modal_data(&p, &Rational::new(), &cert, &request(&["1"], Normalisation::Mass));
    let d = data(&set, 0);
    assert!(d.effective_mass_translation.lo > 0.6130 && d.effective_mass_translation.hi < 0.6132);
    // mass-normalised: M = 1, and w(1) > 0 by the sign rule
    assert!(d.generalised_mass.contains(&Rational::from(1)));
    assert!(d.stations[0].values[0].lo > 0);
}

/// ∫_0^1 f by Gauss–Legendre on `panels` panels of 8 nodes, in MPFR (the
/// nodes by Newton on P_8 from Chebyshev guesses).
fn gauss_legendre<F: Fn(&Float) -> Float>(f: F, panels: u32) -> Float {
    let n = 8usize;
    let pi = Float::with_val(PREC, rug::float::Constant::Pi);
    let mut nodes = Vec::new();
    for k in 1..=n {
        let mut x = Float::with_val(PREC, &pi * (4 * k as u32 - 1)) / (4 * n as u32 + 2);
        x = x.cos();
        let mut dp = Float::new(PREC);
        for _ in 0..100 {
            let (mut p0, mut p1) = (Float::with_val(PREC, 1), x.clone());
            for j in 2..=n {
                let p2 = (Float::with_val(PREC, &x * &p1) * (2 * j as u32 - 1)
                    - Float::with_val(PREC, &p0 * (j as u32 - 1)))
                    / j as u32;
                p0 = p1;
                p1 = p2;
            }
            dp = Float::with_val(PREC, &x * &p1) - &p0;
            dp = Float::with_val(PREC, &dp * n as u32) / (Float::with_val(PREC, &x * &x) - 1u32);
            x -= Float::with_val(PREC, &p1 / &dp);
        }
        let w = Float::with_val(PREC, 2u32)
            / ((Float::with_val(PREC, 1) - Float::with_val(PREC, &x * &x)) * Float::with_val(PREC, &dp * &dp));
        nodes.push((x, w));
    }
    let mut total = Float::new(PREC);
    let h = Float::with_val(PREC, 1) / panels;
    for k in 0..panels {
        let a = Float::with_val(PREC, &h * k);
        for (x, w) in &nodes {
            let t = Float::with_val(
                PREC,
                &a + Float::with_val(PREC, &h * (Float::with_val(PREC, x + 1u32) / 2u32)),
            );
            total += Float::with_val(PREC, w * &f(&t)) * &h / 2u32;
        }
    }
    total
}

/// A uniform cantilever with a tip mass μ = 1/2 (a beam with a point mass at
/// η = 1): the shape is the cantilever's with σ from φ''(1) = 0 and x from
/// 1 + cos x cosh x + μ x (cos x sinh x − sin x cosh x) = 0 (solved here by
/// bisection); the generalised mass normalised at the tip is
/// (∫φ² + μ φ(1)²)/φ(1)², ∫φ² by Gauss–Legendre.
#[test]
fn cantilever_with_tip_mass_has_the_generalised_mass_of_its_closed_form() {
    let mu = Float::with_val(PREC, 0.5);
    let p = common::engine::tip_mass_cantilever();
    let o = CertifyOptions {
        modes: 2,
        digits: 16,
        ..CertifyOptions::default()
    };
    let cert = certify(&p, &Rational::new(), &o).unwrap();
    let set = modal_data(
        &p,
        &Rational::new(),
        &cert,
        &request(&["1/2", "1"], Normalisation::Nose),
    );
    let g = |x: &Float| {
        let (ch, sh) = (Float::with_val(PREC, x.cosh_ref()), Float::with_val(PREC, x.sinh_ref()));
        let (s, c) = x.clone().sin_cos(Float::new(PREC));
        let a = Float::with_val(PREC, &c * &ch) + 1u32;
        let b = Float::with_val(PREC, &c * &sh) - Float::with_val(PREC, &s * &ch);
        (a + Float::with_val(PREC, &mu * x) * b) / &ch
    };
    let brackets = [(1.0, 2.0), (3.0, 5.0)];
    for (i, (a, b)) in brackets.iter().enumerate() {
        let x = bisect(g, &Float::with_val(PREC, *a), &Float::with_val(PREC, *b), PREC - 8);
        let sigma = uniform_shape_sigma(false, &x);
        let tip_value = uniform_shape(false, &x, &sigma, &Float::with_val(PREC, 1))[0].clone();
        let integral = gauss_legendre(|t| uniform_shape(false, &x, &sigma, t)[0].clone().square(), 64);
        let expected = (integral / Float::with_val(PREC, &tip_value * &tip_value)) + &mu;
        let d = data(&set, i);
        let one = Float::with_val(PREC, 1);
        assert_holds(
            &d.generalised_mass,
            &expected,
            &one,
            1e-14,
            &format!("tip mass, mode {}", i + 1),
        );
        let half = uniform_shape(false, &x, &sigma, &Float::with_val(PREC, 0.5))[0].clone() / &tip_value;
        assert_holds(&d.stations[0].values[0], &half, &one, 1e-14, "w(1/2)");
        // the tip station carries the mass: its values are the beam's own
        assert_eq!(d.stations[1].side, Side::Only);
    }
}

/// A point mass inside the beam makes w''' jump: the station is reported on
/// both sides, and the jump of the shear is the mass's inertia force
/// λ1 m w (docs/method.md §7).
#[test]
fn an_interior_mass_reports_both_sides_and_its_shear_jump() {
    let segment = Segment {
        start: Rational::new(),
        end: Rational::from(1),
        stiffness: vec![Rational::from(1)],
        mass: vec![Rational::from(1)],
        added_mass: Vec::new(),
    };
    let mass = Attachment {
        at: q("1/2"),
        mass: Rational::from(1),
        ..Attachment::default()
    };
    let beam = Beam::from_segments(vec![segment], vec![mass], Default::default()).unwrap();
    let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
    let o = CertifyOptions {
        modes: 1,
        digits: 16,
        ..CertifyOptions::default()
    };
    let cert = certify(&p, &Rational::new(), &o).unwrap();
    let set = modal_data(&p, &Rational::new(), &cert, &request(&["1/2"], Normalisation::Nose));
    let d = data(&set, 0);
    assert_eq!(d.stations.len(), 2);
    assert_eq!((d.stations[0].side, d.stations[1].side), (Side::Aft, Side::Fore));
    // w and w' are continuous; the shear jumps by −λ1 m w (S⁺ − S⁻)
    let lambda = Float::with_val(PREC, &cert.modes[0].bounds.lambda1_lo);
    let w = d.stations[0].values[0].midpoint();
    let jump = Float::with_val(PREC, &d.stations[1].shear.midpoint() - &d.stations[0].shear.midpoint());
    let expected = Float::with_val(PREC, &lambda * &w);
    let gap = Float::with_val(PREC, &*jump.as_abs() - &*expected.as_abs());
    let rel = Float::with_val(64, &*gap.as_abs()) / Float::with_val(64, &*expected.as_abs());
    assert!(rel < 1e-12, "shear jump {jump} against λ1 m w = {expected}");
    // the mode is symmetric about the mass: w(1/2) has the sign opposite to the ends'
    assert!(d.stations[0].values[0].hi < 0);
}

/// What cannot be proved is refused with its reason: a normalisation at a
/// node of the mode (η = 1/2 of the antisymmetric free–free mode 2), a
/// station outside the beam, an eigenvalue that is not certified.
#[test]
fn unprovable_normalisations_are_refused_with_the_reason() {
    let p = uniform(EndCondition::Free, EndCondition::Free);
    let o = CertifyOptions {
        modes: 2,
        digits: 12,
        ..CertifyOptions::default()
    };
    let cert = certify(&p, &Rational::new(), &o).unwrap();
    let set = modal_data(
        &p,
        &Rational::new(),
        &cert,
        &request(&["0"], Normalisation::Station(q("1/2"))),
    );
    assert!(set.modes[0].data.is_ok(), "the symmetric mode 1 has no node at 1/2");
    assert_eq!(
        set.modes[1].data.as_ref().unwrap_err(),
        &ModalStop::Proof(EigenfunctionStop::NormaliserNotProvedNonzero { at: Some(q("1/2")) })
    );
    let b = &cert.modes[0].bounds;
    let (lo, hi) = (b.lambda1_lo.to_rational().unwrap(), b.lambda1_hi.to_rational().unwrap());
    let outside = EigenfunctionRequest {
        stations: vec![q("3/2")],
        normalisation: Normalisation::Nose,
        precision: 96,
        max_terms: 400,
        left: false,
    };
    assert_eq!(
        enclose_eigenfunction(&p, &Rational::new(), [&lo, &hi], &outside).unwrap_err(),
        EigenfunctionStop::StationOutsideBeam(q("3/2"))
    );
    // a disc of λ1 holding the eigenvalues 1 and 2 has no rank-one end matrix:
    // a bracket of two eigenvalues is refused, not averaged
    let wide = EigenfunctionRequest {
        stations: vec![q("1")],
        normalisation: Normalisation::Nose,
        precision: 96,
        max_terms: 400,
        left: false,
    };
    let hi2 = cert.modes[1].bounds.lambda1_hi.to_rational().unwrap();
    assert_eq!(
        enclose_eigenfunction(&p, &Rational::new(), [&lo, &hi2], &wide).unwrap_err(),
        EigenfunctionStop::EndRowsNotProvedNonzero
    );
}

/// With no thrust the vehicle's problem is self-adjoint, and every elastic
/// mode of a free–free vehicle is mass-orthogonal to the rigid translation
/// and rotation, point masses and inertias included: both effective masses
/// are proved to hold 0 (an invariant that fails if a point mass, an inertia
/// or a propellant step were left out of the integrals).
#[test]
fn free_free_vehicle_without_thrust_has_no_effective_mass() {
    let text = std::fs::read_to_string("data/vehicles/two-stage.toml").unwrap();
    let text = text.replace("newtons = 900e3", "");
    let file = amdm::vehicle::VehicleFile::parse(&text, amdm::vehicle::Format::Toml).unwrap();
    let p = Problem::new(
        file.beam().clone(),
        ThrustModel::Eq17,
        EndCondition::Free,
        EndCondition::Free,
    );
    let o = CertifyOptions {
        modes: 3,
        digits: 14,
        ..CertifyOptions::default()
    };
    let cert = certify(&p, &Rational::new(), &o).unwrap();
    let request = ModalRequest {
        stations: file.stations().to_vec(),
        normalisation: Normalisation::Nose,
        digits: 14,
    };
    let set = modal_data(&p, &Rational::new(), &cert, &request);
    assert_eq!(set.left, LeftEigenvectors::EqualToRight);
    for (i, m) in set.modes.iter().enumerate() {
        let d = m.data.as_ref().unwrap();
        let zero = Float::new(64);
        for (e, what) in [
            (&d.effective_mass_translation, "translation"),
            (&d.effective_mass_rotation, "rotation"),
        ] {
            assert!(
                e.lo <= zero && zero <= e.hi,
                "mode {} {what}: [{}, {}]",
                i + 1,
                e.lo,
                e.hi
            );
            assert!(e.width() < 1e-20, "mode {} {what} too wide: {}", i + 1, e.width());
        }
        assert!(
            d.generalised_mass.lo > 0.01,
            "mode {}: M = {}",
            i + 1,
            d.generalised_mass.lo
        );
    }
}

mod cli {
    use super::common::cli::{amdm, refused};

    #[test]
    fn bad_stations_and_normalisations_are_one_line_and_exit_2() {
        refused(&["modal", "--normalise", "station:zz"], "--normalise");
        refused(&["modal", "--normalise", "wobble"], "--normalise");
        // every grid point of an SI file's CSV is a proof: refused up front above the limit
        refused(
            &[
                "mode",
                "--beam",
                "data/vehicles/two-stage.toml",
                "--mode",
                "1",
                "--export",
                "csv",
                "--samples",
                "1002",
            ],
            "--samples",
        );
        refused(
            &[
                "mode",
                "--beam",
                "data/vehicles/two-stage.toml",
                "--mode",
                "1",
                "--export",
                "csv",
                "--samples",
                "1001",
                "--digits",
                "21",
            ],
            "--samples",
        );
        refused(&["modal", "--stations", "foo"], "--stations");
        refused(&["modal", "--station", "x=2"], "--station");
        refused(&["modal", "--station", "x"], "--station");
        refused(&["modal", "--station", "a=1/2", "--station", "a=1/3"], "--station");
        // a node of mode 2 at the middle of the free–free uniform beam
        let e = refused(
            &[
                "modal",
                "--taper",
                "uniform",
                "--modes",
                "2",
                "--station",
                "mid=1/2",
                "--normalise",
                "station:mid",
            ],
            "--normalise",
        );
        assert!(e.contains("mode 2"), "{e}");
    }

    /// The mode figure of an SI file is in metres and hertz, titled with the
    /// vehicle's name, its stations marked.
    #[test]
    fn mode_figure_of_an_si_file_is_in_metres_and_hertz_with_its_stations() {
        let (code, out, err) = amdm(&[
            "mode",
            "--beam",
            "data/vehicles/two-stage.toml",
            "--mode",
            "1",
            "--export",
            "svg",
        ]);
        assert_eq!(code, 0, "{err}");
        for text in [
            "Mode 1 of two-stage launcher",
            "f = 2.62959 Hz",
            "x [m] from the base",
            "1/m²",
            "IMU",
            "payload and adapter",
        ] {
            assert!(out.contains(text), "{text} missing");
        }
    }

    #[test]
    fn csv_and_json_carry_si_columns_and_bounds() {
        let (code, out, err) = amdm(&[
            "modal",
            "--beam",
            "data/vehicles/two-stage.toml",
            "--modes",
            "2",
            "--digits",
            "8",
            "--csv",
            "--stations",
            "IMU,nose",
        ]);
        assert_eq!(code, 0, "{err}");
        let lines: Vec<&str> = out.lines().collect();
        assert!(lines[0].starts_with("mode,station,side,eta,x_m,f_Hz,f_lower_Hz,f_upper_Hz,generalised_mass_kg,w,"));
        assert!(lines[0].ends_with("shear_N,shear_N_lower,shear_N_upper"));
        assert_eq!(lines.len(), 1 + 2 * 2);
        assert!(lines[1].starts_with("1,IMU,only,0.82,24.6,2.6295911,"), "{}", lines[1]);
        let (code, out, err) = amdm(&[
            "modal",
            "--beam",
            "data/vehicles/two-stage.toml",
            "--modes",
            "1",
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let m = &v["modal"]["modes"][0];
        assert_eq!(m["certified"], true);
        let lo: f64 = m["si"]["generalised_mass_kg"]["lower"]
            .as_str()
            .unwrap()
            .parse()
            .unwrap();
        let hi: f64 = m["si"]["generalised_mass_kg"]["upper"]
            .as_str()
            .unwrap()
            .parse()
            .unwrap();
        // the table's M = 3028.5326 kg, as the JSON's bounds
        assert!((lo - 3028.5326).abs() < 1e-4 && lo < hi && hi - lo < 1e-8, "{lo} {hi}");
        let names: Vec<&str> = m["stations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["names"][0].as_str().unwrap())
            .collect();
        assert!(names.contains(&"IMU") && names.first() == Some(&"base") && names.last() == Some(&"nose"));
    }
}

mod left {
    use super::*;
    use amdm::model::{LoadLaw, ThrustAt};

    fn beck(extra: Vec<Attachment>) -> Problem {
        let segment = Segment {
            start: Rational::new(),
            end: Rational::from(1),
            stiffness: vec![Rational::from(1)],
            mass: vec![Rational::from(1)],
            added_mass: Vec::new(),
        };
        let load = LoadLaw::EndForce {
            at: ThrustAt::Nose,
            follower: true,
        };
        let beam = Beam::from_segments(vec![segment], extra, load).unwrap();
        Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free)
    }

    /// y(η) = A (cosh aη − cos bη) + B (sinh aη − (a/b) sin bη) with its first
    /// three derivatives: the solutions of y'''' + P y'' = λ y with
    /// y(0) = y'(0) = 0, a² = (√(P² + 4λ) − P)/2, b² = (√(P² + 4λ) + P)/2.
    fn column(a: &Float, b: &Float, coeff: [&Float; 2], eta: &Float) -> [Float; 4] {
        let (ta, tb) = (Float::with_val(PREC, a * eta), Float::with_val(PREC, b * eta));
        let (ch, sh) = (
            Float::with_val(PREC, ta.cosh_ref()),
            Float::with_val(PREC, ta.sinh_ref()),
        );
        let (s, c) = tb.clone().sin_cos(Float::new(PREC));
        let ab = Float::with_val(PREC, a / b);
        std::array::from_fn(|k| {
            let ak = Float::with_val(PREC, rug::ops::Pow::pow(a, k as u32));
            let bk = Float::with_val(PREC, rug::ops::Pow::pow(b, k as u32));
            let hyp = |even: bool| if even { ch.clone() } else { sh.clone() };
            // d^k cos = b^k cos(bη + kπ/2), d^k sin = b^k sin(bη + kπ/2)
            let (cosk, sink) = match k % 4 {
                0 => (c.clone(), s.clone()),
                1 => (Float::with_val(PREC, -&s), c.clone()),
                2 => (Float::with_val(PREC, -&c), Float::with_val(PREC, -&s)),
                _ => (s.clone(), Float::with_val(PREC, -&c)),
            };
            let first = Float::with_val(PREC, &ak * &hyp(k % 2 == 0)) - Float::with_val(PREC, &bk * &cosk);
            let second = Float::with_val(PREC, &ak * &hyp(k % 2 == 1)) - Float::with_val(PREC, &ab * &bk) * &sink;
            Float::with_val(PREC, coeff[0] * &first) + Float::with_val(PREC, coeff[1] * &second)
        })
    }

    /// The closed-form eigenfunction of Beck's column at λ with end rows
    /// r0(y(1)) = r1(y(1)) = 0 (two linear forms of (y, y', y'', y''')),
    /// normalised at the tip.
    fn closed(p: &Float, lambda: &Float, rows: [[Float; 4]; 2], eta: &Float) -> [Float; 4] {
        let root = Float::with_val(
            PREC,
            Float::with_val(PREC, p * p) + Float::with_val(PREC, lambda * 4u32),
        )
        .sqrt();
        let a = Float::with_val(PREC, Float::with_val(PREC, &root - p) / 2u32).sqrt();
        let b = Float::with_val(PREC, Float::with_val(PREC, &root + p) / 2u32).sqrt();
        let one = Float::with_val(PREC, 1);
        let zero = Float::new(PREC);
        let at_tip = |co: [&Float; 2]| column(&a, &b, co, &one);
        let (ya, yb) = (at_tip([&one, &zero]), at_tip([&zero, &one]));
        let dot = |r: &[Float; 4], y: &[Float; 4]| {
            r.iter()
                .zip(y)
                .fold(Float::new(PREC), |s, (x, v)| s + Float::with_val(PREC, x * v))
        };
        // A r0(ya) + B r0(yb) = 0 → (A, B) = (r0(yb), −r0(ya))
        let (ca, cb) = (dot(&rows[0], &yb), Float::with_val(PREC, -dot(&rows[0], &ya)));
        let y = column(&a, &b, [&ca, &cb], eta);
        let tip = column(&a, &b, [&ca, &cb], &one)[0].clone();
        y.map(|v| v / &tip)
    }

    fn rows(p: &Float, adjoint: bool) -> [[Float; 4]; 2] {
        let z = || Float::new(PREC);
        let one = || Float::with_val(PREC, 1);
        if adjoint {
            // ψ″(1) + P ψ(1) = 0 and ψ‴(1) + P ψ′(1) = 0
            [[p.clone(), z(), one(), z()], [z(), p.clone(), z(), one()]]
        } else {
            // the follower force: φ″(1) = φ‴(1) = 0
            [[z(), z(), one(), z()], [z(), z(), z(), one()]]
        }
    }

    /// Beck's column under the follower load P = 5: the right eigenfunction
    /// obeys φ″(1) = φ‴(1) = 0, the left (adjoint) one ψ″(1) + Pψ(1) = 0 and
    /// ψ‴(1) + Pψ′(1) = 0 (Green's identity, docs/method.md §5.11); both closed
    /// forms are built here and are checked to be bi-orthogonal by
    /// Gauss–Legendre, ∫ ψ_1 φ_2 = ∫ ψ_2 φ_1 = 0, before the engine's
    /// enclosures of ψ and of ⟨ψ, φ⟩ are checked against them.
    #[test]
    fn becks_column_left_eigenfunctions_match_the_closed_form() {
        let p_value = Float::with_val(PREC, 5);
        let problem = beck(Vec::new());
        let o = CertifyOptions {
            modes: 2,
            digits: 20,
            ..CertifyOptions::default()
        };
        let cert = certify(&problem, &q("5"), &o).unwrap();
        let set = modal_data(
            &problem,
            &q("5"),
            &cert,
            &request(&["0", "1/3", "1/2", "1"], Normalisation::Nose),
        );
        assert_eq!(set.left, LeftEigenvectors::Enclosed);
        let lambdas: Vec<Float> = cert.modes[..2]
            .iter()
            .map(|m| Float::with_val(PREC, &m.bounds.lambda1_lo + &m.bounds.lambda1_hi) / 2u32)
            .collect();
        let shape = |i: usize, adjoint: bool, t: &Float| closed(&p_value, &lambdas[i], rows(&p_value, adjoint), t);
        let product = |i: usize, j: usize| {
            gauss_legendre(
                |t| Float::with_val(PREC, &shape(i, true, t)[0] * &shape(j, false, t)[0]),
                32,
            )
        };
        let diagonal = [product(0, 0), product(1, 1)];
        for (i, j) in [(0, 1), (1, 0)] {
            let off = product(i, j);
            assert!(
                Float::with_val(64, off.abs_ref()) < 1e-30,
                "the closed forms' ⟨ψ_{}, φ_{}⟩ = {off}",
                i + 1,
                j + 1
            );
        }
        for (i, m) in set.modes.iter().enumerate() {
            let d = m.data.as_ref().unwrap();
            let left = d.left.as_ref().expect("the left eigenfunction under a follower load");
            let one = Float::with_val(PREC, 1);
            assert_holds(&left.biorthogonal_mass, &diagonal[i], &one, 1e-17, "⟨ψ, φ⟩");
            for st in &left.stations {
                let t = Float::with_val(PREC, &st.at);
                let exact = shape(i, true, &t);
                for (k, (e, x)) in st.values.iter().zip(&exact).enumerate() {
                    let scale = Float::with_val(PREC, 25u32.pow(k as u32));
                    assert_holds(e, x, &scale, 1e-16, &format!("mode {} ψ^({k})({})", i + 1, st.at));
                }
            }
            for st in &d.stations {
                let t = Float::with_val(PREC, &st.at);
                let exact = shape(i, false, &t);
                let scale = Float::with_val(PREC, 1);
                assert_holds(
                    &st.values[0],
                    &exact[0],
                    &scale,
                    1e-16,
                    &format!("mode {} φ({})", i + 1, st.at),
                );
            }
        }
    }

    /// With no thrust the adjoint problem is the problem itself: asked for,
    /// the left eigenfunction's enclosures hold the right one's values.
    #[test]
    fn without_thrust_the_left_eigenfunction_is_the_right_one() {
        let problem = uniform(EndCondition::Clamped, EndCondition::Free);
        let o = CertifyOptions {
            modes: 1,
            digits: 16,
            ..CertifyOptions::default()
        };
        let cert = certify(&problem, &Rational::new(), &o).unwrap();
        let b = &cert.modes[0].bounds;
        let (lo, hi) = (b.lambda1_lo.to_rational().unwrap(), b.lambda1_hi.to_rational().unwrap());
        let r = EigenfunctionRequest {
            stations: vec![q("1/4"), q("1")],
            normalisation: Normalisation::Nose,
            precision: 128,
            max_terms: 400,
            left: true,
        };
        let e = enclose_eigenfunction(&problem, &Rational::new(), [&lo, &hi], &r).unwrap();
        let left = e.left.unwrap();
        for (l, w) in left.stations.iter().zip(&e.stations) {
            for (a, b) in l.values.iter().zip(&w.values) {
                assert!(a.lo <= b.hi && b.lo <= a.hi, "ψ {a:?} and φ {b:?} at {}", l.at);
            }
        }
        assert!(
            left.biorthogonal_mass.lo <= e.generalised_mass.hi && e.generalised_mass.lo <= left.biorthogonal_mass.hi
        );
    }

    /// Bi-orthogonality with point masses under a follower load:
    /// ⟨ψ_1, φ_2⟩ = ∫ ψ_1 φ_2 + m ψ_1 φ_2 + J ψ_1′ φ_2′ (the mass m = 1/2 with
    /// J = 1/100 at η = 1/2) integrated here by Simpson's rule on the engine's
    /// station values (h = 1/100, the mass on a node), against the diagonal.
    #[test]
    fn left_and_right_eigenfunctions_are_biorthogonal_with_point_masses() {
        let mass = Attachment {
            at: q("1/2"),
            mass: q("1/2"),
            rotary_inertia: q("1/100"),
            ..Attachment::default()
        };
        let problem = beck(vec![mass]);
        let o = CertifyOptions {
            modes: 2,
            digits: 16,
            ..CertifyOptions::default()
        };
        let cert = certify(&problem, &q("4"), &o).unwrap();
        let grid: Vec<String> = (0..=100).map(|k| format!("{k}/100")).collect();
        let names: Vec<&str> = grid.iter().map(String::as_str).collect();
        let set = modal_data(&problem, &q("4"), &cert, &request(&names, Normalisation::Nose));
        let value = |e: &Enclosure| e.midpoint().to_f64();
        // one value per grid point (the mass's two sides agree in ψ, ψ′, φ, φ′)
        let samples = |st: &[amdm::certify::StationEnclosure], d: usize| -> Vec<f64> {
            let mut out: Vec<f64> = Vec::new();
            let mut last = None;
            for s in st {
                if last.as_ref() != Some(&s.at) {
                    out.push(value(&s.values[d]));
                    last = Some(s.at.clone());
                }
            }
            out
        };
        let inner = |i: usize, j: usize| -> f64 {
            let psi = set.modes[i].data.as_ref().unwrap().left.as_ref().unwrap();
            let phi = set.modes[j].data.as_ref().unwrap();
            let (u, w) = (samples(&psi.stations, 0), samples(&phi.stations, 0));
            assert_eq!(u.len(), 101);
            let simpson: f64 = (0..=100)
                .map(|k| {
                    let c = if k == 0 || k == 100 {
                        1.0
                    } else if k % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    c * u[k] * w[k]
                })
                .sum::<f64>()
                / 300.0;
            let (du, dw) = (samples(&psi.stations, 1), samples(&phi.stations, 1));
            simpson + 0.5 * u[50] * w[50] + 0.01 * du[50] * dw[50]
        };
        let scale = inner(0, 0).abs().min(inner(1, 1).abs());
        for (i, j) in [(0, 1), (1, 0)] {
            let off = inner(i, j);
            assert!(
                off.abs() < 1e-6 * scale,
                "⟨ψ_{}, φ_{}⟩ = {off} against {scale}",
                i + 1,
                j + 1
            );
        }
        // the engine's own ⟨ψ_i, φ_i⟩ agrees with the quadrature's
        for i in 0..2 {
            let own = set.modes[i]
                .data
                .as_ref()
                .unwrap()
                .left
                .as_ref()
                .unwrap()
                .biorthogonal_mass
                .midpoint()
                .to_f64();
            assert!(
                (own - inner(i, i)).abs() < 1e-6 * scale,
                "mode {}: {own} against {}",
                i + 1,
                inner(i, i)
            );
        }
    }
}

/// `mode --export csv` of an SI vehicle file carries, at every grid point,
/// the proved enclosures of w (= 1 at the nose), dw/dx, d²w/dx², EI w″ and
/// the shear EI w‴ in SI: here a uniform free–free steel-like bar written as
/// an SI file (l = 2 m, EI = 8·10⁶ N·m², ρA = 4 kg/m, no thrust), against the
/// closed-form shape of its second mode scaled by hand to metres.
#[test]
fn mode_csv_of_an_si_file_holds_the_closed_form_in_si() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bar.toml");
    std::fs::write(
        &path,
        "version = 1\nunits = \"si\"\n[[segment]]\nshape = \"uniform\"\nfrom = 0\nto = 2\nei = 8e6\nrho_a = 4\n",
    )
    .unwrap();
    let (code, out, err) = common::cli::amdm(&[
        "mode",
        "--beam",
        path.to_str().unwrap(),
        "--mode",
        "2",
        "--export",
        "csv",
        "--samples",
        "5",
        "--digits",
        "12",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap_or_else(|| panic!("{name}"));
    let x = &uniform_roots(UniformEnds::FreeFree, 2, PREC)[1];
    let sigma = uniform_shape_sigma(true, x);
    let nose = uniform_shape(true, x, &sigma, &Float::with_val(PREC, 1));
    let (l, ei) = (Float::with_val(PREC, 2), Float::with_val(PREC, 8e6));
    let mut rows = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        let eta: Float = Float::with_val(PREC, Float::parse(f[col("eta")]).unwrap());
        let shape = uniform_shape(true, x, &sigma, &eta);
        let w = |k: usize| Float::with_val(PREC, &shape[k] / &nose[0]);
        let l2 = Float::with_val(PREC, &l * &l);
        let l3 = Float::with_val(PREC, &l2 * &l);
        // each with its unit scale (a value of 0 is checked against it)
        let expected = [
            ("w", w(0), Float::with_val(64, 1)),
            ("dw_dx", w(1) / &l, Float::with_val(64, 1 / &l)),
            ("d2w_dx2", w(2) / &l2, Float::with_val(64, 1 / &l2)),
            ("moment_Nm", w(2) * &ei / &l2, Float::with_val(64, &ei / &l2)),
            ("shear_N", w(3) * &ei / &l3, Float::with_val(64, &ei / &l3)),
        ];
        let x_m: f64 = f[col("x_m")].parse().unwrap();
        assert!((x_m - 2.0 * eta.to_f64()).abs() < 1e-15, "{line}");
        for (name, v, unit) in expected {
            let get = |c: &str| Float::with_val(PREC, Float::parse(f[col(c)]).unwrap());
            let (lo, hi) = (get(&format!("{name}_lower")), get(&format!("{name}_upper")));
            assert!(lo <= v && v <= hi, "{name} at η = {eta}: {v} outside [{lo}, {hi}]");
            let scale = Float::with_val(64, &*v.as_abs()).max(&unit);
            assert!(
                Float::with_val(64, &hi - &lo) < scale * 1e-9,
                "{name} at η = {eta}: [{lo}, {hi}] too wide"
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 5);
}
