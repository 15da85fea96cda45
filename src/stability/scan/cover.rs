//! The static-instability cover (docs/method.md §6.5): a negative
//! eigenvalue proved for every λ2 of a range, cell by cell, and its onset
//! from λ2 = 0⁺.

use super::follow::spectrum_from;
use super::lambda2_models::{model_in_lambda2, model_with_bound};
use super::not_proved;
use crate::boundary::{Problem, has_sharp_tip, zero_root_order};
use crate::error::{AmdmError, Result};
use crate::roots::descartes_root_free;
use crate::series::{TaylorModel, TaylorModelRing};
use rug::{Float, Rational};
use std::cell::RefCell;

/// A proof that the beam is statically unstable on a whole thrust range: for
/// every λ2 in [from, to] some eigenvalue λ1 < 0 exists.
#[derive(Clone, Debug)]
pub struct StaticInstability {
    /// The proof covers λ2 from here.
    pub from: Rational,
    /// The proof covers [from, to]; `to` is below the thrust asked when the
    /// cover stopped (`stopped` says why).
    pub to: Rational,
    /// λ2 cells of the cover, each with its own window edges x < y ≤ 0.
    pub cells: usize,
    /// Why the cover stopped short of the thrust asked (`None`: it did not).
    pub stopped: Option<CoverStop>,
    /// The onset is proved too: a negative eigenvalue exists for every λ2 in
    /// (0, from] (two models along rays from the origin, docs/method.md §6.5).
    pub onset: bool,
}

/// Why a cover of static instability ([`prove_static_instability`]) stopped
/// short of the thrust asked.
#[derive(Clone, Debug, PartialEq)]
pub enum CoverStop {
    /// The cover tried [`INSTABILITY_TRIES`] cells (proved and failed alike);
    /// `width` is the width of the next cell it would have tried at λ2 =
    /// `at`.
    Budget {
        /// Where the cover stood.
        at: Rational,
        /// The next cell width.
        width: Rational,
        /// The thrust asked.
        to: Rational,
    },
    /// A cell that failed at λ2 = `at` was halved down to
    /// 2^-[`INSTABILITY_MIN_CELL_BITS`] λ2 without a proof (an eigenvalue
    /// close to a window edge).
    TooNarrow {
        /// Where the cover stood.
        at: Rational,
    },
    /// The certified spectrum at λ2 = `above` has no negative eigenvalue
    /// (none in its whole proved negative range), and the cells from `at`
    /// towards it were halved to 2^-[`INSTABILITY_MIN_CELL_BITS`] λ2 without
    /// a proof: the negative eigenvalues may end in between (two meeting and
    /// leaving the real axis, or one crossing λ1 = 0).
    NoNegative {
        /// Where the cover stood.
        at: Rational,
        /// The nearest thrust above it whose spectrum has no negative
        /// eigenvalue.
        above: Rational,
    },
    /// A step of the cover failed (no negative eigenvalue proved where the
    /// cover starts, a model that could not be built); the reason is the
    /// step's own.
    Step(AmdmError),
}

impl std::fmt::Display for CoverStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = |r: &Rational| Float::with_val(64, r);
        match self {
            CoverStop::Budget { at, width, to } => write!(
                f,
                "the cover stopped after {INSTABILITY_TRIES} cells at λ2 = {:.6e}, its next cell {:.3e} wide, short of λ2 = {:.6}",
                x(at),
                x(width),
                x(to)
            ),
            CoverStop::TooNarrow { at } => write!(
                f,
                "the signs of D at the window edges are not proved over any λ2 cell of width 2^-{INSTABILITY_MIN_CELL_BITS} λ2 at λ2 = {:.6e} (is another eigenvalue close to the branch?)",
                x(at)
            ),
            CoverStop::NoNegative { at, above } => write!(
                f,
                "the certified spectrum at λ2 = {:.6e} has no negative eigenvalue, and no cell from λ2 = {:.6e} towards it is proved down to width 2^-{INSTABILITY_MIN_CELL_BITS} λ2 (the negative eigenvalues may end in between)",
                x(above),
                x(at)
            ),
            CoverStop::Step(why) => write!(f, "{why}"),
        }
    }
}

/// The cover starts at `to`·2^-INSTABILITY_OCTAVES.
const INSTABILITY_OCTAVES: u32 = 16;
/// A failed cell halved below 2^-INSTABILITY_MIN_CELL_BITS λ2 stops the
/// cover ([`CoverStop::TooNarrow`]).
pub const INSTABILITY_MIN_CELL_BITS: u32 = 20;
/// Most cells one cover tries, proved and failed alike (each costs two or
/// three Taylor models in λ2 and up to one certified spectrum).
pub const INSTABILITY_TRIES: usize = 200;
/// First degree in t of the models in λ2.  D(x, c + w t) is entire in λ2,
/// and the degree a cell needs grows slowly with its width: a model whose
/// sign is not proved while its last coefficient is not below E/2^16 (the
/// terms past the degree may be what E holds) is rebuilt at twice the
/// degree, and the next models start from 1.5 times the degree the last one
/// used.
const LAMBDA2_DEGREE: usize = 16;
/// Highest degree in t of the models in λ2.
const LAMBDA2_DEGREE_MAX: usize = 128;
/// Working precision of the models in λ2, in bits.
const LAMBDA2_PREC: u32 = 128;
/// A certified spectrum that proves no negative eigenvalue while its negative
/// range was cut short is asked again with twice the modes (a larger disc),
/// up to this many.
const SPECTRUM_MODES_MAX: usize = 16;
/// Windows tried in one cell before it counts as failed.
const WINDOWS_PER_CELL: usize = 3;

/// Precision and λ2-degree of the two models of the onset proof (the rays are
/// short: λ2 ≤ thrust·2^-16, so a low degree leaves a tiny remainder).
const ONSET_PREC: u32 = 192;
const ONSET_DEGREE: usize = 12;

/// The onset of static instability (docs/method.md §6.5): a proof that for
/// every λ2 in (0, w] some eigenvalue λ1 < 0 exists, from the rigid-body root
/// D(0, 0) = 0 of the unloaded beam.  On a ray λ1 = μλ2 with λ2 = w·u, one
/// Taylor model in u (`TaylorModelRing::in_lambda2` with
/// `with_lambda1_slope(μ)`) gives D = Q(u) + e(u), |e| ≤ E on |u| ≤ 1.  As
/// D vanishes at u = 0, g = D/u = (Q(u) − Q(0))/u + (e(u) − e(0))/u, and the
/// last quotient is analytic with modulus ≤ 2E on |u| = 1, hence on the disc
/// (maximum principle).  If g keeps one proved sign on [−1, 1] on the ray
/// μ = 0 and the opposite one on μ = −K, then for every λ2 = w·u, u ∈ (0, 1],
/// D(0, λ2) and D(−Kλ2, λ2) have opposite signs, so a real zero lies in
/// (−Kλ2, 0).  K is taken from the branch λ1 ≈ −κλ2 certified at λ2 = w
/// (2κ, else 4κ or 3κ/2).  `Ok(false)`: not proved (no rigid-body root at
/// λ2 = 0, a sharp tip, or signs not separated).
fn prove_onset(problem: &Problem, w: &Rational, branch: &Float, step_terms: usize) -> Result<bool> {
    if has_sharp_tip(problem) || zero_root_order(problem, &Rational::new(), false) == 0 || *branch >= 0 {
        return Ok(false);
    }
    let kappa = Float::with_val(64, -branch) / Float::with_val(64, w);
    for factor in [2.0f64, 4.0, 1.5] {
        // a short dyadic K keeps the exact weights small
        let k = Float::with_val(24, &kappa * factor)
            .to_rational()
            .ok_or_else(|| not_proved("the branch is not finite"))?;
        let mut signs = [0i32; 2];
        for (sign, slope) in signs.iter_mut().zip([Rational::new(), -k]) {
            let ring =
                TaylorModelRing::in_lambda2(ONSET_PREC, ONSET_DEGREE, Rational::new(), Rational::new(), w.clone())
                    .with_lambda1_slope(slope);
            let (det, rem) = model_with_bound(problem, &ring, step_terms)?;
            let quotient = TaylorModel::new(det.coeffs().iter().skip(1).cloned().collect(), &Float::with_val(64, 0));
            *sign = proved_sign_on_cell(&quotient, &Rational::from(&rem * 2u32))?;
        }
        if signs[0] != 0 && signs[0] == -signs[1] {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Prove that D(·, λ2) has a zero λ1 < 0 for every λ2 in [to·2^-16, to]: the
/// range is covered by consecutive cells [l, h] from below; in each, the
/// negative eigenvalues certified at l and h give window edges x < y ≤ 0
/// with an odd number of them between at both ends,
/// and at each edge one Taylor model in λ2 over the whole cell
/// (`TaylorModelRing::in_lambda2`: D(x, c + w t) = Q(t) + e, |e| ≤ E for
/// |t| ≤ 1) proves that D(x, ·) and D(y, ·) keep constant, opposite signs on
/// the cell (Q ∓ E free of roots on [−1, 1], exactly): by the intermediate
/// value theorem a zero lies in (x, y) for every λ2 of the cell.  The λ2
/// dependence is in the polynomial, so E does not grow with the cell: the
/// width is doubled after a proved cell and halved after a failed one (kept
/// once after a failure).  The cover stops when a failed cell is halved
/// below 2^-[`INSTABILITY_MIN_CELL_BITS`] λ2 or after [`INSTABILITY_TRIES`]
/// cells; what was proved by then is returned with the typed reason
/// ([`CoverStop`]).
pub fn prove_static_instability(problem: &Problem, to: &Rational, step_terms: usize) -> Result<StaticInstability> {
    let from = Rational::from(to >> INSTABILITY_OCTAVES);
    let memo: RefCell<std::collections::HashMap<String, NegativeSpectrum>> = RefCell::new(Default::default());
    // where the last spectrum of each size ended: the next one starts there
    let last_pass: RefCell<std::collections::HashMap<usize, crate::certify::FirstPass>> =
        RefCell::new(Default::default());
    // the negative eigenvalues at λ2 and their proved range; a spectrum that
    // proves none while its negative range was cut short is asked again for
    // more modes, on a larger disc
    let negative_at = |l2: &Rational| -> Result<NegativeSpectrum> {
        if let Some(x) = memo.borrow().get(&l2.to_string()) {
            return Ok(x.clone());
        }
        let mut count = 1;
        let sp = loop {
            let start = last_pass.borrow().get(&count).cloned();
            let sp = spectrum_from(problem, l2, count, step_terms, start.as_ref())?;
            last_pass.borrow_mut().insert(count, sp.last_pass.clone());
            if !sp.negative.is_empty() || sp.negative_complete || count >= SPECTRUM_MODES_MAX {
                break sp;
            }
            count *= 2;
        };
        let found = NegativeSpectrum {
            eigenvalues: sp.negative,
            range: Float::with_val(128, &sp.negative_range),
        };
        memo.borrow_mut().insert(l2.to_string(), found.clone());
        Ok(found)
    };
    // below the first cell: the onset from the rigid-body root (its branch is
    // the negative eigenvalue nearest 0)
    let onset = negative_at(&from)
        .ok()
        .and_then(|n| n.eigenvalues.iter().max_by(|a, b| a.total_cmp(b)).cloned())
        .is_some_and(|branch| prove_onset(problem, &from, &branch, step_terms).unwrap_or(false));
    let mut cells = 0;
    let mut l = from.clone();
    let mut width = from.clone();
    let partial = |reached: &Rational, cells: usize, why: CoverStop| {
        if *reached == from {
            Err(match why {
                CoverStop::Step(e) => e,
                other => not_proved(other.to_string()),
            })
        } else {
            Ok(StaticInstability {
                from: from.clone(),
                to: reached.clone(),
                cells,
                stopped: Some(why),
                onset,
            })
        }
    };
    let mut tries = 0;
    let mut failed_last = false;
    // the nearest thrust above l found with no negative eigenvalue
    let mut empty_above: Option<Rational> = None;
    let degree = std::cell::Cell::new(LAMBDA2_DEGREE);
    while l < *to {
        if tries >= INSTABILITY_TRIES {
            let why = CoverStop::Budget {
                at: l.clone(),
                width,
                to: to.clone(),
            };
            return partial(&l, cells, why);
        }
        tries += 1;
        let h = Rational::from(&l + &width).min(to.clone());
        let outcome = match prove_cell(problem, [&l, &h], &negative_at, &degree, step_terms) {
            Ok(p) => p,
            Err(why) => return partial(&l, cells, CoverStop::Step(why)),
        };
        let cell = Rational::from(&h - &l);
        match outcome {
            CellOutcome::NoNegativeAt(0) => {
                let why = not_proved(format!(
                    "no negative eigenvalue is proved at λ2 = {:.6e}",
                    Float::with_val(64, &l)
                ));
                return partial(&l, cells, CoverStop::Step(why));
            }
            CellOutcome::NoNegativeAt(_) => empty_above = Some(h.clone()),
            _ => {}
        }
        if outcome == CellOutcome::Proved {
            cells += 1;
            l = h;
            width = if failed_last { cell } else { cell * 2u32 };
            failed_last = false;
            continue;
        }
        failed_last = true;
        width = cell / 2u32;
        if width < Rational::from(&l >> INSTABILITY_MIN_CELL_BITS) {
            let why = match empty_above.take() {
                Some(above) => CoverStop::NoNegative { at: l.clone(), above },
                None => CoverStop::TooNarrow { at: l.clone() },
            };
            return partial(&l, cells, why);
        }
    }
    Ok(StaticInstability {
        from,
        to: to.clone(),
        cells,
        stopped: None,
        onset,
    })
}

/// The negative eigenvalues certified at one thrust (midpoints, most
/// negative first) and the range [−range, 0) where no other real one lies.
#[derive(Clone, Debug)]
struct NegativeSpectrum {
    eigenvalues: Vec<Float>,
    range: Float,
}

impl NegativeSpectrum {
    /// How many of the eigenvalues lie above λ1 = z.
    fn above(&self, z: &Float) -> usize {
        self.eigenvalues.iter().filter(|e| *e > z).count()
    }
}

/// A candidate edge of a window: a point of [−R, 0] that is no eigenvalue
/// at either end of the cell (R the shorter proved range), with the
/// relative width of the gap it sits in (its distance from the eigenvalues,
/// as a share of their size).
struct WindowEdge {
    at: Float,
    clearance: f64,
}

/// The candidate windows (x, y) of a cell, best first: edges between the
/// eigenvalues certified at l and at h (the midpoints of the gaps of both
/// lists together, and λ1 = 0 when `zero_edge`) such that (x, y) holds an odd
/// number of eigenvalues at both ends.  Each is ranked by its worse edge's
/// clearance, so the window follows whichever negative eigenvalue is best
/// separated from the others (near the top of the spectrum, not the most
/// negative one, which under a strong nose load lies among many).
fn candidate_windows(at_l: &NegativeSpectrum, at_h: &NegativeSpectrum, zero_edge: bool) -> Vec<(Float, Float)> {
    let range = Float::with_val(
        128,
        -if at_l.range < at_h.range {
            &at_l.range
        } else {
            &at_h.range
        },
    );
    let mut points: Vec<Float> = at_l
        .eigenvalues
        .iter()
        .chain(&at_h.eigenvalues)
        .filter(|e| **e > range)
        .cloned()
        .collect();
    points.sort_by(|a, b| b.partial_cmp(a).expect("finite"));
    let mut bounds = vec![Float::with_val(128, 0)];
    bounds.extend(points);
    bounds.push(range);
    let mut edges = Vec::with_capacity(bounds.len());
    if zero_edge {
        edges.push(WindowEdge {
            at: Float::with_val(128, 0),
            clearance: 1.0,
        });
    }
    for pair in bounds.windows(2) {
        let (top, bottom) = (&pair[0], &pair[1]);
        let width = Float::with_val(128, top - bottom);
        if width <= 0 || (zero_edge && *top == 0) {
            continue;
        }
        let size = Float::with_val(128, &*top.as_abs() + &*bottom.as_abs());
        edges.push(WindowEdge {
            at: Float::with_val(128, top + bottom) / 2u32,
            clearance: (width / size).to_f64(),
        });
    }
    let mut windows: Vec<(f64, Float, Float)> = Vec::new();
    for (i, y) in edges.iter().enumerate() {
        for x in &edges[i + 1..] {
            let inside = |sp: &NegativeSpectrum| sp.above(&x.at) - sp.above(&y.at);
            if x.at < y.at && inside(at_l) % 2 == 1 && inside(at_h) % 2 == 1 {
                windows.push((x.clearance.min(y.clearance), x.at.clone(), y.at.clone()));
            }
        }
    }
    windows.sort_by(|a, b| b.0.partial_cmp(&a.0).expect("finite"));
    windows.into_iter().map(|(_, x, y)| (x, y)).collect()
}

/// The proof of one cell [l, h] of [`prove_static_instability`]: window
/// edges x < y ≤ 0 between the eigenvalues certified at l and h
/// ([`candidate_windows`], at most [`WINDOWS_PER_CELL`] of them), and the
/// proved signs of D(x, ·) and D(y, ·) on the whole cell (a model in λ2 at
/// each edge, [`proved_sign_on_cell`]); proved when they are opposite.  A
/// failure only means that this cell is not proved (too wide for the window,
/// or an eigenvalue crossing an edge inside it), as does a spectrum without
/// a negative eigenvalue at its upper end.
fn prove_cell(
    problem: &Problem,
    [l, h]: [&Rational; 2],
    negative_at: &dyn Fn(&Rational) -> Result<NegativeSpectrum>,
    degree: &std::cell::Cell<usize>,
    step_terms: usize,
) -> Result<CellOutcome> {
    let (at_l, at_h) = (negative_at(l)?, negative_at(h)?);
    for (end, at) in [&at_l, &at_h].into_iter().enumerate() {
        if at.eigenvalues.is_empty() {
            return Ok(CellOutcome::NoNegativeAt(end));
        }
    }
    let zero_edge = zero_root_order(problem, l, false) == 0 && zero_root_order(problem, h, false) == 0;
    let c = Rational::from(l + h) / 2u32;
    let w = Rational::from(h - l) / 2u32;
    let mut signs: Vec<(Rational, i32)> = Vec::new();
    let mut sign = |edge: &Float| -> Result<i32> {
        let edge = edge.to_rational().ok_or_else(|| not_proved("not finite"))?;
        if let Some((_, s)) = signs.iter().find(|(e, _)| *e == edge) {
            return Ok(*s);
        }
        let s = sign_over_cell(problem, &edge, &c, &w, degree, LAMBDA2_PREC, step_terms)?.sign;
        signs.push((edge, s));
        Ok(s)
    };
    for (x, y) in candidate_windows(&at_l, &at_h, zero_edge).iter().take(WINDOWS_PER_CELL) {
        let sy = sign(y)?;
        if sy != 0 && sign(x)? == -sy {
            return Ok(CellOutcome::Proved);
        }
    }
    Ok(CellOutcome::NotProved)
}

/// The sign of D(x, λ2) over a whole cell, from one model in λ2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct EdgeSign {
    /// The sign D(x, ·) keeps on the cell, proved; 0 when not proved.
    pub(super) sign: i32,
    /// Not proved, and Q(−1), Q(0), Q(1) show no sign change beyond E: the
    /// bound E (the working precision) is what stands in the way, so a model
    /// at more bits may prove it.
    pub(super) limited_by_bound: bool,
}

/// The sign of D(x, ·) on [c − w, c + w], proved by one model in λ2
/// (`TaylorModelRing::in_lambda2`, docs/method.md §6.5) at `prec` bits and
/// [`proved_sign_on_cell`].  The degree starts at `degree` and is doubled
/// while the sign is not proved and the last coefficient is not below
/// E/2^16 (the terms past the degree may be what E holds); `degree` is left
/// at 1.5 times what the model used, for the next cells.
pub(super) fn sign_over_cell(
    problem: &Problem,
    x: &Rational,
    c: &Rational,
    w: &Rational,
    degree: &std::cell::Cell<usize>,
    prec: u32,
    step_terms: usize,
) -> Result<EdgeSign> {
    loop {
        let d = degree.get();
        let (det, rem) = model_in_lambda2(problem, x, c, w, d, prec, step_terms)?;
        let s = proved_sign_on_cell(&det, &rem)?;
        // the last coefficient not below E/2^16: the terms past the degree
        // may be what E holds
        let floor = Rational::from(&rem >> 16u32);
        let mut used = 0;
        let mut q = Vec::with_capacity(det.coeffs().len());
        for (k, c) in det.coeffs().iter().enumerate() {
            let c = c.to_rational().ok_or_else(|| not_proved("not finite"))?;
            if Rational::from(c.abs_ref()) >= floor {
                used = k;
            }
            q.push(c);
        }
        if s != 0 || d >= LAMBDA2_DEGREE_MAX || used + 2 < d {
            // the next cells: the degree this one used, with room to grow
            degree.set((used + used / 2 + 4).clamp(LAMBDA2_DEGREE, LAMBDA2_DEGREE_MAX));
            // Q at t = −1, 0, 1: a sign change beyond E is a zero of D(x, ·)
            // in the cell, which no precision removes
            let at = |t: i32| -> Rational { q.iter().rev().fold(Rational::new(), |acc, c| acc * t + c) };
            let clear: Vec<i32> = [-1, 0, 1]
                .into_iter()
                .map(at)
                .filter(|v| Rational::from(v.abs_ref()) > rem)
                .map(|v| v.cmp0() as i32)
                .collect();
            let changes = clear.windows(2).any(|p| p[0] != p[1]);
            return Ok(EdgeSign {
                sign: s,
                limited_by_bound: s == 0 && !changes,
            });
        }
        degree.set(2 * d);
    }
}

/// What [`prove_cell`] found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum CellOutcome {
    /// A negative eigenvalue for every λ2 of the cell.
    Proved,
    /// No window proved.
    NotProved,
    /// The certified spectrum at the cell's lower (0) or upper (1) end has no
    /// negative eigenvalue.
    NoNegativeAt(usize),
}

/// The sign D keeps on the whole cell, proved from a model Q + [−E, E] in t:
/// s = sign Q(0) with |Q(0)| > E, and Q − sE has no root on [−1, 1]
/// (Descartes' rule on the exact dyadic coefficients of Q(t) − sE and
/// Q(−t) − sE over [0, 1]), so s·D ≥ s·Q − E > 0 for every t ∈ [−1, 1].
/// 0 when this is not proved.
pub(super) fn proved_sign_on_cell(det: &TaylorModel, rem: &Rational) -> Result<i32> {
    let mut q: Vec<Rational> = det
        .coeffs()
        .iter()
        .map(|c| c.to_rational().ok_or_else(|| not_proved("a coefficient is not finite")))
        .collect::<Result<_>>()?;
    let Some(q0) = q.first_mut() else { return Ok(0) };
    let s = q0.cmp0() as i32;
    if Rational::from(q0.abs_ref()) <= *rem {
        return Ok(0);
    }
    if s > 0 {
        *q0 -= rem;
    } else {
        *q0 += rem;
    }
    // every coefficient is dyadic (MPFR values, a 64-bit bound): one power of
    // two clears the denominators
    let mut scale = rug::Integer::from(1);
    for c in &q {
        let d = c.denom();
        if !d.is_power_of_two() {
            return Err(not_proved("a coefficient is not dyadic"));
        }
        if *d > scale {
            scale = d.clone();
        }
    }
    let ints: Vec<rug::Integer> = q.iter().map(|c| Rational::from(c * &scale).numer().clone()).collect();
    let mirrored: Vec<rug::Integer> = ints
        .iter()
        .enumerate()
        .map(|(k, c)| {
            if k % 2 == 1 {
                Rational::from(-c).numer().clone()
            } else {
                c.clone()
            }
        })
        .collect();
    let unit = crate::roots::Dyadic::power_of_two(0);
    let free = descartes_root_free(&ints, &unit) && descartes_root_free(&mirrored, &unit);
    Ok(if free { s } else { 0 })
}

#[cfg(test)]
mod tests {
    //! The cover's failing cell check and its first-cell stop, from a
    //! spectrum that claims an eigenvalue where none is, and a beam without one.
    use super::*;
    use crate::boundary::EndCondition;
    use crate::certify::DEFAULT_MAX_STEP_TERMS;
    use crate::error::AmdmError;
    use crate::model::{Beam, LoadLaw, Taper, ThrustModel};

    fn uniform(model: ThrustModel) -> Problem {
        let beam = Beam::preset(Taper::Uniform, Rational::new())
            .unwrap()
            .with_load(LoadLaw::paper())
            .unwrap();
        Problem::new(beam, model, EndCondition::Free, EndCondition::Free)
    }

    /// The cell check succeeds where it should: the free–pinned beam under
    /// the nose load has one negative eigenvalue, λ1 ≈ −4.518 at λ2 = 1
    /// (tests/spectrum.rs computes it outside the engine), and none other
    /// above −1000.
    #[test]
    fn a_cell_whose_window_holds_the_negative_eigenvalue_is_proved() {
        let beam = Beam::preset(Taper::Uniform, Rational::new())
            .unwrap()
            .with_load(LoadLaw::paper())
            .unwrap();
        let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Pinned);
        let at = |x: &Rational| {
            Ok(NegativeSpectrum {
                eigenvalues: vec![Float::with_val(128, -4.518 * x.to_f64())],
                range: Float::with_val(128, 1000),
            })
        };
        let degree = std::cell::Cell::new(LAMBDA2_DEGREE);
        let (l, h) = (Rational::from(1), Rational::from((17, 16)));
        let outcome = prove_cell(&p, [&l, &h], &at, &degree, DEFAULT_MAX_STEP_TERMS).unwrap();
        assert_eq!(outcome, CellOutcome::Proved);
    }

    /// The cover's cell check: a spectrum that claims a negative eigenvalue
    /// at λ1 = −1000 where the uniform free–free beam has none (at λ2 ≈ 1
    /// every eigenvalue is positive) gives the window (−1500, −500), where
    /// D keeps one sign: the cell is not proved.
    #[test]
    fn a_cell_whose_window_holds_no_eigenvalue_is_not_proved() {
        let p = uniform(ThrustModel::Eq17);
        let claimed = |_: &Rational| {
            Ok(NegativeSpectrum {
                eigenvalues: vec![Float::with_val(128, -1000)],
                range: Float::with_val(128, 2000),
            })
        };
        let degree = std::cell::Cell::new(LAMBDA2_DEGREE);
        let (l, h) = (Rational::from(1), Rational::from((17, 16)));
        let outcome = prove_cell(&p, [&l, &h], &claimed, &degree, DEFAULT_MAX_STEP_TERMS).unwrap();
        assert_eq!(outcome, CellOutcome::NotProved);
        // and with nothing claimed at the upper end, the cell says which end
        let upper_empty = |x: &Rational| {
            Ok(NegativeSpectrum {
                eigenvalues: if *x == l {
                    vec![Float::with_val(128, -1000)]
                } else {
                    Vec::new()
                },
                range: Float::with_val(128, 2000),
            })
        };
        let outcome = prove_cell(&p, [&l, &h], &upper_empty, &degree, DEFAULT_MAX_STEP_TERMS).unwrap();
        assert_eq!(outcome, CellOutcome::NoNegativeAt(1));
    }

    /// The cover of a beam with no negative eigenvalue stops at its first
    /// cell with the typed reason (nothing proved, so an error).
    #[test]
    fn a_cover_without_a_negative_eigenvalue_is_not_proved() {
        let p = uniform(ThrustModel::Eq17);
        match prove_static_instability(&p, &Rational::from(1), DEFAULT_MAX_STEP_TERMS) {
            Err(e @ AmdmError::ProofNotReached { .. }) => {
                assert!(e.to_string().contains("no negative eigenvalue is proved at λ2"), "{e}")
            }
            other => panic!("expected a proof not reached, got {other:?}"),
        }
    }
}
