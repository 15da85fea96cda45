//! The first instability, proved (docs/method.md §6.8): below the proved
//! bracket of the coalescence, for every λ2 of [0, λ2_lo], the K lowest
//! eigenvalues are real, positive and simple, each alone in its own window of
//! λ1, and D has no other zero in the disc |λ1| < R.
//!
//! [0, to] is covered by cells [l, h] from below.  In a cell:
//! 1. the certified spectra at l and h (K + 1 positive eigenvalues) place the
//!    edges 0 < x_0 < x_1 < … < x_K = R in the gaps common to both ends;
//! 2. one Taylor model of D on |λ1| ≤ Λ valid for every λ2 of the cell
//!    (`TaylorModelRing::with_lambda2_radius`) has |P| > E on the circle
//!    |λ1| = R, so D(·, λ2)/λ1^k has the same number N of zeros in the disc for
//!    every λ2 of the cell (Rouché), counted by the winding number of P;
//! 3. at each edge one model in λ2 (`TaylorModelRing::in_lambda2`) proves the
//!    sign of D(x_i, ·) over the whole cell, and consecutive signs alternate:
//!    every window (x_{i−1}, x_i) holds a real zero for every λ2 of the cell.
//!
//! N = K then leaves exactly one zero per window, simple and real, and none
//! elsewhere in the disc: no complex pair, no negative eigenvalue, no
//! eigenvalue at λ1 = 0 (divergence) with |λ1| < R.  Soundness rests on the
//! models alone; the spectra only choose the edges, and an eigenvalue that
//! crosses an edge inside the cell makes a sign proof fail.

use super::cover::sign_over_cell;
use super::follow::{SCAN_DIGITS, spectrum_with_digits};
use super::lambda2_models::model_over_cell;
use crate::boundary::{Problem, has_sharp_tip, zero_root_order};
use crate::certify::{FirstPass, dyadic_between, power_of_two_at_least, zeros_in_disc};
use crate::error::{AmdmError, Result};
use rug::{Float, Rational};
use std::cell::{Cell, RefCell};
use std::collections::HashMap;

/// Most cells one proof tries, proved and failed alike (each costs one
/// certified spectrum, one model over the cell in λ1 and K + 1 models in λ2).
pub const FIRST_TRIES: usize = 200;
/// A failed cell halved below 2^-FIRST_MIN_CELL_BITS · λ2_lo stops the proof
/// ([`FirstStop::TooNarrow`]).
pub const FIRST_MIN_CELL_BITS: u32 = 24;
/// The first cell is [0, λ2_lo/2^FIRST_START_OCTAVES].
const FIRST_START_OCTAVES: u32 = 3;
/// Working precision of the edge models; a sign held back by the bound E
/// alone is tried again at twice the bits, up to [`EDGE_PREC_MAX`] (near the
/// coalescence D at the edge between the meeting pair is ~(λ2* − λ2) small).
const EDGE_PREC: u32 = 128;
const EDGE_PREC_MAX: u32 = 1024;
/// Digits of the spectra at the cell ends, tried in turn until the K + 1
/// eigenvalues are proved apart (near the coalescence they are ~√(λ2* − λ2)
/// apart).
const SPECTRUM_DIGITS: [u32; 3] = [SCAN_DIGITS, 16, 32];

/// What [`prove_first_stable`] proved: for every λ2 in [0, reached] the
/// `modes` lowest eigenvalues are real, positive and simple and D has no
/// other zero (complex or real, negative or at λ1 = 0) with |λ1| < `radius`.
#[derive(Clone, Debug)]
pub struct FirstStability {
    /// The thrust asked: the proof covers [0, to] when `stopped` is `None`.
    pub to: Rational,
    /// The proof covers [0, reached].
    pub reached: Rational,
    /// Cells whose windows are proved (a real eigenvalue in each window for
    /// every λ2 of the cell).
    pub cells: usize,
    /// Of those, the cells whose circle is proved too (exactly K zeros in
    /// the disc, so one simple real eigenvalue per window and nothing else).
    pub closed: usize,
    /// The first cell whose circle was not proved, and why (`None`: every
    /// cell was closed).
    pub open_cell: Option<(Rational, Rational, String)>,
    /// Cells tried (proved and failed).
    pub tries: usize,
    /// K: the real eigenvalues followed, one per window.
    pub modes: usize,
    /// Λ: the smallest disc radius (in λ1) of the proved cells (`None`: no
    /// cell proved).
    pub radius: Option<Rational>,
    /// Why the proof stopped short of `to` (`None`: it did not).
    pub stopped: Option<FirstStop>,
}

impl FirstStability {
    /// Whether [0, to] is covered by closed cells: the whole statement holds.
    pub fn proved(&self) -> bool {
        self.windows_proved() && self.closed == self.cells
    }

    /// Whether [0, to] is covered by cells whose windows are proved (at least
    /// one real eigenvalue in each of the K windows for every λ2).
    pub fn windows_proved(&self) -> bool {
        self.stopped.is_none() && self.reached == self.to
    }
}

/// Why [`prove_first_stable`] stopped short of the thrust asked.
#[derive(Clone, Debug, PartialEq)]
pub enum FirstStop {
    /// [`FIRST_TRIES`] cells (or the `tries` asked) were tried; the proof
    /// stood at λ2 = `at`.
    Budget {
        /// Where the proof stood.
        at: Rational,
        /// Cells tried.
        tries: usize,
    },
    /// A cell at λ2 = `at` was halved below 2^-[`FIRST_MIN_CELL_BITS`] λ2_lo
    /// without a proof; `why` is the last cell's reason.
    TooNarrow {
        /// Where the proof stood.
        at: Rational,
        /// What the last cell did not prove.
        why: String,
    },
    /// The certified spectrum at λ2 = `at` holds a negative eigenvalue or a
    /// complex pair: the beam is not stable there.
    Unstable {
        /// The thrust of that spectrum.
        at: Rational,
        /// What it holds.
        why: String,
    },
    /// The proof does not apply (a sharp tip, whose bounded solutions the
    /// models in λ2 do not build).
    Refused(String),
    /// A step failed (a spectrum or a model that could not be built).
    Step(AmdmError),
}

impl std::fmt::Display for FirstStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = |r: &Rational| Float::with_val(64, r);
        match self {
            FirstStop::Budget { at, tries } => {
                write!(f, "the proof stopped after {tries} cells at λ2 = {:.10}", x(at))
            }
            FirstStop::TooNarrow { at, why } => write!(
                f,
                "no cell from λ2 = {:.10} is proved down to width 2^-{FIRST_MIN_CELL_BITS} λ2: {why}",
                x(at)
            ),
            FirstStop::Unstable { at, why } => write!(f, "the certified spectrum at λ2 = {:.10} {why}", x(at)),
            FirstStop::Refused(why) => write!(f, "{why}"),
            FirstStop::Step(why) => write!(f, "{why}"),
        }
    }
}

/// The certified positive eigenvalues at one cell end (midpoints), or what
/// makes the beam unstable there.
#[derive(Clone, Debug)]
enum EndSpectrum {
    Stable(Vec<Float>),
    Unstable(String),
}

/// What one cell gave.
#[derive(Clone, Debug, PartialEq)]
enum CellOutcome {
    /// The windows are proved, with the disc radius R of the circle and
    /// whether the circle is proved too (`Err`: why not).
    Proved(Rational, std::result::Result<(), String>),
    /// Not proved, and why (a narrower cell may be).
    NotProved(String),
    /// A cell end is unstable.
    Unstable(Rational, String),
}

fn rational(x: &Float) -> Result<Rational> {
    x.to_rational()
        .ok_or_else(|| super::not_proved("an eigenvalue is not finite"))
}

/// Prove that for every λ2 in [0, to] the `modes` lowest eigenvalues are
/// real, positive and simple, and that D has no other zero in a disc
/// |λ1| < R above them (module notes; docs/method.md §6.8).  At most `tries`
/// cells are tried (at most [`FIRST_TRIES`]); a proof that stops returns the
/// range it covered with its typed reason ([`FirstStop`]).
///
/// ```no_run
/// use amdm::boundary::{EndCondition, Problem};
/// use amdm::model::{Beam, Taper, ThrustModel};
/// use amdm::stability::scan::prove_first_stable;
/// use rug::Rational;
/// let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
/// let p = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
/// // below Beal's flutter (λ2 ≈ 36.56) the three lowest modes stay real and apart
/// let f = prove_first_stable(&p, &Rational::from(30), 3, 200, 1000).unwrap();
/// assert!(f.proved() && f.cells > 1);
/// ```
///
/// # Errors
///
/// [`AmdmError::Cancelled`] and [`AmdmError::DeadlinePassed`] when a
/// [`crate::certify::Cancellation`] in effect stops it; every other failure
/// is a [`FirstStop`].
pub fn prove_first_stable(
    problem: &Problem,
    to: &Rational,
    modes: usize,
    tries: usize,
    step_terms: usize,
) -> Result<FirstStability> {
    let k_modes = modes.max(1);
    let mut out = FirstStability {
        to: to.clone(),
        reached: Rational::new(),
        cells: 0,
        closed: 0,
        open_cell: None,
        tries: 0,
        modes: k_modes,
        radius: None,
        stopped: None,
    };
    if has_sharp_tip(problem) {
        out.stopped = Some(FirstStop::Refused(
            "the proof of the first instability does not cover a sharp tip".into(),
        ));
        return Ok(out);
    }
    if *to <= 0 {
        out.stopped = Some(FirstStop::Refused("nothing to prove below λ2 = 0".into()));
        return Ok(out);
    }
    let memo: RefCell<HashMap<String, EndSpectrum>> = RefCell::new(HashMap::new());
    let starts: RefCell<HashMap<u32, FirstPass>> = RefCell::new(HashMap::new());
    let spectrum = |l2: &Rational| -> Result<EndSpectrum> {
        if let Some(s) = memo.borrow().get(&l2.to_string()) {
            return Ok(s.clone());
        }
        let mut found = EndSpectrum::Stable(Vec::new());
        for digits in SPECTRUM_DIGITS {
            let start = starts.borrow().get(&digits).cloned();
            let sp = spectrum_with_digits(problem, l2, k_modes + 1, digits, step_terms, start.as_ref())?;
            starts.borrow_mut().insert(digits, sp.last_pass.clone());
            if !sp.negative.is_empty() {
                found = EndSpectrum::Unstable(format!("has {} negative eigenvalue(s)", sp.negative.len()));
                break;
            }
            if sp.pairs.is_some_and(|p| p > 0) {
                found = EndSpectrum::Unstable(format!("has {} complex pair(s)", sp.pairs.unwrap_or(0)));
                break;
            }
            let enough = sp.positive.len() > k_modes;
            found = EndSpectrum::Stable(sp.positive);
            if enough {
                break;
            }
        }
        memo.borrow_mut().insert(l2.to_string(), found.clone());
        Ok(found)
    };
    let degrees: Vec<Cell<usize>> = (0..=k_modes).map(|_| Cell::new(16)).collect();
    let precs: Vec<Cell<u32>> = (0..=k_modes).map(|_| Cell::new(EDGE_PREC)).collect();
    // the widest half-cell the circle's model may pass, from the last failure
    let circle_width: RefCell<Option<Rational>> = RefCell::new(None);
    let mut l = Rational::new();
    let mut width = Rational::from(to >> FIRST_START_OCTAVES);
    let min_width = Rational::from(to >> FIRST_MIN_CELL_BITS);
    let mut failed_last = false;
    let budget = tries.min(FIRST_TRIES);
    while l < *to {
        if out.tries >= budget {
            out.stopped = Some(FirstStop::Budget {
                at: l.clone(),
                tries: out.tries,
            });
            return Ok(out);
        }
        out.tries += 1;
        let h = Rational::from(&l + &width).min(to.clone());
        let cell = Rational::from(&h - &l);
        let outcome = match prove_cell(
            problem,
            [&l, &h],
            &spectrum,
            k_modes,
            &degrees,
            &precs,
            &circle_width,
            step_terms,
        ) {
            Ok(o) => o,
            Err(e @ (AmdmError::Cancelled | AmdmError::DeadlinePassed { .. })) => return Err(e),
            Err(why) => {
                out.stopped = Some(FirstStop::Step(why));
                return Ok(out);
            }
        };
        match outcome {
            CellOutcome::Proved(r, circle) => {
                out.cells += 1;
                match circle {
                    Ok(()) => out.closed += 1,
                    Err(why) => {
                        if out.open_cell.is_none() {
                            out.open_cell = Some((l.clone(), h.clone(), why));
                        }
                    }
                }
                out.radius = Some(match out.radius.take() {
                    Some(old) => old.min(r),
                    None => r,
                });
                l = h;
                out.reached = l.clone();
                width = if failed_last { cell } else { cell * 2u32 };
                failed_last = false;
            }
            CellOutcome::Unstable(at, why) => {
                out.stopped = Some(FirstStop::Unstable { at, why });
                return Ok(out);
            }
            CellOutcome::NotProved(why) => {
                failed_last = true;
                width = cell / 2u32;
                if width < min_width {
                    out.stopped = Some(FirstStop::TooNarrow { at: l.clone(), why });
                    return Ok(out);
                }
            }
        }
    }
    Ok(out)
}

/// The edges x_0 < x_1 < … < x_K of a cell from the eigenvalues at its two
/// ends: x_0 in (0, μ_1), x_i in the gap between μ_i and μ_{i+1} at both
/// ends; `Err` names the first gap the two ends do not share.
fn edges(a: &[Float], b: &[Float], k: usize) -> std::result::Result<Vec<Rational>, String> {
    let mut out = Vec::with_capacity(k + 1);
    let lowest = rational(if a[0] < b[0] { &a[0] } else { &b[0] }).map_err(|e| e.to_string())?;
    out.push(dyadic_between(&Rational::new(), &lowest).ok_or("the lowest eigenvalue is not above 0")?);
    for i in 1..=k {
        let below = rational(if a[i - 1] > b[i - 1] { &a[i - 1] } else { &b[i - 1] }).map_err(|e| e.to_string())?;
        let above = rational(if a[i] < b[i] { &a[i] } else { &b[i] }).map_err(|e| e.to_string())?;
        out.push(dyadic_between(&below, &above).ok_or_else(|| {
            format!(
                "eigenvalues {i} and {} at the two ends leave no common gap between them",
                i + 1
            )
        })?);
    }
    Ok(out)
}

/// One cell [l, h] of [`prove_first_stable`] (module notes, steps 1–3).
#[allow(clippy::too_many_arguments)]
fn prove_cell(
    problem: &Problem,
    [l, h]: [&Rational; 2],
    spectrum: &dyn Fn(&Rational) -> Result<EndSpectrum>,
    k: usize,
    degrees: &[Cell<usize>],
    precs: &[Cell<u32>],
    circle_width: &RefCell<Option<Rational>>,
    step_terms: usize,
) -> Result<CellOutcome> {
    let mut ends = Vec::with_capacity(2);
    for x in [l, h] {
        match spectrum(x)? {
            EndSpectrum::Unstable(why) => return Ok(CellOutcome::Unstable(x.clone(), why)),
            EndSpectrum::Stable(p) if p.len() <= k => {
                return Ok(CellOutcome::NotProved(format!(
                    "the spectrum at λ2 = {:.10} proves {} of the {} eigenvalues needed",
                    Float::with_val(64, x),
                    p.len(),
                    k + 1
                )));
            }
            EndSpectrum::Stable(p) => ends.push(p),
        }
    }
    let x = match edges(&ends[0], &ends[1], k) {
        Ok(x) => x,
        Err(why) => return Ok(CellOutcome::NotProved(why)),
    };
    let c = Rational::from(l + h) / 2u32;
    let w = Rational::from(h - l) / 2u32;
    let rigid = zero_root_order(problem, &c, false).min(zero_root_order(problem, l, false));
    // the signs at the edges, each proved over the whole cell, alternate
    let mut last = 0;
    for (i, xi) in x.iter().enumerate() {
        // the bits D(x_i) loses against the size of its terms: near a root at
        // distance δ of x_i, D(x_i) is ~δ/x_i (times (δ/x_i)^k for x_0, beside
        // the rigid-body root; δ² for the edge between a meeting pair)
        let f = |v: &Float| Float::with_val(64, v).to_f64();
        let xf = f(&Float::with_val(64, xi));
        let near = ends
            .iter()
            .flatten()
            .map(|m| (f(m) - xf).abs())
            .fold(f64::INFINITY, f64::min);
        let loss = if i == 0 {
            (rigid as f64 + 1.0) * (f(&Float::with_val(64, &x[1])) / xf).log2()
        } else {
            2.0 * (xf / near).log2()
        };
        let guess = (EDGE_PREC as f64 + (loss - 16.0).max(0.0)).min(EDGE_PREC_MAX as f64) as u32;
        precs[i].set(precs[i].get().max(guess.next_multiple_of(64)));
        let s = loop {
            let prec = precs[i].get();
            let e = sign_over_cell(problem, xi, &c, &w, &degrees[i], prec, step_terms)?;
            if e.sign != 0 || !e.limited_by_bound || prec >= EDGE_PREC_MAX {
                break e.sign;
            }
            precs[i].set((prec + prec / 2).next_multiple_of(64).min(EDGE_PREC_MAX));
        };
        if s == 0 {
            return Ok(CellOutcome::NotProved(format!(
                "the sign of D at λ1 = {:.8} is not proved over the cell",
                Float::with_val(64, xi)
            )));
        }
        if i > 0 && s == last {
            return Ok(CellOutcome::NotProved(format!(
                "D has one sign at λ1 = {:.8} and {:.8}: the window between holds no proved eigenvalue",
                Float::with_val(64, &x[i - 1]),
                Float::with_val(64, xi)
            )));
        }
        last = s;
    }
    // the circle |λ1| = R, R = x_K, on the model's disc |λ1| ≤ Λ
    let r = x[k].clone();
    let mut lambda = power_of_two_at_least(&Float::with_val(64, &r));
    if lambda == r {
        lambda *= 2u32;
    }
    let rho = Rational::from(&r / &lambda);
    // the order of λ1 = 0 at every λ2 ≠ 0 is zero_root_order's (a structural
    // count); at λ2 = 0 it is at least that, so D/λ1^k is entire throughout
    // the model's bound grows in proportion to the half-width (its first-order
    // term, docs/method.md §6.6 step 3): a cell more than twice as wide as
    // the last failure allows is not tried (an open cell, never a proof)
    if let Some(most) = circle_width.borrow().as_ref()
        && w > Rational::from(most * 2u32)
    {
        return Ok(CellOutcome::Proved(
            r.clone(),
            Err(format!(
                "the model over a cell grows with its width, and the circle |λ1| = {:.6} needs half-widths below about {:.3e} in λ2",
                Float::with_val(64, &r),
                Float::with_val(64, most)
            )),
        ));
    }
    let (det, rem) = match model_over_cell(problem, &lambda, &c, &w, step_terms) {
        Ok(m) => m,
        Err(e @ (AmdmError::Cancelled | AmdmError::DeadlinePassed { .. })) => return Err(e),
        Err(why) => return Ok(CellOutcome::Proved(r.clone(), Err(why.to_string()))),
    };
    // |P| > E must hold at u = ρ on the real axis first: a cheap exact test
    // that spares the winding count of a cell far too wide for its model
    let at_rho = det
        .coeffs()
        .iter()
        .rev()
        .try_fold(Rational::new(), |acc, c| c.to_rational().map(|c| acc * &rho + c));
    let circle_open = || {
        CellOutcome::Proved(
            r.clone(),
            Err(format!(
                "|D| is not proved above the model's bound {:.3e} on the circle |λ1| = {:.6} over the cell",
                Float::with_val(64, &rem),
                Float::with_val(64, &r)
            )),
        )
    };
    if at_rho.as_ref().is_none_or(|v| Rational::from(v.abs_ref()) <= rem) {
        if let Some(v) = &at_rho {
            *circle_width.borrow_mut() = Some(Rational::from(&w * &Rational::from(v.abs_ref())) / &rem);
        }
        return Ok(circle_open());
    }
    let Some(zeros) = zeros_in_disc(&det, rigid, &rho) else {
        return Ok(circle_open());
    };
    if zeros != k {
        return Ok(CellOutcome::Proved(
            r.clone(),
            Err(format!(
                "the disc |λ1| < {:.6} holds {zeros} zeros of D/λ1^{rigid}, not the {k} of the windows",
                Float::with_val(64, &r)
            )),
        ));
    }
    Ok(CellOutcome::Proved(r, Ok(())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::EndCondition;
    use crate::model::{Beam, Taper, ThrustModel};

    fn uniform() -> Problem {
        let beam = Beam::preset(Taper::Uniform, Rational::new()).unwrap();
        Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free)
    }

    fn cell(spectrum: &dyn Fn(&Rational) -> Result<EndSpectrum>, k: usize) -> CellOutcome {
        let degrees: Vec<Cell<usize>> = (0..=k).map(|_| Cell::new(16)).collect();
        let precs: Vec<Cell<u32>> = (0..=k).map(|_| Cell::new(EDGE_PREC)).collect();
        let (l, h) = (Rational::new(), Rational::from(1));
        prove_cell(
            &uniform(),
            [&l, &h],
            spectrum,
            k,
            &degrees,
            &precs,
            &RefCell::new(None),
            1000,
        )
        .unwrap()
    }

    /// The spectra only choose the edges: wrong ones (eigenvalues 100, 200,
    /// 300 where the uniform free–free beam has β⁴ = 500.6, 3803.5, 14617.3)
    /// put every edge below the first true eigenvalue, D has one sign at all
    /// of them, and the cell must not be proved.
    #[test]
    fn wrong_spectra_cannot_prove_a_cell() {
        let f = |v: u32| Float::with_val(64, v);
        let wrong = |_: &Rational| Ok(EndSpectrum::Stable(vec![f(100), f(200), f(300)]));
        match cell(&wrong, 2) {
            CellOutcome::NotProved(why) => assert!(why.contains("one sign"), "{why}"),
            other => panic!("{other:?}"),
        }
    }

    /// The true spectra at both ends (the closed form's β⁴ of
    /// cos β cosh β = 1 shift little over λ2 ∈ [0, 1]) prove the windows.
    #[test]
    fn true_spectra_prove_the_cells_windows() {
        let f = |v: f64| Float::with_val(64, v);
        let near = |_: &Rational| Ok(EndSpectrum::Stable(vec![f(500.56), f(3803.5), f(14617.3)]));
        assert!(matches!(cell(&near, 2), CellOutcome::Proved(..)));
    }
}
