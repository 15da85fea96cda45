//! Following the certified spectrum in λ2 (docs/method.md §6.4, step 1):
//! the certified spectra at grid points, the branches matched from step to
//! step, and the first cell where the real spectrum changes.

use crate::boundary::{Problem, has_sharp_tip, zero_root_order};
use crate::certify::{CertifyOptions, DEFAULT_MAX_STEP_TERMS};
use crate::error::{AmdmError, Message, Parameter, Result};
use crate::stability::kind::CriticalKind;
use rug::{Float, Rational};

/// Digits of the scan's spectra (enough to match branches).
pub(super) const SCAN_DIGITS: u32 = 8;
/// The scan's largest step is B / STEPS_PER_RANGE.
const STEPS_PER_RANGE: u32 = 64;
/// Cells narrower than 2^-CELL_BITS · λ2 end the scan's bisection.
pub(super) const CELL_BITS: u32 = 12;

/// The first change of the real spectrum found by the scan.
#[derive(Clone, Debug)]
pub struct Event {
    /// Flutter or divergence.
    pub kind: CriticalKind,
    /// The modes that meet, in the one numbering of the spectrum (negative
    /// eigenvalues first, docs/method.md §5.7), below the event; (i, i) for
    /// divergence.
    pub modes: (usize, usize),
    /// The place of the first of them among the positive real eigenvalues
    /// (1-based; what the certificate's `modes` list holds).
    pub positive_position: usize,
    /// Divergence from λ2 = 0⁺: a rigid-body root of λ2 = 0 leaves λ1 = 0
    /// for λ1 < 0 as soon as there is thrust.
    pub from_zero_thrust: bool,
    /// The cell [lo, hi] of λ2 that holds it.
    pub lo: Rational,
    /// Upper end of the cell.
    pub hi: Rational,
    /// λ1 of the merging pair at `lo` (its midpoint; 0 for divergence).
    pub lambda1: Float,
    /// λ1 of the mode above the pair at `lo` (the scale of the window).
    pub lambda1_above: Float,
    /// Grid points evaluated.
    pub evaluations: usize,
}

/// The certified real eigenvalues λ1 (midpoints of proved enclosures) of the
/// first `count` positive modes at `lambda2`; fewer if the proof stopped (as it
/// does when two eigenvalues are closer than its resolution).
pub fn certified_spectrum(problem: &Problem, lambda2: &Rational, count: usize) -> Result<Vec<Float>> {
    Ok(spectrum_at(problem, lambda2, count, DEFAULT_MAX_STEP_TERMS)?.positive)
}

/// What the scan sees of the spectrum at one thrust: the certified positive
/// eigenvalues, the negative ones (proved), and the proved number of complex
/// pairs in the disc of the proof.
#[derive(Clone, Debug)]
pub struct ScanSpectrum {
    /// Midpoints of the first positive real eigenvalues, in order.
    pub positive: Vec<Float>,
    /// Midpoints of the negative real eigenvalues, most negative first.
    pub negative: Vec<Float>,
    /// No real eigenvalue in [−negative_range, 0) other than `negative`
    /// (proved; 0 when the certificate has no spectrum).
    pub negative_range: Rational,
    /// The negative range is the whole one the proof asked for (false: the
    /// walk along it stopped short, so a larger disc may prove more).
    pub negative_complete: bool,
    /// Complex pairs inside the disc of the count (`None`: not proved).
    pub pairs: Option<usize>,
    /// Why the proof stopped before the modes asked (`None`: it did not).
    pub stopped: Option<crate::certify::ProofStop>,
    /// Where the proof ended: the first pass of a spectrum at a nearby thrust
    /// ([`spectrum_from`]).
    pub last_pass: crate::certify::FirstPass,
}

/// The certified spectrum at `lambda2` (`count` positive modes, 8 digits),
/// with at most `step_terms` terms per re-expansion step.
pub fn spectrum_at(problem: &Problem, lambda2: &Rational, count: usize, step_terms: usize) -> Result<ScanSpectrum> {
    spectrum_from(problem, lambda2, count, step_terms, None)
}

/// [`spectrum_at`] with the proof's first pass at `start`, where the proof
/// of a nearby thrust ended (`certify::certify_starting_at`; only the cost
/// depends on it).
pub fn spectrum_from(
    problem: &Problem,
    lambda2: &Rational,
    count: usize,
    step_terms: usize,
    start: Option<&crate::certify::FirstPass>,
) -> Result<ScanSpectrum> {
    spectrum_with_digits(problem, lambda2, count, SCAN_DIGITS, step_terms, start)
}

/// [`spectrum_from`] at `digits` digits (more separate two eigenvalues that
/// nearly meet).
pub(super) fn spectrum_with_digits(
    problem: &Problem,
    lambda2: &Rational,
    count: usize,
    digits: u32,
    step_terms: usize,
    start: Option<&crate::certify::FirstPass>,
) -> Result<ScanSpectrum> {
    let o = CertifyOptions {
        modes: count,
        digits,
        max_terms: step_terms,
        lambda1_degree: None,
        ..Default::default()
    };
    let c = crate::certify::certify_starting_at(problem, lambda2, &o, start)?;
    let mid = |lo: &Float, hi: &Float| Float::with_val(128, lo + hi) / 2u32;
    let (negative, negative_range, negative_complete, pairs) = match &c.spectrum {
        Some(sp) => (
            sp.negative.iter().map(|n| mid(&n.lambda1_lo, &n.lambda1_hi)).collect(),
            sp.negative_range.clone(),
            sp.negative_stopped.is_none(),
            sp.complex_count.filter(|_| sp.count_failure.is_none()).map(|k| k / 2),
        ),
        None => (Vec::new(), Rational::new(), false, None),
    };
    Ok(ScanSpectrum {
        positive: c
            .modes
            .iter()
            .take_while(|m| m.certified)
            .map(|m| mid(&m.bounds.lambda1_lo, &m.bounds.lambda1_hi))
            .collect(),
        negative,
        negative_range,
        negative_complete,
        pairs,
        last_pass: c.last_pass(),
        stopped: c.stopped,
    })
}

/// Distance from a[j] to its nearest neighbour (0 counts below a[0]).
fn spacing(a: &[Float], j: usize) -> Float {
    let below = if j == 0 {
        a[0].clone()
    } else {
        Float::with_val(128, &a[j] - &a[j - 1])
    };
    match a.get(j + 1) {
        Some(next) => {
            let above = Float::with_val(128, next - &a[j]);
            if above < below { above } else { below }
        }
        None => below,
    }
}

/// The room a branch has to move while it is still matched: the distance
/// from a[j] to its nearest neighbouring eigenvalue.  λ1 = 0 is no
/// neighbour here (unlike [`spacing`]): a branch crossing it changes the
/// proved count of negative eigenvalues, which the scan sees anyway.
fn match_room(a: &[Float], j: usize) -> Float {
    if j == 0 && a.len() > 1 {
        Float::with_val(128, &a[1] - &a[0])
    } else {
        spacing(a, j)
    }
}

/// True when `b` continues `a` branch by branch on the first `track` modes.
pub(super) fn continues(a: &[Float], b: &[Float], track: usize) -> bool {
    if a.len() < track || b.len() < track {
        return false;
    }
    (0..track).all(|j| {
        let moved = Float::with_val(128, &b[j] - &a[j]).abs();
        moved * 3u32 < match_room(a, j)
    })
}

/// The first thrust of the scan: small enough that a rigid-body root of
/// λ2 = 0 that thrust moves off λ1 = 0 is still the lowest (B / 2^16).
fn first_thrust(max_thrust: &Rational) -> Rational {
    Rational::from(max_thrust >> 16u32)
}

/// Follow the certified spectrum from λ2 = 0 to `max_thrust` and return the
/// first cell where two of the first `modes` eigenvalues vanish together
/// (flutter), the lowest vanishes at λ1 = 0 (divergence), or a negative
/// eigenvalue exists from λ2 = 0⁺ on; `None` if the spectrum continues to the
/// end.  The kind of a change is read from the proved counts of negative
/// eigenvalues and complex pairs, so a branch that moves fast without meeting
/// another does not count.
pub fn first_event(problem: &Problem, modes: usize, max_thrust: &Rational, step_terms: usize) -> Result<Option<Event>> {
    let h_max = Rational::from(max_thrust / STEPS_PER_RANGE);
    first_event_in(problem, modes, &Rational::new(), max_thrust, &h_max, true, step_terms)
}

/// How the scan ends on a change of the counts.
fn clean_event(
    spec_a: &ScanSpectrum,
    spec_b: &ScanSpectrum,
    track: usize,
    modes: usize,
) -> Option<(CriticalKind, usize)> {
    let (pa, pb) = (&spec_a.positive, &spec_b.positive);
    let matches = |i: usize, k: usize| {
        pb.get(i)
            .zip(pa.get(k))
            .is_some_and(|(x, y)| Float::with_val(128, x - y).abs() * 3u32 < spacing(pa, k))
    };
    let negatives = spec_a.negative.len();
    match (spec_a.pairs, spec_b.pairs) {
        (Some(x), Some(y)) if y == x && spec_b.negative.len() == negatives + 1 => {
            // the lowest positive one went below 0; the others continue
            (0..track.saturating_sub(1))
                .all(|i| matches(i, i + 1))
                .then_some((CriticalKind::Divergence, 0))
        }
        (Some(x), Some(y)) if y == x + 1 && spec_b.negative.len() == negatives => {
            // exactly one adjacent pair (j, j+1) left the real axis
            let fits: Vec<usize> = (0..modes.saturating_sub(1))
                .filter(|&j| {
                    pa.len() > j + 1
                        && (0..j).all(|i| matches(i, i))
                        && (j..track.saturating_sub(2)).all(|i| matches(i, i + 2))
                })
                .collect();
            (fits.len() == 1).then(|| (CriticalKind::Flutter, fits[0]))
        }
        _ => None,
    }
}

/// [`first_event`] on [from, to] with steps up to `h_max`; the rigid-body
/// start of λ2 = 0⁺ is looked at only when `from` is 0.  With `coarse`, a
/// step where the proved counts change in one clean way ([`clean_event`]:
/// one more negative eigenvalue and the rest continuing, or one more complex
/// pair and exactly one adjacent pair gone) ends the scan at once, however
/// wide; otherwise the cell is halved down to 2^-CELL_BITS λ2 first.
pub(super) fn first_event_in(
    problem: &Problem,
    modes: usize,
    from: &Rational,
    max_thrust: &Rational,
    h_max: &Rational,
    coarse: bool,
    step_terms: usize,
) -> Result<Option<Event>> {
    if let Some(reason) = crate::certify::sharp_tip_thrust_refusal(problem) {
        return Err(AmdmError::invalid(Parameter::Beta, reason));
    }
    let track = modes;
    let count = modes + 1;
    let mut evaluations = 1;
    let mut a = from.clone();
    let mut spec_a = spectrum_at(problem, &a, count, step_terms)?;
    if spec_a.positive.len() < track {
        let found = format!("only {} eigenvalues were certified at λ2 = {a}", spec_a.positive.len());
        // a proof cut short by the cap on the terms of a step names that cap
        return Err(match spec_a.stopped.as_ref().filter(|s| s.term_ceiling_reached()) {
            Some(why) => AmdmError::limit_exceeded(
                Parameter::MaxTerms,
                Message::text(found + ": ").then_message(why.message()),
            ),
            None => AmdmError::limit_exceeded(Parameter::Modes, found),
        });
    }
    // a rigid-body root of λ2 = 0 that thrust moves off λ1 = 0: the scan
    // starts just above 0, where it is the lowest eigenvalue
    let sharp = has_sharp_tip(problem);
    let start = first_thrust(max_thrust);
    if a == 0 && zero_root_order(problem, &start, sharp) < zero_root_order(problem, &a, sharp) {
        let spec = spectrum_at(problem, &start, count, step_terms)?;
        evaluations += 1;
        if !spec.negative.is_empty() {
            return Ok(Some(Event {
                kind: CriticalKind::Divergence,
                modes: (1, 1),
                positive_position: 0,
                from_zero_thrust: true,
                lo: a,
                hi: start,
                lambda1: spec.negative[0].clone(),
                lambda1_above: spec
                    .positive
                    .first()
                    .cloned()
                    .unwrap_or_else(|| Float::with_val(128, 1)),
                evaluations,
            }));
        }
        a = start;
        spec_a = spec;
    }
    let h_max = h_max.clone();
    let mut h = h_max.clone();
    while a < *max_thrust {
        let b = Rational::from(&a + &h).min(max_thrust.clone());
        let spec_b = spectrum_at(problem, &b, count, step_terms)?;
        evaluations += 1;
        let same_counts = spec_b.negative.len() == spec_a.negative.len() && spec_b.pairs == spec_a.pairs;
        if same_counts && continues(&spec_a.positive, &spec_b.positive, track) {
            // the next step from the largest move relative to what the
            // matching allows (a rejected step costs a spectrum): doubled
            // below a quarter of it, else kept (never shrunk here, so a branch
            // falling to λ1 = 0 is crossed, not approached); steps stay
            // h_max·2^-k, so every λ2 is a short dyadic multiple of it
            let worst = (0..track)
                .map(|j| {
                    let moved = Float::with_val(64, &spec_b.positive[j] - &spec_a.positive[j]).abs() * 3u32;
                    (moved / match_room(&spec_a.positive, j)).to_f64()
                })
                .fold(0.0f64, f64::max);
            if worst < 0.25 {
                h = Rational::from(&h * 2u32).min(h_max.clone());
            }
            a = b;
            spec_a = spec_b;
            continue;
        }
        let (pa, pb) = (&spec_a.positive, &spec_b.positive);
        let negatives = spec_a.negative.len();
        let event = |kind: CriticalKind, j: usize| {
            let lambda1 = match kind {
                CriticalKind::Divergence => Float::with_val(128, 0),
                CriticalKind::Flutter => Float::with_val(128, &pa[j] + &pa[j + 1]) / 2u32,
            };
            let above = match kind {
                CriticalKind::Divergence => pa.get(1).cloned().unwrap_or_else(|| pa[0].clone() * 2u32),
                CriticalKind::Flutter => pa
                    .get(j + 2)
                    .cloned()
                    .unwrap_or_else(|| Float::with_val(128, &pa[j + 1] * 2u32)),
            };
            let modes = match kind {
                CriticalKind::Divergence => (negatives + 1, negatives + 1),
                CriticalKind::Flutter => (negatives + j + 1, negatives + j + 2),
            };
            Event {
                kind,
                modes,
                positive_position: j + 1,
                from_zero_thrust: false,
                lo: a.clone(),
                hi: b.clone(),
                lambda1,
                lambda1_above: above,
                evaluations,
            }
        };
        if coarse
            && !same_counts
            && let Some((kind, j)) = clean_event(&spec_a, &spec_b, track, modes)
        {
            return Ok(Some(event(kind, j)));
        }
        let scale = Rational::from(b.abs_ref()).max(Rational::from(1));
        if Rational::from(&b - &a) > scale >> CELL_BITS {
            h /= 2u32;
            continue;
        }
        // a cell too narrow to split further: classify what changed
        if spec_b.negative.len() > negatives {
            return Ok(Some(event(CriticalKind::Divergence, 0)));
        }
        let more_pairs = match (spec_a.pairs, spec_b.pairs) {
            (Some(x), Some(y)) => y > x,
            _ => pb.len() + 2 <= pa.len(),
        };
        if more_pairs {
            // the first tracked branch that moved too far is the lower of the pair
            let j = (0..track)
                .find(|&j| {
                    pb.get(j)
                        .is_none_or(|x| Float::with_val(128, x - &pa[j]).abs() * 3u32 >= spacing(pa, j))
                })
                .unwrap_or(0);
            if j + 1 < modes && pa.len() > j + 1 {
                return Ok(Some(event(CriticalKind::Flutter, j)));
            }
        }
        // a pair appearing (complex → real), a change above the tracked
        // modes, or a fast but unbroken branch: go on
        a = b;
        spec_a = spec_b;
        h = h_max.clone();
        if spec_a.positive.len() < track {
            return Err(AmdmError::limit_exceeded(
                Parameter::MaxThrust,
                format!("at λ2 = {a} fewer than {track} real eigenvalues could be followed"),
            ));
        }
    }
    Ok(None)
}
