//! amdm: exact Adomian modified decomposition for nonuniform beams under thrust.
//!
//! The pipeline, one module a step: [`model`] (taper, thrust, ODE
//! coefficients) → [`series`] (the C_m recurrence over exact polynomials) →
//! [`boundary`] (end conditions, the frequency determinant) → [`roots`]
//! (square-free part, Sturm isolation, MPFR refinement) → [`certify`]
//! (convergence in the truncation order n) → [`report`] (tables, JSON, plots).
//! [`modes`] gives the mode shapes of Eq. (38)–(40) and [`units`] the
//! dimensional frequencies ω (rad/s) and f (Hz); [`limits`] holds every
//! limit on a request.

pub mod boundary;
pub mod certify;
pub mod error;
pub mod exact;
pub mod limits;
pub mod model;
pub mod modes;
pub mod poly;
pub mod report;
pub mod roots;
pub mod series;
pub mod stability;
pub mod units;
pub mod vehicle;
