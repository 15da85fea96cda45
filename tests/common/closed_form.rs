//! Closed-form reference frequencies for nondimensional Euler–Bernoulli beams,
//! computed independently of the `amdm` engine with MPFR (through `rug`).
//!
//! Conventions (shared with the engine):
//! * uniform beam on 0 ≤ η ≤ 1, equation φ'''' = λ1 φ;
//! * x = λ1^{1/4} is the root of the characteristic equation and the
//!   returned frequency parameter is Ω = √λ1 = x².
//!
//! General solution used throughout the uniform part:
//!   φ(η)    =      A cos xη + B sin xη + C cosh xη + D sinh xη
//!   φ'(η)   = x  (−A sin xη + B cos xη + C sinh xη + D cosh xη)
//!   φ''(η)  = x² (−A cos xη − B sin xη + C cosh xη + D sinh xη)
//!   φ'''(η) = x³ ( A sin xη − B cos xη + C sinh xη + D cosh xη)
//!
//! Every public function takes a precision `prec` in bits and returns
//! `rug::Float` values of that precision, accurate to (nearly) all of it:
//! roots are bracketed by a coarse scan and refined (bisection-safeguarded
//! Illinois regula falsi, the bracket always kept) at
//! `prec + 32` bits until the bracket is below 2^-(prec+4) relative
//! (well inside the required 2^-(prec-8)); the midpoint is returned.
//!
//! This file is self-contained: it needs only the `rug` crate (features
//! "integer", "rational", "float").

use rug::float::Constant;
use rug::{Float, Rational};
use std::cmp::Ordering;

// ---------------------------------------------------------------------------
// small helpers
// ---------------------------------------------------------------------------

/// Extra working bits used for root refinement.
const WORK_GUARD: u32 = 32;

fn pi(prec: u32) -> Float {
    Float::with_val(prec, Constant::Pi)
}

fn sign(v: &Float) -> Ordering {
    v.cmp0().expect("NaN in closed-form evaluation")
}

/// Approximate log2 of |x| (0 for x == 0), as an i64.
fn ilog2(x: &Float) -> i64 {
    if x.is_zero() {
        0
    } else {
        x.get_exp().map(|e| e as i64).unwrap_or(0)
    }
}

/// Number of bits needed to hold numerator and denominator of a rational;
/// used as a guard against cancellation caused by large spring constants.
fn rational_bits(r: &Rational) -> u32 {
    r.numer().significant_bits() + r.denom().significant_bits()
}

/// Determinant of a square matrix by Gaussian elimination with partial
/// pivoting, carried out at the precision of the entries.
#[allow(clippy::needless_range_loop)]
pub fn det(mut m: Vec<Vec<Float>>) -> Float {
    let n = m.len();
    let prec = m[0][0].prec();
    let mut d = Float::with_val(prec, 1);
    for col in 0..n {
        // pivot: largest magnitude in this column
        let mut piv = col;
        for r in col + 1..n {
            if m[r][col].clone().abs() > m[piv][col].clone().abs() {
                piv = r;
            }
        }
        if m[piv][col].is_zero() {
            return Float::with_val(prec, 0);
        }
        if piv != col {
            m.swap(piv, col);
            d = -d;
        }
        let p = m[col][col].clone();
        d *= &p;
        for r in col + 1..n {
            let f = Float::with_val(prec, &m[r][col] / &p);
            if f.is_zero() {
                continue;
            }
            for c in col..n {
                let t = Float::with_val(prec, &f * &m[col][c]);
                m[r][c] -= t;
            }
        }
    }
    d
}

/// Root refinement on a bracket [a, b] with f(a), f(b) of opposite signs:
/// Illinois-modified regula falsi (superlinear) safeguarded by bisection,
/// always keeping a sign-change bracket.  Works at the precision of `a`/`b`;
/// stops once (b − a) < 2^-(bits) · |mid| and returns the midpoint.
pub fn bisect<F: Fn(&Float) -> Float>(f: F, a: &Float, b: &Float, bits: u32) -> Float {
    let prec = a.prec().max(b.prec());
    let mut a = Float::with_val(prec, a);
    let mut b = Float::with_val(prec, b);
    let mut fa = f(&a);
    let mut fb = f(&b);
    let sa = sign(&fa);
    let sb = sign(&fb);
    if sa == Ordering::Equal {
        return a;
    }
    if sb == Ordering::Equal {
        return b;
    }
    assert!(sa != sb, "bisect: no sign change on bracket");
    // which end was kept in the previous step (for the Illinois halving)
    let mut kept: i8 = 0; // −1: a kept, +1: b kept
    let mut width_ref = Float::with_val(prec, &b - &a);
    let mut iter_since_halving = 0u32;
    loop {
        let mid = Float::with_val(prec, &a + &b) / 2u32;
        let width = Float::with_val(prec, &b - &a);
        let tol = Float::with_val(prec, mid.clone().abs() >> bits as i32);
        if width <= tol || mid == a || mid == b {
            return mid;
        }
        // guarantee progress: if the bracket has not halved in 4 steps, bisect
        let use_bisection = iter_since_halving >= 4;
        let mut t = mid.clone();
        if !use_bisection {
            let den = Float::with_val(prec, &fb - &fa);
            if !den.is_zero() {
                let num = Float::with_val(prec, &a * &fb) - Float::with_val(prec, &b * &fa);
                let s = Float::with_val(prec, &num / &den);
                if s > a && s < b {
                    t = s;
                }
            }
        }
        let ft = f(&t);
        let st = sign(&ft);
        if st == Ordering::Equal {
            return t;
        }
        if st == sign(&fb) {
            b = t;
            fb = ft;
            if kept == -1 {
                fa /= 2u32;
            }
            kept = -1;
        } else {
            a = t;
            fa = ft;
            if kept == 1 {
                fb /= 2u32;
            }
            kept = 1;
        }
        let w = Float::with_val(prec, &b - &a);
        if Float::with_val(prec, &w * 2u32) <= width_ref {
            width_ref = w;
            iter_since_halving = 0;
        } else {
            iter_since_halving += 1;
        }
    }
}

/// The first `count` sign changes of g on the grid start, start + step, …
/// (below `limit`), each refined by [`bisect`] to 2^-(prec+4) relative, at
/// `prec` bits.  Two roots within one step cancel and are missed, so a caller
/// picks the step well below the roots' spacing.
pub fn scan_roots<F: Fn(&Float) -> Float>(
    g: F,
    start: f64,
    step: f64,
    limit: f64,
    count: usize,
    prec: u32,
) -> Vec<Float> {
    let wp = prec + 32;
    let h = Float::with_val(wp, step);
    let mut a = Float::with_val(wp, start);
    let mut ga = g(&a);
    let mut out = Vec::new();
    while out.len() < count {
        assert!(a < limit, "only {} roots below {limit}", out.len());
        let b = Float::with_val(wp, &a + &h);
        let gb = g(&b);
        if ga.cmp0() != gb.cmp0() {
            out.push(Float::with_val(prec, bisect(&g, &a, &b, prec + 4)));
        }
        a = b;
        ga = gb;
    }
    out
}

// ---------------------------------------------------------------------------
// Uniform beam, classical ends
// ---------------------------------------------------------------------------

/// Classical end-condition pairs (left end at η = 0, right end at η = 1).
///
/// Boundary conditions: clamped φ = φ' = 0; pinned φ = φ'' = 0;
/// free φ'' = φ''' = 0; sliding φ' = φ''' = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UniformEnds {
    FreeFree,
    ClampedFree,
    ClampedClamped,
    PinnedPinned,
    SlidingFree,
    ClampedPinned,
}

/// Characteristic function g(x) of a classical end pair, written in a form
/// that is free of overflow and of cancellation for large x (each form is
/// the textbook equation divided by cosh x, which is positive):
///
/// * free-free and clamped-clamped:  cos x cosh x = 1
///   → g = cos x − 1/cosh x
/// * clamped-free:                   cos x cosh x = −1
///   → g = cos x + 1/cosh x
/// * pinned-pinned:                  sin x = 0
///   → g = sin x                  (roots x = kπ)
/// * sliding-free:                   tan x + tanh x = 0
///   → g = sin x + cos x tanh x
///   Derivation: φ'(0) = x(B + D) = 0 and φ'''(0) = x³(D − B) = 0 give
///   B = D = 0; then φ''(1) = x²(−A cos x + C cosh x) = 0 and
///   φ'''(1) = x³(A sin x + C sinh x) = 0 have a nontrivial (A, C) iff
///   −cos x sinh x − sin x cosh x = 0, i.e. tan x + tanh x = 0.
///   (x = 0 is the rigid translation and is skipped.)
/// * clamped-pinned:                 tan x = tanh x
///   → g = sin x − cos x tanh x
///   (φ(0) = φ'(0) = 0 give C = −A, D = −B; φ(1) = φ''(1) = 0 give
///   A(cos − cosh) + B(sin − sinh) = 0, A(cos + cosh) + B(sin + sinh) = 0,
///   determinant 2(cos x sinh x − sin x cosh x) = 0.)
fn uniform_char(ends: UniformEnds, x: &Float) -> Float {
    let p = x.prec();
    let (s, c) = x.clone().sin_cos(Float::new(p));
    match ends {
        UniformEnds::FreeFree | UniformEnds::ClampedClamped => {
            let sech = Float::with_val(p, x.cosh_ref()).recip();
            c - sech
        }
        UniformEnds::ClampedFree => {
            let sech = Float::with_val(p, x.cosh_ref()).recip();
            c + sech
        }
        UniformEnds::PinnedPinned => s,
        UniformEnds::SlidingFree => {
            let th = Float::with_val(p, x.tanh_ref());
            s + c * th
        }
        UniformEnds::ClampedPinned => {
            let th = Float::with_val(p, x.tanh_ref());
            s - c * th
        }
    }
}

/// The first `count` roots x > 0 of the characteristic equation of `ends`,
/// at `prec` bits.
pub fn uniform_roots(ends: UniformEnds, count: usize, prec: u32) -> Vec<Float> {
    let wp = prec + WORK_GUARD;
    if ends == UniformEnds::PinnedPinned {
        // sin x = 0: x_k = kπ exactly.
        return (1..=count)
            .map(|k| Float::with_val(prec, pi(prec) * k as u32))
            .collect();
    }
    // Coarse scan with step π/8 starting at π/16 (the origin, a root of
    // every g above except clamped-free, is excluded).  All roots of these
    // equations are more than π/2 apart, so no root pair can be skipped.
    let h = Float::with_val(wp, pi(wp) / 8u32);
    let mut a = Float::with_val(wp, pi(wp) / 16u32);
    let mut ga = uniform_char(ends, &a);
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let b = Float::with_val(wp, &a + &h);
        let gb = uniform_char(ends, &b);
        if sign(&ga) != sign(&gb) {
            let r = bisect(|t| uniform_char(ends, t), &a, &b, prec + 4);
            out.push(Float::with_val(prec, &r));
        }
        a = b;
        ga = gb;
    }
    out
}

/// The first `count` positive Ω = x² of a uniform beam with classical ends,
/// increasing.  For free-free the rigid-body root x = 0 is skipped.
pub fn uniform_omegas(ends: UniformEnds, count: usize, prec: u32) -> Vec<Float> {
    uniform_roots(ends, count, prec + 8)
        .into_iter()
        .map(|x| Float::with_val(prec, x.square_ref()))
        .collect()
}

// ---------------------------------------------------------------------------
// Uniform beam with general end springs
// ---------------------------------------------------------------------------

/// Working precision for evaluating the spring matrices at x: the basis is
/// ill-conditioned near x = 0 (cos ≈ cosh, sin ≈ sinh) and the determinant
/// cancels by about e^x for large x; large springs add their own bits.
fn spring_work_prec(x: &Float, springs: [&Rational; 4]) -> u32 {
    let e = ilog2(x); // |x| ≈ 2^e
    let small = if e < 0 { (-e) as u32 * 12 } else { 0 };
    let ax = x.to_f64().abs();
    let big = (1.5 * ax).ceil() as u32;
    let kb: u32 = springs.iter().map(|k| rational_bits(k)).sum();
    x.prec() + 64 + small + big + kb
}

fn trig_hyp(x: &Float, p: u32) -> (Float, Float, Float, Float) {
    let xx = Float::with_val(p, x);
    let (s, c) = xx.clone().sin_cos(Float::new(p));
    let (sh, ch) = xx.sinh_cosh(Float::new(p));
    (c, s, ch, sh)
}

/// The 4×4 boundary-condition matrix of the spring-supported uniform beam
/// (columns: coefficients of cos xη, sin xη, cosh xη, sinh xη), rows
///   R1: φ''(0) − KR_L φ'(0) = 0  → [−x²,  −KR_L x,  x²,  −KR_L x]
///   R2: φ'''(0) + KT_L φ(0) = 0  → [KT_L, −x³,    KT_L,  x³]
///   R3: φ''(1) + KR_R φ'(1) = 0  → [−x²c − KR_R x s, −x²s + KR_R x c,
///                                     x²ch + KR_R x sh, x²sh + KR_R x ch]
///   R4: φ'''(1) − KT_R φ(1) = 0  → [x³s − KT_R c, −x³c − KT_R s,
///                                     x³sh − KT_R ch, x³ch − KT_R sh]
/// with c = cos x, s = sin x, ch = cosh x, sh = sinh x.
fn spring_matrix(
    x: &Float,
    kt_l: &Rational,
    kr_l: &Rational,
    kt_r: &Rational,
    kr_r: &Rational,
    p: u32,
) -> Vec<Vec<Float>> {
    let (c, s, ch, sh) = trig_hyp(x, p);
    let x1 = Float::with_val(p, x);
    let x2 = Float::with_val(p, x1.square_ref());
    let x3 = Float::with_val(p, &x2 * &x1);
    let ktl = Float::with_val(p, kt_l);
    let krl = Float::with_val(p, kr_l);
    let ktr = Float::with_val(p, kt_r);
    let krr = Float::with_val(p, kr_r);
    let krl_x = Float::with_val(p, &krl * &x1);
    let krr_x = Float::with_val(p, &krr * &x1);
    vec![
        vec![-x2.clone(), -krl_x.clone(), x2.clone(), -krl_x.clone()],
        vec![ktl.clone(), -x3.clone(), ktl.clone(), x3.clone()],
        vec![
            Float::with_val(p, -(Float::with_val(p, &x2 * &c)) - Float::with_val(p, &krr_x * &s)),
            Float::with_val(p, -(Float::with_val(p, &x2 * &s)) + Float::with_val(p, &krr_x * &c)),
            Float::with_val(p, Float::with_val(p, &x2 * &ch) + Float::with_val(p, &krr_x * &sh)),
            Float::with_val(p, Float::with_val(p, &x2 * &sh) + Float::with_val(p, &krr_x * &ch)),
        ],
        vec![
            Float::with_val(p, Float::with_val(p, &x3 * &s) - Float::with_val(p, &ktr * &c)),
            Float::with_val(p, -(Float::with_val(p, &x3 * &c)) - Float::with_val(p, &ktr * &s)),
            Float::with_val(p, Float::with_val(p, &x3 * &sh) - Float::with_val(p, &ktr * &ch)),
            Float::with_val(p, Float::with_val(p, &x3 * &ch) - Float::with_val(p, &ktr * &sh)),
        ],
    ]
}

/// Determinant of the 4×4 boundary-condition matrix of the uniform beam with
/// end springs (see `spring_matrix` for the rows; λ1 = x⁴).  Boundary
/// conditions, η ∈ [0, 1]:
///   η = 0:  φ''(0) − KR_L φ'(0) = 0,   φ'''(0) + KT_L φ(0) = 0
///   η = 1:  φ''(1) + KR_R φ'(1) = 0,   φ'''(1) − KT_R φ(1) = 0
/// (the natural conditions of ∫φ''² + KT_L φ(0)² + KR_L φ'(0)² + KT_R φ(1)²
/// + KR_R φ'(1)², so nonnegative constants are physical springs).
///
/// No row is rescaled.  Evaluated with guard bits, returned at x.prec().
pub fn uniform_spring_determinant(
    x: &Float,
    kt_left: &Rational,
    kr_left: &Rational,
    kt_right: &Rational,
    kr_right: &Rational,
) -> Float {
    let p = spring_work_prec(x, [kt_left, kr_left, kt_right, kr_right]);
    let m = spring_matrix(x, kt_left, kr_left, kt_right, kr_right, p);
    Float::with_val(x.prec(), det(m))
}

/// Inverse of a square matrix by Gauss–Jordan with partial pivoting.
fn invert(mut a: Vec<Vec<Float>>) -> Option<Vec<Vec<Float>>> {
    let n = a.len();
    let p = a[0][0].prec();
    let mut inv: Vec<Vec<Float>> = (0..n)
        .map(|i| (0..n).map(|j| Float::with_val(p, (i == j) as u32)).collect())
        .collect();
    for col in 0..n {
        let mut piv = col;
        for r in col + 1..n {
            if a[r][col].clone().abs() > a[piv][col].clone().abs() {
                piv = r;
            }
        }
        if a[piv][col].is_zero() {
            return None;
        }
        a.swap(piv, col);
        inv.swap(piv, col);
        let pv = a[col][col].clone();
        for c in 0..n {
            a[col][c] /= &pv;
            inv[col][c] /= &pv;
        }
        for r in 0..n {
            if r == col {
                continue;
            }
            let f = a[r][col].clone();
            if f.is_zero() {
                continue;
            }
            for c in 0..n {
                let t = Float::with_val(p, &f * &a[col][c]);
                a[r][c] -= t;
                let t = Float::with_val(p, &f * &inv[col][c]);
                inv[r][c] -= t;
            }
        }
    }
    Some(inv)
}

/// Number of clamped-clamped roots of cos x cosh x = 1 in (0, x).  There is
/// none in (0, π] and exactly one in each (kπ, (k+1)π), k ≥ 1.
fn clamped_clamped_count_below(x: &Float) -> usize {
    let p = x.prec();
    let k = Float::with_val(p, x / pi(p)).floor().to_f64() as usize;
    if k == 0 {
        return 0;
    }
    let g = uniform_char(UniformEnds::ClampedClamped, x);
    // sign of g at kπ: (−1)^k − sech(kπ), positive for even k
    let g_at_kpi_positive = k.is_multiple_of(2);
    let crossed = (sign(&g) == Ordering::Greater) != g_at_kpi_positive;
    (k - 1) + crossed as usize
}

/// Wittrick–Williams count: number of eigenvalues λ < x⁴ (zero eigenvalues
/// included) of the spring-supported beam.  J = J0 + s{K}, with J0 the
/// clamped-clamped member eigenvalues below λ and s{K} the number of
/// negative eigenvalues of the dynamic stiffness matrix K(λ) + diag(springs)
/// in the end coordinates u = (φ(0), φ'(0), φ(1), φ'(1)).  K is defined by
/// uᵀKu = ∫(φ''² − λφ²) = [φ''φ' − φ'''φ]₀¹, i.e. f = K u with
/// f = (φ'''(0), −φ''(0), −φ'''(1), φ''(1)).
/// Returns None if x is (numerically) a clamped-clamped root.
#[allow(clippy::needless_range_loop)]
fn spring_count_below(x: &Float, kt_l: &Rational, kr_l: &Rational, kt_r: &Rational, kr_r: &Rational) -> Option<usize> {
    let p = spring_work_prec(x, [kt_l, kr_l, kt_r, kr_r]) + 64;
    let (c, s, ch, sh) = trig_hyp(x, p);
    let x1 = Float::with_val(p, x);
    let x2 = Float::with_val(p, x1.square_ref());
    let x3 = Float::with_val(p, &x2 * &x1);
    let z = || Float::with_val(p, 0);
    let one = || Float::with_val(p, 1);
    let mul = |a: &Float, b: &Float| Float::with_val(p, a * b);
    let delta = vec![
        vec![one(), z(), one(), z()],
        vec![z(), x1.clone(), z(), x1.clone()],
        vec![c.clone(), s.clone(), ch.clone(), sh.clone()],
        vec![-mul(&x1, &s), mul(&x1, &c), mul(&x1, &sh), mul(&x1, &ch)],
    ];
    let force = [
        vec![z(), -x3.clone(), z(), x3.clone()],
        vec![x2.clone(), z(), -x2.clone(), z()],
        vec![-mul(&x3, &s), mul(&x3, &c), -mul(&x3, &sh), -mul(&x3, &ch)],
        vec![-mul(&x2, &c), -mul(&x2, &s), mul(&x2, &ch), mul(&x2, &sh)],
    ];
    let dinv = invert(delta)?;
    let mut k = vec![vec![z(), z(), z(), z()]; 4];
    for i in 0..4 {
        for j in 0..4 {
            let mut acc = z();
            for l in 0..4 {
                acc += mul(&force[i][l], &dinv[l][j]);
            }
            k[i][j] = acc;
        }
    }
    // symmetrise (K is symmetric in exact arithmetic) and add the springs
    let mut ks = vec![vec![z(), z(), z(), z()]; 4];
    for i in 0..4 {
        for j in 0..4 {
            ks[i][j] = Float::with_val(p, &k[i][j] + &k[j][i]) / 2u32;
        }
    }
    ks[0][0] += Float::with_val(p, kt_l);
    ks[1][1] += Float::with_val(p, kr_l);
    ks[2][2] += Float::with_val(p, kt_r);
    ks[3][3] += Float::with_val(p, kr_r);
    // Sylvester: count negative pivots of symmetric elimination (LDLᵀ).
    let mut neg = 0;
    for col in 0..4 {
        let pv = ks[col][col].clone();
        if pv.is_zero() {
            return None;
        }
        if pv < 0 {
            neg += 1;
        }
        for r in col + 1..4 {
            let f = Float::with_val(p, &ks[r][col] / &pv);
            for cc in col..4 {
                let t = mul(&f, &ks[col][cc]);
                ks[r][cc] -= t;
            }
        }
    }
    Some(clamped_clamped_count_below(&x1) + neg)
}

/// Multiplicity of the eigenvalue λ = 0: dimension of the linear functions
/// φ = a + bη with zero spring energy KT_L a² + KR_L b² + KT_R (a+b)² + KR_R b²
/// (springs assumed ≥ 0), i.e. 2 − rank [[KT_L+KT_R, KT_R],[KT_R, KR_L+KT_R+KR_R]].
fn zero_mode_count(kt_l: &Rational, kr_l: &Rational, kt_r: &Rational, kr_r: &Rational) -> usize {
    let a = Rational::from(kt_l + kt_r);
    let b = kt_r.clone();
    let d = Rational::from(kr_l + kt_r) + kr_r;
    let det = Rational::from(&a * &d) - Rational::from(&b * &b);
    if det != 0 {
        0
    } else if a != 0 || b != 0 || d != 0 {
        1
    } else {
        2
    }
}

/// The first `count` positive Ω = x² of the uniform beam with end springs
/// (conditions as in `uniform_spring_determinant`; springs ≥ 0).
///
/// Roots are located as sign changes of the spring determinant on a scan of
/// (0, bound]: a geometric grid (ratio 2) from a lower limit x_lo, below which
/// no positive root lies, up to x = 1, then steps of 1/4.  Each scan cell is
/// checked with the Wittrick–Williams eigenvalue count; a cell holding more
/// than one root (or a root without visible sign change) is split until every
/// root is isolated, so adjacent roots cannot be skipped.  Brackets are then
/// refined by bisection of the determinant.  The origin (rigid modes of a beam
/// with too few springs) is never returned.
pub fn uniform_spring_omegas(
    kt_left: &Rational,
    kr_left: &Rational,
    kt_right: &Rational,
    kr_right: &Rational,
    count: usize,
    prec: u32,
) -> Vec<Float> {
    for k in [kt_left, kr_left, kt_right, kr_right] {
        assert!(*k >= 0, "uniform_spring_omegas: springs must be nonnegative");
    }
    let z = zero_mode_count(kt_left, kr_left, kt_right, kr_right);
    let sp = 96u32; // scan precision (count and sign at grid points)
    let wp = prec + 8 + WORK_GUARD;
    let cnt = |x: &Float| -> usize {
        // nudge off a (numerical) clamped-clamped root if ever hit
        let mut xx = x.clone();
        for _ in 0..8 {
            if let Some(n) = spring_count_below(&xx, kt_left, kr_left, kt_right, kr_right) {
                return n;
            }
            xx *= Float::with_val(xx.prec(), 1.0 + 1e-20);
        }
        panic!("Wittrick–Williams count failed");
    };
    let detf = |x: &Float| uniform_spring_determinant(x, kt_left, kr_left, kt_right, kr_right);

    // lower limit: shrink until no positive eigenvalue lies below it
    let mut x_lo = Float::with_val(sp, 0.5);
    let mut guard = 0;
    while cnt(&x_lo) > z {
        x_lo /= 16u32;
        guard += 1;
        assert!(guard < 200, "uniform_spring_omegas: no lower limit found");
    }
    // the k-th positive eigenvalue is the (k+z)-th one and lies below the
    // (k+z)-th clamped-clamped root < (k+z+1)π
    let bound = Float::with_val(sp, pi(sp) * (count + z + 1) as u32) + 1u32;

    let mut grid = vec![x_lo.clone()];
    loop {
        let last = grid.last().unwrap().clone();
        let next = if last < 1 {
            Float::with_val(sp, &last * 2u32).min(&Float::with_val(sp, 1))
        } else {
            Float::with_val(sp, &last + 0.25)
        };
        grid.push(next.clone());
        if next > bound {
            break;
        }
    }

    let mut brackets: Vec<(Float, Float)> = Vec::new();
    let mut c_prev = cnt(&grid[0]);
    for w in grid.windows(2) {
        if brackets.len() >= count {
            break;
        }
        let c_next = cnt(&w[1]);
        isolate(&w[0], &w[1], c_prev, c_next, &cnt, &detf, &mut brackets, 0);
        c_prev = c_next;
    }
    assert!(
        brackets.len() >= count,
        "uniform_spring_omegas: found {} of {} roots below the bound",
        brackets.len(),
        count
    );
    brackets.truncate(count);
    brackets
        .iter()
        .map(|(a, b)| {
            let a = Float::with_val(wp, a);
            let b = Float::with_val(wp, b);
            let r = bisect(detf, &a, &b, prec + 4);
            Float::with_val(prec, r.square_ref())
        })
        .collect()
}

/// Split [a, b) until each piece holds exactly one eigenvalue (by count) with a
/// determinant sign change, and push those brackets in increasing order.
#[allow(clippy::too_many_arguments)]
fn isolate<C: Fn(&Float) -> usize, D: Fn(&Float) -> Float>(
    a: &Float,
    b: &Float,
    ca: usize,
    cb: usize,
    cnt: &C,
    detf: &D,
    out: &mut Vec<(Float, Float)>,
    depth: u32,
) {
    if cb <= ca {
        return;
    }
    assert!(depth < 200, "isolate: could not separate roots (multiple eigenvalue?)");
    if cb - ca == 1 {
        let sa = sign(&detf(a));
        let sb = sign(&detf(b));
        if sa != sb && sa != Ordering::Equal && sb != Ordering::Equal {
            out.push((a.clone(), b.clone()));
            return;
        }
    }
    let p = a.prec().max(b.prec()) + 8;
    let m = if *a > 0 && Float::with_val(p, b / a) > 4 {
        Float::with_val(p, a * b).sqrt()
    } else {
        Float::with_val(p, a + b) / 2u32
    };
    let cm = cnt(&m);
    isolate(a, &m, ca, cm, cnt, detf, out, depth + 1);
    isolate(&m, b, cm, cb, cnt, detf, out, depth + 1);
}

// ---------------------------------------------------------------------------
// Tapered beams without rotary inertia (λ2 = 0): cone and wedge, Bessel forms
// ---------------------------------------------------------------------------
//
// Beam equation (p φ'')'' = λ1 q φ on 0 ≤ η ≤ 1 with ξ = 1 − βη, d/dη = −β d/dξ:
//   cone  (n = 2): q = ξ², p = ξ⁴;   wedge (n = 1): q = ξ, p = ξ³.
// With μ = λ1/β⁴, k = μ^{1/4} and z = 2k√ξ the equation reads
// (ξ^{n+2} φ_ξξ)_ξξ = μ ξⁿ φ, solved by φ = ξ^{-n/2} Z_n(z), Z ∈ {J, Y, I, K}.
// Using d/dz[z^{-ν}Z_ν] = −z^{-ν}Z_{ν+1} (J, Y, K; +I_{ν+1} for I) and
// d/dz[z^ν Z_ν] = z^ν Z_{ν−1} (J, Y, I; −K_{ν−1} for K), with dz/dξ = 2k²/z:
//   φ_ξ          = ∓ k ξ^{-(n+1)/2} Z_{n+1}        (− for J, Y, K; + for I)
//   φ_ξξ         =   k² ξ^{-(n+2)/2} Z_{n+2}        (all four)
//   M = ξ^{n+2}φ_ξξ = k² ξ^{(n+2)/2} Z_{n+2}
//   M_ξ          = ± k³ ξ^{(n+1)/2} Z_{n+1}        (+ for J, Y, I; − for K)
//   M_ξξ         =   k⁴ ξ^{n/2} Z_n = μ ξⁿ φ        (checks the solution)
// Free end (p φ'' = 0 and (p φ'')' = 0 in η, i.e. M = 0 and M_ξ = 0 since the
// η-derivatives only add factors β², −β³) at a section with argument z gives
// the two rows, after dropping the positive factors k² ξ^{(n+2)/2}, k³ ξ^{(n+1)/2}:
//   [J_{n+2}(z), Y_{n+2}(z), I_{n+2}(z),  K_{n+2}(z)]
//   [J_{n+1}(z), Y_{n+1}(z), I_{n+1}(z), −K_{n+1}(z)]
// Truncated (0 < β < 1): free at ξ = 1 (z_b = 2k) and ξ = 1 − β
// (z_a = 2k√(1−β)), 4×4 determinant.  Sharp tip (β = 1): only J and I are
// bounded at ξ = 0 (where p vanishes, so the tip conditions hold
// automatically); free at ξ = 1 gives the 2×2 determinant
//   J_{n+2}(2k) I_{n+1}(2k) − I_{n+2}(2k) J_{n+1}(2k) = 0.
// Frequency: λ1 = μβ⁴ = k⁴β⁴, so Ω = √λ1 = (kβ)²; roots are sought in
// x = kβ = √Ω.

/// Modified Bessel function I_n(z), z > 0, by its power series
/// I_n(z) = Σ_{m≥0} (z/2)^{2m+n} / (m! (m+n)!)  (all terms positive).
pub fn bessel_i(n: u32, z: &Float, prec: u32) -> Float {
    let p = prec + 32;
    let h = Float::with_val(p, z / 2u32);
    let w = Float::with_val(p, h.square_ref()); // z²/4
    // t0 = (z/2)^n / n!
    let mut t = Float::with_val(p, 1);
    for j in 1..=n {
        t *= &h;
        t /= j;
    }
    let mut sum = t.clone();
    let mut m: u32 = 0;
    loop {
        m += 1;
        t *= &w;
        t /= m;
        t /= m + n;
        sum += &t;
        if t.is_zero() || (t.get_exp().unwrap_or(0) as i64) < (sum.get_exp().unwrap_or(0) as i64) - (p as i64 + 8) {
            break;
        }
    }
    Float::with_val(prec, sum)
}

/// Modified Bessel function K_n(z), integer n ≥ 0, z > 0, by the series
/// (Abramowitz–Stegun 9.6.11)
///   K_n(z) = ½ (z/2)^{-n} Σ_{m=0}^{n−1} (n−m−1)!/m! (−z²/4)^m
///          + (−1)^{n+1} ln(z/2) I_n(z)
///          + (−1)^n ½ (z/2)^n Σ_{m≥0} [ψ(m+1) + ψ(n+m+1)] (z²/4)^m / (m!(n+m)!)
/// with ψ(j+1) = −γ + H_j.  The terms reach e^{z} while K_n ~ e^{-z}, so the
/// sum is carried out with about 2z·log2(e) extra bits.
pub fn bessel_k(n: u32, z: &Float, prec: u32) -> Float {
    let zf = z.to_f64();
    let p = prec + 64 + (2.9 * zf).ceil().max(0.0) as u32 + ((-zf.log2()).max(0.0) * (n as f64 + 2.0)) as u32;
    let z = Float::with_val(p, z);
    let h = Float::with_val(p, &z / 2u32);
    let w = Float::with_val(p, h.square_ref());
    let gamma = Float::with_val(p, Constant::Euler);
    // finite part: ½ (z/2)^{-n} Σ_{m<n} (n−m−1)!/m! (−w)^m
    let mut fin = Float::with_val(p, 0);
    if n > 0 {
        let mut fact_nm1 = Float::with_val(p, 1); // (n−1)!
        for j in 1..n {
            fact_nm1 *= j;
        }
        // term_m = (n−m−1)!/m! (−w)^m ; term_{m+1} = term_m · (−w)/((m+1)(n−m−1))
        let mut term = fact_nm1;
        for m in 0..n {
            fin += &term;
            if m + 1 < n {
                term *= &w;
                term = -term;
                term /= m + 1;
                term /= n - m - 1;
            }
        }
        let mut hn = Float::with_val(p, 1);
        for _ in 0..n {
            hn *= &h;
        }
        fin /= hn;
        fin /= 2u32;
    }
    // logarithmic part
    let ln_h = Float::with_val(p, h.ln_ref());
    let i_n = bessel_i(n, &z, p);
    let mut logp = Float::with_val(p, &ln_h * &i_n);
    if n.is_multiple_of(2) {
        logp = -logp; // (−1)^{n+1}
    }
    // digamma series: t_m = (z/2)^n (z²/4)^m / (m!(n+m)!)
    let mut t = Float::with_val(p, 1);
    for j in 1..=n {
        t *= &h;
        t /= j;
    }
    let mut h_m = Float::with_val(p, 0); // H_m
    let mut h_nm = Float::with_val(p, 0); // H_{n+m}
    for j in 1..=n {
        h_nm += Float::with_val(p, 1) / j;
    }
    let psi_sum = |hm: &Float, hnm: &Float| Float::with_val(p, hm + hnm) - Float::with_val(p, &gamma * 2u32);
    let mut ser = Float::with_val(p, &t * psi_sum(&h_m, &h_nm));
    let mut m: u32 = 0;
    loop {
        m += 1;
        t *= &w;
        t /= m;
        t /= m + n;
        h_m += Float::with_val(p, 1) / m;
        h_nm += Float::with_val(p, 1) / (m + n);
        let term = Float::with_val(p, &t * psi_sum(&h_m, &h_nm));
        ser += &term;
        if t.is_zero()
            || ((m as f64) > zf
                && (term.get_exp().unwrap_or(0) as i64) < (ser.get_exp().unwrap_or(0) as i64) - (p as i64 + 8))
        {
            break;
        }
    }
    ser /= 2u32;
    if !n.is_multiple_of(2) {
        ser = -ser; // (−1)^n
    }
    Float::with_val(prec, fin + logp + ser)
}

/// Free-end rows at argument z (see the derivation above) for order n.
fn tapered_free_rows(n: u32, z: &Float, p: u32, with_singular: bool) -> [Vec<Float>; 2] {
    let zz = Float::with_val(p, z);
    let j2 = Float::with_val(p, &zz).jn((n + 2) as i32);
    let j1 = Float::with_val(p, &zz).jn((n + 1) as i32);
    let i2 = bessel_i(n + 2, &zz, p);
    let i1 = bessel_i(n + 1, &zz, p);
    if !with_singular {
        return [vec![j2, i2], vec![j1, i1]];
    }
    let y2 = Float::with_val(p, &zz).yn((n + 2) as i32);
    let y1 = Float::with_val(p, &zz).yn((n + 1) as i32);
    let k2 = bessel_k(n + 2, &zz, p);
    let k1 = bessel_k(n + 1, &zz, p);
    [vec![j2, y2, i2, k2], vec![j1, y1, i1, -k1]]
}

/// Free-free frequency determinant of the tapered beam of order n (2 cone,
/// 1 wedge) as a function of x = √Ω; returned at x.prec().
pub fn tapered_free_free_determinant(n: u32, beta: &Rational, x: &Float) -> Float {
    assert!(*beta > 0 && *beta <= 1, "tapered beam needs 0 < β ≤ 1");
    let xf = x.to_f64();
    let bf = beta.to_f64();
    let zb = 2.0 * xf / bf;
    let p = x.prec() + 64 + (4.5 * zb).ceil() as u32 + rational_bits(beta);
    let b = Float::with_val(p, beta);
    let k = Float::with_val(p, x) / &b;
    let z_b = Float::with_val(p, &k * 2u32);
    if *beta == 1 {
        let [m, v] = tapered_free_rows(n, &z_b, p, false);
        let d = Float::with_val(p, &m[0] * &v[1]) - Float::with_val(p, &m[1] * &v[0]);
        return Float::with_val(x.prec(), d);
    }
    let one_minus = Float::with_val(p, 1u32 - b);
    let z_a = Float::with_val(p, &z_b * one_minus.sqrt());
    let [ma, va] = tapered_free_rows(n, &z_a, p, true);
    let [mb, vb] = tapered_free_rows(n, &z_b, p, true);
    Float::with_val(x.prec(), det(vec![ma, va, mb, vb]))
}

/// Clamped-base rows at argument z for order n: φ ∝ z^-n Z_n(z) gives
/// φ = 0 → [J_n, Y_n, I_n, K_n] and, from d/dz(z^-n J_n) = −z^-n J_{n+1}
/// (the same for Y), d/dz(z^-n I_n) = z^-n I_{n+1} and
/// d/dz(z^-n K_n) = −z^-n K_{n+1}, φ' = 0 → [J_{n+1}, Y_{n+1}, −I_{n+1}, K_{n+1}].
fn tapered_clamped_rows(n: u32, z: &Float, p: u32, with_singular: bool) -> [Vec<Float>; 2] {
    let zz = Float::with_val(p, z);
    let j0 = Float::with_val(p, &zz).jn(n as i32);
    let j1 = Float::with_val(p, &zz).jn((n + 1) as i32);
    let i0 = bessel_i(n, &zz, p);
    let i1 = bessel_i(n + 1, &zz, p);
    if !with_singular {
        return [vec![j0, i0], vec![j1, -i1]];
    }
    let y0 = Float::with_val(p, &zz).yn(n as i32);
    let y1 = Float::with_val(p, &zz).yn((n + 1) as i32);
    let k0 = bessel_k(n, &zz, p);
    let k1 = bessel_k(n + 1, &zz, p);
    [vec![j0, y0, i0, k0], vec![j1, y1, -i1, k1]]
}

/// Clamped (η = 0, the wide end) – free (η = 1) determinant of the tapered
/// beam of order n as a function of x = √Ω; β = 1 keeps only J and I, the
/// solutions bounded at the sharp tip.
pub fn tapered_clamped_free_determinant(n: u32, beta: &Rational, x: &Float) -> Float {
    assert!(*beta > 0 && *beta <= 1, "tapered beam needs 0 < β ≤ 1");
    let zb = 2.0 * x.to_f64() / beta.to_f64();
    let p = x.prec() + 64 + (4.5 * zb).ceil() as u32 + rational_bits(beta);
    let b = Float::with_val(p, beta);
    let z_b = Float::with_val(p, Float::with_val(p, x) / &b) * 2u32;
    if *beta == 1 {
        let [m, v] = tapered_clamped_rows(n, &z_b, p, false);
        let d = Float::with_val(p, &m[0] * &v[1]) - Float::with_val(p, &m[1] * &v[0]);
        return Float::with_val(x.prec(), d);
    }
    let one_minus = Float::with_val(p, 1u32 - b);
    let z_a = Float::with_val(p, &z_b * one_minus.sqrt());
    let [ma, va] = tapered_free_rows(n, &z_a, p, true);
    let [mb, vb] = tapered_clamped_rows(n, &z_b, p, true);
    Float::with_val(x.prec(), det(vec![ma, va, mb, vb]))
}

/// Roots Ω = x² of `f(x)` for x > 1/2, by a scan of step 1/4 and refinement.
fn scan_omegas<F: Fn(&Float) -> Float + Copy>(f: F, count: usize, prec: u32) -> Vec<Float> {
    let wp = prec + 8 + WORK_GUARD;
    let sp = 96u32;
    // Scan x = √Ω from 0.5 (the rigid-body roots sit at x = 0) with step
    // 1/4; consecutive elastic roots are ≳ 1.5 apart in x (asymptotically π/2
    // for the sharp cone, π for truncated beams).
    let mut a = Float::with_val(sp, 0.5);
    let mut fa = f(&a);
    let mut out = Vec::with_capacity(count);
    let mut steps = 0u32;
    while out.len() < count {
        let b = Float::with_val(sp, &a + 0.25);
        let fb = f(&b);
        if sign(&fa) != sign(&fb) {
            let r = bisect(f, &Float::with_val(wp, &a), &Float::with_val(wp, &b), prec + 4);
            out.push(Float::with_val(prec, r.square_ref()));
        }
        a = b;
        fa = fb;
        steps += 1;
        assert!(steps < 100_000, "scan_omegas: scan ran away");
    }
    out
}

fn tapered_free_free_omegas(n: u32, beta: &Rational, count: usize, prec: u32) -> Vec<Float> {
    scan_omegas(|t: &Float| tapered_free_free_determinant(n, beta, t), count, prec)
}

/// First `count` Ω of the clamped-free cone (clamped at the wide end η = 0),
/// 0 < β ≤ 1, λ2 = 0.
pub fn cone_clamped_free_omegas(beta: &Rational, count: usize, prec: u32) -> Vec<Float> {
    scan_omegas(|t: &Float| tapered_clamped_free_determinant(2, beta, t), count, prec)
}

/// First `count` Ω of the clamped-free wedge, 0 < β ≤ 1, λ2 = 0.
pub fn wedge_clamped_free_omegas(beta: &Rational, count: usize, prec: u32) -> Vec<Float> {
    scan_omegas(|t: &Float| tapered_clamped_free_determinant(1, beta, t), count, prec)
}

/// First `count` elastic Ω of the free-free cone (q = (1−βη)², p = (1−βη)⁴,
/// λ2 = 0): truncated for 0 < β < 1 (4×4 Bessel determinant), complete cone
/// with a sharp tip for β = 1 (2×2).  Rigid-body modes (Ω = 0) are skipped.
pub fn cone_free_free_omegas(beta: &Rational, count: usize, prec: u32) -> Vec<Float> {
    tapered_free_free_omegas(2, beta, count, prec)
}

/// First `count` elastic Ω of the free-free wedge (q = 1−βη, p = (1−βη)³,
/// λ2 = 0), 0 < β ≤ 1 (β = 1: sharp edge).  Same construction as the cone
/// with n = 1.
pub fn wedge_free_free_omegas(beta: &Rational, count: usize, prec: u32) -> Vec<Float> {
    tapered_free_free_omegas(1, beta, count, prec)
}

/// The closed-form shape of a uniform beam and its first three derivatives
/// at η, x the root of the frequency equation, at x's precision: free base
/// φ = cosh xη + cos xη − σ (sinh xη + sin xη), clamped base
/// φ = cosh xη − cos xη − σ (sinh xη − sin xη), σ of [`uniform_shape_sigma`].
pub fn uniform_shape(free_base: bool, x: &Float, sigma: &Float, eta: &Float) -> [Float; 4] {
    let prec = x.prec();
    let t = Float::with_val(prec, x * eta);
    let (ch, sh) = (Float::with_val(prec, t.cosh_ref()), Float::with_val(prec, t.sinh_ref()));
    let (s, c) = t.clone().sin_cos(Float::new(prec));
    let sg = if free_base { 1 } else { -1 };
    let f = |v: &Float| Float::with_val(prec, v);
    std::array::from_fn(|k| {
        let (hyp_even, hyp_odd) = if k % 2 == 0 { (f(&ch), f(&sh)) } else { (f(&sh), f(&ch)) };
        // d^k/dt^k of cos and sin
        let (cosk, sink) = match k % 4 {
            0 => (f(&c), f(&s)),
            1 => (-f(&s), f(&c)),
            2 => (-f(&c), -f(&s)),
            _ => (f(&s), -f(&c)),
        };
        let a = hyp_even + cosk * sg;
        let b = hyp_odd + sink * sg;
        (a - Float::with_val(prec, sigma * &b)) * Float::with_val(prec, rug::ops::Pow::pow(x, k as u32))
    })
}

/// σ of [`uniform_shape`]: (cosh x − cos x)/(sinh x − sin x) for the
/// free–free beam, (cosh x + cos x)/(sinh x + sin x) for the clamped–free.
pub fn uniform_shape_sigma(free_base: bool, x: &Float) -> Float {
    let prec = x.prec();
    let (ch, sh) = (Float::with_val(prec, x.cosh_ref()), Float::with_val(prec, x.sinh_ref()));
    let (s, c) = x.clone().sin_cos(Float::new(prec));
    if free_base {
        Float::with_val(prec, &ch - &c) / Float::with_val(prec, &sh - &s)
    } else {
        Float::with_val(prec, &ch + &c) / Float::with_val(prec, &sh + &s)
    }
}
