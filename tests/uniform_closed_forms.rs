//! The uniform beam against the roots of its transcendental equations, which
//! the tests compute themselves in MPFR (tests/common/closed_form.rs).

// Parallel arrays (engine vs closed form) are indexed side by side.
#![allow(clippy::needless_range_loop)]

mod common;
use amdm::model::{Taper, ThrustModel};
use common::closed_form::{UniformEnds, uniform_omegas, uniform_spring_omegas};
use common::engine::*;
use rug::Float;

const PREC: u32 = 160;

fn check(left: &str, right: &str, ends: UniformEnds) {
    let p = problem(Taper::Uniform, "0", left, right, ThrustModel::Eq17);
    let s = solve_auto(&p, "0", 3, 30);
    let exact = uniform_omegas(ends, 3, PREC);
    assert!(s.modes.iter().all(|m| m.converged), "{left}-{right} not converged");
    assert_modes_match(&s, &exact, "1e-30", &format!("{left}-{right}"));
}

#[test]
fn free_free_matches_cos_cosh_equals_one() {
    check("free", "free", UniformEnds::FreeFree);
}

#[test]
fn clamped_free_matches_cos_cosh_equals_minus_one() {
    check("clamped", "free", UniformEnds::ClampedFree);
}

#[test]
fn clamped_clamped_matches_cos_cosh_equals_one() {
    check("clamped", "clamped", UniformEnds::ClampedClamped);
}

#[test]
fn pinned_pinned_matches_k_squared_pi_squared() {
    check("pinned", "pinned", UniformEnds::PinnedPinned);
}

#[test]
fn sliding_free_matches_tan_plus_tanh() {
    check("sliding", "free", UniformEnds::SlidingFree);
}

#[test]
fn end_springs_match_the_four_by_four_determinant() {
    // (KT_L, KR_L, KT_R, KR_R) = (7/3, 150, 1/10, 40)
    let p = problem(
        Taper::Uniform,
        "0",
        "spring:kt=7/3,kr=150",
        "spring:kt=1/10,kr=40",
        ThrustModel::Eq17,
    );
    let s = solve_auto(&p, "0", 3, 30);
    let exact = uniform_spring_omegas(&q("7/3"), &q("150"), &q("1/10"), &q("40"), 3, PREC);
    assert_modes_match(&s, &exact, "1e-30", "springs");
}

#[test]
fn clamped_free_equals_free_clamped() {
    let a = solve_auto(
        &problem(Taper::Uniform, "0", "clamped", "free", ThrustModel::Eq17),
        "0",
        3,
        25,
    );
    let b = solve_auto(
        &problem(Taper::Uniform, "0", "free", "clamped", ThrustModel::Eq17),
        "0",
        3,
        25,
    );
    for i in 0..3 {
        assert!(close(&omega(&a, i), &omega(&b, i), "1e-25"));
    }
}

#[test]
fn frequencies_rise_with_spring_stiffness_towards_clamped() {
    let clamped = solve_auto(
        &problem(Taper::Uniform, "0", "clamped", "free", ThrustModel::Eq17),
        "0",
        2,
        12,
    );
    let mut last = [Float::new(64), Float::new(64)];
    for k in ["1", "10", "100", "10000", "1000000"] {
        let spring = format!("spring:kt={k},kr={k}");
        let s = solve_auto(
            &problem(Taper::Uniform, "0", &spring, "free", ThrustModel::Eq17),
            "0",
            2,
            12,
        );
        for i in 0..2 {
            let w = omega(&s, i);
            assert!(w > last[i], "mode {} did not rise at k = {k}", i + 1);
            assert!(
                w < omega(&clamped, i),
                "mode {} above the clamped value at k = {k}",
                i + 1
            );
            last[i] = w;
        }
    }
    // at k = 10^6 both modes are within 0.01 % of the clamped limit
    for i in 0..2 {
        assert!(close(&last[i], &omega(&clamped, i), "1e-4"));
    }
}
