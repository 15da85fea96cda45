//! A cone or wedge whose section almost vanishes at the free end (β just
//! below 1): the solutions that are free at η = 1 are the solutions bounded
//! at the singular point η_s = 1/β, corrected by a proved bound
//! (docs/method.md §5.9).
//!
//! With σ = η_s − η, p = P σ^a and q = Q σ^(a−2) (a = 4 cone, a = 3 wedge),
//! Eq. (17) at λ2 = 0 reads (σ^a φ'')'' = ν σ^(a−2) φ, ν = λ1 Q/P: a regular
//! singular point at σ = 0, the free end at σ = ε = 1/β − 1.  The bounded
//! Frobenius solutions u (exponents 0 and 1, [`crate::series::tip_coefficients`])
//! leave M = σ^a u'' and M' nonzero at ε, of order ε^(a−1).  Z = u − w, with w
//! the solution whose moment data at ε are those of u, is free at ε; w is
//! w0 (the ν = 0 solution σ^-1, σ^-2 or log σ carrying the same moment,
//! closed form) plus v, bounded by the Volterra series of the integral
//! equation for v.  Every bound is rounded outward in MPFR.
//!
//! Under thrust at the base, N = n0 + c σ^(a−1) about η_s with N(ε) = 0:
//! u are the bounded solutions of the equation with N − n0 (the sharp tip's
//! thrust series), and v also carries the thrust term and the forcing
//! λ2 n0 u'' that the constant n0 leaves.

use super::continuation::{ModelFailure, State, TipSolution};
use crate::boundary::{EndCondition, Problem, has_sharp_tip, plain_series_applies};
use crate::model::{OdeCoefficients, Taper};
use crate::series::{TaylorModel, TipThrust, bound_add, bound_mul, bound_of, tip_thrust};
use rug::float::Round;
use rug::{Float, Rational};

/// Precision of the bounds (they are only upper bounds).
const PREC: u32 = 64;

/// The singular point just past the free end of a near-sharp cone or wedge.
#[derive(Clone, Debug)]
pub struct NearTip {
    /// η_s = 1/β.
    pub tip: Rational,
    /// a: p = P σ^a, q = Q σ^(a−2).
    pub order: u32,
    /// |Q/P|: |ν| ≤ Λ |Q/P|.
    pub nu_per_lambda1: Rational,
    /// ε = η_s − 1, the distance of the free end from the singular point.
    pub gap: Rational,
    /// N about η_s when it has the form of thrust at the base (`None`: the
    /// tip is not solved under thrust).
    pub base_thrust: Option<NearTipBaseThrust>,
}

/// The axial force about η_s of a near-sharp tip under thrust at the base:
/// N = n0 + c σ^(a−1) exactly (σ = η_s − η), with N' = (a−1) c σ^(a−2)
/// (Eq. 17) and N(ε) = 0 at the free end, so n0 = −c ε^(a−1)
/// (docs/method.md §5.9).
#[derive(Clone, Debug)]
pub struct NearTipBaseThrust {
    /// The model with N − n0 in place of N: its tip η_s is the sharp tip of
    /// §5.5 under base thrust, whose bounded solutions are power series.
    pub shifted_ode: OdeCoefficients,
    /// |c/P|: |N| ≤ |c| σ^(a−1) and |N'| ≤ (a−1)|c| σ^(a−2) on σ ≥ ε.
    pub axial_slope: Rational,
    /// |n0/P| = |N(η_s)/P|.
    pub axial_at_tip: Rational,
}

/// Whether `c` is `value` σ^k and nothing else (trailing zeros allowed).
fn is_monomial(c: &[Rational], k: usize, value: &Rational) -> bool {
    c.iter()
        .enumerate()
        .all(|(i, x)| if i == k { x == value } else { x.is_zero() })
        && (c.len() > k || value.is_zero())
}

/// [`NearTipBaseThrust`] from the exact model about η_s (`local`, in
/// σ = η_s − η), or `None` when N is not of that form (a nose load or an end
/// force, N(ε) ≠ 0; Eq. (18), without N'φ').
fn base_thrust(
    ode: &OdeCoefficients,
    local: &OdeCoefficients,
    a: u32,
    p: &Rational,
    gap: &Rational,
) -> Option<NearTipBaseThrust> {
    let k = a as usize - 1;
    let c = local.a2.get(k)?.clone();
    let n0 = local.a2.first()?.clone();
    let only = local
        .a2
        .iter()
        .enumerate()
        .all(|(i, x)| i == 0 || i == k || x.is_zero());
    let end = Rational::from(&c * &rug::ops::Pow::pow(gap.clone(), k as u32)) + &n0;
    if c.is_zero() || !only || !end.is_zero() || !is_monomial(&local.a1, k - 1, &Rational::from(&c * k as u32)) {
        return None;
    }
    let mut shifted_ode = ode.clone();
    shifted_ode.a2[0] -= &n0;
    Some(NearTipBaseThrust {
        shifted_ode,
        axial_slope: Rational::from(&c / p).abs(),
        axial_at_tip: Rational::from(&n0 / p).abs(),
    })
}

/// The order a (4 cone, 3 wedge) and β of a cone or wedge preset with
/// 1/2 < β < 1 and a free right end, whatever its load and stations.
fn near_sharp_preset(problem: &Problem) -> Option<(u32, &Rational)> {
    let beam = &problem.beam;
    let order = match beam.taper()? {
        Taper::Cone => 4u32,
        Taper::Wedge => 3,
        Taper::Uniform => return None,
    };
    let beta = beam.beta();
    if *beta <= Rational::from((1, 2)) || *beta >= 1 || problem.right != EndCondition::Free {
        return None;
    }
    Some((order, beta))
}

/// ε = 1/β − 1 of a cone or wedge preset with 1/2 < β < 1 and a free right
/// end, whatever its load and stations (under thrust such a tip closer than
/// 2^-64 is solved only through [`NearTip::base_thrust`]).
fn near_sharp_gap(problem: &Problem) -> Option<Rational> {
    let (_, beta) = near_sharp_preset(problem)?;
    Some(Rational::from(beta.recip_ref()) - 1u32)
}

/// ε = 1/β − 1 of a near-sharp tip that no thrust λ2 ≠ 0 can be solved
/// for: closer than 2^-64 to its singular point (re-expansion cannot reach
/// the free end) and without the base thrust's N about it (docs/method.md
/// §5.9).
pub(super) fn near_tip_unsolvable_under_thrust(problem: &Problem) -> Option<Rational> {
    let far = Rational::from((1, rug::Integer::from(1) << 64u32));
    let gap = near_sharp_gap(problem)?;
    (gap < far && near_tip(problem).is_none_or(|near| near.base_thrust.is_none())).then_some(gap)
}

/// The near-sharp tip of `problem`, when it has one: a cone or wedge preset
/// with 1/β − 1 ≤ 1/64, a free right end, one piece and no stations, whose
/// coefficients about η_s = 1/β are the monomials P σ^a and Q σ^(a−2); with
/// N read from the same exact model ([`NearTip::base_thrust`]).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::near_tip;
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beta = Rational::from((999_999, 1_000_000));
/// let beam = Beam::preset(Taper::Cone, beta).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// let near = near_tip(&problem).unwrap();
/// assert_eq!(near.gap, Rational::from((1, 999_999)));
/// // thrust at the base: N = β²(σ³ − ε³) vanishes at the free end σ = ε
/// assert!(near.base_thrust.is_some());
/// ```
pub fn near_tip(problem: &Problem) -> Option<NearTip> {
    let (order, beta) = near_sharp_preset(problem)?;
    if !plain_series_applies(problem) {
        return None;
    }
    let tip = Rational::from(beta.recip_ref());
    let local = problem.ode.recentred(&tip, &Rational::from(-1));
    let monomial = |c: &[Rational], k: usize| {
        c.iter()
            .enumerate()
            .all(|(i, x)| (i == k) != x.is_zero())
            .then(|| c[k].clone())
    };
    let p = monomial(&local.p, order as usize)?;
    let q = monomial(&local.q, order as usize - 2)?;
    let gap = Rational::from(&tip - 1u32);
    if gap > Rational::from((1, 64)) {
        return None;
    }
    let base_thrust = base_thrust(&problem.ode, &local, order, &p, &gap);
    Some(NearTip {
        tip,
        order,
        nu_per_lambda1: (q / p).abs(),
        gap,
        base_thrust,
    })
}

/// Why the sharp tip η = 1 of `problem` cannot be solved under a thrust
/// λ2 ≠ 0, or `None` when it can (or the beam has no sharp tip).  The tip
/// series ([`crate::series::tip_coefficients`]) carry the thrust terms when N,
/// read from the exact model about the tip, vanishes there like the mass
/// ahead of the section ([`TipThrust::Unchanged`]).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::sharp_tip_thrust_refusal;
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// // thrust at the base: N = 3∫_η^1 q vanishes like σ³ at the tip of the cone
/// let beam = Beam::preset(Taper::Cone, Rational::from(1)).unwrap();
/// let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// assert_eq!(sharp_tip_thrust_refusal(&problem), None);
/// ```
pub fn sharp_tip_thrust_refusal(problem: &Problem) -> Option<&'static str> {
    if !has_sharp_tip(problem) {
        return None;
    }
    if problem.beam.pieces().len() > 1 {
        return Some(
            "a sharp tip (β = 1) under thrust is solved only for a beam of one piece (thrust at the base or at the nose, no engine inside the body)",
        );
    }
    match tip_thrust(&problem.ode.recentred(&Rational::from(1), &Rational::from((-1, 2)))) {
        Some(TipThrust::Unchanged) => None,
        Some(TipThrust::ShiftedExponents) => Some(
            "under this load the sharp tip (β = 1) is a regular singular point whose exponents depend on λ2 (N vanishes there only like q); a sharp tip under thrust is solved where N vanishes like the mass ahead of the section (thrust at the base)",
        ),
        Some(TipThrust::Irregular) | None => Some(
            "under this load the sharp tip (β = 1) is an irregular singular point (N does not vanish there while p and q do); a sharp tip under thrust is solved where N vanishes like the mass ahead of the section (thrust at the base)",
        ),
    }
}

fn scale(a: &Float, k: u32) -> Float {
    Float::with_val_round(PREC, a * k, Round::Up).0
}

fn shrink(a: &Float, k: u32) -> Float {
    Float::with_val_round(PREC, a / k, Round::Up).0
}

fn pow(a: &Float, k: u32) -> Float {
    let mut r = Float::with_val(PREC, 1);
    for _ in 0..k {
        r = bound_mul(&r, a);
    }
    r
}

/// Σ_{m=from}^{n−1} m^(d) sup|C_m| x^(m−d) + x^(n−d) T_d: a bound of
/// |d^d/dx^d Σ_{m≥from} C_m x^m| at 0 ≤ x ≤ 1, T_d bounding Σ_{m≥n} m^(d)|C_m|.
fn derivative_bound(coeffs: &[TaylorModel], tail: &Float, from: usize, d: usize, x: &Float) -> Float {
    let n = coeffs.len();
    let mut sum = Float::with_val(PREC, 0);
    for (m, c) in coeffs.iter().enumerate().skip(from.max(d)) {
        let falling: u64 = (0..d as u64).map(|i| m as u64 - i).product();
        let term = bound_mul(&scale_u64(&c.sup_bound(), falling), &pow(x, (m - d) as u32));
        sum = bound_add(&sum, &term);
    }
    bound_add(&sum, &bound_mul(tail, &pow(x, (n - d) as u32)))
}

fn scale_u64(a: &Float, k: u64) -> Float {
    Float::with_val_round(PREC, a * Float::with_val(PREC, k), Round::Up).0
}

/// Σ_{n≥0} x^n / ((2n+1)!)², rounded up (the Volterra series of §5.9).
fn volterra_sum(x: &Float) -> Float {
    let mut term = Float::with_val(PREC, 1);
    let mut sum = Float::with_val(PREC, 1);
    for n in 0u32..100_000 {
        let f = u64::from(2 * n + 2) * u64::from(2 * n + 3);
        let ratio = Float::with_val_round(PREC, x / Float::with_val(PREC, f * f), Round::Up).0;
        term = bound_mul(&term, &ratio);
        // the ratios fall from here on: the rest is at most term·r/(1−r) ≤ term
        if ratio <= 0.5 && term <= Float::with_val(PREC, &sum >> 70u32) {
            return bound_add(&sum, &scale(&term, 2));
        }
        sum = bound_add(&sum, &term);
    }
    Float::with_val(PREC, rug::float::Special::Infinity)
}

/// Bounds of the correction w = w0 + v of one bounded solution u.
struct Correction {
    /// |w^(k)| at the matching point σ = S, k = 0..3 (σ- and η-derivatives
    /// agree in size).
    at_matching: [Float; 4],
    /// |w0| and |dw0/dσ| at the free end σ = ε (v and v' vanish there).
    at_end: [Float; 2],
}

/// The moment data of u at the free end and the closed-form part w0 of its
/// correction (docs/method.md §5.9).
struct MomentData {
    /// |c0| and |c1|: σ^a w0'' = c0 + c1 σ.
    c0: Float,
    c1: Float,
    /// L ≥ ln(1/ε).
    log: Float,
    /// |w0^(k)| at S and at ε, k = 0..3.
    w0_s: [Float; 4],
    w0_e: [Float; 4],
    /// G(S) = ∫(S−r) r^(a−2)|w0|, G1(S) = ∫ r^(a−2)|w0|, B ≥ ∫_ε^S t^-a G.
    g: Float,
    g1: Float,
    b: Float,
}

/// [`MomentData`] of a solution u with |u''| ≤ `u2` and |u'''| ≤ `u3` at
/// σ = ε (σ-derivatives), matching at σ = `s`.
fn moment_data(a: u32, eps: &Rational, s: &Rational, u2: &Float, u3: &Float) -> MomentData {
    let eps_up = bound_of(eps);
    let inv_eps = bound_of(&Rational::from(eps.recip_ref()));
    let s_up = bound_of(s);
    let inv_s = bound_of(&Rational::from(s.recip_ref()));
    // L ≥ ln(1/ε) ≥ |ln σ| on [ε, S] (S ≤ 1)
    let log = Float::with_val_round(PREC, inv_eps.ln_ref(), Round::Up).0;
    // moment data of u at ε: m0 = ε^a u'', m1 = a ε^(a−1) u'' + ε^a u'''
    let ea = pow(&eps_up, a);
    let c1 = bound_add(&scale(&bound_mul(&pow(&eps_up, a - 1), u2), a), &bound_mul(&ea, u3));
    let c0 = bound_add(&bound_mul(&ea, u2), &bound_mul(&eps_up, &c1));
    // w0 = c0 σ^-2/6 + c1 σ^-1/2 (cone) or c0 σ^-1/2 − c1 ln σ (wedge), and
    // G = ∫(t−r) r^(a−2)|w0|, G1 = ∫ r^(a−2)|w0|, B ≥ ∫ t^-a G, at S
    let at = |inv: &Float| -> [Float; 4] {
        if a == 4 {
            [
                bound_add(
                    &shrink(&bound_mul(&c0, &pow(inv, 2)), 6),
                    &shrink(&bound_mul(&c1, inv), 2),
                ),
                bound_add(
                    &shrink(&bound_mul(&c0, &pow(inv, 3)), 3),
                    &shrink(&bound_mul(&c1, &pow(inv, 2)), 2),
                ),
                bound_add(&bound_mul(&c0, &pow(inv, 4)), &bound_mul(&c1, &pow(inv, 3))),
                bound_add(
                    &scale(&bound_mul(&c0, &pow(inv, 5)), 4),
                    &scale(&bound_mul(&c1, &pow(inv, 4)), 3),
                ),
            ]
        } else {
            [
                bound_add(&shrink(&bound_mul(&c0, inv), 2), &bound_mul(&c1, &log)),
                bound_add(&shrink(&bound_mul(&c0, &pow(inv, 2)), 2), &bound_mul(&c1, inv)),
                bound_add(&bound_mul(&c0, &pow(inv, 3)), &bound_mul(&c1, &pow(inv, 2))),
                bound_add(
                    &scale(&bound_mul(&c0, &pow(inv, 4)), 3),
                    &scale(&bound_mul(&c1, &pow(inv, 3)), 2),
                ),
            ]
        }
    };
    let w0_s = at(&inv_s);
    let w0_e = at(&inv_eps);
    let (g, g1, b) = if a == 4 {
        (
            bound_add(
                &shrink(&bound_mul(&c0, &pow(&s_up, 2)), 12),
                &shrink(&bound_mul(&c1, &pow(&s_up, 3)), 12),
            ),
            bound_add(
                &shrink(&bound_mul(&c0, &s_up), 6),
                &shrink(&bound_mul(&c1, &pow(&s_up, 2)), 4),
            ),
            bound_add(
                &shrink(&bound_mul(&c0, &inv_eps), 12),
                &shrink(&bound_mul(&c1, &log), 12),
            ),
        )
    } else {
        (
            bound_add(
                &shrink(&bound_mul(&c0, &pow(&s_up, 2)), 4),
                &shrink(&bound_mul(&bound_mul(&c1, &log), &pow(&s_up, 3)), 6),
            ),
            bound_add(
                &shrink(&bound_mul(&c0, &s_up), 2),
                &shrink(&bound_mul(&bound_mul(&c1, &log), &pow(&s_up, 2)), 2),
            ),
            bound_mul(&log, &bound_add(&shrink(&c0, 4), &shrink(&bound_mul(&c1, &s_up), 6))),
        )
    };
    MomentData {
        c0,
        c1,
        log,
        w0_s,
        w0_e,
        g,
        g1,
        b,
    }
}

/// The bounds of docs/method.md §5.9 for a solution u with |u''| ≤ `u2` and
/// |u'''| ≤ `u3` at σ = ε (σ-derivatives), |ν| ≤ `nu`, matching at σ = `s`.
fn correction(a: u32, eps: &Rational, s: &Rational, nu: &Float, u2: &Float, u3: &Float) -> Correction {
    let MomentData {
        w0_s, w0_e, g, g1, b, ..
    } = moment_data(a, eps, s, u2, u3);
    let s_up = bound_of(s);
    let inv_s = bound_of(&Rational::from(s.recip_ref()));
    // |v(σ)| ≤ K σ on [ε, S], K = |ν| B F(|ν| S²)
    let k = bound_mul(&bound_mul(nu, &b), &volterra_sum(&bound_mul(nu, &pow(&s_up, 2))));
    let v0 = bound_mul(&k, &s_up);
    let m = bound_mul(
        nu,
        &bound_add(&g, &shrink(&bound_mul(&k, &pow(&s_up, a + 1)), a * (a + 1))),
    );
    let m1 = bound_mul(nu, &bound_add(&g1, &shrink(&bound_mul(&k, &pow(&s_up, a)), a)));
    let v1 = bound_mul(
        nu,
        &bound_add(&b, &shrink(&bound_mul(&k, &pow(&s_up, 2)), 2 * a * (a + 1))),
    );
    let inv_sa = pow(&inv_s, a);
    let v2 = bound_mul(&m, &inv_sa);
    let v3 = bound_mul(&bound_add(&m1, &scale(&bound_mul(&pow(&s_up, a - 1), &v2), a)), &inv_sa);
    let v = [v0, v1, v2, v3];
    let [e0, e1, ..] = w0_e;
    Correction {
        at_matching: std::array::from_fn(|i| bound_add(&w0_s[i], &v[i])),
        at_end: [e0, e1],
    }
}

/// Σ_{j≥1} t_j with t_1 = 1, t_0 = 0 and
/// t_j = x t_{j−1}/((j−1)j) + y t_{j−2}/((j−1)j)², rounded up: V(S)/S for
/// the majorant V = Σ b_j s^j of the Volterra series under thrust
/// (docs/method.md §5.9; x = 2mS, y = |ν|S²; at x = 0 it is
/// [`volterra_sum`]'s F(y)).
fn thrust_volterra_sum(x: &Float, y: &Float) -> Float {
    let up = |a: &Float, d: u64| Float::with_val_round(PREC, a / Float::with_val(PREC, d), Round::Up).0;
    let (mut before, mut last) = (Float::with_val(PREC, 0), Float::with_val(PREC, 1));
    let mut sum = Float::with_val(PREC, 1);
    for j in 2u64..50_000 {
        let d = (j - 1) * j;
        let next = bound_add(&up(&bound_mul(x, &last), d), &up(&up(&bound_mul(y, &before), d), d));
        sum = bound_add(&sum, &next);
        before = last;
        last = next;
        // every later t_j ≤ r max(t_{j−1}, t_{j−2}) with r = the ratio at
        // j + 1 (the ratios fall), so two steps gain a factor r ≤ 1/2 and
        // the rest is at most 2r/(1 − r) max(t_j, t_{j−1}) ≤ 2 max(…)
        let e = if before > last { before.clone() } else { last.clone() };
        let d = j * (j + 1);
        let r = bound_add(&up(x, d), &up(&up(y, d), d));
        if r <= 0.5 && e <= Float::with_val(PREC, &sum >> 70u32) {
            return bound_add(&sum, &scale(&e, 2));
        }
    }
    Float::with_val(PREC, rug::float::Special::Infinity)
}

/// The thrust part of docs/method.md §5.9: |μ N| ≤ `axial` σ^(a−1) and
/// |μ N'| ≤ (a−1) `axial` σ^(a−2) on [ε, S] (μ = λ2/P), and the forcing
/// f = κ u'' (κ = λ2 n0/P) through its moment M_f = κ(u − u(ε) − (σ−ε)u'(ε)):
/// `forcing` = [∫_ε^S t^-a |M_f|, sup |M_f|, sup |M_f'|].
struct ThrustTerms {
    axial: Float,
    forcing: [Float; 3],
}

/// [`correction`] under thrust at the base: v also carries μ (N(w0 + v)')'
/// and the forcing (docs/method.md §5.9).
fn thrust_correction(
    a: u32,
    eps: &Rational,
    s: &Rational,
    nu: &Float,
    (u2, u3): (&Float, &Float),
    thrust: &ThrustTerms,
) -> Correction {
    let data = moment_data(a, eps, s, u2, u3);
    let (c0, c1, log) = (&data.c0, &data.c1, &data.log);
    let ThrustTerms {
        axial: m,
        forcing: [f_b, f_m, f_m1],
    } = thrust;
    let s_up = bound_of(s);
    let inv_s = bound_of(&Rational::from(s.recip_ref()));
    let inv_eps = bound_of(&Rational::from(eps.recip_ref()));
    // |N w0'| ≤ |c|(|c0|/d0 + |c1| σ/d1): N kills the pole of w0'
    let (d0, d1) = if a == 4 { (3, 2) } else { (2, 1) };
    // ∫_ε^S t^(1−a) ≤ i1, ∫_ε^S t^(2−a) ≤ i2
    let (i1, i2) = if a == 4 {
        (shrink(&pow(&inv_eps, 2), 2), inv_eps.clone())
    } else {
        (inv_eps.clone(), log.clone())
    };
    // the moment of h = T w0 + (forcing) at S: |ν| G + H + sup|M_f|, with
    // H = m ∫|N w0'| ≤ m(|c0| t/d0 + |c1| t²/(2 d1))
    let h_s = bound_mul(
        m,
        &bound_add(
            &shrink(&bound_mul(c0, &s_up), d0),
            &shrink(&bound_mul(c1, &pow(&s_up, 2)), 2 * d1),
        ),
    );
    let moment_h = bound_add(&bound_add(&bound_mul(nu, &data.g), &h_s), f_m);
    // |h(σ)| ≤ B̂ σ, B̂ ≥ ∫_ε^S t^-a |M_h|
    let b_hat = bound_add(
        &bound_add(
            &bound_mul(nu, &data.b),
            &bound_mul(
                m,
                &bound_add(&shrink(&bound_mul(c0, &i1), d0), &shrink(&bound_mul(c1, &i2), 2 * d1)),
            ),
        ),
        f_b,
    );
    // |v(σ)| ≤ K σ, K = B̂ V(S)/S
    let k = bound_mul(
        &b_hat,
        &thrust_volterra_sum(&scale(&bound_mul(m, &s_up), 2), &bound_mul(nu, &pow(&s_up, 2))),
    );
    let v0 = bound_mul(&k, &s_up);
    let two_mk = scale(&bound_mul(m, &k), 2);
    let mv = bound_add(
        &bound_add(
            &moment_h,
            &shrink(&bound_mul(&bound_mul(nu, &k), &pow(&s_up, a + 1)), a * (a + 1)),
        ),
        &bound_mul(&two_mk, &pow(&s_up, a)),
    );
    let v1 = bound_add(
        &bound_add(
            &b_hat,
            &shrink(&bound_mul(&bound_mul(nu, &k), &pow(&s_up, 2)), 2 * a * (a + 1)),
        ),
        &bound_mul(&two_mk, &s_up),
    );
    // M_v' = ν∫r^(a−2)(w0 + v) + μ N (w0 + v)' + ∫f
    let nw_s = bound_mul(m, &bound_add(&shrink(c0, d0), &shrink(&bound_mul(c1, &s_up), d1)));
    let mv1 = bound_add(
        &bound_add(&bound_add(&bound_mul(nu, &data.g1), &nw_s), f_m1),
        &bound_add(
            &shrink(&bound_mul(&bound_mul(nu, &k), &pow(&s_up, a)), a),
            &bound_mul(&bound_mul(m, &pow(&s_up, a - 1)), &v1),
        ),
    );
    let inv_sa = pow(&inv_s, a);
    let v2 = bound_mul(&mv, &inv_sa);
    let v3 = bound_mul(
        &bound_add(&mv1, &scale(&bound_mul(&pow(&s_up, a - 1), &v2), a)),
        &inv_sa,
    );
    let v = [v0, v1, v2, v3];
    let [e0, e1, ..] = data.w0_e;
    Correction {
        at_matching: std::array::from_fn(|i| bound_add(&data.w0_s[i], &v[i])),
        at_end: [e0, e1],
    }
}

/// The two solutions free at η = 1 of a near-sharp beam, at η = `matching`
/// (as [`super::continuation::tip_states`] gives the bounded ones of the sharp
/// tip): the bounded solutions about η_s, each widened by its correction.
/// Also returns whether every widening is below 2^-prec of the state's size
/// (else the correction costs accuracy and re-expansion to η = 1 is better).
/// Under a thrust |λ2| ≤ `lambda2_abs` ≠ 0 the tip must have
/// [`NearTip::base_thrust`] and `series` must be the bounded solutions of its
/// `shifted_ode`.
pub fn near_tip_states(
    near: &NearTip,
    series: [TipSolution; 2],
    ring_prec: u32,
    [lambda1_scale, lambda2_abs]: [&Rational; 2],
    matching: &Rational,
) -> Result<([State; 2], bool), ModelFailure> {
    let s = Rational::from(&near.tip - matching);
    // near_tip keeps ε ≤ 1/64, so ε < S = η_s − 1/2 ≤ 1 for the matching point 1/2
    if s > 1 || s <= near.gap {
        return Err(ModelFailure::NearTipNotSeparated);
    }
    let nu = bound_of(&Rational::from(lambda1_scale * &near.nu_per_lambda1));
    let inv_s = bound_of(&Rational::from(s.recip_ref()));
    let thrust = match &near.base_thrust {
        _ if lambda2_abs.is_zero() => None,
        Some(base) => Some((
            bound_of(&Rational::from(lambda2_abs * &base.axial_slope)),
            bound_of(&Rational::from(lambda2_abs * &base.axial_at_tip)),
        )),
        None => return Err(ModelFailure::NearTipUnderThrust { gap: near.gap.clone() }),
    };
    let one = Float::with_val(PREC, 1);
    let inv_eps = bound_of(&Rational::from(near.gap.recip_ref()));
    // L ≥ ln(1/ε)
    let log = Float::with_val_round(PREC, inv_eps.ln_ref(), Round::Up).0;
    // x = σ/S: the free end is at x_ε = ε/S
    let x_end = bound_of(&Rational::from(&near.gap / &s));
    let mut accurate = true;
    let mut edges = Vec::with_capacity(2);
    let mut states = Vec::with_capacity(2);
    for TipSolution {
        coeffs,
        tails,
        mut state,
    } in series
    {
        let u2 = bound_mul(&derivative_bound(&coeffs, &tails[2], 2, 2, &x_end), &pow(&inv_s, 2));
        let u3 = bound_mul(&derivative_bound(&coeffs, &tails[3], 3, 3, &x_end), &pow(&inv_s, 3));
        let c = match &thrust {
            None => correction(near.order, &near.gap, &s, &nu, &u2, &u3),
            Some((axial, kappa)) => {
                // M_f = κ Σ_{m≥2} C_m (x^m − x_ε^m − m x_ε^(m−1)(x − x_ε)), each
                // bracket in [0, x^m] for x ≥ x_ε: |M_f| ≤ |κ| Σ |C_m| x^m,
                // and t^-a x^m integrates to ≤ S^-2/ε, S^-3 L, S^-3 (cone,
                // m = 2, 3, ≥ 4) or S^-2 L, S^-2 (wedge, m = 2, ≥ 3)
                let sum_from = |m: usize| derivative_bound(&coeffs, &tails[0], m, 0, &one);
                let c2 = coeffs
                    .get(2)
                    .map_or_else(|| Float::with_val(PREC, 0), TaylorModel::sup_bound);
                let inv_s2 = pow(&inv_s, 2);
                let integral = if near.order == 4 {
                    let c3 = coeffs
                        .get(3)
                        .map_or_else(|| Float::with_val(PREC, 0), TaylorModel::sup_bound);
                    bound_add(
                        &bound_mul(&bound_mul(&c2, &inv_s2), &inv_eps),
                        &bound_mul(&pow(&inv_s, 3), &bound_add(&bound_mul(&c3, &log), &sum_from(4))),
                    )
                } else {
                    bound_mul(&inv_s2, &bound_add(&bound_mul(&c2, &log), &sum_from(3)))
                };
                let shear = bound_mul(&derivative_bound(&coeffs, &tails[1], 2, 1, &one), &inv_s);
                let terms = ThrustTerms {
                    axial: axial.clone(),
                    forcing: [
                        bound_mul(kappa, &integral),
                        bound_mul(kappa, &sum_from(2)),
                        bound_mul(kappa, &shear),
                    ],
                };
                thrust_correction(near.order, &near.gap, &s, &nu, (&u2, &u3), &terms)
            }
        };
        for (v, e) in state.iter_mut().zip(&c.at_matching) {
            let size = v.sup_bound();
            if !e.is_finite() || *e > Float::with_val(PREC, &size >> ring_prec as i32) {
                accurate = false;
            }
            v.widen(e);
        }
        // φ − C_0 − C_1 x and dφ/dx − C_1 at x_ε, plus the w0 part
        let s_up = bound_of(&s);
        let value = bound_add(&derivative_bound(&coeffs, &tails[0], 2, 0, &x_end), &c.at_end[0]);
        let slope = bound_add(
            &derivative_bound(&coeffs, &tails[1], 2, 1, &x_end),
            &bound_mul(&s_up, &c.at_end[1]),
        );
        edges.push((value, slope));
        states.push(state);
    }
    // Z1, Z2 are independent (so D vanishes only at eigenvalues) when the
    // matrix of (Z, dZ/dx) at x_ε, within (e11, x_ε + e12; e21, 1 ± e22) of
    // (1, x_ε; 0, 1), stays nonsingular.
    let (e11, e21) = &edges[0];
    let (e12, e22) = &edges[1];
    let low = |e: &Float| Float::with_val_round(PREC, &one - e, Round::Down).0;
    let diag = Float::with_val_round(PREC, low(e11) * low(e22), Round::Down).0;
    let off = bound_mul(&bound_add(&x_end, e12), e21);
    if !(*e11 < 1 && *e22 < 1 && diag > off) {
        return Err(ModelFailure::NearTipNotSeparated);
    }
    let second = states.pop().expect("two states");
    let first = states.pop().expect("two states");
    Ok(([first, second], accurate))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn volterra_sum_matches_its_first_terms() {
        // x = 36: 1 + 36/36 + 36²/14400 + … = 2.09…
        let f = volterra_sum(&Float::with_val(PREC, 36));
        assert!(f > 2.09 && f < 2.1, "{f}");
    }

    fn near_cone(load: Option<crate::model::LoadLaw>, model: crate::model::ThrustModel) -> NearTip {
        let beta = Rational::from(1) - Rational::from((1, rug::Integer::from(1) << 70u32));
        let mut beam = crate::model::Beam::preset(Taper::Cone, beta).unwrap();
        if let Some(load) = load {
            beam = beam.with_load(load).unwrap();
        }
        near_tip(&Problem::new(beam, model, EndCondition::Free, EndCondition::Free)).unwrap()
    }

    #[test]
    fn base_thrust_is_read_from_the_model_about_the_singular_point() {
        use crate::model::{LoadLaw, ThrustAt, ThrustModel};
        let near = near_cone(None, ThrustModel::Eq17);
        let base = near.base_thrust.expect("thrust at the base");
        // p = β⁴σ⁴, N = β²(σ³ − ε³): |c/P| = β^-2, |n0/P| = ε³/β²
        let beta = Rational::from(near.tip.recip_ref());
        let beta2 = Rational::from(beta.square_ref());
        assert_eq!(base.axial_slope, Rational::from(beta2.recip_ref()));
        let gap3 = Rational::from(&near.gap * &near.gap) * &near.gap;
        assert_eq!(base.axial_at_tip, gap3 / &beta2);
        let shifted = base.shifted_ode.recentred(&near.tip, &Rational::from(-1));
        assert!(shifted.a2.iter().take(3).all(|c| c.is_zero()));
        // the nose load (N(1) ≠ 0) and Eq. (18) (no N'φ') are not of that form
        let nose = near_cone(Some(LoadLaw::InertiaRelief(ThrustAt::Nose)), ThrustModel::Eq17);
        assert!(nose.base_thrust.is_none());
        assert!(near_cone(None, ThrustModel::PaperEq18).base_thrust.is_none());
    }

    #[test]
    fn thrust_volterra_sum_is_the_volterra_sum_without_thrust() {
        let y = Float::with_val(PREC, 36);
        let (f, g) = (volterra_sum(&y), thrust_volterra_sum(&Float::with_val(PREC, 0), &y));
        let gap = Float::with_val(PREC, &f - &g).abs();
        assert!(gap < Float::with_val(PREC, &f >> 60u32), "{f} vs {g}");
    }

    #[test]
    fn thrust_volterra_sum_of_the_thrust_part_is_a_bessel_series() {
        // y = 0: t_j = x^(j−1)/((j−1)! j!), Σ = I_1(2√x)/√x = 2.3948330992734… at x = 2
        let f = thrust_volterra_sum(&Float::with_val(PREC, 2), &Float::with_val(PREC, 0));
        assert!(f > 2.394_833_099_273 && f < 2.394_833_099_274, "{f}");
    }
}
