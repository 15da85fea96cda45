//! Estimates of all complex roots of an exact polynomial (the complex pairs of
//! D(λ1) past a coalescence) by the Aberth–Ehrlich iteration in MPFR.
//!
//! These are *estimates*: every operation rounds to nearest at the working
//! precision and nothing encloses the result (the real roots keep their
//! rigorous Sturm enclosures; only the complex pairs come from here).  The
//! iteration starts from circles whose radii come from the Newton polygon of
//! |a_k| (Bini 1996), which matters here: the roots of D_{n,c} span many
//! orders of magnitude.

use rug::float::Constant;
use rug::{Float, Integer};

/// A complex number as two MPFR floats (round to nearest).
#[derive(Clone, Debug)]
pub struct Complex {
    /// Real part.
    pub re: Float,
    /// Imaginary part.
    pub im: Float,
}

impl Complex {
    fn new(prec: u32) -> Self {
        Complex {
            re: Float::new(prec),
            im: Float::new(prec),
        }
    }

    fn add(&self, o: &Complex) -> Complex {
        let p = self.re.prec();
        Complex {
            re: Float::with_val(p, &self.re + &o.re),
            im: Float::with_val(p, &self.im + &o.im),
        }
    }

    fn sub(&self, o: &Complex) -> Complex {
        let p = self.re.prec();
        Complex {
            re: Float::with_val(p, &self.re - &o.re),
            im: Float::with_val(p, &self.im - &o.im),
        }
    }

    fn mul(&self, o: &Complex) -> Complex {
        let p = self.re.prec();
        Complex {
            re: Float::with_val(p, &self.re * &o.re) - Float::with_val(p, &self.im * &o.im),
            im: Float::with_val(p, &self.re * &o.im) + Float::with_val(p, &self.im * &o.re),
        }
    }

    fn norm2(&self) -> Float {
        let p = self.re.prec();
        Float::with_val(p, self.re.square_ref()) + Float::with_val(p, self.im.square_ref())
    }

    fn div(&self, o: &Complex) -> Complex {
        let p = self.re.prec();
        let d = o.norm2();
        let re = Float::with_val(p, &self.re * &o.re) + Float::with_val(p, &self.im * &o.im);
        let im = Float::with_val(p, &self.im * &o.re) - Float::with_val(p, &self.re * &o.im);
        Complex {
            re: re / &d,
            im: im / &d,
        }
    }

    /// Modulus.
    pub fn abs(&self) -> Float {
        self.norm2().sqrt()
    }

    /// The principal square root (Re ≥ 0): Ω = √λ1.
    ///
    /// ```
    /// use amdm::roots::complex::Complex;
    /// use rug::Float;
    /// let z = Complex { re: Float::with_val(64, -4), im: Float::with_val(64, 0) };
    /// let w = z.sqrt();
    /// assert_eq!(w.re, 0);
    /// assert_eq!(w.im, 2);
    /// ```
    pub fn sqrt(&self) -> Complex {
        let p = self.re.prec();
        let r = self.abs();
        // √z = √((r + x)/2) + i·sign(y)·√((r − x)/2)
        let a = (Float::with_val(p, &r + &self.re) / 2u32).sqrt();
        let mut b = (Float::with_val(p, &r - &self.re) / 2u32).sqrt();
        if self.im.is_sign_negative() {
            b = -b;
        }
        Complex { re: a, im: b }
    }
}

/// p(z) and p'(z) by Horner.
fn eval_with_derivative(coeffs: &[Float], z: &Complex) -> (Complex, Complex) {
    let prec = z.re.prec();
    let n = coeffs.len();
    let mut p = Complex {
        re: coeffs[n - 1].clone(),
        im: Float::new(prec),
    };
    let mut dp = Complex::new(prec);
    for c in coeffs[..n - 1].iter().rev() {
        dp = dp.mul(z).add(&p);
        p = p.mul(z);
        p.re += c;
    }
    (p, dp)
}

/// Σ|c_k| |z|^k at 64 bits (`abs_coeffs` holds the |c_k|), rounded up.
fn absolute_value(abs_coeffs: &[Float], z: &Complex) -> Float {
    use rug::float::Round;
    let r = Float::with_val_round(64, z.abs(), Round::Up).0;
    let mut acc = Float::new(64);
    for c in abs_coeffs.iter().rev() {
        acc.mul_add_round(&r, c, Round::Up);
    }
    acc
}

/// Initial guesses on the Newton-polygon circles.
fn initial_guesses(coeffs: &[Float], prec: u32) -> Vec<Complex> {
    let d = coeffs.len() - 1;
    // log2 |a_k| (−∞ for zero coefficients: left out of the hull)
    let logs: Vec<Option<Float>> = coeffs
        .iter()
        .map(|c| (!c.is_zero()).then(|| Float::with_val(64, c.abs_ref()).log2()))
        .collect();
    // upper convex hull of (k, log|a_k|)
    let mut hull: Vec<usize> = Vec::new();
    for k in 0..=d {
        let Some(lk) = &logs[k] else { continue };
        while hull.len() >= 2 {
            let (i, j) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            let (li, lj) = (logs[i].as_ref().unwrap(), logs[j].as_ref().unwrap());
            // j is below the chord i–k: (lj − li)(k − i) ≤ (lk − li)(j − i)
            let lhs = Float::with_val(64, lj - li) * ((k - i) as u32);
            let rhs = Float::with_val(64, lk - li) * ((j - i) as u32);
            if lhs <= rhs {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(k);
    }
    let two_pi = Float::with_val(prec, Constant::Pi) * 2u32;
    let mut out = Vec::with_capacity(d);
    for w in hull.windows(2) {
        let (i, j) = (w[0], w[1]);
        let m = (j - i) as u32;
        let slope = Float::with_val(64, logs[i].as_ref().unwrap() - logs[j].as_ref().unwrap()) / m;
        let r = Float::with_val(prec, &slope).exp2();
        for t in 0..m {
            // an angle offset (0.7) keeps the guesses off the real axis
            let ang = Float::with_val(prec, &two_pi * t) / m
                + Float::with_val(prec, 0.7)
                + Float::with_val(prec, i as u32) / 10u32;
            let (s, c) = ang.sin_cos(Float::new(prec));
            out.push(Complex {
                re: Float::with_val(prec, &r * &c),
                im: Float::with_val(prec, &r * &s),
            });
        }
    }
    out
}

/// All roots of the integer polynomial `p` (constant term first, p(0) ≠ 0
/// not required), estimated at `prec` bits by Aberth–Ehrlich.
///
/// ```
/// use amdm::roots::complex::all_roots;
/// use rug::Integer;
/// // x² + 2x + 5 = 0: −1 ± 2i
/// let p: Vec<Integer> = [5, 2, 1].iter().map(|&c| Integer::from(c)).collect();
/// let r = all_roots(&p, 128);
/// assert_eq!(r.len(), 2);
/// for z in r {
///     assert!((z.re + 1u32).abs() < 1e-30);
///     assert!((z.im.abs() - 2u32).abs() < 1e-30);
/// }
/// ```
pub fn all_roots(p: &[Integer], prec: u32) -> Vec<Complex> {
    let mut v = p.to_vec();
    crate::poly::zvec_normalise(&mut v);
    if v.len() < 2 {
        return Vec::new();
    }
    let coeffs: Vec<Float> = v.iter().map(|c| Float::with_val(prec, c)).collect();
    let mut z = initial_guesses(&coeffs, prec);
    let d = z.len();
    let mut done = vec![false; d];
    let tol_bits = prec.saturating_sub(12) as i32;
    // |p(z)| at the rounding level of Σ|c_k||z|^k: z is a root of a
    // polynomial within that of p, and Aberth's step cannot shrink further
    // (a double root converges only linearly, to half the bits, and the
    // relative-step test alone then ran all 2000 rounds: 1 s for d = 38)
    let abs_coeffs: Vec<Float> = coeffs.iter().map(|c| Float::with_val(64, c.abs_ref())).collect();
    let level_bits = prec.saturating_sub(8 + 2 * (usize::BITS - d.leading_zeros())) as i32;
    for _ in 0..2000 {
        if done.iter().all(|&x| x) {
            break;
        }
        for i in 0..d {
            if done[i] {
                continue;
            }
            let (pz, dpz) = eval_with_derivative(&coeffs, &z[i]);
            if pz.re.is_zero() && pz.im.is_zero() || pz.abs() <= absolute_value(&abs_coeffs, &z[i]) >> level_bits {
                done[i] = true;
                continue;
            }
            let ratio = pz.div(&dpz);
            let mut s = Complex::new(prec);
            for (j, zj) in z.iter().enumerate() {
                if j != i {
                    let one = Complex {
                        re: Float::with_val(prec, 1),
                        im: Float::new(prec),
                    };
                    s = s.add(&one.div(&z[i].sub(zj)));
                }
            }
            let one = Complex {
                re: Float::with_val(prec, 1),
                im: Float::new(prec),
            };
            let w = ratio.div(&one.sub(&ratio.mul(&s)));
            let small = Float::with_val(prec, z[i].abs() >> tol_bits);
            if w.abs() <= small {
                done[i] = true;
            }
            z[i] = z[i].sub(&w);
        }
    }
    z
}

/// Newton's iteration on `p` from `z` (a root of a nearby polynomial), `steps`
/// at most; used to follow a complex root to the next truncation order.
pub fn newton_polish(p: &[Integer], z: &Complex, steps: usize) -> Complex {
    let prec = z.re.prec();
    let coeffs: Vec<Float> = p.iter().map(|c| Float::with_val(prec, c)).collect();
    let mut x = z.clone();
    for _ in 0..steps {
        let (pz, dpz) = eval_with_derivative(&coeffs, &x);
        if dpz.re.is_zero() && dpz.im.is_zero() {
            break;
        }
        let w = pz.div(&dpz);
        x = x.sub(&w);
        if w.abs() <= Float::with_val(prec, x.abs() >> (prec as i32 - 8)) {
            break;
        }
    }
    x
}
