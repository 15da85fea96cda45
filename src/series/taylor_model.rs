//! Taylor models: the coefficient ring of the certified path.
//!
//! A [`TaylorModel`] stands for an analytic function f on a closed complex
//! disc of one variable.  Mostly that variable is λ1, on |λ1 − λ*| ≤ Λ (λ* = 0
//! for the global models of the whole range; a centre λ* ≠ 0 for the local
//! models of docs/method.md §5.10), with u = (λ1 − λ*)/Λ; a ring built by
//! [`TaylorModelRing::in_lambda2`] takes λ2 instead, λ2 = c + w·u at a fixed
//! λ1 (docs/method.md §6.5).  The model holds MPFR coefficients a_0..a_c and a
//! bound `rem` such that
//!
//! ```text
//! |f(u) − Σ_k a_k u^k| ≤ rem     for every complex u with |u| ≤ 1.
//! ```
//!
//! Every operation of [`TaylorModelRing`] keeps this true: rounding errors of
//! the coefficient arithmetic, the terms above u^c that a product or a shift by
//! the variable drops, and the remainders of the operands are all added to
//! `rem`, with the bounds themselves rounded up.  Nothing is estimated; the
//! scaling by the radius makes the sup-norm of a polynomial on the disc at
//! most Σ|a_k|.

use super::fixed_point::{self, Block, Scalar};
use super::{CoefficientRing, Term};
use rug::float::Round;
use rug::ops::{AddAssignRound, AssignRound};
use rug::{Assign, Float, Integer, Rational};

/// Precision of the bounds (they only need to be upper bounds).
const BOUND_PREC: u32 = 64;

/// A polynomial in u (u = (λ1 − λ*)/Λ, or (λ2 − c)/w in a ring in λ2) with
/// MPFR coefficients plus a rigorous remainder bound valid on |u| ≤ 1.
///
/// The fields are private so that the invariant of the module holds for every
/// value of the type: the remainder is a non-negative bound, rounded up, that
/// covers everything the coefficients leave out (truncation, rounding, the
/// operands' own remainders).  A model is built by [`TaylorModel::new`] (a
/// polynomial and a bound known by other means) or by the operations of
/// [`TaylorModelRing`]; it is read through [`TaylorModel::coeffs`] and
/// [`TaylorModel::remainder`].
///
/// ```
/// use amdm::series::TaylorModel;
/// use rug::Float;
/// // f(u) = 1 − u/2 + e(u) with |e| ≤ 1/100 on the unit disc
/// let f = TaylorModel::new(vec![Float::with_val(64, 1), Float::with_val(64, -0.5)], &Float::with_val(64, 0.01));
/// assert_eq!(f.coeffs().len(), 2);
/// assert!(*f.remainder() >= 0.01);
/// assert!(f.sup_bound() > 1.5); // Σ|a_k| + r
/// ```
#[derive(Clone, Debug)]
pub struct TaylorModel {
    /// a_0..a_c, the coefficients of u^k (formed from `fixed` when first
    /// read, for a model the fixed-point kernel built).
    coeffs: std::sync::OnceLock<Vec<Float>>,
    /// The same coefficients in fixed point, for a model built by the
    /// fixed-point kernel (`series::fixed_point`): the next combination reads
    /// them without conversion.
    fixed: Option<Block>,
    /// Upper bound of |f − Σ a_k u^k| on the unit disc.
    rem: Float,
    /// Upper bound of Σ|a_k|.
    norm: Float,
}

impl TaylorModel {
    /// The model Σ a_k u^k + [−r, r] for the coefficients a_0..a_c and a bound
    /// r of the remainder on the unit disc.  The bound is stored rounded up at
    /// 64 bits; one that is not a non-negative number (negative or NaN) bounds
    /// nothing and is stored as +∞, so the model then claims no more than
    /// that f is analytic.
    ///
    /// ```
    /// use amdm::series::TaylorModel;
    /// use rug::Float;
    /// let third = Float::with_val(10, 1) / 3u32; // 0.33349..., 10 bits
    /// let m = TaylorModel::new(vec![Float::with_val(64, 2)], &third);
    /// assert!(*m.remainder() >= third);
    /// let nothing = TaylorModel::new(vec![], &Float::with_val(64, -1));
    /// assert!(m.remainder().is_finite() && nothing.remainder().is_infinite());
    /// ```
    pub fn new(coeffs: Vec<Float>, remainder: &Float) -> Self {
        let rem = if remainder.is_nan() || *remainder < 0 {
            Float::with_val(BOUND_PREC, rug::float::Special::Infinity)
        } else {
            Float::with_val_round(BOUND_PREC, remainder, Round::Up).0
        };
        let norm = abs_sum_up(&coeffs);
        TaylorModel {
            coeffs: coeffs.into(),
            fixed: None,
            rem,
            norm,
        }
    }

    /// The coefficients a_0..a_c of u^k (u = (λ1 − λ*)/Λ, or (λ2 − c)/w in a
    /// ring in λ2).
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(64, 4, Rational::from(1), Rational::new());
    /// assert_eq!(ring.constant(&Rational::from(5)).coeffs()[0], 5);
    /// ```
    pub fn coeffs(&self) -> &[Float] {
        self.coeffs
            .get_or_init(|| self.fixed.as_ref().map(Block::to_floats).unwrap_or_default())
    }

    /// The coefficients as a block of `limbs` limbs, and a bound of Σ_k of
    /// what the conversion changed (0 for a model the kernel built at that
    /// width).
    fn block(&self, limbs: usize) -> Option<(std::borrow::Cow<'_, Block>, Float)> {
        match &self.fixed {
            Some(b) if b.limbs() == limbs => Some((std::borrow::Cow::Borrowed(b), Float::new(BOUND_PREC))),
            _ => {
                let (b, e) = Block::from_floats(self.coeffs(), limbs)?;
                Some((std::borrow::Cow::Owned(b), e))
            }
        }
    }

    /// The remainder bound: |f(u) − Σ a_k u^k| ≤ this for every |u| ≤ 1.
    /// Never negative; rounded up; +∞ where nothing is known.
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(64, 4, Rational::from(1), Rational::new());
    /// assert_eq!(*ring.constant(&Rational::from(5)).remainder(), 0); // 5 is exact
    /// assert!(*ring.constant(&Rational::from((1, 3))).remainder() > 0); // 1/3 is rounded
    /// ```
    pub fn remainder(&self) -> &Float {
        &self.rem
    }

    /// Upper bound of |f(u)| on the unit disc: Σ|a_k| + rem.
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(128, 8, Rational::from(1), Rational::new());
    /// let t = ring.constant(&Rational::from((-3, 2)));
    /// assert_eq!(t.sup_bound(), 1.5);
    /// ```
    pub fn sup_bound(&self) -> Float {
        bound_add(&self.norm, &self.rem)
    }

    /// Add `bound` to the remainder (for a term bounded elsewhere, such as a
    /// series tail).  Its magnitude is added, rounded up, so the remainder
    /// can only grow.
    ///
    /// ```
    /// use amdm::series::TaylorModel;
    /// use rug::Float;
    /// let mut m = TaylorModel::new(vec![Float::with_val(64, 1)], &Float::with_val(64, 0.25));
    /// m.widen(&Float::with_val(64, 0.5));
    /// assert_eq!(*m.remainder(), 0.75);
    /// ```
    pub fn widen(&mut self, bound: &Float) {
        self.rem = bound_add(&self.rem, &bound.as_abs());
    }
}

fn up_abs(x: &Float) -> Float {
    Float::with_val_round(BOUND_PREC, &*x.as_abs(), Round::Up).0
}

/// An upper bound of a + b at `BOUND_PREC` bits (rounded up).
///
/// ```
/// use amdm::series::bound_add;
/// use rug::Float;
/// // 1 + 2^-100 is not a 64-bit float: the bound is the next one above 1
/// let tiny = Float::with_val(64, -100).exp2();
/// assert!(bound_add(&Float::with_val(64, 1), &tiny) > 1);
/// ```
pub fn bound_add(a: &Float, b: &Float) -> Float {
    Float::with_val_round(BOUND_PREC, a + b, Round::Up).0
}

/// An upper bound of a·b at `BOUND_PREC` bits (rounded up).
///
/// ```
/// use amdm::series::bound_mul;
/// use rug::Float;
/// // (1 + 2^-63)² = 1 + 2^-62 + 2^-126 needs more than 64 bits: rounded up
/// let a = Float::with_val(64, 1) + Float::with_val(64, -63).exp2();
/// assert!(bound_mul(&a, &a) > Float::with_val(64, 1) + Float::with_val(64, -62).exp2());
/// ```
pub fn bound_mul(a: &Float, b: &Float) -> Float {
    Float::with_val_round(BOUND_PREC, a * b, Round::Up).0
}

fn abs_sum_up(v: &[Float]) -> Float {
    let mut s = Float::new(BOUND_PREC);
    for x in v {
        s.add_assign_round(&*x.as_abs(), Round::Up);
    }
    s
}

/// 2^(2−prec)·(count + 2): a bound on the relative error of a sum of `count`
/// products computed with rounding to nearest at `prec` bits (each product
/// and each addition contributes at most 2^-prec relative to the sum of
/// absolute values; the factor 2 covers the rounding of that sum itself).
fn rounding_factor(prec: u32, count: usize) -> Float {
    let mut f = Float::with_val(BOUND_PREC, count as u64 + 2);
    f >>= prec as i32 - 2;
    f
}

/// The ring of [`TaylorModel`]s: λ1 = λ* + Λu and λ2 in [λ2 − r, λ2 + r]
/// (a fixed rational when r = 0), or, built by [`TaylorModelRing::in_lambda2`],
/// λ1 fixed and λ2 = c + w·u; truncation at u^`degree`, working precision
/// `prec` bits.
#[derive(Clone, Debug)]
pub struct TaylorModelRing {
    /// Working precision of the coefficients, in bits.
    pub prec: u32,
    /// c: the models keep a_0..a_c; what a product or a shift puts above u^c
    /// moves into the remainder.
    pub degree: usize,
    /// Λ: the models are valid for |λ1 − λ*| ≤ Λ (the radius of the disc).
    pub lambda1_scale: Rational,
    /// λ*: the centre of the disc (0 for the whole range |λ1| ≤ Λ), so that
    /// λ1 = λ* + Λu.
    pub lambda1_centre: Rational,
    /// The centre of λ2.
    pub lambda2: Rational,
    /// The models are valid for every λ2 with |λ2 − lambda2| ≤ this radius
    /// (0: λ2 exactly `lambda2`).
    pub lambda2_radius: Rational,
    /// The models' variable is λ2 (λ2 = `lambda2` + `lambda2_radius`·u, λ1 =
    /// `lambda1_centre` + `lambda1_slope`·`lambda2_radius`·u, `lambda1_scale` =
    /// |`lambda1_slope`|·`lambda2_radius`), not λ1.
    in_lambda2: bool,
    /// In a ring in λ2: dλ1/dλ2 along the segment the models follow (0: λ1
    /// fixed, [`Self::with_lambda1_slope`]).
    lambda1_slope: Rational,
}

impl TaylorModelRing {
    /// A ring valid for |λ1| ≤ `lambda1_scale`.
    pub fn new(prec: u32, degree: usize, lambda1_scale: Rational, lambda2: Rational) -> Self {
        TaylorModelRing {
            prec,
            degree,
            lambda1_scale,
            lambda1_centre: Rational::new(),
            lambda2,
            lambda2_radius: Rational::new(),
            in_lambda2: false,
            lambda1_slope: Rational::new(),
        }
    }

    /// A ring whose variable is λ2: λ1 = `lambda1` exactly and
    /// λ2 = `centre` + `radius`·u on |u| ≤ 1 (docs/method.md §6.5).  A λ1
    /// term of the recurrence is then a number (weight·λ1, no shift) and a λ2
    /// term is weight·centre plus weight·radius·u (a shift by one), so the λ2
    /// dependence stays in the polynomial instead of the remainder.  The
    /// fields keep their meaning for the tail bounds: |λ1| ≤ |`lambda1`|
    /// ([`Self::lambda1_bound`]) and |λ2| ≤ |centre| + radius.
    ///
    /// ```
    /// use amdm::model::OdeCoefficients;
    /// use amdm::series::{taylor_coefficients, TaylorModelRing};
    /// use rug::Rational;
    /// // φ'''' + λ2 φ'' − λ1 φ = 0 with φ(0) = 1, φ''(0) = 1:
    /// // C_4 = (λ1 C_0 − 2 λ2 C_2)/24 = (λ1 − λ2)/24
    /// let r = |n: i32| Rational::from(n);
    /// let ode = OdeCoefficients { p: vec![r(1)], a2: vec![r(1)], a1: vec![], q: vec![r(1)], order: Default::default() };
    /// // λ1 = 6, λ2 = 3 + 3u/4: C_4 = 1/8 − u/32
    /// let ring = TaylorModelRing::in_lambda2(128, 8, r(6), r(3), Rational::from((3, 4)));
    /// assert!(ring.variable_is_lambda2() && ring.lambda1_bound() == 6);
    /// let (one, zero, half) = (r(1), r(0), Rational::from((1, 2)));
    /// let c = taylor_coefficients(&ode, &ring, [&one, &zero, &half, &zero], 5);
    /// assert_eq!((c[4].coeffs()[0].to_f64(), c[4].coeffs()[1].to_f64()), (0.125, -0.03125));
    /// assert!(*c[4].remainder() < 1e-30);
    /// ```
    pub fn in_lambda2(prec: u32, degree: usize, lambda1: Rational, centre: Rational, radius: Rational) -> Self {
        TaylorModelRing {
            prec,
            degree,
            lambda1_scale: Rational::new(),
            lambda1_centre: lambda1,
            lambda2: centre,
            lambda2_radius: radius.abs(),
            in_lambda2: true,
            lambda1_slope: Rational::new(),
        }
    }

    /// A ring in λ2 ([`Self::in_lambda2`]) along a segment of the (λ2, λ1)
    /// plane instead of a line of fixed λ1: λ1 = λ1₀ + `slope`·(λ2 − centre),
    /// so that with λ2 = centre + w·u a λ1 term is weight·λ1₀ plus
    /// weight·slope·w·u (a shift by one).  The tail bounds take |λ1| ≤ |λ1₀| +
    /// |slope|·w.  A ray λ1 = μ λ2 from the origin (centre 0, λ1₀ = 0) is how
    /// the onset of static instability at λ2 → 0⁺ is proved (docs/method.md
    /// §6.5).  A ring in λ1 is returned unchanged.
    ///
    /// ```
    /// use amdm::model::OdeCoefficients;
    /// use amdm::series::{taylor_coefficients, TaylorModelRing};
    /// use rug::Rational;
    /// // φ'''' + λ2 φ'' − λ1 φ = 0, φ(0) = 1, φ''(0) = 1: C_4 = (λ1 − λ2)/24;
    /// // on the ray λ1 = 3 λ2, λ2 = u/2: C_4 = (3 − 1)(u/2)/24 = u/24
    /// let r = |n: i32| Rational::from(n);
    /// let ode = OdeCoefficients { p: vec![r(1)], a2: vec![r(1)], a1: vec![], q: vec![r(1)], order: Default::default() };
    /// let ring = TaylorModelRing::in_lambda2(128, 8, r(0), r(0), Rational::from((1, 2))).with_lambda1_slope(r(3));
    /// assert_eq!(ring.lambda1_bound(), Rational::from((3, 2)));
    /// let (one, zero, half) = (r(1), r(0), Rational::from((1, 2)));
    /// let c = taylor_coefficients(&ode, &ring, [&one, &zero, &half, &zero], 5);
    /// assert_eq!(c[4].coeffs()[0], 0);
    /// assert_eq!(c[4].coeffs()[1].to_f64(), 1.0 / 24.0);
    /// ```
    pub fn with_lambda1_slope(mut self, slope: Rational) -> Self {
        // a ring in λ1 has no segment to follow: unchanged
        if !self.in_lambda2 {
            return self;
        }
        self.lambda1_scale = Rational::from(slope.abs_ref()) * &self.lambda2_radius;
        self.lambda1_slope = slope;
        self
    }

    /// λ1 when it is one number in a ring in λ2 (no slope,
    /// [`Self::with_lambda1_slope`]): a recurrence may then fold each λ1 term
    /// into the plain term of the same index, since λ1·w·f + v·f =
    /// (λ1·w + v)·f exactly (`series::extend_taylor_models`).
    ///
    /// ```
    /// use amdm::series::TaylorModelRing;
    /// use rug::Rational;
    /// let r = |n: i32| Rational::from(n);
    /// assert_eq!(TaylorModelRing::in_lambda2(64, 4, r(-3), r(5), r(1)).fixed_lambda1(), Some(&r(-3)));
    /// assert_eq!(TaylorModelRing::in_lambda2(64, 4, r(0), r(0), r(1)).with_lambda1_slope(r(2)).fixed_lambda1(), None);
    /// assert_eq!(TaylorModelRing::new(64, 4, r(8), r(0)).fixed_lambda1(), None);
    /// ```
    pub fn fixed_lambda1(&self) -> Option<&Rational> {
        (self.in_lambda2 && self.lambda1_slope == 0).then_some(&self.lambda1_centre)
    }

    /// Whether the models' variable is λ2 ([`Self::in_lambda2`]) rather than λ1.
    ///
    /// ```
    /// use amdm::series::TaylorModelRing;
    /// use rug::Rational;
    /// assert!(!TaylorModelRing::new(64, 4, Rational::from(1), Rational::new()).variable_is_lambda2());
    /// ```
    pub fn variable_is_lambda2(&self) -> bool {
        self.in_lambda2
    }

    /// The same ring on the disc |λ1 − centre| ≤ Λ: λ1 = centre + Λu, so a
    /// term λ1·f becomes centre·f + Λ·u·f (a local model about one
    /// eigenvalue, docs/method.md §5.10).
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing, Term};
    /// use rug::Rational;
    /// // λ1 = 100 + u/4 on |λ1 − 100| ≤ 1/4
    /// let ring = TaylorModelRing::new(64, 4, Rational::from((1, 4)), Rational::new()).with_lambda1_centre(Rational::from(100));
    /// let one = ring.constant(&Rational::from(1));
    /// let t = ring.combine(&[Term { weight: Rational::from(2), lambda1: true, lambda2: false, poly: &one }]);
    /// assert_eq!((t.coeffs()[0].to_f64(), t.coeffs()[1].to_f64()), (200.0, 0.5));
    /// assert_eq!(ring.lambda1_bound(), Rational::from((401, 4)));
    /// ```
    pub fn with_lambda1_centre(mut self, centre: Rational) -> Self {
        self.lambda1_centre = centre;
        self
    }

    /// sup |λ1| on the disc of the models: |λ*| + Λ (what the tail bounds of
    /// docs/method.md §5.2 take for |λ1|).
    pub fn lambda1_bound(&self) -> Rational {
        Rational::from(self.lambda1_centre.abs_ref()) + &self.lambda1_scale
    }

    /// The same ring valid for every λ2 in [λ2 − radius, λ2 + radius]: each
    /// λ2 term adds |weight|·radius·sup|poly| to the remainder.
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing, Term};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(64, 4, Rational::from(1), Rational::from(2)).with_lambda2_radius(Rational::from((1, 8)));
    /// let one = ring.constant(&Rational::from(1));
    /// let t = ring.combine(&[Term { weight: Rational::from(1), lambda1: false, lambda2: true, poly: &one }]);
    /// assert_eq!(t.coeffs()[0], 2); // centre 2·1, and λ2 ∈ [15/8, 17/8]
    /// assert!(*t.remainder() >= 0.125 && *t.remainder() < 0.1251);
    /// ```
    pub fn with_lambda2_radius(mut self, radius: Rational) -> Self {
        self.lambda2_radius = radius.abs();
        self
    }

    fn model(&self, coeffs: Vec<Float>, rem: Float) -> TaylorModel {
        let norm = abs_sum_up(&coeffs);
        TaylorModel {
            coeffs: coeffs.into(),
            fixed: None,
            rem,
            norm,
        }
    }

    /// λ2 when it is one number (no radius, and not the variable of a ring in
    /// λ2, [`Self::in_lambda2`]): a recurrence may then fold each
    /// λ2 term into the plain term of the same index, since λ2·w·f + v·f =
    /// (λ2·w + v)·f exactly (`series::extend_taylor_models`).
    ///
    /// ```
    /// use amdm::series::TaylorModelRing;
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(64, 4, Rational::from(8), Rational::from(5));
    /// assert_eq!(ring.fixed_lambda2(), Some(&Rational::from(5)));
    /// let cell = ring.with_lambda2_radius(Rational::from((1, 4)));
    /// assert_eq!(cell.fixed_lambda2(), None);
    /// let in_lambda2 = TaylorModelRing::in_lambda2(64, 4, Rational::from(-2), Rational::from(5), Rational::new());
    /// assert_eq!(in_lambda2.fixed_lambda2(), None);
    /// ```
    pub fn fixed_lambda2(&self) -> Option<&Rational> {
        // in a ring in λ2 the thrust is the variable, never one number
        (self.lambda2_radius == 0 && !self.in_lambda2).then_some(&self.lambda2)
    }

    /// The weight of one term of [`CoefficientRing::combine`] (`weight · λ2^b ·
    /// Λ^a`, formed exactly, then rounded once to the working precision) with
    /// the upper bounds the remainder needs, so that a recurrence applied to
    /// several solutions computes it once.
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(64, 4, Rational::from(8), Rational::new());
    /// let one = ring.constant(&Rational::from(1));
    /// let w = ring.prepare(&Rational::from((1, 2)), true, false); // λ1/2 = 4u
    /// let t = ring.combine_prepared(&[w], &[&one]);
    /// assert_eq!(t.coeffs()[1], 4);
    /// ```
    pub fn prepare(&self, weight: &Rational, lambda1: bool, lambda2: bool) -> PreparedWeight {
        if self.in_lambda2 {
            return self.prepare_in_lambda2(weight, lambda1, lambda2);
        }
        let mut plain = weight.clone();
        if lambda1 {
            times_exactly(&mut plain, &self.lambda1_scale);
        }
        // λ1 = λ* + Λu: the part λ*·weight multiplies f itself (no shift)
        let mut centred = (lambda1 && self.lambda1_centre != 0).then(|| Rational::from(weight * &self.lambda1_centre));
        let radius_part = (lambda2 && self.lambda2_radius != 0).then(|| {
            // (λ2 − centre)·weight·λ1·f, bounded by radius·|weight|·sup|λ1|·sup|f|
            let mut size = Rational::from(plain.abs_ref());
            if let Some(c) = &centred {
                size += Rational::from(c.abs_ref());
            }
            let pw = Float::with_val_round(BOUND_PREC, &size, Round::Up).0;
            let r = Float::with_val_round(BOUND_PREC, &self.lambda2_radius, Round::Up).0;
            bound_mul(&pw, &r)
        });
        if lambda2 {
            plain *= &self.lambda2;
            if let Some(c) = centred.as_mut() {
                *c *= &self.lambda2;
            }
        }
        self.rounded_weight(&plain, usize::from(lambda1), centred, radius_part)
    }

    /// [`Self::prepare`] in a ring in λ2: λ1 = x is a number, and
    /// λ2 = c + w·u splits a λ2 term into weight·c (unshifted) and weight·w
    /// (shifted by one).  No radius term: the λ2 dependence is in the
    /// polynomial.
    fn prepare_in_lambda2(&self, weight: &Rational, lambda1: bool, lambda2: bool) -> PreparedWeight {
        if lambda1 && self.lambda1_slope != 0 {
            // λ1 = λ1₀ + slope·w·u: weight·λ1₀ unshifted, weight·slope·w shifted
            let centred = (self.lambda1_centre != 0).then(|| Rational::from(weight * &self.lambda1_centre));
            let shifted = Rational::from(weight * &self.lambda1_slope) * &self.lambda2_radius;
            return self.rounded_weight(&shifted, 1, centred, None);
        }
        let mut base = weight.clone();
        if lambda1 {
            base *= &self.lambda1_centre;
        }
        if !lambda2 {
            return self.rounded_weight(&base, 0, None, None);
        }
        let centred = (self.lambda2 != 0).then(|| Rational::from(&base * &self.lambda2));
        base *= &self.lambda2_radius;
        self.rounded_weight(&base, 1, centred, None)
    }

    /// The weight of [`Self::prepare`] from its exact parts, each rounded once
    /// to the working precision.
    fn rounded_weight(
        &self,
        shifted: &Rational,
        shift: usize,
        unshifted: Option<Rational>,
        radius_part: Option<Float>,
    ) -> PreparedWeight {
        // rounded to nearest: |x − value| ≤ 2^-prec·|value|, 0 when exact
        let round = |x: &Rational| {
            let (v, dir) = Float::with_val_round(self.prec, x, Round::Nearest);
            let a = up_abs(&v);
            let mut err = Float::new(BOUND_PREC);
            if dir != std::cmp::Ordering::Equal {
                err.assign(&a);
                err >>= self.prec as i32;
            }
            (v, a, err)
        };
        let (value, abs_up, value_err) = round(shifted);
        let centre = unshifted.as_ref().map(round);
        let fixed = fixed_point::limbs_for(self.prec).and_then(|limbs| {
            let shifted = (Scalar::from_float(&value, limbs)?, value_err);
            let centre = match &centre {
                Some((v, _, e)) => Some((Scalar::from_float(v, limbs)?, e.clone())),
                None => None,
            };
            Some((shifted, centre))
        });
        let centre_part = centre.map(|(v, a, _)| (v, a));
        // above the kernel's precisions the exact weight is kept for
        // [`Self::prepare_terms`], which may put it over a common denominator
        let exact = fixed.is_none().then(|| (shifted.clone(), unshifted));
        PreparedWeight {
            value,
            abs_up,
            radius_part,
            shift,
            centre_part,
            fixed,
            exact,
            integer: None,
        }
    }

    /// The weights of one linear combination, as [`Self::prepare`] forms
    /// each, and, at precisions above the fixed-point kernel's, over one
    /// common denominator D when D and every numerator N_i = w_i·D are small
    /// integers (at most a quarter of the working precision's bits).  The
    /// weights of Eq. M3 are such: p_k/p_0 times ratios of small integers in
    /// m over the lead (m)(m−1)(m−2)(m−3), and the end sums' m^(d)/h^d have
    /// the denominator k^d of the step h = k/2^b.  [`Self::combine_prepared`]
    /// then multiplies each coefficient by the integer N_i, a product of the
    /// working precision by a few words (`mpfr_mul_z`) instead of one of full
    /// precision by full precision, and divides each output coefficient once
    /// by D (docs/method.md §5.1); no weight is rounded.
    ///
    /// ```
    /// use amdm::series::{CoefficientRing, TaylorModelRing};
    /// use rug::Rational;
    /// let ring = TaylorModelRing::new(2048, 4, Rational::from(1), Rational::new());
    /// let one = ring.constant(&Rational::from(1));
    /// let (third, sixth) = (Rational::from((1, 3)), Rational::from((-1, 6)));
    /// let w = ring.prepare_terms([(&third, false, false), (&sixth, false, false)]);
    /// assert!(w.iter().all(|w| w.over_common_denominator()));
    /// let t = ring.combine_prepared(&w, &[&one, &one]); // 1/3 − 1/6 = 1/6
    /// let sixth_up = rug::Float::with_val(2048, 1) / 6u32;
    /// assert_eq!(t.coeffs()[0], sixth_up);
    /// ```
    pub fn prepare_terms<'a>(
        &self,
        terms: impl IntoIterator<Item = (&'a Rational, bool, bool)>,
    ) -> Vec<PreparedWeight> {
        let mut weights: Vec<PreparedWeight> = terms
            .into_iter()
            .map(|(w, lambda1, lambda2)| self.prepare(w, lambda1, lambda2))
            .collect();
        self.share_denominator(&mut weights);
        weights
    }

    /// Put the exact weights over their least common denominator when it
    /// and the numerators are small ([`Self::prepare_terms`]).
    fn share_denominator(&self, weights: &mut [PreparedWeight]) {
        let limit = self.prec / 4;
        // x = n·2^e/d with n, d odd: the powers of two (the radii Λ of the
        // certified path are ones) are exponents, not digits
        let odd = |x: &Integer| -> (Integer, u32) {
            let z = x.find_one(0).unwrap_or(0);
            (Integer::from(x >> z), z)
        };
        let mut d = Integer::from(1);
        let mut parts = Vec::with_capacity(weights.len());
        for w in weights.iter() {
            let Some((x, _)) = &w.exact else { return };
            let ((n, a), (dd, b)) = (odd(x.numer()), odd(x.denom()));
            if dd.significant_bits() > limit {
                return;
            }
            d.lcm_mut(&dd);
            if d.significant_bits() > limit {
                return;
            }
            let Ok(e) = i32::try_from(i64::from(a) - i64::from(b)) else {
                return;
            };
            parts.push((n, dd, e));
        }
        let mut numerators = Vec::with_capacity(weights.len());
        // the one ratio of every centre part to its weight, if there is one
        let mut ratio: Option<Option<Rational>> = None;
        for (w, (n, dd, e)) in weights.iter().zip(parts) {
            let (x, centre) = w.exact.as_ref().expect("checked above");
            let n = n * Integer::from(d.div_exact_ref(&dd));
            if n.significant_bits() > limit {
                return;
            }
            numerators.push((n, e));
            if let Some(c) = centre {
                let r = (!x.is_zero()).then(|| Rational::from(c / x));
                match &ratio {
                    None => ratio = Some(r),
                    Some(seen) if *seen != r => ratio = Some(None),
                    Some(_) => {}
                }
            }
        }
        let centre_factor = ratio
            .flatten()
            .map(|r| Float::with_val(self.prec, &(r / Rational::from(&d))));
        let shared = std::sync::Arc::new(CommonDenominator {
            d: exact_float(&d, 0),
            centre_factor,
        });
        for (w, (n, e)) in weights.iter_mut().zip(numerators) {
            w.integer = Some((exact_float(&n, e), shared.clone()));
        }
    }

    /// `Σ w_i · f_i` for weights from [`Self::prepare`], with the remainder of
    /// [`CoefficientRing::combine`]: Σ|W_i|·rem_i, the λ2-radius terms, the
    /// rounding of weights, products and sums, and the terms shifted past u^c.
    pub fn combine_prepared(&self, weights: &[PreparedWeight], polys: &[&TaylorModel]) -> TaylorModel {
        debug_assert_eq!(weights.len(), polys.len());
        if let Some(m) = self.combine_fixed(weights, polys) {
            return m;
        }
        self.combine_mpfr(weights, polys)
    }

    /// [`Self::combine_prepared`] in MPFR: every product and every sum
    /// rounded once, at any precision.
    fn combine_mpfr(&self, weights: &[PreparedWeight], polys: &[&TaylorModel]) -> TaylorModel {
        let prec = self.prec;
        let len = weights
            .iter()
            .zip(polys)
            .map(|(w, f)| f.coeffs().len() + w.shift)
            .max()
            .unwrap_or(0);
        let mut out: Vec<Float> = (0..len).map(|_| Float::new(prec)).collect();
        let mut tmp = Float::new(prec);
        let mut parts = weights.len();
        // the weights over one shared denominator D (`prepare_terms`): the
        // exact Σ_i (N_i/D) f_i is formed as (Σ_i N_i f_i)/D, each product by
        // a small integer and each sum rounded once and one division per
        // coefficient, 2·parts + 1 roundings where the rounded weights take
        // 2·parts and theirs: within the factor below either way
        let common = match weights.first().and_then(|w| w.integer.as_ref()) {
            Some((_, d))
                if weights
                    .iter()
                    .all(|w| w.integer.as_ref().is_some_and(|(_, e)| std::sync::Arc::ptr_eq(d, e))) =>
            {
                Some(d.clone())
            }
            _ => None,
        };
        // with one ratio r of the centre parts to their weights, T = Σ N_i f_i
        // over the centred terms (unshifted) adds T·(r/D) at the end: n_c
        // products and sums, the rounding of r/D, one product and one sum
        // where the centre parts' own roundings took 3·n_c (all within the
        // factor below, which allows 4·(2·parts + 4) roundings)
        let factored = common.as_ref().and_then(|c| c.centre_factor.as_ref());
        if let Some(c) = &common {
            let mut centred: Option<Vec<Float>> = factored.map(|_| (0..len).map(|_| Float::new(prec)).collect());
            for (w, f) in weights.iter().zip(polys) {
                let n = &w.integer.as_ref().expect("checked above").0;
                for (o, x) in out[w.shift..].iter_mut().zip(f.coeffs()) {
                    tmp.assign(x * n);
                    *o += &tmp;
                }
                if let (Some(t), Some(_)) = (centred.as_mut(), &w.centre_part) {
                    for (o, x) in t.iter_mut().zip(f.coeffs()) {
                        tmp.assign(x * n);
                        *o += &tmp;
                    }
                }
            }
            if c.d != 1 {
                for o in out.iter_mut() {
                    *o /= &c.d;
                }
            }
            if let (Some(t), Some(r)) = (centred, factored) {
                for (o, x) in out.iter_mut().zip(&t) {
                    tmp.assign(x * r);
                    *o += &tmp;
                }
            }
        }
        for (w, f) in weights.iter().zip(polys) {
            if common.is_none() {
                for (o, x) in out[w.shift..].iter_mut().zip(f.coeffs()) {
                    // a product and a sum, each rounded once (covered by the factor below);
                    // MPFR's fused multiply-add forms the exact product first and is slower
                    tmp.assign(&w.value * x);
                    *o += &tmp;
                }
            }
            if let Some((v, _)) = &w.centre_part {
                parts += 1;
                if factored.is_some() {
                    continue;
                }
                for (o, x) in out.iter_mut().zip(f.coeffs()) {
                    tmp.assign(v * x);
                    *o += &tmp;
                }
            }
        }
        // rem = Σ|W_i|·rem_i + rounding of the coefficients and of the weights
        let mut rem = Float::new(BOUND_PREC);
        let mut mass = Float::new(BOUND_PREC);
        let mut scratch = Float::new(BOUND_PREC);
        for (w, f) in weights.iter().zip(polys) {
            let sup = f.sup_bound();
            for abs_up in std::iter::once(&w.abs_up).chain(w.centre_part.as_ref().map(|(_, a)| a)) {
                scratch.assign_round(abs_up * &f.rem, Round::Up);
                rem.add_assign_round(&scratch, Round::Up);
                scratch.assign_round(abs_up * &sup, Round::Up);
                mass.add_assign_round(&scratch, Round::Up);
            }
            if let Some(r) = &w.radius_part {
                scratch.assign_round(r * &sup, Round::Up);
                rem.add_assign_round(&scratch, Round::Up);
            }
        }
        let factor = rounding_factor(prec, 2 * parts + 2);
        scratch.assign_round(&mass * &factor, Round::Up);
        rem.add_assign_round(&scratch, Round::Up);
        // the term of degree c+1 (from a shift by λ1) leaves the model
        if out.len() > self.degree + 1 {
            let dropped = abs_sum_up(&out[self.degree + 1..]);
            rem.add_assign_round(&dropped, Round::Up);
            out.truncate(self.degree + 1);
        }
        self.model(out, rem)
    }
}

impl TaylorModelRing {
    /// [`Self::combine_prepared`] by the fixed-point kernel, when the
    /// precision fits it (`None` otherwise, or when an exponent leaves its
    /// range).  The remainder is Σ_i (|w_i|·(rem_i + c_i) + e_i·(Σ|a_ik| + c_i)),
    /// plus the radius terms, the kernel's truncations and the dropped terms;
    /// c_i bounds a conversion of f_i to fixed point and e_i the weight's
    /// rounding (from the exact rational) and alignment.
    fn combine_fixed(&self, weights: &[PreparedWeight], polys: &[&TaylorModel]) -> Option<TaylorModel> {
        let limbs = fixed_point::limbs_for(self.prec)?;
        let blocks: Vec<(std::borrow::Cow<'_, Block>, Float)> =
            polys.iter().map(|f| f.block(limbs)).collect::<Option<_>>()?;
        // (scalar, its rounding, shift, operand, |value| rounded up), the
        // centre parts as terms of their own
        let mut terms: Vec<(&Scalar, &Float, usize, usize, &Float)> = Vec::with_capacity(2 * weights.len());
        for (i, w) in weights.iter().enumerate() {
            let ((shifted, err), centre) = w.fixed.as_ref()?;
            terms.push((shifted, err, w.shift, i, &w.abs_up));
            if let (Some((c, err)), Some((_, a))) = (centre, &w.centre_part) {
                terms.push((c, err, 0, i, a));
            }
        }
        let kernel_terms: Vec<(&Scalar, usize, &Block)> = terms
            .iter()
            .map(|&(s, _, shift, i, _)| (s, shift, &*blocks[i].0))
            .collect();
        let out = fixed_point::combine(limbs, &kernel_terms, self.degree + 1)?;
        let mut rem = out.rounding;
        // scratch bounds, reused (no allocation per term)
        let (mut weight, mut operand) = (Float::new(BOUND_PREC), Float::new(BOUND_PREC));
        for (&(_, rounding, _, i, abs_up), aligned) in terms.iter().zip(&out.weight_errors) {
            let (f, conv) = (polys[i], &blocks[i].1);
            // w·(f − p') + (w − w')·p' for the exact weight w, the operand's
            // block p' and the weight w' multiplied: |w − value| ≤ `rounding`,
            // and the alignment truncates value toward zero, so it takes off
            // less than 2^e and at most |value|
            weight.assign_round(abs_up + rounding, Round::Up);
            operand.assign_round(&f.rem + conv, Round::Up);
            rem.add_assign_round(&weight * &operand, Round::Up);
            weight.assign(rounding);
            if let Some(e) = aligned {
                let cut = fixed_point::power_of_two(*e)?;
                weight.add_assign_round(if cut < *abs_up { &cut } else { abs_up }, Round::Up);
            }
            if !weight.is_zero() {
                operand.assign_round(&f.norm + conv, Round::Up);
                rem.add_assign_round(&weight * &operand, Round::Up);
            }
        }
        for (w, (f, (_, conv))) in weights.iter().zip(polys.iter().zip(&blocks)) {
            if let Some(r) = &w.radius_part {
                rem.add_assign_round(&bound_mul(r, &bound_add(&f.sup_bound(), conv)), Round::Up);
            }
        }
        rem.add_assign_round(&out.dropped, Round::Up);
        let norm = out.block.abs_sum_up();
        Some(TaylorModel {
            coeffs: std::sync::OnceLock::new(),
            fixed: Some(out.block),
            rem,
            norm,
        })
    }
}

/// x·s exactly; a shift when s is a power of two (the radii Λ of the
/// certified path are), which skips the gcds of a general product (the
/// result is the same rational).
fn times_exactly(x: &mut Rational, s: &Rational) {
    let (n, d) = (s.numer(), s.denom());
    if *n > 0 && n.is_power_of_two() && d.is_power_of_two() {
        let k = n.significant_bits() as i64 - d.significant_bits() as i64;
        if let Ok(k) = i32::try_from(k) {
            *x <<= k;
            return;
        }
    }
    *x *= s;
}

/// A weight in fixed point and the bound of its rounding, for the shifted
/// part and the centre part.
type FixedWeight = ((Scalar, Float), Option<(Scalar, Float)>);

/// A weight prepared by [`TaylorModelRing::prepare`].
#[derive(Clone, Debug)]
pub struct PreparedWeight {
    value: Float,
    abs_up: Float,
    radius_part: Option<Float>,
    shift: usize,
    /// The unshifted part of a term whose factor is centre + radius·u: λ*·weight
    /// of a λ1 term on a disc centred at λ* ≠ 0, or c·weight of a λ2 term in
    /// a ring in λ2 (its value and an upper bound of its magnitude).
    centre_part: Option<(Float, Float)>,
    /// `value` and the centre part's value in fixed point, each with a bound
    /// of its rounding from the exact weight, when the working precision fits
    /// the fixed-point kernel.
    fixed: Option<FixedWeight>,
    /// The exact weight whose rounding is `value` and the exact centre part,
    /// above the kernel's precisions ([`TaylorModelRing::prepare_terms`]).
    exact: Option<(Rational, Option<Rational>)>,
    /// N·2^e, an MPFR number of exactly N's bits, with N·2^e/D the exact
    /// weight, and the odd D shared by the weights of one combination
    /// ([`TaylorModelRing::prepare_terms`]).
    integer: Option<(Float, std::sync::Arc<CommonDenominator>)>,
}

/// The denominator D shared by the weights of one combination, and, when
/// every centre part is the same multiple r of its weight (r = λ*/Λ on a
/// disc about λ*), r/D rounded to the working precision: the centre parts
/// then sum as r·Σ_i (N_i/D) f_i, one full product per coefficient.
#[derive(Debug)]
struct CommonDenominator {
    /// D, exactly (as many bits as it has).
    d: Float,
    centre_factor: Option<Float>,
}

/// n·2^e exactly, in as many bits as n has (a product by it costs MPFR a
/// few words per limb of the other operand).
fn exact_float(n: &Integer, e: i32) -> Float {
    let mut f = Float::with_val(n.significant_bits().max(1), n);
    f <<= e;
    f
}

impl PreparedWeight {
    /// Whether the weight is an integer over a denominator shared with the
    /// other weights it was prepared with ([`TaylorModelRing::prepare_terms`]).
    ///
    /// ```
    /// use amdm::series::TaylorModelRing;
    /// use rug::Rational;
    /// let (x, y) = (Rational::from((2, 3)), Rational::from(5));
    /// // at 128 bits the fixed-point kernel rounds the weights instead
    /// let kernel = TaylorModelRing::new(128, 4, Rational::from(1), Rational::new());
    /// assert!(!kernel.prepare_terms([(&x, false, false), (&y, true, false)])[0].over_common_denominator());
    /// let mpfr = TaylorModelRing::new(1536, 4, Rational::from(1), Rational::new());
    /// assert!(mpfr.prepare_terms([(&x, false, false), (&y, true, false)])[1].over_common_denominator());
    /// ```
    pub fn over_common_denominator(&self) -> bool {
        self.integer.is_some()
    }
}

impl CoefficientRing for TaylorModelRing {
    type Poly = TaylorModel;

    fn constant(&self, c: &Rational) -> TaylorModel {
        let (v, dir) = Float::with_val_round(self.prec, c, Round::Nearest);
        let mut rem = Float::new(BOUND_PREC);
        if dir != std::cmp::Ordering::Equal {
            rem = bound_mul(&up_abs(&v), &rounding_factor(self.prec, 0));
        }
        self.model(vec![v], rem)
    }

    fn lambda2_vanishes(&self) -> bool {
        self.lambda2 == 0 && self.lambda2_radius == 0
    }

    fn combine(&self, terms: &[Term<'_, TaylorModel>]) -> TaylorModel {
        let weights = self.prepare_terms(terms.iter().map(|t| (&t.weight, t.lambda1, t.lambda2)));
        let polys: Vec<&TaylorModel> = terms.iter().map(|t| t.poly).collect();
        self.combine_prepared(&weights, &polys)
    }

    fn mul(&self, a: &TaylorModel, b: &TaylorModel) -> TaylorModel {
        let prec = self.prec;
        let keep = (a.coeffs().len() + b.coeffs().len())
            .saturating_sub(1)
            .min(self.degree + 1);
        let mut out: Vec<Float> = (0..keep).map(|_| Float::new(prec)).collect();
        let mut tmp = Float::new(prec);
        for (i, x) in a.coeffs().iter().enumerate() {
            for (j, y) in b.coeffs().iter().enumerate() {
                if i + j >= keep {
                    break;
                }
                tmp.assign(x * y);
                out[i + j] += &tmp;
            }
        }
        // dropped part: Σ_{i+j>c} |a_i||b_j|, from suffix sums of |b|
        let babs: Vec<Float> = b.coeffs().iter().map(up_abs).collect();
        let mut suffix = vec![Float::new(BOUND_PREC); babs.len() + 1];
        for j in (0..babs.len()).rev() {
            suffix[j] = bound_add(&suffix[j + 1], &babs[j]);
        }
        let mut dropped = Float::new(BOUND_PREC);
        for (i, x) in a.coeffs().iter().enumerate() {
            let from = (self.degree + 1).saturating_sub(i);
            if from < suffix.len() {
                dropped = bound_add(&dropped, &bound_mul(&up_abs(x), &suffix[from]));
            }
        }
        let mut rem = bound_add(&bound_mul(&a.norm, &b.rem), &bound_mul(&b.norm, &a.rem));
        rem = bound_add(&rem, &bound_mul(&a.rem, &b.rem));
        rem = bound_add(&rem, &dropped);
        let factor = rounding_factor(prec, 2 * keep + 2);
        rem = bound_add(&rem, &bound_mul(&bound_mul(&a.norm, &b.norm), &factor));
        self.model(out, rem)
    }
}

/// An upper bound of a rational at `BOUND_PREC` bits.
pub fn bound_of(r: &Rational) -> Float {
    Float::with_val_round(BOUND_PREC, r, Round::Up).0
}

/// An upper bound of |x|.
pub fn bound_abs(x: &Float) -> Float {
    up_abs(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_power_of_two_scale_is_a_shift_with_the_same_product() {
        let x = Rational::from((-35, 12));
        for s in [(32, 1), (1, 128), (3, 4), (-8, 1), (1, 1)] {
            let s = Rational::from(s);
            let mut shifted = x.clone();
            times_exactly(&mut shifted, &s);
            assert_eq!(shifted, Rational::from(&x * &s), "{s}");
        }
    }

    #[test]
    fn a_term_far_below_the_others_adds_no_more_than_its_size() {
        // f = 1 + u/2 (exact), g = 2^-300·(1 + u) + [−2^-200, 2^-200]: the
        // kernel's alignment shifts the weight of g out entirely, and the
        // remainder may take at most |w|·sup|g| for it, not the alignment's
        // 2^-128 on g's own scale
        let ring = TaylorModelRing::new(128, 4, Rational::from(1), Rational::new());
        let tiny = |k: i32| Float::with_val(128, 1) >> k;
        let f = TaylorModel::new(
            vec![Float::with_val(128, 1), Float::with_val(128, 0.5)],
            &Float::new(64),
        );
        let g = TaylorModel::new(vec![tiny(300), tiny(300)], &tiny(200));
        let w = [
            ring.prepare(&Rational::from(3), false, false),
            ring.prepare(&Rational::from((1, 7)), false, false),
        ];
        let h = ring.combine_prepared(&w, &[&f, &g]);
        assert!(h.fixed.is_some(), "128 bits take the fixed-point kernel");
        assert_eq!(h.coeffs()[0], 3);
        assert_eq!(h.coeffs()[1], 1.5);
        // |w_g|·sup|g| ≈ 2^-200/7, and the rest is rounding far below
        assert!(
            *h.remainder() > tiny(203) && *h.remainder() < tiny(202),
            "{}",
            h.remainder()
        );
    }

    #[test]
    fn the_kernel_and_mpfr_enclose_the_same_sum() {
        // the same combination at 128 bits (kernel) and 1088 bits (MPFR):
        // each encloses the other's polynomial within the two remainders
        let fl = |x: f64| Float::with_val(128, x);
        let f = TaylorModel::new(vec![fl(1.25), fl(-3e-5), fl(7.0)], &Float::with_val(64, 1e-30));
        let g = TaylorModel::new(vec![fl(-0.5), fl(2.0)], &Float::with_val(64, 1e-25));
        let both = |prec: u32| {
            let ring = TaylorModelRing::new(prec, 2, Rational::from(4), Rational::new());
            let w = [
                ring.prepare(&Rational::from((1, 3)), true, false),
                ring.prepare(&Rational::from((-2, 9)), false, false),
            ];
            let h = ring.combine_prepared(&w, &[&f, &g]);
            (h.fixed.is_some(), h)
        };
        let ((k, a), (m, b)) = (both(128), both(1088));
        assert!(k && !m);
        assert_eq!((a.coeffs().len(), b.coeffs().len()), (3, 3));
        let gap = a
            .coeffs()
            .iter()
            .zip(b.coeffs())
            .fold(Float::with_val(600, 0), |s, (x, y)| {
                s + Float::with_val(600, x - y).abs()
            });
        assert!(gap <= Float::with_val(64, a.remainder() + b.remainder()));
        // and the kernel's bound is no wider than MPFR's at 128 bits
        let ring = TaylorModelRing::new(128, 2, Rational::from(4), Rational::new());
        let w = [
            ring.prepare(&Rational::from((1, 3)), true, false),
            ring.prepare(&Rational::from((-2, 9)), false, false),
        ];
        let mpfr = ring.combine_mpfr(&w, &[&f, &g]);
        // (to the rounding of the bounds themselves, 2^-60 of them)
        let slack = Float::with_val(64, mpfr.remainder() * (1 + Float::with_val(64, -60).exp2()));
        assert!(*a.remainder() <= slack, "{} > {}", a.remainder(), mpfr.remainder());
    }

    #[test]
    fn weights_over_a_common_denominator_enclose_the_exact_sum() {
        // at 1536 bits (above the kernel) the weights 5/12, −7/18 and 11/30
        // (λ1 terms on |λ1| ≤ 2^-3) share D = 180; the sum of the operands'
        // exact coefficients times the exact weights, written out here, lies
        // within the remainder, and rounding each weight instead gives the
        // same polynomial to the working precision
        let prec = 1536;
        let ring = TaylorModelRing::new(prec, 4, Rational::from((1, 8)), Rational::new());
        let q = |n: i32, d: u32| Float::with_val(prec, n) / d;
        let f = TaylorModel::new(vec![q(1, 3), q(-2, 7), q(5, 11)], &Float::with_val(64, 1e-300));
        let g = TaylorModel::new(vec![q(-9, 13), q(4, 17)], &Float::new(64));
        let terms = [
            (Rational::from((5, 12)), false),
            (Rational::from((-7, 18)), true),
            (Rational::from((11, 30)), false),
        ];
        let shared = ring.prepare_terms(terms.iter().map(|(w, l1)| (w, *l1, false)));
        assert!(shared.iter().all(PreparedWeight::over_common_denominator));
        let polys = [&f, &g, &g];
        let h = ring.combine_prepared(&shared, &polys);
        let mut exact = vec![Rational::new(); 4];
        for ((w, l1), p) in terms.iter().zip(polys) {
            let scaled = if *l1 { Rational::from(w / 8u32) } else { w.clone() };
            for (k, c) in p.coeffs().iter().enumerate() {
                exact[k + usize::from(*l1)] += Rational::from(&scaled * &c.to_rational().unwrap());
            }
        }
        let gap: Rational = h
            .coeffs()
            .iter()
            .zip(&exact)
            .map(|(c, x)| Rational::from(&c.to_rational().unwrap() - x).abs())
            .sum();
        assert!(gap > 0, "the division by 180 rounds");
        assert!(gap <= h.remainder().to_rational().unwrap(), "{gap}");
        // the remainder is the operand's 1e-300 carried and the rounding
        // allowance, not more
        assert!(*h.remainder() < 1e-300);
        let rounded: Vec<PreparedWeight> = terms.iter().map(|(w, l1)| ring.prepare(w, *l1, false)).collect();
        assert!(!rounded.iter().any(PreparedWeight::over_common_denominator));
        let r = ring.combine_prepared(&rounded, &polys);
        let apart: Rational = h
            .coeffs()
            .iter()
            .zip(r.coeffs())
            .map(|(a, b)| Rational::from(&a.to_rational().unwrap() - &b.to_rational().unwrap()).abs())
            .sum();
        assert!(
            apart
                <= Float::with_val(64, h.remainder() + r.remainder())
                    .to_rational()
                    .unwrap()
        );
        assert!(h.remainder() <= r.remainder());
    }

    #[test]
    fn weights_share_a_denominator_only_within_a_quarter_of_the_precision() {
        // at 2048 bits the limit is 512 bits for D and for every numerator
        let ring = TaylorModelRing::new(2048, 4, Rational::from(1), Rational::new());
        let odd_of_bits = |bits: u32| (Integer::from(1) << (bits - 1)) + 1u32;
        let shared = |ws: &[Rational]| -> Vec<bool> {
            ring.prepare_terms(ws.iter().map(|w| (w, false, false)))
                .iter()
                .map(PreparedWeight::over_common_denominator)
                .collect()
        };
        let over = |d: Integer| Rational::from((Integer::from(1), d));
        assert_eq!(shared(&[over(odd_of_bits(512))]), [true], "D of exactly 512 bits");
        assert_eq!(shared(&[over(odd_of_bits(513))]), [false], "D of 513 bits");
        // two coprime odd denominators of 300 bits: their lcm has 599 or 600
        let (a, b) = (odd_of_bits(300), odd_of_bits(300) + 2u32);
        assert_eq!(shared(&[over(a), over(b)]), [false, false], "the lcm is too long");
        // a numerator of exactly 512 bits over 3 is shared, one of 513 not
        let just = Rational::from((odd_of_bits(512), Integer::from(3)));
        assert_eq!(
            shared(&[just, Rational::from((1, 3))]),
            [true, true],
            "a 512-bit numerator"
        );
        // a 513-bit numerator over 3
        let long = Rational::from((odd_of_bits(513), Integer::from(3)));
        assert_eq!(
            shared(&[long, Rational::from((1, 3))]),
            [false, false],
            "a numerator too long"
        );
        // powers of two are exponents, not digits: 1/2^900 is shared
        assert_eq!(shared(&[Rational::from(1) >> 900u32]), [true]);
    }

    #[test]
    fn mixed_centre_ratios_are_not_factored() {
        // a ring in λ2 along λ1 = λ1₀ + slope·(λ2 − c), λ2 = c + w u: a λ2
        // term's centre part is c/w times its weight, a λ1 term's λ1₀/(slope w);
        // the two differ, so no one factor may stand for both (the λ2 term
        // first, so that a ratio seen first cannot be kept for the other)
        let prec = 1536;
        let (c, w) = (Rational::from((7, 3)), Rational::from((1, 8)));
        let (l0, slope) = (Rational::from((50, 7)), Rational::from(3));
        let ring =
            TaylorModelRing::in_lambda2(prec, 3, l0.clone(), c.clone(), w.clone()).with_lambda1_slope(slope.clone());
        let q = |n: i32, d: u32| Float::with_val(prec, n) / d;
        let f = TaylorModel::new(vec![q(1, 3), q(-2, 7), q(5, 11)], &Float::new(64));
        let g = TaylorModel::new(vec![q(-9, 13), q(4, 17)], &Float::new(64));
        let (a, b) = (Rational::from((5, 12)), Rational::from((-7, 18)));
        let terms = [(&a, false, true), (&b, true, false)];
        let weights = ring.prepare_terms(terms);
        assert!(weights.iter().all(PreparedWeight::over_common_denominator));
        let shared = &weights[0].integer.as_ref().expect("over D").1;
        assert!(shared.centre_factor.is_none(), "two ratios, no one factor");
        let h = ring.combine_prepared(&weights, &[&f, &g]);
        // a·λ2·f + b·λ1·g with λ2 = c + w u and λ1 = λ1₀ + slope·w·u, exactly
        let mut exact = vec![Rational::new(); 4];
        for (k, x) in f.coeffs().iter().enumerate() {
            let x = Rational::from(&a * &x.to_rational().unwrap());
            exact[k] += Rational::from(&x * &c);
            exact[k + 1] += x * &w;
        }
        for (k, x) in g.coeffs().iter().enumerate() {
            let x = Rational::from(&b * &x.to_rational().unwrap());
            exact[k] += Rational::from(&x * &l0);
            exact[k + 1] += x * Rational::from(&slope * &w);
        }
        let gap: Rational = h
            .coeffs()
            .iter()
            .zip(&exact)
            .map(|(c, x)| Rational::from(&c.to_rational().unwrap() - x).abs())
            .sum();
        assert!(gap <= h.remainder().to_rational().unwrap(), "{gap} > {}", h.remainder());
    }

    #[test]
    fn centre_parts_factored_over_the_common_denominator_enclose_the_exact_sum() {
        // λ1 = λ* + Λu with λ* = 1000/3 + 2^-700, Λ = 2^-600: the λ1 terms'
        // centre parts are (λ*/Λ)·(N_i/D)·f_i, summed once and multiplied by
        // λ*/(Λ D); the result against the exact sum written out here
        let prec = 1536;
        let centre = Rational::from((1000, 3)) + (Rational::from(1) >> 700u32);
        let scale = Rational::from(1) >> 600u32;
        let ring = TaylorModelRing::new(prec, 3, scale.clone(), Rational::new()).with_lambda1_centre(centre.clone());
        let q = |n: i32, d: u32| Float::with_val(prec, n) / d;
        let f = TaylorModel::new(vec![q(1, 3), q(-2, 7), q(5, 11)], &Float::new(64));
        let g = TaylorModel::new(vec![q(-9, 13), q(4, 17)], &Float::new(64));
        let terms = [
            (Rational::from((5, 12)), true),
            (Rational::from((-7, 18)), true),
            (Rational::from((11, 30)), false),
        ];
        let w = ring.prepare_terms(terms.iter().map(|(w, l1)| (w, *l1, false)));
        let shared = &w[0].integer.as_ref().expect("over D").1;
        assert!(shared.centre_factor.is_some(), "one ratio λ*/Λ");
        let polys = [&f, &g, &g];
        let h = ring.combine_prepared(&w, &polys);
        let mut exact = vec![Rational::new(); 4];
        for ((w, l1), p) in terms.iter().zip(polys) {
            for (k, c) in p.coeffs().iter().enumerate() {
                let x = Rational::from(w * &c.to_rational().unwrap());
                if *l1 {
                    exact[k] += Rational::from(&x * &centre);
                    exact[k + 1] += x * &scale;
                } else {
                    exact[k] += x;
                }
            }
        }
        let gap: Rational = h
            .coeffs()
            .iter()
            .zip(&exact)
            .map(|(c, x)| Rational::from(&c.to_rational().unwrap() - x).abs())
            .sum();
        let rem = h.remainder().to_rational().unwrap();
        assert!(gap > 0 && gap <= rem, "{gap} > {rem}");
        // no wider than the rounded weights' remainder
        let rounded: Vec<PreparedWeight> = terms.iter().map(|(w, l1)| ring.prepare(w, *l1, false)).collect();
        assert!(h.remainder() <= ring.combine_prepared(&rounded, &polys).remainder());
    }

    #[test]
    fn numerators_past_a_quarter_of_the_precision_keep_the_rounded_weights() {
        let ring = TaylorModelRing::new(1536, 4, Rational::from(1), Rational::new());
        let big = Rational::from((Integer::from(Integer::u_pow_u(3, 300)), Integer::from(7)));
        let small = Rational::from((1, 3));
        let w = ring.prepare_terms([(&big, false, false), (&small, false, false)]);
        assert!(!w.iter().any(PreparedWeight::over_common_denominator));
    }

    #[test]
    fn models_enclose_exact_arithmetic() {
        // (1/3 + λ1/3)² with Λ = 3: (1/3 + u)² = 1/9 + 2u/3 + u², degree 1 kept.
        let ring = TaylorModelRing::new(64, 1, Rational::from(3), Rational::new());
        let third = ring.constant(&Rational::from((1, 3)));
        let x = ring.combine(&[
            Term {
                weight: Rational::from(1),
                lambda1: false,
                lambda2: false,
                poly: &third,
            },
            Term {
                weight: Rational::from(1),
                lambda1: true,
                lambda2: false,
                poly: &third,
            },
        ]);
        let sq = ring.mul(&x, &x);
        // at u = 1 the true value is 16/9; the model must enclose it
        let val = Float::with_val(64, &sq.coeffs()[0] + &sq.coeffs()[1]);
        let err = Float::with_val(64, &val - &Float::with_val(64, &Rational::from((16, 9))));
        assert!(*err.as_abs() <= *sq.remainder());
        assert!(*sq.remainder() >= 1.0 && *sq.remainder() < 1.0001); // the dropped u² term
    }

    #[test]
    fn a_ring_in_lambda2_keeps_the_thrust_in_the_polynomial() {
        // λ1 = −3, λ2 = 5 + u/2: 2·λ1·λ2·f + λ1·f + λ2·f with f = 1 + u,
        // exactly (−30 − 3u)(1 + u) + (−3 − 3u) + (5 + u/2)(1 + u)
        // = −28 − (61/2)u − (5/2)u², of which u² leaves the model (degree 1)
        let ring = TaylorModelRing::in_lambda2(64, 1, Rational::from(-3), Rational::from(5), Rational::from((1, 2)));
        let one = ring.constant(&Rational::from(1));
        let f = ring.combine(&[
            Term {
                weight: Rational::from(1),
                lambda1: false,
                lambda2: false,
                poly: &one,
            },
            Term {
                weight: Rational::from(2),
                lambda1: false,
                lambda2: true,
                poly: &one,
            },
        ]);
        // 1 + 2(5 + u/2) − 10 = 1 + u
        let f = ring.combine(&[
            Term {
                weight: Rational::from(1),
                lambda1: false,
                lambda2: false,
                poly: &f,
            },
            Term {
                weight: Rational::from(-10),
                lambda1: false,
                lambda2: false,
                poly: &one,
            },
        ]);
        assert_eq!((f.coeffs()[0].to_f64(), f.coeffs()[1].to_f64()), (1.0, 1.0));
        let g = ring.combine(&[
            Term {
                weight: Rational::from(2),
                lambda1: true,
                lambda2: true,
                poly: &f,
            },
            Term {
                weight: Rational::from(1),
                lambda1: true,
                lambda2: false,
                poly: &f,
            },
            Term {
                weight: Rational::from(1),
                lambda1: false,
                lambda2: true,
                poly: &f,
            },
        ]);
        assert_eq!((g.coeffs()[0].to_f64(), g.coeffs()[1].to_f64()), (-28.0, -30.5));
        // the dropped (5/2)u² and the a-priori rounding allowance, no radius term
        assert!(*g.remainder() >= 2.5 && *g.remainder() < 2.5001, "{}", g.remainder());
        assert_eq!(ring.lambda1_bound(), 3);
    }
}
