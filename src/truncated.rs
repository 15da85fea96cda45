//! The plain truncated series: the roots of D_{n,c} at successive orders n,
//! the paper's convergence criterion Eq. (37), and the automatic choice of n;
//! builds on `boundary` and `roots`.
//!
//! What is proved here is the enclosure of each root of the *truncated*
//! determinant D_{n,c} (Sturm isolation + outward-rounded bisection).  That two
//! successive orders agree is evidence, not proof, that the true eigenvalue of
//! Eq. (17) has the printed digits; results say so (`converged`) and never call
//! it certified.  The proof path is [`crate::certify`].

use crate::boundary::has_sharp_tip;
use crate::boundary::{Problem, RemovedFactors, frequency_determinant};
use crate::error::{AmdmError, Message, Parameter, Result};
use crate::limits::{MAX_DIGITS, MAX_TERMS, check_modes_and_digits};
use crate::roots::{RootBounds, SturmSequence, isolate_positive_roots, precision_for, refine_root};
use rug::ops::Pow;
use rug::{Float, Rational};

/// Default ceiling of the automatic search in n.
pub const DEFAULT_MAX_TERMS: usize = 600;

/// The first roots of D_{n,c} at one order.
#[derive(Clone, Debug)]
pub struct OrderRoots {
    /// Truncation order n.
    pub terms: usize,
    /// λ1-degree c kept.
    pub lambda1_degree: usize,
    /// Length of the Sturm sequence.
    pub sturm_length: usize,
    /// Factors of λ1 divided out of D_{n,c} (rigid-body roots).
    pub removed: RemovedFactors,
    /// Enclosures of the roots of D_{n,c}, from the lowest.
    pub roots: Vec<RootBounds>,
}

/// The λ1-degree c to keep: the smallest c such that the terms |a_k| Λ^k of the
/// determinant beyond c fall below 10^-(digits+8) of the largest term, with
/// Λ an estimate of the highest root wanted.  A choice of truncation, not a
/// bound; the convergence check covers it.
fn choose_lambda1_degree(full: &crate::poly::QPoly, lambda: &Float, digits: u32, prec: u32) -> usize {
    let coeffs = full.numerators();
    let d = coeffs.len().saturating_sub(1);
    let mut terms = Vec::with_capacity(coeffs.len());
    let mut pow = Float::with_val(prec, 1);
    for a in coeffs {
        let t = Float::with_val(prec, &rug::Integer::from(a.abs_ref())) * &pow;
        terms.push(t);
        pow *= lambda;
    }
    let max = terms
        .iter()
        .fold(Float::new(prec), |m, t| if *t > m { t.clone() } else { m });
    let small = Float::with_val(prec, &max / Float::with_val(prec, 10).pow(digits + 8));
    let mut c = d;
    while c > 8 && terms[c - 4..=c].iter().all(|t| *t <= small) {
        c -= 1;
    }
    c.min(d)
}

/// The plain series about η = 0 reaches η = 1 only when the section does not
/// vanish there: a sharp tip (β = 1) is singular and needs [`crate::certify`].
/// A flaring preset (β < 0) has its section's zero at η = 1/β < 0, so the
/// series converges only for |η| < 1/|β|: at β ≤ −1 (α ≥ 2) it does not
/// reach η = 1 (at β = −15 it "converged" to a wrong Ω1 = 3918.7 where the
/// certified one is 251.3).
///
/// # Errors
///
/// [`AmdmError::Invalid`] for a sharp tip or a flare with β ≤ −1, where
/// the plain series does not reach η = 1.
pub fn check_series_reaches_end(problem: &Problem) -> Result<()> {
    // the two ways of asking for the plain series instead of the certified path
    let plain = |before: &str, after: &str| {
        Message::text(before)
            .name(Parameter::Terms)
            .then("/")
            .name(Parameter::Uncertified)
            .then(after)
    };
    if has_sharp_tip(problem) {
        return Err(AmdmError::invalid(
            Parameter::Beta,
            plain(
                "the plain AMDM series about η = 0 cannot be evaluated at a sharp tip (β = 1, section zero at η = 1); use `amdm solve` without ",
                " (certified, Frobenius expansion at the tip)",
            ),
        ));
    }
    if problem.beam.taper().is_some() && *problem.beam.beta() <= -1 {
        return Err(AmdmError::invalid(
            Parameter::Beta,
            plain(
                &format!(
                    "the plain AMDM series about η = 0 converges only for |η| < 1/|β| = {}, short of the tip η = 1 (a flare with β ≤ −1, α ≥ 2); use `amdm solve` without ",
                    Rational::from(1) / Rational::from(problem.beam.beta().abs_ref())
                ),
                " (certified, re-expanded along the beam)",
            ),
        ));
    }
    if !crate::boundary::plain_series_applies(problem) {
        return Err(AmdmError::invalid(
            Parameter::Beam,
            plain(
                "the plain AMDM series about η = 0 covers one piece with plain ends; this beam has several pieces, point masses, springs or a dead end load: use the certified path (omit ",
                ")",
            ),
        ));
    }
    Ok(())
}

/// Enclose the first `modes` positive roots of the truncated determinant at
/// order `n` to `digits` significant digits.  `lambda1_degree` fixes c; `None`
/// chooses it (the smallest c whose dropped terms fall below 10^-(digits+8) of the largest at Λ ≈ 4 λ_K).
pub fn roots_at_order(
    problem: &Problem,
    lambda2: &Rational,
    n: usize,
    lambda1_degree: Option<usize>,
    modes: usize,
    digits: u32,
) -> OrderRoots {
    let prec = precision_for(digits);
    // Degree cap: no coefficient of D_n above ≈ n/4 is meaningful (each C_m has
    // λ1-degree ⌊m/4⌋); the cap also keeps the exact determinant cheap.
    let cap = lambda1_degree.unwrap_or(n / 4 + 2).max(1);
    let det = frequency_determinant(problem, lambda2, n, Some(cap));
    let c = match lambda1_degree {
        Some(c) => c,
        None => {
            // Λ from a cheap low-degree isolation (twice the wanted root).
            let low = det.reduced.clone().truncate(cap.min(16));
            let (_, lowp) = low.content_and_primitive();
            let s = SturmSequence::new(&lowp);
            let iso = isolate_positive_roots(&s, modes);
            let lambda = match iso.last() {
                Some(it) => Float::with_val(prec, &it.hi.to_float(prec) * 4u32),
                None => Float::with_val(prec, 1u32) << 20u32,
            };
            choose_lambda1_degree(&det.reduced, &lambda, digits, 64)
        }
    };
    let poly = det.reduced.clone().truncate(c);
    let roots = if poly.degree().unwrap_or(0) == 0 {
        (Vec::new(), 1)
    } else {
        let (_, p) = poly.content_and_primitive();
        let sturm = SturmSequence::new(&p);
        let iso = isolate_positive_roots(&sturm, modes);
        let rel_bits = prec;
        let roots = iso
            .iter()
            .map(|it| {
                let e = refine_root(sturm.polynomial(), it, rel_bits);
                RootBounds::from_lambda1(e.lo, e.hi)
            })
            .collect();
        (roots, sturm.len())
    };
    OrderRoots {
        terms: n,
        lambda1_degree: c.min(poly.degree().unwrap_or(0)),
        sturm_length: roots.1,
        removed: det.removed,
        roots: roots.0,
    }
}

/// True when both enclosures lie within half a unit of the `digits`-th
/// significant digit of each other (so both print the same digits, up to a
/// rounding tie).
pub fn agree_to_digits(a: &RootBounds, b: &RootBounds, digits: u32) -> bool {
    let prec = a.omega_hi.prec().max(b.omega_hi.prec());
    let lo = if a.omega_lo < b.omega_lo {
        &a.omega_lo
    } else {
        &b.omega_lo
    };
    let hi = if a.omega_hi > b.omega_hi {
        &a.omega_hi
    } else {
        &b.omega_hi
    };
    let spread = Float::with_val(prec, hi - lo);
    let unit = digit_unit(lo, digits, prec);
    spread <= unit
}

/// Half a unit in the `digits`-th significant decimal place of `x > 0`: the
/// tolerance of every digit-agreement check.
pub(crate) fn digit_unit(x: &Float, digits: u32, prec: u32) -> Float {
    let e = x.clone().log10().floor().to_i32_saturating().unwrap_or(0);
    let ten = Float::with_val(prec, 10);
    Float::with_val(prec, ten.pow(e - digits as i32 + 1)) / 2u32
}

/// One computed mode.
#[derive(Clone, Debug)]
pub struct Mode {
    /// Its number, from 1.
    pub index: usize,
    /// Enclosures of λ1 and Ω (roots of the truncated determinant).
    pub bounds: RootBounds,
    /// Truncation order n.
    pub terms: usize,
    /// λ1-degree c.
    pub lambda1_degree: usize,
    /// Enclosure at the previous order of the comparison, if any.
    pub previous: Option<(usize, RootBounds)>,
    /// Whether two successive orders agree to the digits asked (Eq. 37); evidence, not proof.
    pub converged: bool,
    /// Why it did not converge (`None` when it did).
    pub reason: Option<ConvergenceReason>,
}

/// Why a mode of the plain series did not converge (Eq. 37 not met).
///
/// ```
/// use amdm::truncated::ConvergenceReason;
/// let r = ConvergenceReason::Disagree { previous: 39, terms: 40, digits: 12 };
/// assert_eq!(r.to_string(), "orders 39 and 40 disagree in the first 12 digits (Eq. 37 not met)");
/// assert_eq!(ConvergenceReason::NoSecondOrder.to_string(), "no second order to compare with");
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConvergenceReason {
    /// The automatic search reached its ceiling `max_terms` with the last two
    /// orders still disagreeing.
    SearchStopped {
        /// The order before the last.
        previous: usize,
        /// The last order.
        terms: usize,
        /// Digits asked.
        digits: u32,
        /// The ceiling on n.
        max_terms: usize,
    },
    /// At a fixed order n, orders n − 1 and n disagree.
    Disagree {
        /// The order n − 1.
        previous: usize,
        /// The order n.
        terms: usize,
        /// Digits asked.
        digits: u32,
    },
    /// Only one order has this root.
    NoSecondOrder,
}

impl std::fmt::Display for ConvergenceReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            // the sentence names the option that raises the ceiling, as the
            // command line prints it
            ConvergenceReason::SearchStopped {
                previous,
                terms,
                digits,
                max_terms,
            } => write!(
                f,
                "orders {previous} and {terms} disagree in the first {digits} digits and the search stopped at --max-terms {max_terms}"
            ),
            ConvergenceReason::Disagree {
                previous,
                terms,
                digits,
            } => write!(
                f,
                "orders {previous} and {terms} disagree in the first {digits} digits (Eq. 37 not met)"
            ),
            ConvergenceReason::NoSecondOrder => f.write_str("no second order to compare with"),
        }
    }
}

/// How to choose the truncation order.
#[derive(Clone, Debug)]
pub struct SolveOptions {
    /// Number of flexible modes, from the lowest.
    pub modes: usize,
    /// Significant digits of each Ω.
    pub digits: u32,
    /// A fixed order n (`None`: automatic).
    pub terms: Option<usize>,
    /// A fixed λ1-degree c (`None`: automatic).
    pub lambda1_degree: Option<usize>,
    /// Ceiling of the automatic search.
    pub max_terms: usize,
}

impl Default for SolveOptions {
    /// What `amdm solve --uncertified` uses by default: 3 modes, 20 digits,
    /// n and c chosen, the search in n capped at [`DEFAULT_MAX_TERMS`].
    ///
    /// ```
    /// let o = amdm::truncated::SolveOptions::default();
    /// assert_eq!((o.modes, o.digits, o.terms, o.max_terms), (3, 20, None, 600));
    /// ```
    fn default() -> Self {
        SolveOptions {
            modes: 3,
            digits: 20,
            terms: None,
            lambda1_degree: None,
            max_terms: DEFAULT_MAX_TERMS,
        }
    }
}

/// Result of [`solve`].
#[derive(Clone, Debug)]
pub struct Solution {
    /// The modes, from the lowest.
    pub modes: Vec<Mode>,
    /// Factors of λ1 divided out (rigid-body roots).
    pub removed: RemovedFactors,
    /// Length of the Sturm sequence.
    pub sturm_length: usize,
    /// The orders tried by the automatic search, in order.
    pub orders_tried: Vec<usize>,
}

/// Validate the options (limits documented in the README).
pub fn check_options(o: &SolveOptions) -> Result<()> {
    check_modes_and_digits(o.modes, o.digits)?;
    if o.digits > MAX_DIGITS {
        return Err(AmdmError::limit_exceeded(
            Parameter::Digits,
            format!("at most {MAX_DIGITS} digits"),
        ));
    }
    if let Some(n) = o.terms {
        if n > MAX_TERMS {
            return Err(AmdmError::limit_exceeded(
                Parameter::Terms,
                format!("at most {MAX_TERMS} terms"),
            ));
        }
        if n < 8 {
            return Err(AmdmError::invalid(Parameter::Terms, "at least 8 terms are needed"));
        }
    }
    if o.max_terms > MAX_TERMS {
        return Err(AmdmError::limit_exceeded(
            Parameter::MaxTerms,
            format!("at most {MAX_TERMS} terms"),
        ));
    }
    if let Some(c) = o.lambda1_degree
        && (c == 0 || c > MAX_TERMS)
    {
        return Err(AmdmError::invalid(
            Parameter::Lambda1Degree,
            format!("must lie in 1..={MAX_TERMS}"),
        ));
    }
    Ok(())
}

/// A first guess of the order n needed for `digits` digits: the series about
/// η = 0 converges like β^m (singular point η = 1/β).
pub(crate) fn initial_order(beta: &Rational, digits: u32, modes: usize) -> usize {
    let base = 24 + 4 * modes;
    if *beta == 0 {
        return base + 2 * digits as usize;
    }
    let b = beta.to_f64(); // a step-size heuristic only; nothing certified depends on it
    let per_digit = std::f64::consts::LN_10 / -b.ln();
    base + 24 + (f64::from(digits) * per_digit) as usize
}

/// Frequencies with the order n chosen automatically (or fixed by the user).
///
/// Automatic: orders n_0 < n_1 < … are tried until every requested mode's
/// enclosures at two successive orders agree to `digits` digits; modes that do
/// not settle by `max_terms` are returned with `converged = false` and a reason.
/// Fixed `terms`: the roots at n, compared with n − 1 as in Eq. (37).
///
/// # Errors
///
/// Those of [`check_options`] and [`check_series_reaches_end`];
/// [`AmdmError::RootsNotFound`] when the truncated determinant has fewer
/// positive roots than asked; [`AmdmError::OrderOutOfReach`] when the digits
/// need more terms than the ceiling.
pub fn solve(problem: &Problem, lambda2: &Rational, o: &SolveOptions) -> Result<Solution> {
    check_options(o)?;
    problem.beam.refuse_sprung("the plain truncated series")?;
    let mut tried = Vec::new();
    if let Some(n) = o.terms {
        let cur = roots_at_order(problem, lambda2, n, o.lambda1_degree, o.modes, o.digits);
        tried.push(n);
        if cur.roots.len() < o.modes {
            return Err(AmdmError::RootsNotFound {
                order: n,
                found: cur.roots.len(),
                requested: o.modes,
                fixed_order: true,
            });
        }
        let prev = roots_at_order(problem, lambda2, n - 1, o.lambda1_degree, o.modes, o.digits);
        tried.push(n - 1);
        return Ok(assemble(cur, Some(prev), o, tried, false));
    }
    let n0 = initial_order(problem.beam.beta(), o.digits, o.modes);
    if n0 > o.max_terms {
        // the series about η = 0 cannot reach these digits within the ceiling:
        // refuse at once rather than run for minutes and report failure.
        return Err(AmdmError::OrderOutOfReach {
            digits: o.digits,
            order: n0,
            beta: problem.beam.beta().clone(),
            max_terms: o.max_terms,
        });
    }
    let mut n = n0;
    let mut prev: Option<OrderRoots> = None;
    loop {
        let cur = roots_at_order(problem, lambda2, n, o.lambda1_degree, o.modes, o.digits);
        tried.push(n);
        let enough = cur.roots.len() >= o.modes;
        if enough
            && let Some(p) = &prev
            && p.roots.len() >= o.modes
            && (0..o.modes).all(|i| agree_to_digits(&p.roots[i], &cur.roots[i], o.digits))
        {
            return Ok(assemble(cur, prev, o, tried, true));
        }
        if n + (n / 10).max(8) > o.max_terms {
            if !enough {
                return Err(AmdmError::RootsNotFound {
                    order: n,
                    found: cur.roots.len(),
                    requested: o.modes,
                    fixed_order: false,
                });
            }
            return Ok(assemble(cur, prev, o, tried, true));
        }
        let step = (n / 10).max(8);
        prev = Some(cur);
        n += step;
    }
}

fn assemble(cur: OrderRoots, prev: Option<OrderRoots>, o: &SolveOptions, tried: Vec<usize>, auto: bool) -> Solution {
    let modes = (0..o.modes.min(cur.roots.len()))
        .map(|i| {
            let previous = prev.as_ref().and_then(|p| p.roots.get(i).map(|r| (p.terms, r.clone())));
            let converged = previous
                .as_ref()
                .is_some_and(|(_, r)| agree_to_digits(r, &cur.roots[i], o.digits));
            let reason = if converged {
                None
            } else if let Some((pn, _)) = &previous {
                Some(if auto {
                    ConvergenceReason::SearchStopped {
                        previous: *pn,
                        terms: cur.terms,
                        digits: o.digits,
                        max_terms: o.max_terms,
                    }
                } else {
                    ConvergenceReason::Disagree {
                        previous: *pn,
                        terms: cur.terms,
                        digits: o.digits,
                    }
                })
            } else {
                Some(ConvergenceReason::NoSecondOrder)
            };
            Mode {
                index: i + 1,
                bounds: cur.roots[i].clone(),
                terms: cur.terms,
                lambda1_degree: cur.lambda1_degree,
                previous,
                converged,
                reason,
            }
        })
        .collect();
    Solution {
        modes,
        removed: cur.removed,
        sturm_length: cur.sturm_length,
        orders_tried: tried,
    }
}

/// One row of the `convergence` table: Ω_i\[n\] for the first modes.
#[derive(Clone, Debug)]
pub struct ConvergenceRow {
    /// Truncation order n.
    pub terms: usize,
    /// Enclosures of the first Ω at that order.
    pub omegas: Vec<RootBounds>,
}

/// Ω_i\[n\] for n in `from..=to` (data of Fig. 3) and, for each mode, the first n
/// at which Eq. (37) |Ω\[n\] − Ω\[n−1\]| ≤ ε holds (midpoints compared).
pub fn convergence_study(
    problem: &Problem,
    lambda2: &Rational,
    from: usize,
    to: usize,
    modes: usize,
    digits: u32,
    epsilon: &Rational,
) -> (Vec<ConvergenceRow>, Vec<Option<usize>>) {
    let rows: Vec<ConvergenceRow> = (from..=to)
        .map(|n| ConvergenceRow {
            terms: n,
            omegas: roots_at_order(problem, lambda2, n, None, modes, digits).roots,
        })
        .collect();
    let prec = precision_for(digits);
    let eps = Float::with_val(prec, epsilon);
    let met = (0..modes)
        .map(|i| {
            rows.windows(2).find_map(|w| {
                let (a, b) = (w[0].omegas.get(i)?, w[1].omegas.get(i)?);
                let ma = Float::with_val(prec, &a.omega_lo + &a.omega_hi) / 2u32;
                let mb = Float::with_val(prec, &b.omega_lo + &b.omega_hi) / 2u32;
                let diff = Float::with_val(prec, ma - mb).abs();
                (diff <= eps).then_some(w[1].terms)
            })
        })
        .collect();
    (rows, met)
}
