//! Shared helpers for the integration tests: build a problem, solve it.

use amdm::boundary::{EndCondition, Problem};
use amdm::model::{Attachment, Beam, LoadLaw, Segment, Taper, ThrustModel};
use amdm::report::{decimal, midpoint};
use amdm::truncated::{Solution, SolveOptions, solve};
use rug::float::Round;
use rug::{Float, Integer, Rational};

pub fn q(s: &str) -> Rational {
    amdm::exact::parse_rational(s, amdm::error::Parameter::Thrust).unwrap()
}

pub fn problem(taper: Taper, beta: &str, left: &str, right: &str, model: ThrustModel) -> Problem {
    // the paper's load (thrust at the nose), which the published values use
    let beam = Beam::preset(taper, q(beta))
        .unwrap()
        .with_load(LoadLaw::paper())
        .unwrap();
    Problem::new(
        beam,
        model,
        left.parse::<EndCondition>().unwrap(),
        right.parse::<EndCondition>().unwrap(),
    )
}

/// The uniform cantilever (clamped at η = 0) carrying half its mass at the
/// free tip: 1 + cos x cosh x + μ x (cos x sinh x − sin x cosh x) = 0 with
/// μ = 1/2 is its frequency equation.
pub fn tip_mass_cantilever() -> Problem {
    let segment = Segment {
        start: Rational::new(),
        end: Rational::from(1),
        stiffness: vec![Rational::from(1)],
        mass: vec![Rational::from(1)],
        added_mass: Vec::new(),
    };
    let tip = Attachment {
        at: Rational::from(1),
        mass: Rational::from((1, 2)),
        ..Attachment::default()
    };
    let beam = Beam::from_segments(vec![segment], vec![tip], Default::default()).unwrap();
    Problem::new(beam, ThrustModel::Eq17, EndCondition::Clamped, EndCondition::Free)
}

pub fn solve_auto(p: &Problem, lambda2: &str, modes: usize, digits: u32) -> Solution {
    let o = SolveOptions {
        modes,
        digits,
        terms: None,
        lambda1_degree: None,
        max_terms: amdm::limits::MAX_TERMS,
    };
    solve(p, &q(lambda2), &o).unwrap()
}

/// Midpoint of mode i's Ω enclosure.
pub fn omega(s: &Solution, i: usize) -> Float {
    midpoint(&s.modes[i].bounds.omega_lo, &s.modes[i].bounds.omega_hi)
}

/// Ω rounded to `decimals` places after the point, as the paper prints it.
pub fn rounded(x: &Float, decimals: usize) -> String {
    let int_digits = decimal(x, 40, Round::Nearest).split('.').next().unwrap().len();
    decimal(x, (int_digits + decimals) as u32, Round::Nearest)
}

/// |a − b| ≤ rel · |b|.
pub fn close(a: &Float, b: &Float, rel: &str) -> bool {
    let prec = a.prec().max(b.prec());
    let diff = Float::with_val(prec, a - b).abs();
    let tol = Float::with_val(prec, b.abs_ref()) * Float::with_val(prec, Float::parse(rel).unwrap());
    diff <= tol
}

/// Every mode of `s` within `rel` (relative) of the closed-form `exact`, in order.
pub fn assert_modes_match(s: &Solution, exact: &[Float], rel: &str, what: &str) {
    for (i, e) in exact.iter().enumerate() {
        let w = omega(s, i);
        assert!(close(&w, e, rel), "{what} mode {}: amdm {w} vs closed form {e}", i + 1);
    }
}

/// 10^-digits.
pub fn tolerance(digits: u32) -> Rational {
    Rational::from((1, Integer::from(Integer::u_pow_u(10, digits))))
}

/// Every mode certified, its Ω enclosure holding the closed-form value and no
/// wider than 10^-digits relative; a failure prints the certificate's reason.
pub fn assert_encloses(c: &amdm::certify::Certificate, exact: &[Float], digits: u32, what: &str) {
    assert_eq!(
        c.modes.len(),
        exact.len(),
        "{what}: modes found; stopped: {:?}",
        c.stopped
    );
    for (m, e) in c.modes.iter().zip(exact) {
        assert!(m.certified, "{what} mode {}: not certified: {:?}", m.index, m.reason);
        let (lo, hi) = (&m.bounds.omega_lo, &m.bounds.omega_hi);
        assert!(
            lo <= e && e <= hi,
            "{what} mode {}: closed form {e} outside [{lo}, {hi}]",
            m.index
        );
        let width = Float::with_val(hi.prec(), hi - lo).to_rational().unwrap();
        assert!(
            width / e.to_rational().unwrap() <= tolerance(digits),
            "{what} mode {}: enclosure too wide",
            m.index
        );
    }
}
