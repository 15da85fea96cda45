//! The proof path: re-expansion of the series along the beam with proved tail
//! bounds, the frequency determinant's Taylor model in λ1, and the proofs of
//! its roots and of the whole spectrum in a disc (mode index, negative real
//! eigenvalues, complex pairs).  Only what is proved here is called certified;
//! the plain truncated series is [`crate::truncated`].  Builds on `poly`,
//! `model`, `series`, `boundary` and `roots`.

mod cancel;
mod certified;
mod continuation;
mod degree;
mod distance;
mod eigenfunction;
mod enclosure;
mod local;
mod pair;
mod proof;
pub(crate) use proof::dyadic_between;
mod stop;
mod tail;
mod tip;
mod winding;

pub use cancel::Cancellation;
pub use certified::{
    Certificate, CertifiedMode, CertifyOptions, DEFAULT_MAX_STEP_TERMS, FirstPass, MAX_CERTIFIED_DIGITS,
    NotCertifiedReason, TruncationBound, certify, certify_on_local_models, certify_starting_at, check_certify_options,
    choose_degree, power_of_two_at_least,
};
pub use continuation::{
    ContinuationStats, MAX_STEP_SHORTENINGS, ModelFailure, State, StepLimit, StepSeries, TipSolution, choose_step,
    continue_states, continue_states_observed, continue_states_within, memory_terms, tip_series, tip_states,
};
pub use distance::{DistanceParts, DistanceRequest, ExportedPiece, PieceDistance, exported_shape_distance};
pub use eigenfunction::{
    EigenfunctionEnclosure, EigenfunctionRequest, EigenfunctionStop, Enclosure, LeftEigenfunction, Normalisation, Side,
    StationEnclosure, enclose_eigenfunction,
};
pub use enclosure::determinant_model;
pub use local::LocalRefinement;
pub use pair::{PairEnclosure, PairStop, enclose_pair};
pub use proof::{
    ComplexPair, NegativeEigenvalue, ProvedRoot, RootProof, Spectrum, SpectrumProof, number_spectrum, prove_roots,
    prove_spectrum, real_by_theorem, spectrum_by_theorem, spectrum_of, zeros_in_disc,
};
pub use stop::ProofStop;
pub use tail::{geometric_ratio, tail_bounds};
pub use tip::{NearTip, near_tip, near_tip_states, sharp_tip_thrust_refusal};
