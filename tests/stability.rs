//! Critical thrust and sweep against the literature (Beal, to 0.5 %) and
//! against each other. The comparisons of one route with another (the
//! discriminant and the root count, the scan and the discriminant, sweep and
//! solve) are consistency checks: they share the model, the recurrence and
//! the end rows, so they cannot see an error in those (tests/spectrum.rs and
//! tests/common hold the references computed outside the engine).

mod common;

use amdm::model::{Taper, ThrustModel};
use amdm::stability::critical::{
    CriticalKind, CriticalOptions, CriticalRoute, critical_by_root_count, first_critical_by_discriminant,
};
use amdm::stability::sweep::{ModeKind, SweepOptions, point};
use common::engine::{problem, q, solve_auto};
use common::references;
use rug::{Float, Rational};

fn uniform(model: ThrustModel) -> amdm::boundary::Problem {
    problem(Taper::Uniform, "0", "free", "free", model)
}

fn opts(digits: u32) -> CriticalOptions {
    CriticalOptions {
        digits,
        max_thrust: Rational::from(100),
        modes: 3,
        max_terms: Some(600),
        route: CriticalRoute::Discriminant,
        prove_first: false,
    }
}

fn mid(lo: &Rational, hi: &Rational) -> Float {
    Float::with_val(256, &Rational::from(lo + hi)) / 2u32
}

#[test]
fn beal_flutter_of_the_uniform_free_free_beam_and_the_consistency_of_two_routes() {
    let p = uniform(ThrustModel::Eq17);
    let c = first_critical_by_discriminant(&p, &opts(12))
        .unwrap()
        .expect("a critical thrust below 100");
    assert_eq!(c.kind, CriticalKind::Flutter);
    assert_eq!(c.modes, (1, 2));
    assert!(c.converged);
    // Beal (1965), Galerkin: P l²/(EI) ≈ 109.9 = 3 λ2 for the uniform beam (docs/paper-errata.md §6)
    let load = mid(&c.last.lambda2_lo, &c.last.lambda2_hi) * 3u32;
    let rel = Float::with_val(64, &load - 109.9f64).abs() / 109.9f64;
    assert!(rel < 0.005, "3 λ2 = {load}, {rel} from Beal's 109.9");
    // independent: the test's own shooting of the beam (tests/common/references.rs)
    // puts the flutter within the 12 digits asked for
    let (lo, hi) = references::beal_flutter();
    let r = Float::with_val(256, lo + hi) / 2u32;
    let gap = Float::with_val(256, &r - &mid(&c.last.lambda2_lo, &c.last.lambda2_hi)).abs();
    assert!(gap < 1e-10, "discriminant route {gap} from the independent {r}");
    // consistency: bisection on the Sturm count of real roots below λ1 = 5000
    // (modes 1 and 2 meet at λ1 ≈ 532; mode 3 is near 9000), same n and c.
    let lo = &c.last.lambda2_lo - Rational::from((1, 100));
    let hi = &c.last.lambda2_hi + Rational::from((1, 100));
    let (a, b) = critical_by_root_count(
        &p,
        c.last.terms,
        c.last.lambda1_degree,
        2,
        &lo,
        &hi,
        &Float::with_val(64, 5000),
        70,
    );
    assert!(
        a <= c.last.lambda2_hi && b >= c.last.lambda2_lo,
        "the two brackets must overlap"
    );
    let d = Float::with_val(256, &(mid(&a, &b) - mid(&c.last.lambda2_lo, &c.last.lambda2_hi))).abs();
    assert!(d < 1e-18, "routes differ by {d}");
}

#[test]
fn both_thrust_models_give_a_critical_value_and_they_differ() {
    let a = first_critical_by_discriminant(&uniform(ThrustModel::Eq17), &opts(8))
        .unwrap()
        .unwrap();
    let b = first_critical_by_discriminant(&uniform(ThrustModel::PaperEq18), &opts(8))
        .unwrap()
        .unwrap();
    let (x, y) = (
        mid(&a.last.lambda2_lo, &a.last.lambda2_hi),
        mid(&b.last.lambda2_lo, &b.last.lambda2_hi),
    );
    // Eq. (17): flutter near 36.56; the paper's Eq. (18) drops N'φ' and diverges earlier
    assert!(x > 36.5 && x < 36.6, "{x}");
    assert!(Float::with_val(64, &x - &y).abs() > 1, "{x} vs {y}");
    assert_eq!(b.kind, CriticalKind::Divergence);
}

#[test]
fn no_critical_thrust_below_a_low_bound() {
    let mut o = opts(8);
    o.max_thrust = Rational::from(10);
    assert!(
        first_critical_by_discriminant(&uniform(ThrustModel::Eq17), &o)
            .unwrap()
            .is_none()
    );
}

#[test]
fn sweep_agrees_with_solve_real_below_complex_above() {
    let p = uniform(ThrustModel::Eq17);
    let o = SweepOptions {
        from: q("30"),
        to: q("40"),
        steps: 10,
        modes: 3,
        digits: 10,
        max_terms: 600,
    };
    for l2 in ["30", "36", "73/2"] {
        let pt = point(&p, &q(l2), &o).unwrap();
        let c = amdm::certify::certify(
            &p,
            &q(l2),
            &amdm::certify::CertifyOptions {
                modes: 3,
                digits: 10,
                max_terms: 600,
                lambda1_degree: None,
                ..Default::default()
            },
        )
        .unwrap();
        // and the plain series, converged in n, lies inside the sweep's proved enclosures
        let s = solve_auto(&p, l2, 3, 10);
        for (i, m) in pt.modes.iter().enumerate() {
            assert_eq!(m.kind, ModeKind::Real, "λ2 = {l2} mode {}", i + 1);
            assert!(m.converged, "certified");
            let b = m.bounds.as_ref().unwrap();
            assert_eq!(b.omega_lo, c.modes[i].bounds.omega_lo);
            assert_eq!(b.omega_hi, c.modes[i].bounds.omega_hi);
            let w = common::engine::omega(&s, i);
            assert!(common::engine::close(
                &w,
                &amdm::report::midpoint(&b.omega_lo, &b.omega_hi),
                "1e-9"
            ));
        }
    }
    // just above the coalescence at λ2 ≈ 36.5631: modes 1 and 2 are a complex pair
    for l2 in ["36.57", "37", "40"] {
        let pt = point(&p, &q(l2), &o).unwrap();
        assert_eq!(pt.modes[0].kind, ModeKind::ComplexPair, "λ2 = {l2}");
        assert_eq!(pt.modes[1].kind, ModeKind::ComplexPair, "λ2 = {l2}");
        assert!(pt.modes[0].growth_rate > 0 && pt.modes[1].growth_rate < 0);
        assert_eq!(pt.modes[0].omega_re, pt.modes[1].omega_re);
        assert_eq!(pt.modes[2].kind, ModeKind::Real);
        // the third mode is solve's first real root there (solve for one mode
        // stops at its own order, so compare to the 10 digits asked for)
        let s = solve_auto(&p, l2, 1, 10);
        assert!(common::engine::close(
            &pt.modes[2].omega_re,
            &common::engine::omega(&s, 0),
            "1e-9"
        ));
    }
}

#[test]
fn scan_and_discriminant_routes_are_consistent_for_beal() {
    use amdm::stability::scan;
    let p = uniform(ThrustModel::Eq17);
    let s = scan::first_critical_by_scan(&p, 3, &Rational::from(100), 20)
        .unwrap()
        .unwrap();
    assert_eq!(s.event.kind, CriticalKind::Flutter);
    assert_eq!(s.event.modes, (1, 2));
    assert!(s.converged);
    let d = first_critical_by_discriminant(&p, &opts(12)).unwrap().unwrap();
    let x = mid(&s.refined.lambda2_lo, &s.refined.lambda2_hi);
    let y = mid(&d.last.lambda2_lo, &d.last.lambda2_hi);
    // the discriminant route is converged to 12 digits here
    assert!(
        Float::with_val(256, &x - &y).abs() < 1e-10,
        "scan {x} vs discriminant {y}"
    );
    let load = Float::with_val(256, &x * 3u32);
    assert!(Float::with_val(64, &load - 109.9f64).abs() / 109.9f64 < 0.005);
    // the proved bracket (width < 10^-15) meets the independent flutter
    // thrust's bracket (the shooting's, width < 10^-18), and holds the
    // discriminant route's value too
    let b = s.bracket.as_ref().expect("a certified bracket");
    assert!(b.lo < b.hi && Rational::from(&b.hi - &b.lo) < Rational::from((1, 1_000_000_000_000_000u64)));
    let (lo, hi) = references::beal_flutter();
    assert!(
        b.lo <= *hi && *lo <= b.hi,
        "bracket [{}, {}] vs independent [{lo}, {hi}]",
        b.lo,
        b.hi
    );
    assert!(
        b.lo <= d.last.lambda2_hi && b.hi >= d.last.lambda2_lo,
        "bracket [{}, {}] vs discriminant",
        b.lo,
        b.hi
    );
    // Eq. (18) diverges: the two routes agree there too
    let p18 = uniform(ThrustModel::PaperEq18);
    let s18 = scan::first_critical_by_scan(&p18, 3, &Rational::from(100), 12)
        .unwrap()
        .unwrap();
    assert_eq!(s18.event.kind, CriticalKind::Divergence);
    let d18 = first_critical_by_discriminant(&p18, &opts(8)).unwrap().unwrap();
    let x18 = mid(&s18.refined.lambda2_lo, &s18.refined.lambda2_hi);
    let y18 = mid(&d18.last.lambda2_lo, &d18.last.lambda2_hi);
    assert!(
        Float::with_val(256, &x18 - &y18).abs() < 1e-6,
        "scan {x18} vs discriminant {y18}"
    );
}

#[test]
fn the_rocket_cone_flutters_at_lambda2_3_7054() {
    // α = 1/4 (the paper's rocket): modes 2 and 3 meet just above the paper's
    // Table 4 range (λ2 ≤ 3). Independent: the test's own MPFR shooting of the
    // cone (tests/common/references.rs) has modes 2 and 3 real at
    // λ2 = 3.705409604 and complex at 3.705409605, and its flutter thrust's
    // bracket meets the certified one. The digits 3.70540960… and the bracket's
    // 3.705409604/605 are golden. Consistency: the engine's certified spectra
    // at 3.705 (modes 2 and 3 within 3 % of each other) and 3.706 (the second
    // certified eigenvalue is the old mode 4).
    use amdm::stability::scan;
    let reference = references::rocket_flutter();
    let (edge_lo, edge_hi) = (references::parse("3.705409604"), references::parse("3.705409605"));
    references::assert_flutter_between(&references::rocket(), (2100.0, 2900.0), &edge_lo, &edge_hi);
    let p = problem(Taper::Cone, "3/4", "free", "free", ThrustModel::Eq17);
    let s = scan::first_critical_by_scan(&p, 3, &Rational::from(10), 10)
        .unwrap()
        .unwrap();
    assert_eq!(s.event.kind, CriticalKind::Flutter);
    assert_eq!(s.event.modes, (2, 3));
    let x = mid(&s.refined.lambda2_lo, &s.refined.lambda2_hi);
    let r = Float::with_val(256, &reference.0 + &reference.1) / 2u32;
    assert!(Float::with_val(256, &x - &r).abs() < 1e-9, "{x} vs the independent {r}");
    let b = s.bracket.as_ref().expect("a certified bracket");
    // the proved bracket meets the independent one (width < 10^-14)
    assert!(
        b.lo <= reference.1 && reference.0 <= b.hi,
        "[{}, {}] vs the independent [{}, {}]",
        b.lo,
        b.hi,
        reference.0,
        reference.1
    );
    // golden: the digits when this test was written
    assert!(x > 3.70540960 && x < 3.70540961, "{x}");
    assert!(
        b.lo > q("3.705409604") && b.hi < q("3.705409605"),
        "[{}, {}]",
        b.lo,
        b.hi
    );
    let below = scan::certified_spectrum(&p, &q("3.705"), 4).unwrap();
    let gap = Float::with_val(128, &below[2] - &below[1]) / &below[1];
    assert!(gap < 0.03, "modes 2 and 3 at λ2 = 3.705: {} {}", below[1], below[2]);
    let above = scan::certified_spectrum(&p, &q("3.706"), 3).unwrap();
    assert!(
        above[1] > Float::with_val(128, &below[3] * 0.9f64),
        "{} vs old mode 4 {}",
        above[1],
        below[3]
    );
}

#[test]
fn the_scan_route_honours_a_too_small_term_ceiling() {
    // 40 terms per step cannot carry the certified spectrum at λ2 = 0 (the
    // default of 1000 does, as the Beal test above shows): the scan must stop
    // with the typed error instead of quietly taking the default
    let p = uniform(ThrustModel::Eq17);
    let o = CriticalOptions {
        digits: 10,
        max_terms: Some(40),
        ..CriticalOptions::default()
    };
    assert_eq!(o.route, CriticalRoute::Scan);
    match amdm::stability::critical::critical_thrust(&p, &o) {
        Err(amdm::error::AmdmError::LimitExceeded { parameter, message }) => {
            assert_eq!(parameter, amdm::error::Parameter::MaxTerms);
            assert!(message.to_string().contains("within 40 terms per step"), "{message}");
        }
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("the scan ignored max_terms = 40"),
    }
}

#[test]
fn free_pinned_under_the_nose_load_is_proved_unstable_on_the_whole_range() {
    // the rotation about the pin becomes a negative eigenvalue as soon as
    // λ2 > 0; at λ2 = 1 it is λ1 ≈ −4.5178935216 (README; tests/spectrum.rs
    // checks it against its own series of the equation)
    use amdm::stability::scan::{self, INSTABILITY_TRIES};
    let p = problem(Taper::Uniform, "0", "free", "pinned", ThrustModel::Eq17);
    let c = scan::first_critical_by_scan(&p, 3, &Rational::from(100), 10)
        .unwrap()
        .unwrap();
    assert!(c.event.from_zero_thrust);
    let proof = c.static_instability.expect("a cover").expect("a proved range");
    assert_eq!(proof.from, Rational::from(100) >> 16u32);
    // the models in λ2 do not widen with the cell: the cover reaches the
    // thrust asked, in cells that double (16 octaves, far below the budget)
    assert_eq!(proof.to, 100);
    assert!(proof.stopped.is_none(), "{:?}", proof.stopped);
    assert!(
        proof.cells >= 16 && proof.cells < INSTABILITY_TRIES / 4,
        "{}",
        proof.cells
    );
    // inside the proved range, the certified spectrum at a point (another
    // computation) holds the negative eigenvalue
    let at_one = scan::spectrum_at(&p, &Rational::from(1), 1, 1000).unwrap();
    let l1 = &at_one.negative[0];
    assert!(*l1 > -4.517893522 && *l1 < -4.517893521, "{l1}");
    let near_end = scan::spectrum_at(&p, &Rational::from(99), 1, 1000).unwrap();
    assert!(!near_end.negative.is_empty());
}

#[test]
fn free_spring_under_the_nose_load_is_proved_unstable_until_its_negative_eigenvalue_ends() {
    // with a rotational spring kt = 10 at the support the negative eigenvalue
    // of λ2 = 0⁺ meets the next one near λ2 ≈ 8.63 and the pair leaves the
    // real axis (flutter above): the cover must stop there, with that reason
    use amdm::stability::scan::{self, CoverStop};
    let p = problem(Taper::Uniform, "0", "free", "spring:kt=10", ThrustModel::Eq17);
    let proof =
        scan::prove_static_instability(&p, &Rational::from(100), amdm::certify::DEFAULT_MAX_STEP_TERMS).unwrap();
    let Some(CoverStop::NoNegative { at, above }) = &proof.stopped else {
        panic!("{:?}", proof.stopped)
    };
    assert_eq!(*at, proof.to);
    assert!(*at > 8 && *at < 9 && above > at, "{at} {above}");
    assert!(Rational::from(above - at) < Rational::from(at >> 10u32));
    // the certified spectra on both sides (other computations): a negative
    // eigenvalue just below, none and a complex pair just above
    let below = scan::spectrum_at(&p, &(at * Rational::from((99, 100))), 1, 1000).unwrap();
    assert!(!below.negative.is_empty());
    let past = scan::spectrum_at(&p, &(above * Rational::from((101, 100))), 1, 1000).unwrap();
    assert!(
        past.negative.is_empty() && past.negative_complete && past.pairs >= Some(1),
        "{past:?}"
    );
}

#[test]
fn the_cone_under_the_nose_load_is_proved_unstable_to_the_thrust_asked() {
    // the paper's rocket cone (α = 1/4) with free–pinned ends: many negative
    // eigenvalues under the nose load, the cover follows a well separated one
    use amdm::stability::scan;
    let p = problem(Taper::Cone, "3/4", "free", "pinned", ThrustModel::Eq17);
    let to = Rational::from(5);
    let proof = scan::prove_static_instability(&p, &to, amdm::certify::DEFAULT_MAX_STEP_TERMS).unwrap();
    assert_eq!(proof.from, Rational::from(&to >> 16u32));
    assert_eq!(proof.to, to);
    assert!(proof.stopped.is_none(), "{:?}", proof.stopped);
    let at_end = scan::spectrum_at(&p, &to, 1, 1000).unwrap();
    assert!(!at_end.negative.is_empty());
}

#[test]
fn a_model_in_lambda2_agrees_with_models_in_lambda1_at_fixed_thrusts() {
    // D(x, c + w t) from one model in t, against D(x, c ± w) and D(x, c) from
    // the models in λ1 of the certified path (another ring, the thrust a
    // number): the enclosures must meet at t = −1, 0, 1
    use amdm::certify::{ContinuationStats, determinant_model};
    use amdm::series::{TaylorModel, TaylorModelRing};
    let exact = |m: &TaylorModel, u: &Rational| -> (Rational, Rational) {
        let mut v = Rational::new();
        for c in m.coeffs().iter().rev() {
            v *= u;
            v += c.to_rational().unwrap();
        }
        (v, m.remainder().to_rational().unwrap())
    };
    for (taper, beta) in [(Taper::Uniform, "0"), (Taper::Cone, "3/4")] {
        let p = problem(taper, beta, "free", "pinned", ThrustModel::Eq17);
        let (x, c, w) = (Rational::from(-37), Rational::from(6), Rational::from(2));
        let (in_t, e_t) = amdm::stability::scan::model_in_lambda2(&p, &x, &c, &w, 32, 160, 1000).unwrap();
        for t in [-1, 0, 1] {
            let (qt, _) = exact(&in_t, &Rational::from(t));
            let lambda2 = &c + &w * Rational::from(t);
            let ring = TaylorModelRing::new(160, 24, Rational::from(64), lambda2);
            let mut stats = ContinuationStats::default();
            let d = determinant_model(&p, &ring, 1000, &mut stats).unwrap();
            let (q1, e1) = exact(&d, &(&x / Rational::from(64)));
            let gap = Rational::from(&qt - &q1).abs();
            assert!(
                gap <= Rational::from(&e_t + &e1),
                "{taper:?} t = {t}: {} vs {}",
                qt.to_f64(),
                q1.to_f64()
            );
            // and the value is far above both bounds (a real comparison)
            assert!(q1.abs() > Rational::from(&e_t + &e1) * Rational::from(1u64 << 40));
        }
    }
}
