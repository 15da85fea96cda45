//! Closed-form frequencies of piecewise-uniform beams with lumped
//! attachments (λ2 = 0), computed with MPFR independently of the engine.
//!
//! The beam is a chain of uniform segments i = 0..s−1 of length L_i, stiffness
//! p_i and mass q_i (nondimensional as in the engine), with a station j = 0..s
//! at each end and junction carrying a point mass m, rotary inertia J and
//! springs to ground k_t, k_r.  On segment i, in its local coordinate
//! ξ ∈ [0, L_i], p_i φ'''' = λ1 q_i φ has the solution
//!
//! ```text
//! φ_i(ξ) = A_i cos k_i ξ + B_i sin k_i ξ + C_i cosh k_i ξ + D_i sinh k_i ξ,
//! k_i = x (q_i / p_i)^{1/4},   x = λ1^{1/4},
//! ```
//!
//! and with M = p φ″, S = p φ‴ the station conditions are those of the
//! energy ½∫pφ″² + ½Σ(k_t φ² + k_r φ′²) against the kinetic energy
//! ½λ1(∫qφ² + Σ(m φ² + J φ′²)):
//!
//! ```text
//! interior: φ⁺ = φ⁻, φ′⁺ = φ′⁻, M⁺ − M⁻ = (k_r − λ1 J) φ′, S⁺ − S⁻ = (λ1 m − k_t) φ,
//! η = 0:    M = (k_r − λ1 J) φ′,  S = (λ1 m − k_t) φ         (free; outside M = S = 0)
//! η = 1:   −M = (k_r − λ1 J) φ′, −S = (λ1 m − k_t) φ
//! ```
//!
//! A pinned end replaces the shear condition by φ = 0, a clamped end both by
//! φ = φ′ = 0.  The 4s conditions on the 4s coefficients give the frequency
//! determinant; its roots in x are bracketed on a fine scan and refined by
//! bisection.

use super::closed_form::{det, scan_roots};
use rug::float::Constant;
use rug::ops::Pow;
use rug::{Float, Rational};

/// One uniform segment: length, stiffness p and mass q.
#[derive(Clone, Debug)]
pub struct UniformSegment {
    pub length: Rational,
    pub stiffness: Rational,
    pub mass: Rational,
}

/// What sits at one station: point mass, rotary inertia, springs to ground.
#[derive(Clone, Debug, Default)]
pub struct Lumped {
    pub mass: Rational,
    pub rotary_inertia: Rational,
    pub kt: Rational,
    pub kr: Rational,
}

/// The support at an end (free ends may carry a [`Lumped`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Support {
    Free,
    Pinned,
    Clamped,
}

/// A chain of uniform segments with its stations (`stations.len()` is
/// `segments.len() + 1`) and end supports.
#[derive(Clone, Debug)]
pub struct Chain {
    pub segments: Vec<UniformSegment>,
    pub stations: Vec<Lumped>,
    pub left: Support,
    pub right: Support,
}

/// The four basis functions' d-th derivatives at ξ for wavenumber k.
fn basis(k: &Float, xi: &Float, d: usize, p: u32) -> [Float; 4] {
    let arg = Float::with_val(p, k * xi);
    let (s, c) = arg.clone().sin_cos(Float::new(p));
    let (sh, ch) = arg.sinh_cosh(Float::new(p));
    let v = match d {
        0 => [c, s, ch, sh],
        1 => [-s, c, sh, ch],
        2 => [-c, -s, ch, sh],
        _ => [s, -c, sh, ch],
    };
    let kd = Float::with_val(p, k).pow(d as u32);
    v.map(|e| Float::with_val(p, &e * &kd))
}

impl Chain {
    /// A chain with bare stations.
    pub fn bare(segments: Vec<UniformSegment>, left: Support, right: Support) -> Chain {
        let stations = vec![Lumped::default(); segments.len() + 1];
        Chain {
            segments,
            stations,
            left,
            right,
        }
    }

    fn wavenumbers(&self, x: &Float, p: u32) -> Vec<Float> {
        self.segments
            .iter()
            .map(|s| {
                let ratio = Float::with_val(p, &Rational::from(&s.mass / &s.stiffness));
                Float::with_val(p, ratio.sqrt().sqrt() * x)
            })
            .collect()
    }

    /// The 4s×4s matrix of the station conditions at x = λ1^{1/4}.
    pub fn matrix(&self, x: &Float, p: u32) -> Vec<Vec<Float>> {
        let n = 4 * self.segments.len();
        let k = self.wavenumbers(x, p);
        let lambda1 = Float::with_val(p, x).pow(4u32);
        let zero_row = || vec![Float::new(p); n];
        // add w · (d-th derivative of segment i at its local ξ) to `row`
        let add = |row: &mut Vec<Float>, i: usize, at_end: bool, d: usize, w: &Float| {
            let xi = if at_end {
                Float::with_val(p, &self.segments[i].length)
            } else {
                Float::new(p)
            };
            for (c, v) in basis(&k[i], &xi, d, p).iter().enumerate() {
                row[4 * i + c] += Float::with_val(p, v * w);
            }
        };
        let mut rows = Vec::with_capacity(n);
        let last = self.segments.len();
        for (j, st) in self.stations.iter().enumerate() {
            let moment_spring = Float::with_val(p, &st.kr) - Float::with_val(p, &lambda1 * &st.rotary_inertia);
            let shear_spring = Float::with_val(p, &lambda1 * &st.mass) - Float::with_val(p, &st.kt);
            let one = Float::with_val(p, 1);
            let minus = Float::with_val(p, -1);
            // the sides: (segment, at its end?) before and after the station
            let before = (j > 0).then(|| j - 1);
            let after = (j < last).then_some(j);
            // M⁺ − M⁻ − (k_r − λ1 J) φ′ and S⁺ − S⁻ − (λ1 m − k_t) φ, with
            // φ, φ′ from whichever side exists (they agree at a junction)
            let (side, side_end) = match (before, after) {
                (Some(b), _) => (b, true),
                (None, Some(a)) => (a, false),
                (None, None) => unreachable!("a chain has a segment"),
            };
            // p⁺ φ^(d)⁺ − p⁻ φ^(d)⁻ − spring · φ^(3−d) (d = 2: the moment against
            // φ′, d = 3: the shear against φ)
            let jump_row = |d: usize, spring: &Float| {
                let mut row = zero_row();
                if let Some(a) = after {
                    add(&mut row, a, false, d, &Float::with_val(p, &self.segments[a].stiffness));
                }
                if let Some(b) = before {
                    add(&mut row, b, true, d, &-Float::with_val(p, &self.segments[b].stiffness));
                }
                add(&mut row, side, side_end, 3 - d, &-spring.clone());
                row
            };
            let value_row = |d: usize| {
                let mut row = zero_row();
                add(&mut row, side, side_end, d, &one);
                row
            };
            if let (Some(b), Some(a)) = (before, after) {
                for d in 0..2 {
                    let mut row = zero_row();
                    add(&mut row, a, false, d, &one);
                    add(&mut row, b, true, d, &minus);
                    rows.push(row);
                }
                rows.push(jump_row(2, &moment_spring));
                rows.push(jump_row(3, &shear_spring));
                continue;
            }
            let support = if j == 0 { self.left } else { self.right };
            match support {
                Support::Free => {
                    rows.push(jump_row(2, &moment_spring));
                    rows.push(jump_row(3, &shear_spring));
                }
                Support::Pinned => {
                    rows.push(value_row(0));
                    rows.push(jump_row(2, &moment_spring));
                }
                Support::Clamped => {
                    rows.push(value_row(0));
                    rows.push(value_row(1));
                }
            }
        }
        rows
    }

    /// The frequency determinant at x = λ1^{1/4}, with guard bits for the
    /// growth of cosh k L and the cancellation near x = 0.
    pub fn determinant(&self, x: &Float) -> Float {
        let xf = x.to_f64();
        let growth: f64 = self
            .segments
            .iter()
            .map(|s| (s.mass.to_f64() / s.stiffness.to_f64()).powf(0.25) * s.length.to_f64())
            .sum::<f64>()
            * xf;
        let small = if xf < 1.0 { (-xf.log2() * 16.0) as u32 } else { 0 };
        let p = x.prec() + 96 + (2.0 * growth).ceil() as u32 + small * self.segments.len() as u32;
        Float::with_val(x.prec(), det(self.matrix(x, p)))
    }

    /// The first `count` roots Ω = x² with x > `x_start`, at `prec` bits: a
    /// scan of step `step` in x, each sign change refined by bisection.
    pub fn omegas(&self, count: usize, prec: u32, x_start: f64, step: f64) -> Vec<Float> {
        scan_roots(|x| self.determinant(x), x_start, step, 200.0, count, prec + 8)
            .into_iter()
            .map(|x| Float::with_val(prec, x.square_ref()))
            .collect()
    }
}

/// π at `prec` bits.
pub fn pi(prec: u32) -> Float {
    Float::with_val(prec, Constant::Pi)
}
