//! amdm: exact Adomian modified decomposition for nonuniform beams under thrust.
//!
//! amdm computes *certified* natural frequencies and mode shapes of nonuniform
//! slender beams, above all the free-flying rocket under thrust of Adair,
//! Nagimova & Jaeger (2020), from their Eq. (17),
//! (p φ″)″ + λ2 (N φ′)′ − λ1 q φ = 0, in exact arithmetic.
//!
//! # The pipeline, one module a step
//!
//! - [`poly`]: exact polynomials over Q and Z (one integer vector, one
//!   denominator); uses nothing else;
//! - [`exact`]: exact parsing of user numbers (`1/4`, `0.25`, `25e-2`);
//! - [`error`]: the library's error type;
//! - [`model`]: taper, thrust model and the ODE coefficients of Eq. (17);
//! - [`series`]: the C_m recurrence over exact polynomials and Taylor models
//!   in λ1 (a polynomial plus a proved remainder bound), the sharp-tip series;
//! - [`boundary`]: end conditions (Eq. 21–23) and the frequency determinant
//!   (Eq. 34–36);
//! - [`vehicle`]: the vehicle description file (TOML or JSON, every number
//!   read exactly) turned into a beam, its ends and its axial load;
//! - [`roots`]: square-free part, Sturm isolation and MPFR refinement of real
//!   roots, and estimates of complex roots (Aberth–Ehrlich);
//! - [`truncated`]: the plain truncated series, its roots at successive
//!   orders n and the paper's convergence criterion (Eq. 37): converged, never
//!   called certified;
//! - [`certify`]: the proof path (re-expansion along the beam, tail bounds,
//!   the determinant's Taylor model, root proofs by Sturm sequences of P ∓ E,
//!   the whole spectrum in a disc);
//! - [`modes`]: mode shapes (Eq. 38–40), residuals, orthogonality;
//! - [`units`]: dimensional frequencies ω (rad/s) and f (Hz) (Eq. 16);
//! - [`stability`]: thrust: resultants, the discriminant in λ2, the critical
//!   thrust (flutter or divergence), sweeps and complex pairs;
//! - [`limits`]: every limit on a request, in one place;
//! - [`report`]: tables, JSON, plots and output files;
//! - [`reproduce`]: every table and figure of the paper regenerated beside
//!   amdm's values.
//!
//! Each module uses only those above it in this list, and [`limits`] (which
//! needs only `error`) is used by all; the crate's `cli` binary uses them
//! all. There is no exception: `stability` formats nothing, its sweep's rows
//! are written by `report::sweep`. Where the paper is wrong, and how we checked, is in
//! `docs/paper-errata.md`; the method, with equation references, in
//! `docs/method.md`.
//!
//! # Example
//!
//! The uniform free–free beam, whose Ω1 is x², x the first positive root of
//! cos x cosh x = 1 (x² = 22.373285448061323923…, computed independently):
//!
//! ```
//! use amdm::boundary::{EndCondition, Problem};
//! use amdm::certify::{CertifyOptions, certify};
//! use amdm::model::{Beam, Taper, ThrustModel};
//! use amdm::rug::{Float, Rational};
//!
//! let beam = Beam::preset(Taper::Uniform, Rational::new())?;
//! let problem = Problem::new(beam, ThrustModel::Eq17, EndCondition::Free, EndCondition::Free);
//! let options = CertifyOptions { modes: 1, digits: 18, ..CertifyOptions::default() };
//! let cert = certify(&problem, &Rational::new(), &options)?;
//! let mode = &cert.modes[0];
//! let closed_form = Float::with_val(200, Float::parse("22.373285448061323922957425918038292610659188404")?);
//! assert!(mode.certified);
//! assert!(mode.bounds.omega_lo <= closed_form && closed_form <= mode.bounds.omega_hi);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Features
//!
//! `cli` (the `amdm` binary), `plot` (drawing SVG and PNG) and `parallel`
//! (the sweep on all cores) are on by default; with `default-features = false`
//! the engine depends on rug, serde, num, tempfile and libc only.

pub mod boundary;
pub mod certify;
pub mod error;
pub mod exact;
pub mod limits;
pub mod model;
pub mod modes;
pub mod poly;
pub mod report;
pub mod reproduce;
pub mod roots;
pub mod series;
pub mod stability;
pub mod truncated;
pub mod units;
pub mod vehicle;

/// The GMP/MPFR bindings the engine computes with (exact [`rug::Rational`],
/// directed-rounding [`rug::Float`]), re-exported so that a user needs no
/// separate, version-matched dependency.
pub use rug;

/// The README's code blocks, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
