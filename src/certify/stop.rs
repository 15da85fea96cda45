//! Why a proof stopped short: the typed reasons of [`super::proof`] (the walk
//! along the band |P| ≤ E and the count on a circle, docs/method.md §5.3 and
//! §5.7) and of the passes of [`super::certify`], each printing the sentence a
//! report shows.

use super::continuation::ModelFailure;
use rug::Rational;
use std::fmt;

/// Why a proof of roots, of the negative range or of the count in a disc
/// stopped before it covered what was asked.  u = λ1/Λ throughout.
///
/// ```
/// use amdm::certify::ProofStop;
/// use rug::Rational;
/// let s = ProofStop::RangeExhausted { end: Rational::from((7, 8)) };
/// assert_eq!(s.to_string(), "no further eigenvalue below λ1 = 7/8 Λ");
/// let first = ProofStop::FirstPass(Box::new(ProofStop::BoundTooLarge));
/// assert_eq!(
///     first.to_string(),
///     "the eigenvalues could not be separated in the first pass: |D| ≤ E up to the end of the range: the bound is too large"
/// );
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum ProofStop {
    /// A coefficient of the determinant's Taylor model is not a finite number.
    DeterminantNotFinite,
    /// The remainder bound E of the model is not a finite number.
    RemainderNotFinite,
    /// The model has no coefficient above the rigid order, or E = 0.
    DegenerateModel,
    /// P − E or P + E has a multiple root: P touches the edge of the band.
    BandEdgeTouched,
    /// An edge of the band lies exactly at the end of the range.
    BandEdgeAtEnd,
    /// Every eigenvalue below u = `end` is proved: the range holds no more.
    RangeExhausted {
        /// The end of the range, in u.
        end: Rational,
    },
    /// The isolated band edges do not alternate (a defect, not a property of D).
    BandEdgesOutOfOrder,
    /// The band reaches the end of the range: E is too large there.
    BoundTooLarge,
    /// |P| enters and leaves the band on the same side near u ≈ `near`:
    /// two close eigenvalues or none, so the mode index above is unproved.
    ComponentNotCrossed {
        /// The left end of the component, in u.
        near: Rational,
    },
    /// A refined edge of a component failed the exact check |P| > E.
    EdgeCheckFailed,
    /// Near u ≈ `near`, |P'| does not dominate Cauchy's bound E/(1 − u).
    UniquenessNotProved {
        /// The left end of the component, in u.
        near: Rational,
    },
    /// |P(0)| ≤ E: D is not separated from 0 at λ1 = 0; with `rigid`, the
    /// rigid order divided out (the bound is too large, or the order is higher).
    NotSeparatedAtZero {
        /// The rigid-body order k divided out, when the sentence names it.
        rigid: Option<usize>,
    },
    /// The end of the range is not a dyadic rational (a defect of the caller).
    EndNotDyadic,
    /// No circle lies in the gap above the proved modes and inside the
    /// negative range proved.
    NoSeparatingCircle,
    /// The cover of the circle needed too many points: a zero of P lies near it.
    CircleTooManyPoints,
    /// |P| > E could not be proved on the circle |u| = `radius`.
    CircleNotAboveBound {
        /// The radius of the circle, in u.
        radius: Rational,
    },
    /// The winding number came out negative (a defect, not a property of D).
    NegativeWinding,
    /// The count of non-real zeros is odd (a defect: D is real on the real axis).
    OddComplexCount,
    /// The count proved `proved` complex pairs in the disc, the estimates
    /// located `located`: their places in the numbering are unknown.
    PairsNotLocated {
        /// Pairs proved by the count.
        proved: usize,
        /// Pairs the estimates found.
        located: usize,
    },
    /// The finer model of a fine pass did not keep D's sign change at the
    /// edges of a bracket of the coarse pass.
    BracketNotKept,
    /// The Taylor model of D could not be formed.
    Model(ModelFailure),
    /// The first (coarse) passes did not separate the eigenvalues, for the
    /// reason of the last one.
    FirstPass(Box<ProofStop>),
    /// No pass of the proof completed.
    NoPassCompleted,
}

/// A short decimal for messages (6 significant digits).
fn approx(x: &Rational) -> String {
    format!("{:.6}", rug::Float::with_val(64, x))
}

impl fmt::Display for ProofStop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ProofStop::*;
        match self {
            DeterminantNotFinite => f.write_str("the determinant model is not finite"),
            RemainderNotFinite => f.write_str("the remainder bound is not finite"),
            DegenerateModel => f.write_str("the determinant model is degenerate"),
            BandEdgeTouched => f.write_str("P ∓ E has a multiple root (P touches the band edge)"),
            BandEdgeAtEnd => f.write_str("the band edge meets the end of the range"),
            RangeExhausted { end } => write!(f, "no further eigenvalue below λ1 = {end} Λ"),
            BandEdgesOutOfOrder => f.write_str("internal: band edges out of order"),
            BoundTooLarge => f.write_str("|D| ≤ E up to the end of the range: the bound is too large"),
            ComponentNotCrossed { near } => write!(
                f,
                "near λ1 ≈ {} Λ, |P| dips below the bound without crossing: two close eigenvalues or none, so the mode index above is not proved",
                approx(near)
            ),
            EdgeCheckFailed => f.write_str("an edge check failed after refinement"),
            UniquenessNotProved { near } => write!(
                f,
                "near λ1 ≈ {} Λ the slope of P does not dominate the bound: uniqueness not proved",
                approx(near)
            ),
            NotSeparatedAtZero { rigid: None } => f.write_str("|D| is not separated from 0 at λ1 = 0"),
            NotSeparatedAtZero { rigid: Some(k) } => write!(
                f,
                "|D| is not separated from 0 at λ1 = 0 (the bound is too large, or λ1 = 0 has order above {k})"
            ),
            EndNotDyadic => f.write_str("u_end must be dyadic"),
            NoSeparatingCircle => f.write_str(
                "no circle separates the proved modes from the rest (the negative range proved is shorter than the positive one)",
            ),
            CircleTooManyPoints => f.write_str("the circle needs too many points (a zero of P lies near it)"),
            CircleNotAboveBound { radius } => write!(
                f,
                "|P| is not proved above the bound on the circle |λ1| = {} Λ",
                approx(radius)
            ),
            NegativeWinding => f.write_str("internal: negative winding number"),
            OddComplexCount => f.write_str("internal: an odd number of non-real eigenvalues"),
            PairsNotLocated { proved, located } => write!(
                f,
                "{proved} complex pair(s) proved in the disc, but {located} located: their places among the real modes are not known"
            ),
            BracketNotKept => f.write_str("the finer model did not separate D from 0 at the bracket edges"),
            Model(m) => m.fmt(f),
            FirstPass(why) => write!(f, "the eigenvalues could not be separated in the first pass: {why}"),
            NoPassCompleted => f.write_str("no pass completed"),
        }
    }
}

impl std::error::Error for ProofStop {}

impl From<ModelFailure> for ProofStop {
    fn from(m: ModelFailure) -> Self {
        ProofStop::Model(m)
    }
}
