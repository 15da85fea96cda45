//! The one error type of the library. Every failure names the parameter (in
//! the paper's terms, [`Parameter`]), the field of a beam description, or the
//! output it comes from; it never names a command-line flag. A front end
//! renders an error with its own names for the parameters
//! ([`AmdmError::render`]); [`Display`](std::fmt::Display) uses the paper's.
//!
//! ```
//! use amdm::error::{AmdmError, Parameter};
//! let e = AmdmError::invalid(Parameter::Beta, "must lie in [0, 1)");
//! assert_eq!(e.to_string(), "β: must lie in [0, 1)");
//! assert_eq!(e.parameter(), Some(Parameter::Beta));
//! // a front end names the parameter its own way
//! assert_eq!(e.render(&|p| format!("<{p:?}>")), "<Beta>: must lie in [0, 1)");
//! ```

use rug::Rational;
use std::fmt;

/// The enum and its list [`Parameter::ALL`] from one list of variants, so the
/// two cannot drift apart.
macro_rules! parameters {
    ($($(#[$doc:meta])* $variant:ident,)*) => {
        /// A quantity the library validates, named as in the paper (Eq. numbers refer
        /// to it) or, for a beam's physical data, as in docs/method.md.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[non_exhaustive]
        pub enum Parameter {
            $($(#[$doc])* $variant,)*
        }

        impl Parameter {
            /// Every parameter, in the order of the declaration.
            pub const ALL: &'static [Parameter] = &[$(Parameter::$variant,)*];
        }
    };
}

parameters! {
    /// α = b1/b0 = 1 − β, the taper ratio of the paper's Tables 3–4.
    Alpha,
    /// β, the taper parameter of Eq. (11)–(12).
    Beta,
    /// The α values of a table of critical thrusts.
    Alphas,
    /// The cross-section family ([`crate::model::Taper`]).
    Taper,
    /// The form of the thrust term ([`crate::model::ThrustModel`]).
    ThrustModel,
    /// The load law ([`crate::model::LoadLaw`]).
    LoadLaw,
    /// The station η_T where the thrust acts ([`crate::model::ThrustAt`]).
    ThrustStation,
    /// The thrust parameter λ2 of Eq. (14).
    Thrust,
    /// The thrust as P l²/(E I_ref) (λ2 times the beam's load factor).
    ThrustLoad,
    /// The thrust P in newtons (a beam with physical data).
    ThrustNewtons,
    /// The lower end λ2 of a sweep.
    ThrustFrom,
    /// The upper end λ2 of a sweep.
    ThrustTo,
    /// The end B of the critical-thrust search window [0, B].
    MaxThrust,
    /// The number of sweep steps.
    Steps,
    /// The states of a flight whose stability margins are asked.
    Margins,
    /// An end condition not yet assigned to an end ([`crate::boundary::EndCondition`]).
    EndCondition,
    /// The end condition at η = 0.
    Left,
    /// The end condition at η = 1.
    Right,
    /// The beam as a whole (pieces, attachments, loads).
    Beam,
    /// The number of modes asked for.
    Modes,
    /// The number of one mode (its shape).
    Mode,
    /// The significant digits asked for.
    Digits,
    /// A fixed truncation order n of the series (Eq. 37).
    Terms,
    /// The largest truncation order n tried (or per certified step).
    MaxTerms,
    /// The degree c in λ1 kept in the truncated determinant.
    Lambda1Degree,
    /// The choice of the plain truncated series instead of the certified path.
    Uncertified,
    /// The first order n of a convergence study.
    FirstOrder,
    /// The last order n of a convergence study.
    LastOrder,
    /// The tolerance ε of a convergence study (Eq. 37).
    Tolerance,
    /// The number of grid points of a mode shape.
    Samples,
    /// The length l of the beam.
    Length,
    /// Young's modulus E.
    YoungsModulus,
    /// The density ρ.
    Density,
    /// The reference cross-section area A.
    Area,
    /// The reference second moment of area I.
    SecondMoment,
    /// The diameter of a solid circular reference section.
    Diameter,
    /// The side of a square reference section.
    Side,
    /// A named station of the modal data set (a caller's name and position).
    Station,
    /// The list of stations a modal data set reports.
    Stations,
    /// The normalisation of the modal data set's shapes.
    Normalisation,
    /// The motion solved: bending, axial or torsion ([`crate::model::Motion`]).
    Motion,
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Parameter::*;
        f.write_str(match self {
            Alpha => "α",
            Beta => "β",
            Alphas => "α values",
            Taper => "taper",
            ThrustModel => "thrust model",
            LoadLaw => "load law",
            ThrustStation => "thrust station η_T",
            Thrust => "λ2",
            ThrustLoad => "P l²/(E I)",
            ThrustNewtons => "thrust P (N)",
            ThrustFrom => "first λ2 of the sweep",
            ThrustTo => "last λ2 of the sweep",
            MaxThrust => "critical-thrust window B",
            Steps => "sweep steps",
            Margins => "states with margins",
            EndCondition => "end condition",
            Left => "end condition at η = 0",
            Right => "end condition at η = 1",
            Beam => "beam",
            Modes => "number of modes",
            Mode => "mode number",
            Digits => "digits",
            Terms => "order n",
            MaxTerms => "largest order n",
            Lambda1Degree => "λ1-degree c",
            Uncertified => "plain series",
            FirstOrder => "first order n",
            LastOrder => "last order n",
            Tolerance => "tolerance ε",
            Samples => "samples",
            Length => "length l",
            YoungsModulus => "Young's modulus E",
            Density => "density ρ",
            Area => "area A",
            SecondMoment => "second moment I",
            Diameter => "diameter",
            Side => "side",
            Station => "station",
            Stations => "stations listed",
            Normalisation => "normalisation",
            Motion => "motion",
        })
    }
}

/// One piece of a [`Message`]: text, or a reference to a parameter that each
/// front end names its own way.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Piece {
    /// Literal text.
    Text(String),
    /// A parameter named inside the sentence.
    Parameter(Parameter),
}

/// The sentence of an error: text with the parameters it mentions kept as
/// [`Parameter`]s, so that the sentence reads in the paper's terms here and
/// in a front end's terms there.
///
/// ```
/// use amdm::error::{Message, Parameter};
/// let m = Message::text("above ").name(Parameter::MaxTerms).then(" 400");
/// assert_eq!(m.to_string(), "above largest order n 400");
/// assert_eq!(m.render(&|_| "N".into()), "above N 400");
/// assert!(m.mentions(Parameter::MaxTerms));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Message(Vec<Piece>);

impl Message {
    /// A message of one text.
    pub fn text(s: impl Into<String>) -> Message {
        Message(vec![Piece::Text(s.into())])
    }

    /// Append text.
    pub fn then(mut self, s: impl Into<String>) -> Message {
        self.0.push(Piece::Text(s.into()));
        self
    }

    /// Append a reference to `p`.
    pub fn name(mut self, p: Parameter) -> Message {
        self.0.push(Piece::Parameter(p));
        self
    }

    /// Append another message.
    pub fn then_message(mut self, m: Message) -> Message {
        self.0.extend(m.0);
        self
    }

    /// Append the whole line of `e` (its parameter, then its message).
    pub fn then_error(self, e: &AmdmError) -> Message {
        self.then_message(e.line())
    }

    /// The pieces in order.
    pub fn pieces(&self) -> &[Piece] {
        &self.0
    }

    /// Whether the sentence names `p`.
    pub fn mentions(&self, p: Parameter) -> bool {
        self.0.contains(&Piece::Parameter(p))
    }

    /// The sentence with each parameter named by `name`.
    pub fn render(&self, name: &dyn Fn(Parameter) -> String) -> String {
        self.0
            .iter()
            .map(|piece| match piece {
                Piece::Text(t) => t.clone(),
                Piece::Parameter(p) => name(*p),
            })
            .collect()
    }
}

impl From<String> for Message {
    fn from(s: String) -> Message {
        Message::text(s)
    }
}

impl From<&str> for Message {
    fn from(s: &str) -> Message {
        Message::text(s)
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(&|p| p.to_string()))
    }
}

/// An error that a user can act on.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum AmdmError {
    /// A value of `parameter` is malformed or out of range.
    Invalid {
        /// What was given wrongly.
        parameter: Parameter,
        /// Why.
        message: Message,
    },
    /// A request for `parameter` beyond a documented limit (crate::limits),
    /// or beyond what can be computed as asked.
    LimitExceeded {
        /// What asked too much.
        parameter: Parameter,
        /// The limit and why.
        message: Message,
    },
    /// The truncated determinant has fewer positive roots than requested:
    /// at the fixed order `order` (`fixed_order`), or at every order tried up
    /// to `order`.
    RootsNotFound {
        /// The (last) order n.
        order: usize,
        /// Positive roots found there.
        found: usize,
        /// Modes requested.
        requested: usize,
        /// The order was fixed by the caller rather than searched.
        fixed_order: bool,
    },
    /// The plain series about η = 0 needs about `order` terms for `digits`
    /// digits at this β (it converges like β^n), above the ceiling `max_terms`.
    OrderOutOfReach {
        /// Digits asked.
        digits: u32,
        /// Estimated order needed.
        order: usize,
        /// The taper parameter β.
        beta: Rational,
        /// The ceiling on n.
        max_terms: usize,
    },
    /// A beam description (its segments, attachments, a vehicle file's
    /// lines and fields) is malformed or too large; `location` names the
    /// file's own field or line, not an option.
    Description {
        /// Where: `file`, `line 7, segment.length`, `segments`, ...
        location: String,
        /// Why.
        message: String,
        /// The description exceeds a limit (rather than being malformed).
        limit_exceeded: bool,
    },
    /// A proof (of `quantity`, when named) could not be completed.
    ProofNotReached {
        /// What was to be proved (`critical thrust`); the line starts with
        /// it when given.
        quantity: Option<&'static str>,
        /// Why not.
        reason: Message,
    },
    /// A figure could not be drawn.
    Drawing {
        /// The drawing backend's reason.
        message: String,
    },
    /// The paper's tables embedded in the crate are unusable.
    PaperData {
        /// Why.
        message: String,
    },
    /// An output path that cannot be written, found before any work was done.
    OutputRefused {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
    /// Writing a finished result failed (no space left, a broken pipe, ...).
    OutputFailed {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
    /// The beam has sprung attachments (docs/method.md §7.6) and the path
    /// asked for (`what`) does not carry their own unknowns yet.
    NotForSprung {
        /// The path refused: `mode shapes`, `the plain series`, ...
        what: &'static str,
    },
    /// The caller's cancel flag stopped the request
    /// ([`crate::certify::Cancellation`]); nothing of it is reported.
    Cancelled,
    /// The caller's deadline passed before the request finished
    /// ([`crate::certify::Cancellation::within`]).
    DeadlinePassed {
        /// The wall time the request was given.
        allowed: std::time::Duration,
    },
}

impl AmdmError {
    /// Bad value for `parameter`.
    pub fn invalid(parameter: Parameter, message: impl Into<Message>) -> Self {
        AmdmError::Invalid {
            parameter,
            message: message.into(),
        }
    }

    /// Request beyond a limit for `parameter`.
    pub fn limit_exceeded(parameter: Parameter, message: impl Into<Message>) -> Self {
        AmdmError::LimitExceeded {
            parameter,
            message: message.into(),
        }
    }

    /// A malformed beam description at `location`.
    pub fn description(location: impl Into<String>, message: impl Into<String>) -> Self {
        AmdmError::Description {
            location: location.into(),
            message: message.into(),
            limit_exceeded: false,
        }
    }

    /// A beam description at `location` beyond a limit.
    pub fn description_too_large(location: impl Into<String>, message: impl Into<String>) -> Self {
        AmdmError::Description {
            location: location.into(),
            message: message.into(),
            limit_exceeded: true,
        }
    }

    /// `path` cannot be written, for `message`; found before the work.
    pub fn output_refused(path: &str, message: impl Into<String>) -> Self {
        AmdmError::OutputRefused {
            path: path.to_string(),
            message: message.into(),
        }
    }

    /// Writing to `path` failed, for `message`, after the work was done.
    pub fn output_failed(path: &str, message: impl Into<String>) -> Self {
        AmdmError::OutputFailed {
            path: path.to_string(),
            message: message.into(),
        }
    }

    /// The same error for `parameter` (an end condition parsed without its
    /// end, then given to the left end): `Invalid` and `LimitExceeded` are
    /// re-tagged, other errors kept.
    ///
    /// ```
    /// use amdm::boundary::EndCondition;
    /// use amdm::error::Parameter;
    /// let e = "hinged".parse::<EndCondition>().unwrap_err().for_parameter(Parameter::Left);
    /// assert_eq!(e.parameter(), Some(Parameter::Left));
    /// ```
    pub fn for_parameter(self, parameter: Parameter) -> Self {
        match self {
            AmdmError::Invalid { message, .. } => AmdmError::Invalid { parameter, message },
            AmdmError::LimitExceeded { message, .. } => AmdmError::LimitExceeded { parameter, message },
            other => other,
        }
    }

    /// The parameter the error is about, if it is about one.
    pub fn parameter(&self) -> Option<Parameter> {
        match self {
            AmdmError::Invalid { parameter, .. } | AmdmError::LimitExceeded { parameter, .. } => Some(*parameter),
            AmdmError::RootsNotFound { fixed_order: true, .. } => Some(Parameter::Terms),
            AmdmError::RootsNotFound { fixed_order: false, .. } => Some(Parameter::Modes),
            AmdmError::OrderOutOfReach { .. } => Some(Parameter::Digits),
            _ => None,
        }
    }

    /// The sentence after the parameter, the location or the path.
    pub fn message(&self) -> Message {
        match self {
            AmdmError::Invalid { message, .. } | AmdmError::LimitExceeded { message, .. } => message.clone(),
            AmdmError::RootsNotFound {
                order,
                found,
                requested,
                fixed_order: true,
            } => Message::text(format!(
                "{order} terms are too few: the truncated determinant has only {found} positive root(s), {requested} requested"
            )),
            AmdmError::RootsNotFound { order, found, .. } => {
                Message::text(format!("only {found} positive root(s) found up to {order} terms"))
            }
            AmdmError::OrderOutOfReach {
                digits,
                order,
                beta,
                max_terms,
            } => Message::text(format!(
                "{digits} digits need about {order} terms at β = {beta}, above "
            ))
            .name(Parameter::MaxTerms)
            .then(format!(" {max_terms} (limit {})", crate::limits::MAX_TERMS)),
            AmdmError::Description { message, .. }
            | AmdmError::Drawing { message }
            | AmdmError::PaperData { message }
            | AmdmError::OutputRefused { message, .. }
            | AmdmError::OutputFailed { message, .. } => Message::text(message.clone()),
            AmdmError::ProofNotReached { reason, .. } => reason.clone(),
            AmdmError::NotForSprung { what } => Message::text(format!(
                "{what} are not derived for sprung attachments yet (amdm solve certifies their eigenvalues without thrust)"
            )),
            AmdmError::Cancelled => Message::text("the request was cancelled by its caller"),
            AmdmError::DeadlinePassed { allowed } => {
                Message::text(format!("the request did not finish within {} s", allowed.as_secs_f64()))
            }
        }
    }

    /// The whole line as a [`Message`]: the parameter (or location, or
    /// path), a colon, the sentence.
    pub fn line(&self) -> Message {
        let head = match self {
            AmdmError::Description { location, .. } => Message::text(format!("{location}: ")),
            AmdmError::ProofNotReached { quantity, .. } => {
                Message::text(quantity.map(|q| format!("{q}: ")).unwrap_or_default())
            }
            AmdmError::Drawing { .. } => Message::text("figure: "),
            AmdmError::NotForSprung { .. } => Message::text("sprung attachment: "),
            AmdmError::PaperData { .. } => Message::text("data: "),
            AmdmError::OutputRefused { path, .. } | AmdmError::OutputFailed { path, .. } => {
                Message::text(format!("cannot write '{path}': "))
            }
            _ => match self.parameter() {
                Some(p) => Message::default().name(p).then(": "),
                None => Message::default(),
            },
        };
        head.then_message(self.message())
    }

    /// The line with each parameter named by `name` (a front end's names).
    pub fn render(&self, name: &dyn Fn(Parameter) -> String) -> String {
        self.line().render(name)
    }
}

impl fmt::Display for AmdmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.line().fmt(f)
    }
}

impl std::error::Error for AmdmError {}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, AmdmError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_have_distinct_names() {
        let names: std::collections::HashSet<String> = Parameter::ALL.iter().map(|p| p.to_string()).collect();
        assert_eq!(names.len(), Parameter::ALL.len());
        assert!(names.iter().all(|n| !n.starts_with('-')));
    }

    #[test]
    fn lines_name_parameters_in_the_papers_terms() {
        let e = AmdmError::OrderOutOfReach {
            digits: 30,
            order: 500,
            beta: Rational::from((9, 10)),
            max_terms: 400,
        };
        assert_eq!(
            e.to_string(),
            "digits: 30 digits need about 500 terms at β = 9/10, above largest order n 400 (limit 1000)"
        );
        let wrapped = AmdmError::limit_exceeded(Parameter::ThrustTo, Message::text("at λ2 = 5: ").then_error(&e));
        assert_eq!(
            wrapped.render(&|p| format!("[{p:?}]")),
            "[ThrustTo]: at λ2 = 5: [Digits]: 30 digits need about 500 terms at β = 9/10, above [MaxTerms] 400 (limit 1000)"
        );
        let r = AmdmError::RootsNotFound {
            order: 12,
            found: 1,
            requested: 3,
            fixed_order: true,
        };
        assert_eq!(r.parameter(), Some(Parameter::Terms));
        assert_eq!(
            r.to_string(),
            "order n: 12 terms are too few: the truncated determinant has only 1 positive root(s), 3 requested"
        );
        let o = AmdmError::output_refused("x/y.csv", "directory 'x' does not exist");
        assert_eq!(o.to_string(), "cannot write 'x/y.csv': directory 'x' does not exist");
        assert_eq!(o.parameter(), None);
    }
}
