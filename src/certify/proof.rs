//! From a Taylor model of D to theorems about its roots (docs/method.md §5.3).
//!
//! Given an exact polynomial P and a bound E with |D − P| ≤ E on the unit disc
//! of u = λ1/Λ, the real zeros of D on [0, u_end] lie in the set |P| ≤ E,
//! whose boundary points are the real roots of P − E and P + E.  Both are
//! isolated by Descartes' rule on halvings (a Sturm sequence where that does
//! not decide), so the set is known exactly as a union of intervals
//! ("components"). Then:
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

use super::stop::ProofStop;
use crate::poly::{zpoly_derivative, zpoly_eval};
use crate::roots::{
    AdaptiveSign, Dyadic, IsolatingInterval, SturmSequence, descartes_root_free, isolate_by_descartes, isolate_roots_in,
};
use crate::series::TaylorModel;
use rug::float::Round;
use rug::{Float, Integer, Rational};

/// One certified root: u = λ1/Λ ∈ [lo, hi], exactly one zero of D there.
#[derive(Clone, Debug)]
pub struct ProvedRoot {
    /// Lower end of the u-interval.
    pub lo: Rational,
    /// Upper end of the u-interval.
    pub hi: Rational,
}

/// What [`prove_roots`] established.
#[derive(Clone, Debug)]
pub struct RootProof {
    /// The first eigenvalues in (0, Λ·u_end], in order, each proved.
    pub roots: Vec<ProvedRoot>,
    /// Why no further root is certified (`None` if all wanted were).
    pub stopped: Option<ProofStop>,
    /// True when the proof ran out of range: no further eigenvalue below
    /// Λ·u_end (proved), so a larger Λ is needed for more modes.
    pub range_exhausted: bool,
    /// The bound E used, on the scale of the reduced P (λ1^k divided out).
    pub bound: Rational,
    /// The sup-norm scale Σ|p_k| of the reduced P, to set E in proportion.
    pub scale: Rational,
    /// Where the band |P| ≤ E next begins above the last proved root
    /// (`None`: nowhere below u_end); |D| > 0 on the gap in between.
    pub next_event: Option<Rational>,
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
pub(super) struct Scaled {
    pub(super) n: Vec<Integer>,
    pub(super) ebar: Integer,
    bound: Rational,
    scale: Rational,
}

pub(super) fn scaled_polynomial(det: &TaylorModel, rigid: usize) -> Result<Scaled, ProofStop> {
    let coeffs: Vec<Rational> = det
        .coeffs()
        .iter()
        .map(|c| c.to_rational().ok_or(ProofStop::DeterminantNotFinite))
        .collect::<Result<_, _>>()?;
    let mut e = det.remainder().to_rational().ok_or(ProofStop::RemainderNotFinite)?;
    for c in coeffs.iter().take(rigid) {
        e += Rational::from(c.abs_ref());
    }
    let reduced: Vec<Rational> = coeffs.into_iter().skip(rigid).collect();
    if reduced.is_empty() || e == 0 {
        return Err(ProofStop::DegenerateModel);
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
    /// The relative bits the bracket was last narrowed to (0: as isolated).
    bits: u32,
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

    /// Narrow the bracket to about `bits` relative bits, keeping the root
    /// (Newton's points, proved by signs: [`AdaptiveSign::refine_bracket`]).
    fn narrow(&self, e: &mut Event, bits: u32) {
        let iso = IsolatingInterval {
            lo: e.lo.clone(),
            hi: e.hi.clone(),
        };
        (e.lo, e.hi) = self.signs.refine_bracket(&iso, bits);
        e.bits = bits;
    }
}

fn lt(a: &Dyadic, b: &Dyadic) -> bool {
    a.to_rational() < b.to_rational()
}

/// What one walk along (0, end] of the band |P| ≤ E established.
struct Walk {
    roots: Vec<ProvedRoot>,
    stopped: Option<ProofStop>,
    range_exhausted: bool,
    /// The left end of the first band event not consumed by a proved root
    /// (`None`: no further event up to `end`): |P| > E on [last root, this).
    next_event: Option<Rational>,
}

/// Walk the components of |P| ≤ E on (0, end] from u = 0 (|P(0)| > E
/// checked by the caller) and prove the first `wanted` roots (module notes).
fn walk(s: &Scaled, wanted: usize, end: &Dyadic, rel_bits: u32) -> Walk {
    let done = |roots: Vec<ProvedRoot>, why: Option<ProofStop>, exhausted: bool, next: Option<Rational>| Walk {
        roots,
        stopped: why,
        range_exhausted: exhausted,
        next_event: next,
    };
    let zero = Rational::new();
    let p0 = zpoly_eval(&s.n, &zero);
    let mut upper = s.n.clone();
    upper[0] -= &s.ebar;
    let mut lower = s.n.clone();
    lower[0] += &s.ebar;
    let bands = [Band::new(upper), Band::new(lower)];
    let mut events: Vec<Event> = Vec::new();
    for (b, kind) in bands.iter().zip([1, -1]) {
        if b.sign(end) == 0 {
            return done(Vec::new(), Some(ProofStop::BandEdgeAtEnd), false, Some(zero));
        }
        // Descartes' rule on halvings isolates the band edges, each a simple
        // root (none at all, as a rule, on the negative half-line); where it
        // does not decide (a multiple root), the range may still be proved
        // free, and otherwise the Sturm chain isolates them
        let isolated = match isolate_by_descartes(&b.poly, end) {
            Some(roots) => roots,
            None if descartes_root_free(&b.poly, end) => continue,
            None => {
                let sturm = SturmSequence::new(&b.poly);
                if sturm.polynomial().len() != b.poly.len() {
                    return done(Vec::new(), Some(ProofStop::BandEdgeTouched), false, Some(zero));
                }
                isolate_roots_in(&sturm, &Dyadic::zero(), end)
            }
        };
        for iso in isolated {
            events.push(Event {
                kind,
                lo: iso.lo,
                hi: iso.hi,
                bits: 0,
            });
        }
    }
    // make the brackets pairwise disjoint (roots of P − E and P + E differ,
    // by about 2E/|P'|, so the bits asked double until they part)
    loop {
        events.sort_by_key(|a| a.lo.to_rational());
        let overlap = (0..events.len().saturating_sub(1)).find(|&i| lt(&events[i + 1].lo, &events[i].hi));
        let Some(i) = overlap else { break };
        for j in [i, i + 1] {
            let band = &bands[usize::from(events[j].kind < 0)];
            let bits = events[j].bits.saturating_mul(2).max(8);
            band.narrow(&mut events[j], bits);
        }
    }
    let mut sign = p0.cmp0() as i32;
    let mut roots = Vec::new();
    let mut k = 0;
    let deriv = zpoly_derivative(&s.n);
    let m2: Integer =
        s.n.iter()
            .enumerate()
            .map(|(k, c)| Integer::from(c.abs_ref()) * (k * k.saturating_sub(1)) as u64)
            .sum();
    while roots.len() < wanted {
        let Some(enter) = events.get(k) else {
            return done(
                roots,
                Some(ProofStop::RangeExhausted { end: end.to_rational() }),
                true,
                None,
            );
        };
        let next = Some(enter.lo.to_rational());
        if enter.kind != sign {
            return done(roots, Some(ProofStop::BandEdgesOutOfOrder), false, next);
        }
        let Some(exit) = events.get(k + 1) else {
            return done(roots, Some(ProofStop::BoundTooLarge), false, next);
        };
        if exit.kind == enter.kind {
            let why = ProofStop::ComponentNotCrossed {
                near: enter.lo.to_rational(),
            };
            return done(roots, Some(why), false, next);
        }
        // refine both edges, then check the component's theorems exactly
        let refine = |e: &Event| {
            let band = &bands[usize::from(e.kind < 0)];
            let mut e = e.clone();
            band.narrow(&mut e, rel_bits + 4);
            (e.lo.to_rational(), e.hi.to_rational())
        };
        let (l, _) = refine(enter);
        let (_, r) = refine(exit);
        let ebar = Rational::from(&s.ebar);
        let at_l = zpoly_eval(&s.n, &l) * sign;
        let at_r = zpoly_eval(&s.n, &r) * -sign;
        if at_l <= ebar || at_r <= ebar {
            return done(roots, Some(ProofStop::EdgeCheckFailed), false, next);
        }
        let slope = zpoly_eval(&deriv, &l).abs();
        let drift = &m2 * Rational::from(&r - &l);
        let cauchy = &ebar / (1 - Rational::from(&r));
        if slope - drift <= cauchy {
            let why = ProofStop::UniquenessNotProved { near: l.clone() };
            return done(roots, Some(why), false, next);
        }
        roots.push(ProvedRoot { lo: l, hi: r });
        sign = -sign;
        k += 2;
    }
    let next = events.get(k).map(|e| e.lo.to_rational());
    done(roots, None, false, next)
}

/// Prove the first `wanted` real roots of D in (0, u_end] from the model
/// `det` of D(Λu), with `rigid` rigid-body roots at 0, each root enclosed to
/// a relative width 2^-rel_bits.
pub fn prove_roots(det: &TaylorModel, rigid: usize, wanted: usize, u_end: &Rational, rel_bits: u32) -> RootProof {
    let fail = |bound: Rational, scale: Rational, why: ProofStop| RootProof {
        roots: Vec::new(),
        stopped: Some(why),
        range_exhausted: false,
        bound,
        scale,
        next_event: Some(Rational::new()),
    };
    let s = match scaled_polynomial(det, rigid) {
        Ok(s) => s,
        Err(why) => return fail(Rational::new(), Rational::new(), why),
    };
    let (bound, scale) = (s.bound.clone(), s.scale.clone());
    let p0 = zpoly_eval(&s.n, &Rational::new());
    if Rational::from(p0.abs_ref()) <= s.ebar {
        return fail(bound, scale, ProofStop::NotSeparatedAtZero { rigid: Some(rigid) });
    }
    let Some(end) = dyadic_of(u_end) else {
        return fail(bound, scale, ProofStop::EndNotDyadic);
    };
    let w = walk(&s, wanted, &end, rel_bits);
    RootProof {
        roots: w.roots,
        stopped: w.stopped,
        range_exhausted: w.range_exhausted,
        bound,
        scale,
        next_event: w.next_event,
    }
}

/// The rest of the spectrum in the disc, proved from the same model as
/// [`prove_roots`]: every negative real eigenvalue, and the number of non-real
/// ones (docs/method.md §5.7).
#[derive(Clone, Debug)]
pub struct SpectrumProof {
    /// Every real root of D in [−neg_end, 0), in increasing order (most
    /// negative first), each proved as in [`prove_roots`]; `u = λ1/Λ`.
    pub negative: Vec<ProvedRoot>,
    /// The negative range covered: no other real root in [−neg_end, 0).
    /// Less than the range asked when the walk stopped (`negative_stopped`).
    pub neg_end: Rational,
    /// Why the negative walk did not reach the end of the range.
    pub negative_stopped: Option<ProofStop>,
    /// The radius ρ (in u) of the circle of the count, and the number of
    /// zeros of D/λ1^k inside |u| < ρ (Rouché and the argument principle on
    /// the exact P); `Err` says why no count was proved.
    pub disc: std::result::Result<(Rational, usize), ProofStop>,
    /// Non-real zeros of D in |u| < ρ (total minus the proved real ones).
    pub complex_count: Option<usize>,
}

/// Prove the negative real roots of D in [−u_end, 0) (the walk of
/// [`prove_roots`] on P(−u): Cauchy's estimate is symmetric in u) and count
/// all zeros of D/λ1^k in a disc |u| < ρ that holds the proved positive roots
/// `positive` (ρ in the gap above the last one, where |P| > E).
pub fn prove_spectrum(
    det: &TaylorModel,
    rigid: usize,
    positive: &RootProof,
    u_end: &Rational,
    rel_bits: u32,
) -> SpectrumProof {
    let fail = |why: ProofStop| SpectrumProof {
        negative: Vec::new(),
        neg_end: Rational::new(),
        negative_stopped: Some(why.clone()),
        disc: Err(why),
        complex_count: None,
    };
    let s = match scaled_polynomial(det, rigid) {
        Ok(s) => s,
        Err(why) => return fail(why),
    };
    if Rational::from(zpoly_eval(&s.n, &Rational::new()).abs_ref()) <= s.ebar {
        return fail(ProofStop::NotSeparatedAtZero { rigid: None });
    }
    let Some(end) = dyadic_of(u_end) else {
        return fail(ProofStop::EndNotDyadic);
    };
    // P(−u): the negative half-line walked as the positive one
    let reflected = Scaled {
        n: s.n
            .iter()
            .enumerate()
            .map(|(k, c)| if k % 2 == 1 { Integer::from(-c) } else { c.clone() })
            .collect(),
        ebar: s.ebar.clone(),
        bound: s.bound.clone(),
        scale: s.scale.clone(),
    };
    let w = walk(&reflected, usize::MAX, &end, rel_bits);
    // the walk proves all roots up to `end` when it ends exhausted; otherwise
    // up to the first event it could not resolve
    let neg_end = if w.range_exhausted {
        u_end.clone()
    } else {
        w.next_event.clone().unwrap_or_default()
    };
    let mut negative: Vec<ProvedRoot> = w
        .roots
        .iter()
        .map(|r| ProvedRoot {
            lo: Rational::from(-&r.hi),
            hi: Rational::from(-&r.lo),
        })
        .collect();
    negative.reverse();
    // a walk for every root ends exhausted or with a reason
    let negative_stopped = if w.range_exhausted { None } else { w.stopped.clone() };
    // the circle: in the gap above the last proved positive root, inside the
    // negative range proved, and below the end of the range
    let gap_top = positive.next_event.clone().unwrap_or_else(|| u_end.clone());
    let gap_bottom = positive.roots.last().map(|r| r.hi.clone()).unwrap_or_default();
    let rho = dyadic_between(&gap_bottom, &Rational::from(&gap_top).min(neg_end.clone()));
    // a real eigenvalue is counted inside the disc by its enclosure: one the
    // circle crosses could lie on either side (the positive ones lie below it)
    let crossed = |rho: &Rational| {
        negative
            .iter()
            .any(|r| r.lo <= Rational::from(-rho) && Rational::from(-rho) <= r.hi)
    };
    let disc = match rho {
        None => Err(ProofStop::NoSeparatingCircle),
        Some(rho) if crossed(&rho) => Err(ProofStop::CircleThroughEnclosure { radius: rho }),
        Some(rho) => match super::winding::rounded_winding_count(&s.n, &s.ebar, &rho) {
            Some(z) => Ok(z),
            None => exact_winding_count(&s, &rho),
        }
        .map(|z| (rho, z)),
    };
    let complex_count = match &disc {
        Ok((rho, z)) => {
            let real = negative.iter().filter(|r| Rational::from(-&r.lo) < *rho).count()
                + positive.roots.iter().filter(|r| r.hi < *rho).count();
            z.checked_sub(real)
        }
        Err(_) => None,
    };
    SpectrumProof {
        negative,
        neg_end,
        negative_stopped,
        disc,
        complex_count,
    }
}

/// The number of zeros of D/λ1^k (k = `rigid`) inside |u| < ρ, counted with
/// multiplicity, for a model D(Λu) = P(u) + e(u), |e| ≤ E on |u| ≤ 1, when
/// |P| > E is proved on the circle |u| = ρ (docs/method.md §5.7 step 2: the
/// winding number of P with local Taylor bounds, then Rouché).  The model
/// may hold for a whole family of determinants at once (a λ2 cell,
/// `TaylorModelRing::with_lambda2_radius`): the count then holds for each
/// member, provided each vanishes to order ≥ k at λ1 = 0.  `None` when the
/// circle is not proved (|P| ≤ E near it, or a degenerate model); the exact
/// fallback of the spectrum proof is not tried, so a failure is cheap.
///
/// ```
/// use amdm::certify::zeros_in_disc;
/// use amdm::series::TaylorModel;
/// use rug::{Float, Rational};
/// // P(u) = (u − 1/4)(u + 1/8), E = 2^-20: two zeros in |u| < 1/2, none in |u| < 1/16
/// let c = |x: f64| Float::with_val(64, x);
/// let m = TaylorModel::new(vec![c(-1.0 / 32.0), c(-1.0 / 8.0), c(1.0)], &c(1.0 / 1048576.0));
/// assert_eq!(zeros_in_disc(&m, 0, &Rational::from((1, 2))), Some(2));
/// assert_eq!(zeros_in_disc(&m, 0, &Rational::from((1, 16))), Some(0));
/// ```
pub fn zeros_in_disc(det: &TaylorModel, rigid: usize, rho: &Rational) -> Option<usize> {
    let s = scaled_polynomial(det, rigid).ok()?;
    super::winding::rounded_winding_count(&s.n, &s.ebar, rho)
}

/// A short dyadic strictly between a and b (a < b), nearer the middle.
pub(crate) fn dyadic_between(a: &Rational, b: &Rational) -> Option<Rational> {
    if a >= b {
        return None;
    }
    let width = Rational::from(b - a);
    let mut step = Rational::from(1);
    while step > Rational::from(&width / 4u32) {
        step /= 2u32;
    }
    let mid = Rational::from(a + b) / 2u32;
    let r = Rational::from(&mid / &step).floor() * &step;
    (r > *a && r < *b).then_some(r)
}

/// Gaussian integer numerators over one common positive integer denominator.
struct GaussianPoint {
    re: Integer,
    im: Integer,
}

/// The number of zeros of D/λ1^k inside |u| < ρ: the winding number of the
/// exact P around 0 on the circle, where |P| > E is proved everywhere, so D
/// has as many zeros inside as P (Rouché).  The circle is covered by the
/// rational points ρ((1 − t²) + 2ti)/(1 + t²) of each quadrant (t dyadic);
/// on the arc from t_a to t_b, |P(z) − P(z_a)| ≤ L·2ρ(t_b − t_a) with
/// L = Σ k|p_k|ρ^{k−1} ≥ sup|P'|, and the arc is accepted when that is below
/// |P(z_a)| − E.  Then P stays in a disc about P(z_a) that excludes 0, so the
/// polygon of the P(z_a) has P's winding number, counted exactly.
fn exact_winding_count(s: &Scaled, rho: &Rational) -> std::result::Result<usize, ProofStop> {
    let d = s.n.len();
    let mut lip = Rational::new();
    let mut pw = Rational::from(1);
    for (k, c) in s.n.iter().enumerate().skip(1) {
        lip += Rational::from(c.abs_ref()) * k as u32 * &pw;
        pw *= rho;
    }
    // M2 = Σ k(k−1)|p_k|ρ^{k−2} ≥ sup|P″| on the disc |u| ≤ ρ
    let mut curv = Rational::new();
    let mut pw = Rational::from(1);
    for (k, c) in s.n.iter().enumerate().skip(2) {
        curv += Rational::from(c.abs_ref()) * (k * (k - 1)) as u32 * &pw;
        pw *= rho;
    }
    let ebar = Rational::from(&s.ebar);
    let up = |r: &Rational| Float::with_val_round(64, r, Round::Up).0;
    let (lip_up, curv_up, ebar_up) = (up(&lip), up(&curv), up(&ebar));
    // P and P′ at ρ i^q ((1 − t²) + 2t i)/(1 + t²), t = a/2^j, as Gaussian
    // rationals: (P numerator, its denominator, P′ numerator, its denominator)
    let eval_at = |q: u32, a: &Integer, j: u32| -> (GaussianPoint, Integer, GaussianPoint, Integer) {
        let two_j = Integer::from(1) << j;
        let t2 = Integer::from(a * a);
        let s2 = Integer::from(&two_j * &two_j);
        let (mut x, mut y) = (Integer::from(&s2 - &t2), Integer::from(a * &two_j) * 2u32);
        for _ in 0..q {
            // multiply by i
            let nx = Integer::from(-&y);
            y = x;
            x = nx;
        }
        let qden = Integer::from(&s2 + &t2) * rho.denom();
        let (x, y) = (x * rho.numer(), y * rho.numer());
        // Horner on numerators: acc = acc·(x + iy) + n_k qden^{d−1−k}
        // and for P′ = Σ k p_k z^{k−1} over qden^{d−2}: dacc = dacc·(x + iy) + acc
        let mut re = Integer::from(&s.n[d - 1]);
        let mut im = Integer::new();
        let (mut dre, mut dim) = (Integer::new(), Integer::new());
        let mut qpow = Integer::from(1);
        let mut dpow = Integer::from(1);
        for (i, c) in s.n[..d - 1].iter().rev().enumerate() {
            if i > 0 {
                dpow *= &qden;
            }
            let ndre = Integer::from(&dre * &x) - Integer::from(&dim * &y) + &re;
            let ndim = Integer::from(&dre * &y) + Integer::from(&dim * &x) + &im;
            dre = ndre;
            dim = ndim;
            qpow *= &qden;
            let nre = Integer::from(&re * &x) - Integer::from(&im * &y) + Integer::from(c * &qpow);
            let nim = Integer::from(&re * &y) + Integer::from(&im * &x);
            re = nre;
            im = nim;
        }
        // value = (re + i im) / qden^{d−1}, derivative (dre + i dim) / qden^{d−2}
        (GaussianPoint { re, im }, qpow, GaussianPoint { re: dre, im: dim }, dpow)
    };
    // the points as Gaussian integers over positive denominators: the tests
    // below need only signs and one comparison of norms, so no fraction is
    // ever reduced
    let mut polygon: Vec<GaussianPoint> = Vec::new();
    const MAX_DEPTH: u32 = 40;
    const MAX_POINTS: usize = 200_000;
    for q in 0..4u32 {
        // dyadic t = a/2^j from 0 to 1 in adaptive steps 2^-k (k ≥ 2); t
        // is a multiple of the step, so the walk lands on t = 1 exactly
        let (mut a, mut j) = (Integer::new(), 0u32);
        while Integer::from(&a >> j) < 1u32 {
            let (g, den, dg, dden) = eval_at(q, &a, j);
            // |P(z_a)|² · den² as an integer, compared with margin² · den²
            let norm2 = Integer::from(&g.re * &g.re) + Integer::from(&g.im * &g.im);
            let den2 = Integer::from(&den * &den);
            // |P(z_a)| rounded down and |P′(z_a)| rounded up
            let quotient = |num: &Integer, den: &Integer, round: Round| {
                let (n, d) = (
                    Float::with_val_round(64, num, round).0,
                    Float::with_val_round(64, den, if round == Round::Up { Round::Down } else { Round::Up }).0,
                );
                let mut q = Float::with_val_round(64, &n / &d, round).0;
                q.sqrt_round(round);
                q
            };
            let size_lo = quotient(&norm2, &den2, Round::Down);
            let dnorm2 = Integer::from(&dg.re * &dg.re) + Integer::from(&dg.im * &dg.im);
            let slope_hi = quotient(&dnorm2, &Integer::from(&dden * &dden), Round::Up);
            polygon.push(g);
            if polygon.len() > MAX_POINTS {
                return Err(ProofStop::CircleTooManyPoints);
            }
            let mut k = j.max(2);
            loop {
                // the arc from z_a has length δ ≤ 2ρ·2^−k and stays in the disc:
                // |P(z) − P(z_a)| ≤ |P′(z_a)|δ + M2 δ²/2 (Taylor) and ≤ L δ
                let delta = Float::with_val_round(64, &Rational::from(rho * 2u32), Round::Up).0 >> k;
                let taylor = {
                    let lin = Float::with_val_round(64, &slope_hi * &delta, Round::Up).0;
                    let d2 = Float::with_val_round(64, &delta * &delta, Round::Up).0;
                    let quad = Float::with_val_round(64, &curv_up * &d2, Round::Up).0 >> 1u32;
                    Float::with_val_round(64, &lin + &quad, Round::Up).0
                };
                let global = Float::with_val_round(64, &lip_up * &delta, Round::Up).0;
                let moved = if taylor < global { taylor } else { global };
                if Float::with_val_round(64, &moved + &ebar_up, Round::Up).0 < size_lo {
                    break;
                }
                let dt = Rational::from((Integer::from(1), Integer::from(1) << k));
                let margin = &ebar + Rational::from(&lip * 2u32) * rho * &dt;
                let (mnum, mden) = margin.into_numer_denom();
                let lhs = Integer::from(&norm2 * &mden) * &mden;
                let rhs = Integer::from(&mnum * &mnum) * &den2;
                if lhs > rhs {
                    break;
                }
                k += 1;
                if k > MAX_DEPTH {
                    return Err(ProofStop::CircleNotAboveBound { radius: rho.clone() });
                }
            }
            a = (a << (k - j)) + 1u32;
            j = k;
            // lowest terms, so the next step may be longer
            while j > 0 && a.is_even() {
                a >>= 1;
                j -= 1;
            }
        }
    }
    // winding number of the closed polygon about 0 (exact crossing count;
    // the denominators are positive, so the signs are the numerators')
    let mut wn: i64 = 0;
    for i in 0..polygon.len() {
        let (a, b) = (&polygon[i], &polygon[(i + 1) % polygon.len()]);
        let cross = Integer::from(&a.re * &b.im) - Integer::from(&a.im * &b.re);
        if a.im <= 0 && b.im > 0 && cross > 0 {
            wn += 1;
        } else if b.im <= 0 && a.im > 0 && cross < 0 {
            wn -= 1;
        }
    }
    usize::try_from(wn).map_err(|_| ProofStop::NegativeWinding)
}

/// A negative real eigenvalue λ1 < 0: a statically unstable (divergent)
/// mode, φ growing like e^{√(−λ1) t} in nondimensional time.
#[derive(Clone, Debug)]
pub struct NegativeEigenvalue {
    /// Its number in the spectrum (docs/method.md §5.7).
    pub index: usize,
    /// Proved bounds: exactly one eigenvalue in [lambda1_lo, lambda1_hi].
    pub lambda1_lo: Float,
    /// Upper end of the λ1 enclosure.
    pub lambda1_hi: Float,
    /// √(−λ1), rounded outward: the growth rate.
    pub growth_lo: Float,
    /// Upper end of the growth-rate enclosure.
    pub growth_hi: Float,
    /// The enclosure is as narrow as the digits asked.
    pub certified: bool,
}

/// A complex-conjugate pair λ1 = x ± iy (flutter): counted by proof, located
/// by estimate, and enclosed by proof where [`ComplexPair::enclosure`] is
/// `Ok` (docs/method.md §5.12).
#[derive(Clone, Debug)]
pub struct ComplexPair {
    /// The first of its two numbers (the pair is `index`–`index + 1`).
    pub index: usize,
    /// Estimates of x = Re λ1 and y = |Im λ1| (roots of P, MPFR, round to
    /// nearest; P is within E of D on the disc).
    pub lambda1_re: Float,
    /// Estimate of y = |Im λ1|.
    pub lambda1_im: Float,
    /// Ω = √λ1 = a ± ib (principal root): a and b ≥ 0, the growth rate.
    pub omega_re: Float,
    /// Estimate of b = |Im Ω|, the growth rate.
    pub omega_im: Float,
    /// The proved enclosure of λ1 and Ω (Rouché on a small disc about the
    /// estimate), or why there is none.
    pub enclosure: Result<super::PairEnclosure, super::PairStop>,
}

/// Everything the certificate says about the spectrum besides the positive
/// real modes, in λ1 units (docs/method.md §5.7).
#[derive(Clone, Debug)]
pub struct Spectrum {
    /// Every negative real eigenvalue in [−negative_range, 0), most negative
    /// first, each proved.
    pub negative: Vec<NegativeEigenvalue>,
    /// No other real eigenvalue lies in [−negative_range, 0) (proved).
    pub negative_range: Rational,
    /// Why the negative range is shorter than the disc of the proof.
    pub negative_stopped: Option<ProofStop>,
    /// The complex pairs inside |λ1| < disc_radius, by Re λ1.
    pub pairs: Vec<ComplexPair>,
    /// The radius of the disc of the count (λ1 units), when proved.
    pub disc_radius: Option<Rational>,
    /// Non-real eigenvalues in |λ1| < disc_radius (proved, both members of
    /// each pair counted).
    pub complex_count: Option<usize>,
    /// Why the count (or the placement of the pairs) is not proved.
    pub count_failure: Option<ProofStop>,
    /// Every eigenvalue is real and ≥ 0 by theorem ([`real_by_theorem`]):
    /// the range and the disc above are those of the proof, where the theorem
    /// needs no walk and no count.
    pub real_by_theorem: bool,
}

/// Whether every eigenvalue of `problem` at `lambda2` is real and ≥ 0 by
/// theorem (docs/method.md §5.7): with no thrust (λ2 = 0) Eq. (17) is
/// (p φ″)″ = λ1 q φ, and with p > 0 (no sharp tip), q > 0, point masses,
/// rotary inertias and springs ≥ 0 and the end conditions free, clamped,
/// pinned, sliding or springs of stiffness ≥ 0, the operator is symmetric in
/// the mass inner product ∫ q φ ψ + Σ m φψ + Σ J φ′ψ′ and its energy
/// ∫ p φ″² + Σ k_t φ² + Σ k_r φ′² is ≥ 0: each eigenvalue is the ratio of the
/// two for a real eigenfunction.  p and q are proved positive when the beam
/// is built (`model::positive_on`; a preset with β < 1 has p > 0 on [0, 1]).
///
/// ```
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::certify::real_by_theorem;
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Cone, Rational::from((3, 4))).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// assert!(real_by_theorem(&p, &Rational::new()));
/// assert!(!real_by_theorem(&p, &Rational::from(1))); // thrust: not self-adjoint
/// ```
pub fn real_by_theorem(problem: &crate::boundary::Problem, lambda2: &Rational) -> bool {
    use crate::boundary::EndCondition;
    let ends_symmetric = [&problem.left, &problem.right].iter().all(|e| match e {
        EndCondition::Spring { kt, kr } => kt.cmp0().is_ge() && kr.cmp0().is_ge(),
        _ => true,
    });
    let stations_nonnegative = problem
        .beam
        .stations()
        .iter()
        .all(|s| s.mass >= 0 && s.rotary_inertia >= 0 && s.kt >= 0 && s.kr >= 0);
    // the second-order equation has no thrust term (docs/method.md §8.1):
    // (p u′)′ + λ1 q u = 0 is symmetric with energy ∫ p u′² + Σ k u² for any λ2
    let no_thrust = *lambda2 == 0 || problem.beam.motion().order() == crate::model::Order::Second;
    no_thrust && !crate::boundary::has_sharp_tip(problem) && ends_symmetric && stations_nonnegative
}

/// The spectrum where [`real_by_theorem`] holds, stated on the proof's
/// range: no negative eigenvalue in [−range, 0) and no non-real one in the
/// disc |λ1| < range (both hold on the whole plane).
pub fn spectrum_by_theorem(range: &Rational) -> Spectrum {
    Spectrum {
        negative: Vec::new(),
        negative_range: range.clone(),
        negative_stopped: None,
        pairs: Vec::new(),
        disc_radius: Some(range.clone()),
        complex_count: Some(0),
        count_failure: None,
        real_by_theorem: true,
    }
}

impl Spectrum {
    /// True when a negative real eigenvalue is proved: the beam is statically
    /// unstable (divergence) at this thrust.
    pub fn statically_unstable(&self) -> bool {
        !self.negative.is_empty()
    }

    /// True when the numbering of every listed eigenvalue is proved: the
    /// negative range and the count both cover the disc, and the estimates
    /// found as many pairs as the count.
    pub fn numbering_proved(&self) -> bool {
        self.count_failure.is_none() && self.negative_stopped.is_none()
    }
}

/// Non-real roots u of P with |u| < ρ and Im u > 0, estimated (Aberth–Ehrlich
/// on P rounded to `prec` bits below its largest term on the disc).
fn pair_estimates(det: &TaylorModel, rigid: usize, rho: &Rational, prec: u32) -> Vec<(Float, Float)> {
    use crate::roots::complex::all_roots;
    let coeffs = &det.coeffs()[rigid.min(det.coeffs().len())..];
    let big = coeffs
        .iter()
        .filter(|c| !c.is_zero())
        .map(|c| c.get_exp().unwrap_or(i32::MIN))
        .max()
        .unwrap_or(0);
    let floor = big - prec as i32;
    let mut ints: Vec<Integer> = coeffs
        .iter()
        .map(|c| {
            let mut x = Float::with_val(c.prec(), c);
            x >>= floor;
            x.to_integer().unwrap_or_default()
        })
        .collect();
    while ints.len() > 2 && ints.last().is_some_and(|c| c.is_zero()) {
        ints.pop();
    }
    let rho_f = Float::with_val(prec, rho);
    let mut out = Vec::new();
    for z in all_roots(&ints, prec) {
        if z.abs() >= rho_f {
            continue;
        }
        let tiny = Float::with_val(prec, z.abs() >> (prec as i32 / 3));
        if z.im > tiny {
            out.push((z.re, z.im));
        }
    }
    out
}

/// The spectrum in λ1 units: the negative eigenvalues and the complex pairs of
/// `sp`, numbered together with the positive real roots `positive` of the
/// same proof (each list's members get their index from
/// [`number_spectrum`]).
pub fn spectrum_of(
    sp: &SpectrumProof,
    det: &TaylorModel,
    rigid: usize,
    lambda: &Rational,
    digits_ok: &dyn Fn(&Rational, &Rational) -> bool,
    out_prec: u32,
) -> Spectrum {
    use rug::float::Round;
    let negative: Vec<NegativeEigenvalue> = sp
        .negative
        .iter()
        .map(|r| {
            let lo = Rational::from(lambda * &r.lo);
            let hi = Rational::from(lambda * &r.hi);
            let l = Float::with_val_round(out_prec, &lo, Round::Down).0;
            let h = Float::with_val_round(out_prec, &hi, Round::Up).0;
            let (g_lo, g_hi) =
                crate::roots::sqrt_enclosure(&Float::with_val(out_prec, -&h), &Float::with_val(out_prec, -&l));
            NegativeEigenvalue {
                index: 0,
                lambda1_lo: l,
                lambda1_hi: h,
                growth_lo: g_lo,
                growth_hi: g_hi,
                certified: digits_ok(&Rational::from(-&hi), &Rational::from(-&lo)),
            }
        })
        .collect();
    let mut count_failure = sp.disc.as_ref().err().cloned();
    let mut pairs = Vec::new();
    if let (Ok((rho, _)), Some(count)) = (&sp.disc, sp.complex_count) {
        if count % 2 == 1 {
            count_failure = Some(ProofStop::OddComplexCount);
        } else if count > 0 {
            let prec = 192;
            let lam = Float::with_val(prec, lambda);
            let est = pair_estimates(det, rigid, rho, prec);
            if est.len() != count / 2 {
                count_failure = Some(ProofStop::PairsNotLocated {
                    proved: count / 2,
                    located: est.len(),
                });
            }
            for (re, im) in est {
                let x = Float::with_val(prec, &re * &lam);
                let y = Float::with_val(prec, &im * &lam);
                let w = crate::roots::complex::Complex {
                    re: x.clone(),
                    im: y.clone(),
                }
                .sqrt();
                pairs.push(ComplexPair {
                    index: 0,
                    lambda1_re: x,
                    lambda1_im: y,
                    omega_re: w.re,
                    omega_im: Float::with_val(prec, w.im.abs_ref()),
                    enclosure: Err(super::PairStop::NotAttempted),
                });
            }
            pairs.sort_by(|a, b| {
                a.lambda1_re
                    .partial_cmp(&b.lambda1_re)
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
        }
    }
    Spectrum {
        negative,
        negative_range: Rational::from(lambda * &sp.neg_end),
        negative_stopped: sp.negative_stopped.clone(),
        pairs,
        disc_radius: sp.disc.as_ref().ok().map(|(rho, _)| Rational::from(lambda * rho)),
        complex_count: sp.complex_count,
        count_failure,
        real_by_theorem: false,
    }
}

/// The one numbering (docs/method.md §5.7): every eigenvalue other than the
/// rigid-body roots at λ1 = 0, by increasing Re λ1, a complex pair taking two
/// consecutive numbers.  `positive` are the midpoints of the positive real
/// roots, in order; returns their numbers, and sets those of `spectrum`.
pub fn number_spectrum(spectrum: &mut Spectrum, positive: &[Float]) -> Vec<usize> {
    let mut next = 1;
    for n in &mut spectrum.negative {
        n.index = next;
        next += 1;
    }
    let mut out = Vec::with_capacity(positive.len());
    let mut pairs = spectrum.pairs.iter_mut().peekable();
    for x in positive {
        while let Some(p) = pairs.next_if(|p| p.lambda1_re < *x) {
            p.index = next;
            next += 2;
        }
        out.push(next);
        next += 1;
    }
    for p in pairs {
        p.index = next;
        next += 2;
    }
    out
}

#[cfg(test)]
mod tests {
    //! Synthetic models: a polynomial P with dyadic coefficients and a bound E
    //! chosen by hand, so the function the model stands for (D = P itself, or
    //! any analytic D within E of P on the disc) and its roots are known.
    use super::*;

    fn q(n: i64, d: u64) -> Rational {
        Rational::from((n, d))
    }

    /// The model P + [−E, E] (coefficients exact at 128 bits).
    fn model(p: &[Rational], e: &Rational) -> TaylorModel {
        let coeffs = p.iter().map(|c| Float::with_val(128, c)).collect();
        TaylorModel::new(coeffs, &Float::with_val(64, e))
    }

    fn contains(r: &ProvedRoot, x: &Rational) -> bool {
        r.lo <= *x && *x <= r.hi
    }

    #[test]
    fn a_crossing_component_proves_its_root() {
        // P = 1 − 4u, one root at u = 1/4; E = 2^-10
        let det = model(&[q(1, 1), q(-4, 1)], &q(1, 1024));
        let p = prove_roots(&det, 0, 1, &q(1, 2), 20);
        assert_eq!(p.stopped, None);
        assert_eq!(p.roots.len(), 1);
        let r = &p.roots[0];
        assert!(contains(r, &q(1, 4)), "[{}, {}]", r.lo, r.hi);
        // the enclosure is the component [(1 − E)/4, (1 + E)/4], edges refined outward
        assert!(r.lo <= q(1023, 4096) && r.hi >= q(1025, 4096));
        assert!(Rational::from(&r.hi - &r.lo) < q(1, 2000));
        assert_eq!(p.bound, q(1, 1024));
        assert_eq!(p.next_event, None);
    }

    #[test]
    fn asking_beyond_the_last_root_exhausts_the_range() {
        // the same model, two roots wanted: only one lies in (0, 1/2]
        let det = model(&[q(1, 1), q(-4, 1)], &q(1, 1024));
        let p = prove_roots(&det, 0, 2, &q(1, 2), 20);
        assert_eq!(p.roots.len(), 1);
        assert!(p.range_exhausted);
        assert!(
            p.stopped
                .is_some_and(|s| s.to_string().starts_with("no further eigenvalue"))
        );
    }

    #[test]
    fn a_touching_component_is_not_proved() {
        // P = (1 − 4u)², a double root at 1/4: P − E has two roots there, P + E
        // none, so |P| ≤ E is entered and left from the same side.  Both
        // D = P − E/2 (two roots) and D = P + E/2 (none) fit the model.
        let det = model(&[q(1, 1), q(-8, 1), q(16, 1)], &q(1, 128));
        let p = prove_roots(&det, 0, 1, &q(1, 2), 20);
        assert!(p.roots.is_empty());
        assert!(!p.range_exhausted);
        let why = p.stopped.expect("a reason").to_string();
        assert!(why.contains("dips below the bound without crossing"), "{why}");
        // the band begins where P = E: (1 − 4u)² = 1/128, u = (1 − 1/√128)/4 ≈ 0.2279;
        // the event is a lower bound of that (the left end of its bracket)
        let next = p.next_event.expect("the band's left end");
        assert!(next <= q(2279, 10000), "{next}");
    }

    #[test]
    fn a_band_reaching_the_end_of_the_range_is_too_wide() {
        // P = 1 − 4u, E = 1/2: |P| ≤ E on [1/8, 3/8], past u_end = 1/4
        let det = model(&[q(1, 1), q(-4, 1)], &q(1, 2));
        let p = prove_roots(&det, 0, 1, &q(1, 4), 20);
        assert!(p.roots.is_empty());
        assert_eq!(
            p.stopped.map(|s| s.to_string()).as_deref(),
            Some("|D| ≤ E up to the end of the range: the bound is too large")
        );
        assert!(p.next_event.is_some_and(|x| x <= q(1, 8)));
    }

    #[test]
    fn a_band_covering_zero_is_too_wide() {
        // E = 2 > |P(0)| = 1: no separation at λ1 = 0
        let det = model(&[q(1, 1), q(-4, 1)], &q(2, 1));
        let p = prove_roots(&det, 0, 1, &q(1, 2), 20);
        assert!(p.roots.is_empty());
        assert!(
            p.stopped
                .expect("a reason")
                .to_string()
                .starts_with("|D| is not separated from 0 at λ1 = 0")
        );
    }

    #[test]
    fn a_slope_below_cauchys_bound_does_not_prove_uniqueness() {
        // P = 1 − 9u/8 (root 8/9), E = 3/32: P crosses the band on
        // [5/6, 35/36], but |P'| = 9/8 < E/(1 − 35/36) = 27/8, so D may wiggle
        let det = model(&[q(1, 1), q(-9, 8)], &q(3, 32));
        let p = prove_roots(&det, 0, 1, &q(63, 64), 20);
        assert!(p.roots.is_empty());
        let why = p.stopped.expect("a reason").to_string();
        assert!(why.contains("uniqueness not proved"), "{why}");
    }

    #[test]
    fn the_rigid_order_must_be_right() {
        // P = u²(1 − 4u): two roots at 0, one at 1/4
        let det = model(&[q(0, 1), q(0, 1), q(1, 1), q(-4, 1)], &q(1, 1024));
        // dividing out only u¹ leaves P/u vanishing at 0: not separated
        let wrong = prove_roots(&det, 1, 1, &q(1, 2), 20);
        assert!(wrong.roots.is_empty());
        let why = wrong.stopped.expect("a reason").to_string();
        assert!(why.contains("order above 1"), "{why}");
        // with the order 2 the root at 1/4 is proved
        let right = prove_roots(&det, 2, 1, &q(1, 2), 20);
        assert_eq!(right.stopped, None);
        assert!(contains(&right.roots[0], &q(1, 4)));
    }

    #[test]
    fn a_negative_eigenvalue_is_proved_and_counted() {
        // P = (1 + 4u)(1 − 2u) = 1 + 2u − 8u²: roots −1/4 and 1/2
        let det = model(&[q(1, 1), q(2, 1), q(-8, 1)], &q(1, 1 << 20));
        let end = q(3, 4);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert!(contains(&positive.roots[0], &q(1, 2)));
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert_eq!(sp.negative.len(), 1);
        assert!(contains(&sp.negative[0], &q(-1, 4)));
        assert!(sp.negative[0].hi < 0);
        assert_eq!(sp.negative_stopped, None);
        assert_eq!(sp.neg_end, end);
        let (rho, zeros) = sp.disc.expect("a proved count");
        assert!(rho > q(1, 2) && rho < end, "{rho}");
        assert_eq!(zeros, 2);
        assert_eq!(sp.complex_count, Some(0));
    }

    #[test]
    fn a_complex_pair_is_counted_by_the_winding_number() {
        // P = (1 − 2u)(1/16 + u²): the real root 1/2 and the pair ±i/4
        let det = model(&[q(1, 16), q(-1, 8), q(1, 1), q(-2, 1)], &q(1, 1 << 24));
        let end = q(3, 4);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert_eq!(positive.stopped, None);
        assert!(contains(&positive.roots[0], &q(1, 2)));
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert!(sp.negative.is_empty());
        assert_eq!(sp.negative_stopped, None);
        assert_eq!(sp.disc.as_ref().map(|d| d.1), Ok(3));
        assert_eq!(sp.complex_count, Some(2));
        // the pair's estimate, in λ1 units with Λ = 8: λ1 = ±2i
        let spectrum = spectrum_of(&sp, &det, 0, &Rational::from(8), &|_, _| true, 64);
        assert_eq!(spectrum.count_failure, None);
        assert_eq!(spectrum.pairs.len(), 1);
        let pair = &spectrum.pairs[0];
        assert!(Float::with_val(64, pair.lambda1_re.abs_ref()) < 1e-12);
        assert!(Float::with_val(64, &pair.lambda1_im - 2u32).abs() < 1e-12);
    }

    #[test]
    fn no_circle_without_the_negative_range() {
        // P = (1 − 2u)(1 + 4u)² = 1 + 6u − 32u³: the root 1/2 is proved, but
        // the double root at −1/4 stops the negative walk short of it, so no
        // circle holds the proved modes and the count is not claimed
        let det = model(&[q(1, 1), q(6, 1), q(0, 1), q(-32, 1)], &q(1, 128));
        let end = q(3, 4);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert!(contains(&positive.roots[0], &q(1, 2)));
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert!(sp.negative.is_empty());
        let why = sp.negative_stopped.expect("a reason").to_string();
        assert!(why.contains("without crossing"), "{why}");
        assert!(sp.neg_end < q(1, 4));
        assert!(
            sp.disc
                .expect_err("no count")
                .to_string()
                .starts_with("no circle separates")
        );
        assert_eq!(sp.complex_count, None);
    }

    #[test]
    fn a_circle_through_a_negative_enclosure_proves_no_count() {
        // P = (1 − 2u)(1 + u/r), r = 311/500: the circle falls at |u| = 5/8, in
        // the band of the negative root −r (E = 1/64 makes it wide), so
        // whether that root is inside the disc is not known from its enclosure
        let r = q(311, 500);
        let a = Rational::from(r.recip_ref());
        let coeffs = [q(1, 1), Rational::from(&a - 2u32), Rational::from(&a * -2)];
        let det = model(&coeffs, &q(1, 64));
        let end = q(3, 4);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert!(contains(&positive.roots[0], &q(1, 2)));
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert_eq!(sp.negative.len(), 1);
        assert!(
            sp.negative[0].lo <= q(-5, 8) && q(-5, 8) <= sp.negative[0].hi,
            "{:?}",
            sp.negative[0]
        );
        assert_eq!(sp.disc, Err(ProofStop::CircleThroughEnclosure { radius: q(5, 8) }));
        assert_eq!(sp.complex_count, None);
    }

    // ---- the stops no preset reaches, each from a model built to make it fire

    #[test]
    fn a_model_that_is_not_finite_is_refused() {
        let nan = TaylorModel::new(
            vec![Float::with_val(64, 1), Float::with_val(64, f64::NAN)],
            &Float::with_val(64, 1e-3),
        );
        assert_eq!(
            prove_roots(&nan, 0, 1, &q(1, 2), 20).stopped,
            Some(ProofStop::DeterminantNotFinite)
        );
        // a negative or NaN remainder is made infinite by the model itself
        let inf = TaylorModel::new(
            vec![Float::with_val(64, 1), Float::with_val(64, -4)],
            &Float::with_val(64, -1),
        );
        assert_eq!(
            prove_roots(&inf, 0, 1, &q(1, 2), 20).stopped,
            Some(ProofStop::RemainderNotFinite)
        );
        let none = prove_roots(&inf, 0, 1, &q(1, 2), 20);
        assert!(none.roots.is_empty() && !none.range_exhausted);
    }

    #[test]
    fn a_degenerate_model_is_refused() {
        // nothing above the rigid order
        let det = model(&[q(0, 1), q(0, 1)], &q(1, 1024));
        assert_eq!(
            prove_roots(&det, 2, 1, &q(1, 2), 20).stopped,
            Some(ProofStop::DegenerateModel)
        );
        // E = 0: no model of anything but P itself, and the proof needs E > 0
        let exact = model(&[q(1, 1), q(-4, 1)], &q(0, 1));
        assert_eq!(
            prove_roots(&exact, 0, 1, &q(1, 2), 20).stopped,
            Some(ProofStop::DegenerateModel)
        );
        let sp = prove_spectrum(&exact, 0, &prove_roots(&exact, 0, 1, &q(1, 2), 20), &q(1, 2), 20);
        assert_eq!(sp.disc, Err(ProofStop::DegenerateModel));
        assert_eq!(sp.negative_stopped, Some(ProofStop::DegenerateModel));
    }

    #[test]
    fn a_range_ending_on_a_band_edge_is_refused() {
        // P = 1 − 4u, E = 1/2: P − E = 1/2 − 4u vanishes at u_end = 1/8 exactly
        let det = model(&[q(1, 1), q(-4, 1)], &q(1, 2));
        let p = prove_roots(&det, 0, 1, &q(1, 8), 20);
        assert!(p.roots.is_empty());
        assert_eq!(p.stopped, Some(ProofStop::BandEdgeAtEnd));
        assert_eq!(p.next_event, Some(Rational::new()));
    }

    #[test]
    fn a_band_edge_with_a_double_root_is_refused() {
        // P = E + (1 − 4u)², E = 1/128: P − E has the double root 1/4, which
        // Descartes' rule cannot isolate and the Sturm chain shows as one
        let e = q(1, 128);
        let det = model(&[Rational::from(1 + &e), q(-8, 1), q(16, 1)], &e);
        let p = prove_roots(&det, 0, 1, &q(1, 2), 20);
        assert!(p.roots.is_empty());
        assert_eq!(p.stopped, Some(ProofStop::BandEdgeTouched));
    }

    #[test]
    fn a_range_end_that_is_not_dyadic_is_refused() {
        let det = model(&[q(1, 1), q(-4, 1)], &q(1, 1024));
        assert_eq!(
            prove_roots(&det, 0, 1, &q(1, 3), 20).stopped,
            Some(ProofStop::EndNotDyadic)
        );
        let positive = prove_roots(&det, 0, 1, &q(1, 2), 20);
        let sp = prove_spectrum(&det, 0, &positive, &q(1, 3), 20);
        assert_eq!(sp.disc, Err(ProofStop::EndNotDyadic));
        // D(0) inside the band: no spectrum either
        let wide = model(&[q(1, 1), q(-4, 1)], &q(2, 1));
        let sp = prove_spectrum(&wide, 0, &positive, &q(1, 2), 20);
        assert_eq!(sp.disc, Err(ProofStop::NotSeparatedAtZero { rigid: None }));
    }

    /// P on the integer scale, as `scaled_polynomial` leaves it, with E = `ebar`.
    fn scaled(n: &[i64], ebar: i64) -> Scaled {
        Scaled {
            n: n.iter().map(|&c| Integer::from(c)).collect(),
            ebar: Integer::from(ebar),
            bound: Rational::from(ebar),
            scale: Rational::new(),
        }
    }

    #[test]
    fn the_exact_winding_count_counts_the_zeros_inside_the_circle() {
        // 2^20 (10u − 1)(5u + 1)(100u² + 1) = 2^20 (−1 + 5u − 50u² + 500u³ + 5000u⁴):
        // zeros 1/10, −1/5, ±i/10 (the rounded count's own test polynomial)
        let n: Vec<i64> = [-1i64, 5, -50, 500, 5000].iter().map(|c| c << 20).collect();
        let s = scaled(&n, 1);
        assert_eq!(exact_winding_count(&s, &q(1, 2)), Ok(4));
        assert_eq!(exact_winding_count(&s, &q(1, 8)), Ok(3));
        assert_eq!(exact_winding_count(&s, &q(1, 16)), Ok(0));
        // and the rounded count agrees
        assert_eq!(
            super::super::winding::rounded_winding_count(&s.n, &s.ebar, &q(1, 2)),
            Some(4)
        );
    }

    #[test]
    fn the_exact_winding_count_refuses_a_circle_through_a_zero() {
        // 2^20 (u² + 1/100)·100 on |u| = 1/10: the zeros ±i/10 lie on the circle
        let s = scaled(&[1 << 20, 0, 100 << 20], 1);
        assert_eq!(
            exact_winding_count(&s, &q(1, 10)),
            Err(ProofStop::CircleNotAboveBound { radius: q(1, 10) })
        );
    }

    #[test]
    fn a_circle_through_a_complex_pair_proves_no_count() {
        // P = (1 − 2u)(u² + 25/64): the root 1/2 is proved and the negative
        // half-line is free, so the circle falls at |u| = 5/8, through the
        // pair ±5i/8: the rounded count gives up and the exact one too
        let det = model(&[q(25, 64), q(-25, 32), q(1, 1), q(-2, 1)], &q(1, 1 << 24));
        let end = q(3, 4);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert!(contains(&positive.roots[0], &q(1, 2)));
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert_eq!(sp.negative_stopped, None);
        assert_eq!(sp.disc, Err(ProofStop::CircleNotAboveBound { radius: q(5, 8) }));
        assert_eq!(sp.complex_count, None);
        let spectrum = spectrum_of(&sp, &det, 0, &Rational::from(8), &|_, _| true, 64);
        assert_eq!(
            spectrum.count_failure,
            Some(ProofStop::CircleNotAboveBound { radius: q(5, 8) })
        );
    }

    #[test]
    fn a_constant_polynomial_is_counted_by_the_exact_winding_count() {
        // P = 1, E = 2^-10: no zero anywhere; the rounded count declines a
        // polynomial of degree 0, the exact count (the fallback) proves 0
        let det = model(&[q(1, 1)], &q(1, 1024));
        let end = q(1, 2);
        let positive = prove_roots(&det, 0, 1, &end, 20);
        assert!(positive.roots.is_empty() && positive.range_exhausted);
        let s = scaled_polynomial(&det, 0).unwrap();
        assert_eq!(
            super::super::winding::rounded_winding_count(&s.n, &s.ebar, &q(1, 4)),
            None
        );
        let sp = prove_spectrum(&det, 0, &positive, &end, 20);
        assert_eq!(sp.disc.as_ref().map(|d| d.1), Ok(0));
        assert_eq!(sp.complex_count, Some(0));
    }

    /// A spectrum proof with the given count in the disc |u| < 5/8.
    fn with_count(zeros: usize, complex: usize) -> SpectrumProof {
        SpectrumProof {
            negative: Vec::new(),
            neg_end: q(3, 4),
            negative_stopped: None,
            disc: Ok((q(5, 8), zeros)),
            complex_count: Some(complex),
        }
    }

    #[test]
    fn an_odd_or_unlocated_complex_count_is_not_a_numbering() {
        // P = 1 − 2u has no complex zero: a count of 1, or of one pair, cannot
        // be placed (the spectrum built from a proof that claims them)
        let det = model(&[q(1, 1), q(-2, 1)], &q(1, 1 << 20));
        let lambda = Rational::from(8);
        let odd = spectrum_of(&with_count(2, 1), &det, 0, &lambda, &|_, _| true, 64);
        assert_eq!(odd.count_failure, Some(ProofStop::OddComplexCount));
        let pair = spectrum_of(&with_count(3, 2), &det, 0, &lambda, &|_, _| true, 64);
        assert_eq!(
            pair.count_failure,
            Some(ProofStop::PairsNotLocated { proved: 1, located: 0 })
        );
        assert!(pair.pairs.is_empty());
    }
}
