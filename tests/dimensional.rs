//! Dimensional frequencies (Figure 6): the paper's uniform square beam
//! (E = 70 GPa, ρ = 2700 kg/m³, l = 3 m, A = 0.03 m², clamped–clamped and
//! clamped–free) against the closed form f_n = (β_n l)² / (2π l²) · √(EI/(ρA)),
//! with β_n l the roots of cos x cosh x = 1 and = −1 found by MPFR root
//! finding in tests/common/closed_form.rs.

mod common;
use amdm::model::{Taper, ThrustModel};
use amdm::modes::solved_modes;
use amdm::roots::precision_for;
use amdm::units::{PhysicalBeam, Section};
use common::closed_form::{UniformEnds, uniform_roots};
use common::engine::*;
use rug::Float;
use rug::float::Constant;

const PREC: u32 = 160;

fn figure6_beam() -> PhysicalBeam {
    let a = q("0.03");
    PhysicalBeam::new(
        q("3"),
        q("70e9"),
        q("2700"),
        Section::AreaAndSecondMoment {
            second_moment: rug::Rational::from(a.square_ref()) / 12u32,
            area: a,
        },
    )
    .unwrap()
}

/// The closed-form frequency in Hz, computed here from the SI inputs alone.
fn closed_form_hz(x: &Float) -> Float {
    let (e, rho, l) = (70e9, 2700.0, 3.0);
    let p = PREC;
    let i = Float::with_val(p, Float::parse("0.03").unwrap()).square() / 12u32;
    let area = Float::with_val(p, Float::parse("0.03").unwrap());
    let stiffness = Float::with_val(p, Float::with_val(p, e) * i / (Float::with_val(p, rho) * area)).sqrt();
    let l2 = Float::with_val(p, l).square();
    Float::with_val(p, x.square_ref()) * stiffness / (l2 * Float::with_val(p, Constant::Pi) * 2u32)
}

#[test]
fn closed_form_roots_are_the_textbook_values() {
    let cc = uniform_roots(UniformEnds::ClampedClamped, 1, PREC);
    let cf = uniform_roots(UniformEnds::ClampedFree, 1, PREC);
    assert!(close(
        &cc[0],
        &Float::with_val(PREC, Float::parse("4.730040744862704").unwrap()),
        "1e-15"
    ));
    assert!(close(
        &cf[0],
        &Float::with_val(PREC, Float::parse("1.875104068711961").unwrap()),
        "1e-15"
    ));
}

#[test]
fn figure6_beam_matches_the_closed_form() {
    let beam = figure6_beam();
    for (ends, left, right) in [
        (UniformEnds::ClampedClamped, "clamped", "clamped"),
        (UniformEnds::ClampedFree, "clamped", "free"),
    ] {
        let p = problem(Taper::Uniform, "0", left, right, ThrustModel::Eq17);
        let sol = solve_auto(&p, "0", 5, 20);
        let xs = uniform_roots(ends, 5, PREC);
        for (m, x) in solved_modes(&sol).iter().zip(&xs) {
            let f = beam.frequencies(&m.bounds.omega_lo, &m.bounds.omega_hi, precision_for(20));
            let exact = closed_form_hz(x);
            // the enclosure is rigorous for the truncated determinant; the
            // closed form must lie within it up to the truncation (20 digits)
            let mid = Float::with_val(PREC, &f.hertz_lo + &f.hertz_hi) / 2u32;
            assert!(
                close(&mid, &exact, "1e-18"),
                "{ends:?} mode {}: {mid} Hz vs {exact} Hz",
                m.index
            );
            assert!(f.hertz_lo <= f.hertz_hi);
        }
        // the familiar figures: f1 = 100.73 Hz clamped–clamped, 15.829 Hz clamped–free
        let f1 = beam.frequencies(
            &solved_modes(&sol)[0].bounds.omega_lo,
            &solved_modes(&sol)[0].bounds.omega_hi,
            64,
        );
        let shown = amdm::report::decimal(&f1.hertz_lo, 5, rug::float::Round::Nearest);
        match ends {
            UniformEnds::ClampedClamped => assert_eq!(shown, "100.73"),
            _ => assert_eq!(shown, "15.829"),
        }
    }
}

#[test]
fn sections_give_the_same_scale_when_they_describe_the_same_shape() {
    // a square of side s given as a side or as its area and second moment
    let s = q("0.2");
    let by_side = PhysicalBeam::new(q("2"), q("2e11"), q("7850"), Section::Square { side: s.clone() }).unwrap();
    let a = rug::Rational::from(s.square_ref());
    let i = rug::Rational::from(a.square_ref()) / 12u32;
    let by_area = PhysicalBeam::new(
        q("2"),
        q("2e11"),
        q("7850"),
        Section::AreaAndSecondMoment {
            area: a,
            second_moment: i,
        },
    )
    .unwrap();
    assert_eq!(by_side.frequency_scale(), by_area.frequency_scale());
    // a solid circle: I/A = d²/16, π cancels
    let c = PhysicalBeam::new(q("1"), q("1"), q("1"), Section::SolidCircle { diameter: q("4") }).unwrap();
    assert_eq!(c.frequency_scale(), q("1"));
}
