//! Mode shapes (Eq. 38–40): the exported polynomial against the ODE and both
//! end conditions, orthogonality at λ2 = 0, convergence in n, and the uniform
//! beam against its closed-form (cosh/cos) mode shapes.

mod common;
use amdm::boundary::Problem;
use amdm::model::{Taper, ThrustModel};
use amdm::modes::{ModeShape, lambda1_midpoint, solved_modes, sup_difference, weighted_inner_product};
use amdm::roots::precision_for;
use amdm::truncated::Solution;
use common::closed_form::{UniformEnds, uniform_roots};
use common::engine::*;
use rug::{Float, Rational};

const PREC: u32 = 96;

fn shapes(p: &Problem, lambda2: &str, sol: &Solution, count: usize) -> Vec<ModeShape> {
    (1..=count)
        .map(|i| ModeShape::from_solution(p, &q(lambda2), sol, i, None, PREC).unwrap())
        .collect()
}

fn f(x: &str) -> Float {
    Float::with_val(PREC, Float::parse(x).unwrap())
}

/// The exported polynomial meets the end conditions and the ODE. The
/// residual bound is the sum of the absolute values of the residual's exact
/// coefficients, relative to λ1 (the size of the λ1 q φ̄ term).
fn assert_small_residuals(p: &Problem, shape: &ModeShape, tol: &str, what: &str) {
    let r = shape.residuals(p);
    let l1 = Float::with_val(PREC, &shape.lambda1);
    let rel = Float::with_val(PREC, &r.ode / &l1);
    assert!(
        rel < f(tol),
        "{what} mode {}: ODE residual {} (relative {rel})",
        shape.index,
        r.ode
    );
    for v in &r.left {
        // η = 0 holds exactly: the basis of initial data satisfies it over Q.
        assert!(v.is_zero(), "{what} mode {}: left residual {v}", shape.index);
    }
    for v in &r.right {
        assert!(*v < f(tol), "{what} mode {}: right residual {v}", shape.index);
    }
}

#[test]
fn cone_shapes_meet_ode_and_end_conditions() {
    // the paper's rocket, free–free, and a clamped–pinned cone under thrust
    let ff = problem(Taper::Cone, "3/4", "free", "free", ThrustModel::Eq17);
    let sol = solve_auto(&ff, "0", 3, 20);
    for s in shapes(&ff, "0", &sol, 3) {
        assert_small_residuals(&ff, &s, "1e-15", "α = 1/4 free–free");
    }
    let cp = problem(Taper::Cone, "1/2", "clamped", "pinned", ThrustModel::Eq17);
    let sol = solve_auto(&cp, "3/2", 2, 16);
    for s in shapes(&cp, "3/2", &sol, 2) {
        assert_small_residuals(&cp, &s, "1e-12", "α = 1/2 clamped–pinned, λ2 = 3/2");
    }
}

#[test]
fn modes_are_orthogonal_in_the_mass_at_zero_thrust() {
    for (taper, beta, left, right) in [
        (Taper::Cone, "3/4", "free", "free"),
        (Taper::Wedge, "1/2", "clamped", "free"),
    ] {
        let p = problem(taper, beta, left, right, ThrustModel::Eq17);
        let sol = solve_auto(&p, "0", 4, 20);
        let s = shapes(&p, "0", &sol, 4);
        let mass = p.beam.mass().to_vec();
        for i in 0..4 {
            for j in 0..4 {
                let ip = weighted_inner_product(&s[i], &s[j], &mass, PREC);
                if i == j {
                    // normalised in ∫ φ̄² (Eq. 40), not in ∫ q φ̄²: only positive
                    assert!(ip > 0, "{taper:?} ({i},{i}): {ip}");
                } else {
                    assert!(ip.clone().abs() < f("1e-14"), "{taper:?} ({i},{j}): {ip}");
                }
            }
            // Eq. (40) normalisation
            let unit = weighted_inner_product(&s[i], &s[i], &[Rational::from(1)], PREC);
            assert!(Float::with_val(PREC, &unit - 1u32).abs() < f("1e-25"), "{unit}");
        }
    }
}

#[test]
fn shape_converges_in_the_truncation_order() {
    // sup-norm difference of φ̄ at n and 2n, the same λ1
    let p = problem(Taper::Cone, "3/4", "free", "free", ThrustModel::Eq17);
    let sol = solve_auto(&p, "0", 3, 20);
    for m in solved_modes(&sol) {
        let l1 = lambda1_midpoint(&m.bounds);
        let n = m.terms;
        let a = ModeShape::at(&p, &q("0"), &l1, m.index, n, PREC).unwrap();
        let b = ModeShape::at(&p, &q("0"), &l1, m.index, 2 * n, PREC).unwrap();
        let d = sup_difference(&a, &b, 201).unwrap();
        assert!(d < f("1e-18"), "mode {}: |φ[{n}] − φ[{}]| = {d}", m.index, 2 * n);
        // and a much shorter series is visibly different (the test can fail)
        let c = ModeShape::at(&p, &q("0"), &l1, m.index, 40, PREC).unwrap();
        let d40 = sup_difference(&c, &b, 201).unwrap();
        assert!(d40 > f("1e-6"), "mode {}: n = 40 already within {d40}", m.index);
    }
}

/// Closed-form uniform mode shape at η, normalised so that ∫₀¹ φ² = 1 (for
/// these three end pairs the classical form below has unit mean square).
///   clamped–free:    cosh xη − cos xη − σ (sinh xη − sin xη), σ = (cosh x + cos x)/(sinh x + sin x)
///   clamped–clamped: cosh xη − cos xη − σ (sinh xη − sin xη), σ = (cosh x − cos x)/(sinh x − sin x)
///   free–free:       cosh xη + cos xη − σ (sinh xη + sin xη), σ = (cosh x − cos x)/(sinh x − sin x)
fn uniform_shape(ends: UniformEnds, x: &Float, eta: &Rational) -> Float {
    let p = x.prec();
    let (sx, cx) = x.clone().sin_cos(Float::new(p));
    let (shx, chx) = x.clone().sinh_cosh(Float::new(p));
    let xe = Float::with_val(p, x * Float::with_val(p, eta));
    let (s, c) = xe.clone().sin_cos(Float::new(p));
    let (sh, ch) = xe.sinh_cosh(Float::new(p));
    match ends {
        UniformEnds::ClampedFree => {
            let sigma = Float::with_val(p, &chx + &cx) / Float::with_val(p, &shx + &sx);
            Float::with_val(p, &ch - &c) - sigma * Float::with_val(p, &sh - &s)
        }
        UniformEnds::ClampedClamped => {
            let sigma = Float::with_val(p, &chx - &cx) / Float::with_val(p, &shx - &sx);
            Float::with_val(p, &ch - &c) - sigma * Float::with_val(p, &sh - &s)
        }
        UniformEnds::FreeFree => {
            let sigma = Float::with_val(p, &chx - &cx) / Float::with_val(p, &shx - &sx);
            Float::with_val(p, &ch + &c) - sigma * Float::with_val(p, &sh + &s)
        }
        _ => unreachable!(),
    }
}

#[test]
fn uniform_shapes_match_the_closed_form() {
    for (ends, left, right) in [
        (UniformEnds::ClampedFree, "clamped", "free"),
        (UniformEnds::ClampedClamped, "clamped", "clamped"),
        (UniformEnds::FreeFree, "free", "free"),
    ] {
        let p = problem(Taper::Uniform, "0", left, right, ThrustModel::Eq17);
        let sol = solve_auto(&p, "0", 4, 24);
        let xs = uniform_roots(ends, 4, 160);
        for (i, x) in xs.iter().enumerate() {
            let s = ModeShape::from_solution(&p, &q("0"), &sol, i + 1, None, precision_for(24)).unwrap();
            let mut worst = Float::new(64);
            for sample in s.sample(41).unwrap() {
                let exact = uniform_shape(ends, x, &sample.eta);
                let d = Float::with_val(160, &sample.values[0] - &exact).abs();
                if d > worst {
                    worst = Float::with_val(64, &d);
                }
            }
            // both are normalised to ∫φ² = 1 and have the same sign convention
            // (φ''(0) = 2x² > 0 clamped, φ(0) = 2 > 0 free)
            assert!(
                worst < 1e-18,
                "{ends:?} mode {}: sup |amdm − closed form| = {worst}",
                i + 1
            );
        }
    }
}

#[test]
fn mode_index_beyond_the_solution_is_an_error() {
    let p = problem(Taper::Cone, "3/4", "free", "free", ThrustModel::Eq17);
    let sol = solve_auto(&p, "0", 2, 10);
    let e = ModeShape::from_solution(&p, &q("0"), &sol, 3, None, 64).unwrap_err();
    // the library names the mode number in its own terms; the command line
    // prints it as --mode (src/cli/error.rs)
    assert_eq!(e.parameter(), Some(amdm::error::Parameter::Mode), "{e}");
    assert_eq!(
        e.to_string(),
        "mode number: mode 3 was not solved (2 mode(s) available)"
    );
}

/// The sharp tip's bounded closed form at λ1 = k⁴ (tests/common/closed_form.rs,
/// "Tapered beams"): φ(η) = ξ^{-n/2} [I_m(2k) J_n(z) − J_m(2k) I_n(z)],
/// ξ = 1 − η, z = 2k√ξ; with m = n + 2 it is free at η = 0 (the moment row)
/// for every k, with m = n it vanishes there (clamped: the slope row is the
/// eigenvalue condition).
fn sharp_tip_closed_form(n: u32, m: u32, lambda1: &Rational, eta: &Rational) -> Float {
    let p = 192;
    let k = Float::with_val(p, lambda1).sqrt().sqrt();
    let two_k = Float::with_val(p, &k * 2u32);
    let a = common::closed_form::bessel_i(m, &two_k, p);
    let b = Float::with_val(p, &two_k).jn(m as i32);
    let xi = Float::with_val(p, 1 - eta.clone());
    if xi.is_zero() {
        // the limit ξ → 0: J_n(z) ~ I_n(z) ~ (z/2)^n / n! = k^n ξ^{n/2} / n!
        let fact: u32 = (1..=n).product();
        let kn = Float::with_val(p, rug::ops::Pow::pow(&k, n)) / fact;
        return Float::with_val(p, a - b) * kn;
    }
    let z = Float::with_val(p, xi.sqrt_ref()) * &two_k;
    let j = Float::with_val(p, &z).jn(n as i32);
    let i = common::closed_form::bessel_i(n, &z, p);
    let phi = Float::with_val(p, a * j) - Float::with_val(p, b * i);
    phi / Float::with_val(p, rug::ops::Pow::pow(&xi, Float::with_val(p, n) / 2u32))
}

/// The certified shape of mode `mode` of the sharp `taper` (β = 1, free tip)
/// with the base `left`, at λ2 = 0 and 16 digits, with its problem.
fn sharp_tip_shape(taper: Taper, left: &str, mode: usize) -> (Problem, Box<amdm::modes::PiecewiseShape>) {
    use amdm::modes::{CertifiedShape, ShapeRequest, certified_shape};
    let p = problem(taper, "1", left, "free", ThrustModel::Eq17);
    let r = ShapeRequest {
        mode,
        digits: 16,
        terms: None,
        max_terms: 600,
    };
    let CertifiedShape::Piecewise { solved, shape } = certified_shape(&p, &Rational::new(), &r).unwrap() else {
        panic!("{taper:?}: the sharp tip's shape is piecewise");
    };
    assert!(solved.converged, "{taper:?} {left}: mode {mode} certified");
    (p, shape)
}

/// Mode 1 of the free–free sharp cone (n = 2) and wedge (n = 1): the exported
/// two-piece shape (the series from η = 0 on [0, 1/2], the bounded Frobenius
/// series about the tip on [1/2, 1]) is the Bessel closed form at the same λ1,
/// scaled to φ̄(0); its residuals are small and ∫φ̄² = 1.
#[test]
fn sharp_tip_shapes_match_the_bessel_closed_form() {
    for (taper, n) in [(Taper::Cone, 2u32), (Taper::Wedge, 1)] {
        let (p, shape) = sharp_tip_shape(taper, "free", 1);
        assert_eq!(
            shape.pieces.last().unwrap().start,
            1,
            "{taper:?}: the last piece is about the tip"
        );
        let zero = Rational::new();
        let phi0 = shape.values_at(&zero)[0].clone();
        let ref0 = sharp_tip_closed_form(n, n + 2, &shape.lambda1, &zero);
        assert!(phi0 > 0, "{taper:?}: sign convention φ̄(0) > 0");
        for k in 0..=8 {
            let eta = Rational::from((k, 8));
            let got = Float::with_val(PREC, &shape.values_at(&eta)[0] / &phi0);
            let want = Float::with_val(PREC, sharp_tip_closed_form(n, n + 2, &shape.lambda1, &eta) / &ref0);
            let d = Float::with_val(PREC, &got - &want).abs();
            assert!(d < 1e-15, "{taper:?} η = {eta}: {got} vs closed form {want}");
        }
        let res = shape.residuals(&p);
        assert!(res.ode < 1e-20 && res.continuity < 1e-15, "{taper:?}: {res:?}");
        assert!(res.left.iter().all(|v| v.is_zero()), "{taper:?}: {res:?}");
        // ∫φ̄² by Simpson's rule on 2000 intervals
        let m = 2000;
        let mut sum = Float::with_val(PREC, 0);
        for k in 0..=m {
            let w = if k == 0 || k == m {
                1
            } else if k % 2 == 1 {
                4
            } else {
                2
            };
            let v = shape.values_at(&Rational::from((k, m)))[0].clone();
            sum += Float::with_val(PREC, v.square_ref()) * w;
        }
        let integral = sum / (3 * m);
        assert!(
            Float::with_val(PREC, integral - 1u32).abs() < 1e-9,
            "{taper:?}: ∫φ̄² ≠ 1"
        );
    }
}

/// Mode 2 of the clamped–free sharp cone (n = 2) and wedge (n = 1): the
/// exported shape, divided by its value at the tip, is the clamped Bessel
/// combination I_n(2k) J_n(z) − J_n(2k) I_n(z) at the same λ1, divided by its
/// limit at the tip; φ̄ vanishes at the clamped base.
#[test]
fn clamped_sharp_tip_shapes_match_the_bessel_closed_form() {
    for (taper, n) in [(Taper::Cone, 2u32), (Taper::Wedge, 1)] {
        let (_, shape) = sharp_tip_shape(taper, "clamped", 2);
        let one = Rational::from(1);
        let tip = shape.values_at(&one)[0].clone();
        let ref_tip = sharp_tip_closed_form(n, n, &shape.lambda1, &one);
        assert!(shape.values_at(&Rational::new())[0].is_zero(), "{taper:?}: φ̄(0) = 0");
        for k in 0..=8 {
            let eta = Rational::from((k, 8));
            let got = Float::with_val(PREC, &shape.values_at(&eta)[0] / &tip);
            let want = Float::with_val(PREC, sharp_tip_closed_form(n, n, &shape.lambda1, &eta) / &ref_tip);
            let d = Float::with_val(PREC, &got - &want).abs();
            assert!(d < 1e-15, "{taper:?} η = {eta}: {got} vs closed form {want}");
        }
    }
}
