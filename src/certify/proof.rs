//! From a Taylor model of D to theorems about its roots (docs/method.md §5.3).
//!
//! Given an exact polynomial P and a bound E with |D − P| ≤ E on the unit disc
//! of u = λ1/Λ, the real zeros of D on [0, u_end] lie in the set |P| ≤ E,
//! whose boundary points are the real roots of P − E and P + E.  Both are
//! isolated by Sturm sequences, so the set is known exactly as a union of
//! intervals ("components"). Then:
//!
//! - **existence**: on a component that P crosses (from +E to −E or back), D
//!   changes sign, so it has a zero there;
//! - **uniqueness**: by Cauchy's estimate |(D − P)'(u)| ≤ E/(1 − u) on the
//!   disc, so |P'| > E/(1 − u) on the component makes D strictly monotone;
//! - **mode index**: outside the components |D| ≥ |P| − E > 0, so no zero is
//!   missed, and the i-th crossing component holds the i-th eigenvalue.
//!
//! A component that P enters and leaves on the same side may hold two zeros or
//! none; the proof stops there and says so.  Rigid-body roots at λ1 = 0, whose
//! order k is proved by `boundary::rigid_mode_count`, are divided out first:
//! D/u^k − P_{≥k}/u^k is analytic on the disc, and by the maximum principle it is
//! bounded by E + Σ_{i<k}|p_i| there.

use crate::roots::{AdaptiveSign, Dyadic, IsolatingInterval, SturmSequence, isolate_roots_in, refine_root};
use crate::series::TaylorModel;
use rug::{Integer, Rational};

/// One certified root: u = λ1/Λ ∈ [lo, hi], exactly one zero of D there.
#[derive(Clone, Debug)]
pub struct ProvedRoot {
    pub lo: Rational,
    pub hi: Rational,
}

/// What [`prove_roots`] established.
#[derive(Clone, Debug)]
pub struct RootProof {
    /// The first eigenvalues in (0, Λ·u_end], in order, each proved.
    pub roots: Vec<ProvedRoot>,
    /// Why no further root is certified (`None` if all wanted were).
    pub stopped: Option<String>,
    /// True when the proof ran out of range: no further eigenvalue below
    /// Λ·u_end (proved), so a larger Λ is needed for more modes.
    pub range_exhausted: bool,
    /// The bound E used, on the scale of the reduced P (λ1^k divided out).
    pub bound: Rational,
    /// The sup-norm scale Σ|p_k| of the reduced P, to set E in proportion.
    pub scale: Rational,
}

/// A short decimal for messages (6 significant digits).
fn approx(x: &Rational) -> String {
    format!("{:.6}", rug::Float::with_val(64, x))
}

fn eval(p: &[Integer], x: &Rational) -> Rational {
    let mut acc = Rational::new();
    for c in p.iter().rev() {
        acc *= x;
        acc += c;
    }
    acc
}

fn derivative(p: &[Integer]) -> Vec<Integer> {
    p.iter()
        .enumerate()
        .skip(1)
        .map(|(k, c)| Integer::from(c * k as u32))
        .collect()
}

fn dyadic_of(r: &Rational) -> Option<Dyadic> {
    // r = m / 2^e exactly
    let den = r.denom();
    if !den.is_power_of_two() {
        return None;
    }
    Some(Dyadic {
        mantissa: r.numer().clone(),
        exponent: -(den.significant_bits() as i32 - 1),
    })
}

/// The exact polynomial and the bound on the integer scale: P = 2^g Σ N_k u^k,
/// E ≤ 2^g·ebar, with the rigid-body order k divided out.
struct Scaled {
    n: Vec<Integer>,
    ebar: Integer,
    bound: Rational,
    scale: Rational,
}

fn scaled_polynomial(det: &TaylorModel, rigid: usize) -> Result<Scaled, String> {
    let coeffs: Vec<Rational> = det
        .coeffs
        .iter()
        .map(|c| {
            c.to_rational()
                .ok_or_else(|| "the determinant model is not finite".to_string())
        })
        .collect::<Result<_, _>>()?;
    let mut e = det.rem.to_rational().ok_or("the remainder bound is not finite")?;
    for c in coeffs.iter().take(rigid) {
        e += Rational::from(c.abs_ref());
    }
    let reduced: Vec<Rational> = coeffs.into_iter().skip(rigid).collect();
    if reduced.is_empty() || e == 0 {
        return Err("the determinant model is degenerate".into());
    }
    // round the coefficients to the grid 2^g ≤ E/(4·len), adding the change to E
    let target = Rational::from(&e / (4 * reduced.len() as u32));
    let mut g: i64 = 0;
    let two = Rational::from(2);
    let mut step = Rational::from(1);
    while step > target {
        step /= &two;
        g -= 1;
    }
    while Rational::from(&step * 2u32) <= target {
        step *= &two;
        g += 1;
    }
    let mut n = Vec::with_capacity(reduced.len());
    let mut scale = Rational::new();
    for c in &reduced {
        let q = Rational::from(c / &step).round();
        let rounded = Rational::from(q.numer() * &step);
        e += Rational::from(c - &rounded).abs();
        scale += Rational::from(c.abs_ref());
        n.push(q.numer().clone());
    }
    let mut ebar = Rational::from(&e / &step).ceil().numer().clone();
    // trailing coefficients far below E only add Sturm work: move them into E
    // (|Σ_{k>d} N_k u^k| ≤ Σ_{k>d} |N_k| on the disc), up to a quarter of E
    let budget = Integer::from(&ebar / 4u32);
    let mut dropped = Integer::new();
    while n.len() > 2 {
        let last = Integer::from(n[n.len() - 1].abs_ref());
        if Integer::from(&dropped + &last) > budget {
            break;
        }
        dropped += last;
        n.pop();
    }
    ebar += dropped;
    while n.last().is_some_and(|c| c.is_zero()) {
        n.pop();
    }
    let _ = g;
    Ok(Scaled {
        bound: Rational::from(&ebar * &step),
        n,
        ebar,
        scale,
    })
}

/// A root of one of the band polynomials N ∓ ebar, with its bracket.
#[derive(Clone)]
struct Event {
    /// +1: P = +E here; −1: P = −E.
    kind: i32,
    lo: Dyadic,
    hi: Dyadic,
}

struct Band {
    poly: Vec<Integer>,
    signs: AdaptiveSign,
}

impl Band {
    fn new(poly: Vec<Integer>) -> Band {
        let signs = AdaptiveSign::new(poly.clone());
        Band { poly, signs }
    }

    fn sign(&self, x: &Dyadic) -> i32 {
        self.signs.sign_at(x)
    }

    /// Halve the bracket, keeping the root.
    fn bisect(&self, e: &mut Event) {
        let sa = self.sign(&e.lo);
        let mut m = e.lo.midpoint(&e.hi);
        if self.sign(&m) == 0 {
            // m is the root itself: shrink around it by a tiny margin
            m = m.midpoint(&e.hi);
        }
        if self.sign(&m) == sa {
            e.lo = m;
        } else {
            e.hi = m;
        }
    }
}

fn lt(a: &Dyadic, b: &Dyadic) -> bool {
    a.to_rational() < b.to_rational()
}

/// Prove the first `wanted` real roots of D in (0, u_end] from the model
/// `det` of D(Λu), with `rigid` rigid-body roots at 0, each root enclosed to
/// a relative width 2^-rel_bits.
pub fn prove_roots(det: &TaylorModel, rigid: usize, wanted: usize, u_end: &Rational, rel_bits: u32) -> RootProof {
    let fail = |bound: Rational, scale: Rational, why: String| RootProof {
        roots: Vec::new(),
        stopped: Some(why),
        range_exhausted: false,
        bound,
        scale,
    };
    let s = match scaled_polynomial(det, rigid) {
        Ok(s) => s,
        Err(why) => return fail(Rational::new(), Rational::new(), why),
    };
    let (bound, scale) = (s.bound.clone(), s.scale.clone());
    let zero = Rational::new();
    let p0 = eval(&s.n, &zero);
    if Rational::from(p0.abs_ref()) <= s.ebar {
        return fail(
            bound,
            scale,
            format!(
                "|D| is not separated from 0 at λ1 = 0 (the bound is too large, or λ1 = 0 has order above {rigid})"
            ),
        );
    }
    let mut upper = s.n.clone();
    upper[0] -= &s.ebar;
    let mut lower = s.n.clone();
    lower[0] += &s.ebar;
    let bands = [Band::new(upper), Band::new(lower)];
    let Some(end) = dyadic_of(u_end) else {
        return fail(bound, scale, "u_end must be dyadic".into());
    };
    let mut events: Vec<Event> = Vec::new();
    for (b, kind) in bands.iter().zip([1, -1]) {
        let sturm = SturmSequence::new(&b.poly);
        if sturm.polynomial().len() != b.poly.len() {
            return fail(
                bound,
                scale,
                "P ∓ E has a multiple root (P touches the band edge)".into(),
            );
        }
        if b.sign(&end) == 0 {
            return fail(bound, scale, "the band edge meets the end of the range".into());
        }
        for iso in isolate_roots_in(&sturm, &Dyadic::zero(), &end) {
            events.push(Event {
                kind,
                lo: iso.lo,
                hi: iso.hi,
            });
        }
    }
    // make the brackets pairwise disjoint (roots of P − E and P + E differ)
    loop {
        events.sort_by_key(|a| a.lo.to_rational());
        let overlap = (0..events.len().saturating_sub(1)).find(|&i| lt(&events[i + 1].lo, &events[i].hi));
        let Some(i) = overlap else { break };
        for j in [i, i + 1] {
            let band = &bands[usize::from(events[j].kind < 0)];
            let mut e = events[j].clone();
            band.bisect(&mut e);
            events[j] = e;
        }
    }
    let mut sign = p0.cmp0() as i32;
    let mut roots = Vec::new();
    let mut k = 0;
    let deriv = derivative(&s.n);
    let m2: Integer =
        s.n.iter()
            .enumerate()
            .map(|(k, c)| Integer::from(c.abs_ref()) * (k * k.saturating_sub(1)) as u64)
            .sum();
    while roots.len() < wanted {
        let Some(enter) = events.get(k) else {
            return RootProof {
                roots,
                stopped: Some(format!("no further eigenvalue below λ1 = {} Λ", u_end)),
                range_exhausted: true,
                bound,
                scale,
            };
        };
        if enter.kind != sign {
            return RootProof {
                roots,
                stopped: Some("internal: band edges out of order".into()),
                range_exhausted: false,
                bound,
                scale,
            };
        }
        let Some(exit) = events.get(k + 1) else {
            return RootProof {
                roots,
                stopped: Some("|D| ≤ E up to the end of the range: the bound is too large".into()),
                range_exhausted: false,
                bound,
                scale,
            };
        };
        if exit.kind == enter.kind {
            return RootProof {
                roots,
                stopped: Some(format!(
                    "near λ1 ≈ {} Λ, |P| dips below the bound without crossing: two close eigenvalues or none, so the mode index above is not proved",
                    approx(&enter.lo.to_rational())
                )),
                range_exhausted: false,
                bound,
                scale,
            };
        }
        // refine both edges, then check the component's theorems exactly
        let refine = |e: &Event| {
            let band = &bands[usize::from(e.kind < 0)];
            let iso = IsolatingInterval {
                lo: e.lo.clone(),
                hi: e.hi.clone(),
            };
            let r = refine_root(&band.poly, &iso, rel_bits + 4);
            (r.lo.to_rational().expect("finite"), r.hi.to_rational().expect("finite"))
        };
        let (l, _) = refine(enter);
        let (_, r) = refine(exit);
        let ebar = Rational::from(&s.ebar);
        let at_l = eval(&s.n, &l) * sign;
        let at_r = eval(&s.n, &r) * -sign;
        if at_l <= ebar || at_r <= ebar {
            return RootProof {
                roots,
                stopped: Some("an edge check failed after refinement".into()),
                range_exhausted: false,
                bound,
                scale,
            };
        }
        let slope = eval(&deriv, &l).abs();
        let drift = &m2 * Rational::from(&r - &l);
        let cauchy = &ebar / (1 - Rational::from(&r));
        if slope - drift <= cauchy {
            return RootProof {
                roots,
                stopped: Some(format!(
                    "near λ1 ≈ {} Λ the slope of P does not dominate the bound: uniqueness not proved",
                    approx(&l)
                )),
                range_exhausted: false,
                bound,
                scale,
            };
        }
        roots.push(ProvedRoot { lo: l, hi: r });
        sign = -sign;
        k += 2;
    }
    RootProof {
        roots,
        stopped: None,
        range_exhausted: false,
        bound,
        scale,
    }
}
