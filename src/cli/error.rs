//! The command line's errors: a library error, printed with the flag of each
//! parameter it names ([`flag`]), or an error about a flag the library never
//! sees (`--route`, `--output`, ...).

use amdm::error::{AmdmError, Parameter};
use std::fmt;

/// The flag that gives `p` on the command line: the one place where the
/// library's parameters meet the flags.
pub(super) fn flag(p: Parameter) -> &'static str {
    use Parameter::*;
    match p {
        Alpha => "--alpha",
        Beta => "--beta",
        Alphas => "--alphas",
        Taper => "--taper",
        ThrustModel => "--model",
        LoadLaw => "--load",
        ThrustStation => "--thrust-at",
        Thrust => "--thrust",
        ThrustLoad => "--thrust-pl2",
        ThrustNewtons => "--thrust-newtons",
        ThrustFrom => "--thrust-from",
        ThrustTo => "--thrust-to",
        MaxThrust => "--max-thrust",
        Steps => "--steps",
        Margins => "--margins",
        // an end condition is always parsed for one end here (`for_parameter`)
        EndCondition | Left => "--left",
        Right => "--right",
        Beam => "--beam",
        Modes => "--modes",
        Mode => "--mode",
        Digits => "--digits",
        Terms => "--terms",
        MaxTerms => "--max-terms",
        Lambda1Degree => "--lambda1-degree",
        Uncertified => "--uncertified",
        FirstOrder => "--from",
        LastOrder => "--to",
        Tolerance => "--epsilon",
        Samples => "--samples",
        Length => "--length",
        YoungsModulus => "--youngs-modulus",
        Density => "--density",
        Area => "--area",
        SecondMoment => "--second-moment",
        Diameter => "--diameter",
        Side => "--side",
        Station => "--station",
        Stations => "--stations",
        Normalisation => "--normalise",
        Motion => "--motion",
        // a parameter added to the library but not yet here fails
        // `every_parameter_has_its_own_flag`
        _ => "(a parameter without a flag)",
    }
}

/// The arguments a run gave for the parameters whose flag depends on how
/// the beam was asked for: the library knows only that β, the beam or the
/// thrust is at fault, and an error should name what the user typed.
#[derive(Clone, Copy, Debug)]
pub(super) struct Given {
    /// For [`Parameter::Beta`]: `--alpha` when the taper was given as α.
    pub(super) beta: &'static str,
    /// For [`Parameter::Beam`]: `--beam`, or on a preset the load or taper
    /// argument that made the beam what it is (a dead end load, a sharp tip).
    pub(super) beam: &'static str,
    /// For [`Parameter::Thrust`]: the thrust flag given (`--thrust-pl2`, the
    /// sweep's `--thrust-to`, ...).
    pub(super) thrust: &'static str,
}

static GIVEN: std::sync::Mutex<Option<Given>> = std::sync::Mutex::new(None);

/// Name the parameters of later errors by what this run gave.
pub(super) fn set_given(given: Given) {
    if let Ok(mut g) = GIVEN.lock() {
        *g = Some(given);
    }
}

/// The flag to print for `p` in this run: [`flag`], except where [`Given`]
/// says the user gave the parameter by another argument.
pub(super) fn given_flag(p: Parameter) -> &'static str {
    let given = GIVEN.lock().ok().and_then(|g| *g);
    match (p, given) {
        (Parameter::Beta, Some(g)) => g.beta,
        (Parameter::Beam, Some(g)) => g.beam,
        (Parameter::Thrust, Some(g)) => g.thrust,
        _ => flag(p),
    }
}

/// The flag of `p` as an owned string ([`given_flag`]): the namer the
/// library's messages and reports are rendered with.
pub(super) fn flag_name(p: Parameter) -> String {
    given_flag(p).to_string()
}

/// The one line printed after `amdm: error: ` for a library error.
pub(super) fn line(e: &AmdmError) -> String {
    e.render(&flag_name)
}

/// The sentence of a library error (after its parameter), with flags.
pub(super) fn message(e: &AmdmError) -> String {
    e.message().render(&flag_name)
}

/// An error of the command line.
#[derive(Debug)]
pub(super) enum Error {
    /// From the library.
    Library(AmdmError),
    /// About a flag: `flag: message`.
    Flag { flag: String, message: String },
}

impl Error {
    /// A bad value of `flag`.
    pub(super) fn invalid(flag: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Flag {
            flag: flag.into(),
            message: message.into(),
        }
    }

    /// A request of `flag` beyond a limit (printed like [`Error::invalid`]).
    pub(super) fn too_large(flag: impl Into<String>, message: impl Into<String>) -> Error {
        Error::invalid(flag, message)
    }

    /// The process exit code: 1 when a finished result could not be written,
    /// 2 for any other error.
    pub(super) fn exit_code(&self) -> i32 {
        match self {
            Error::Library(AmdmError::OutputFailed { .. }) => super::EXIT_OUTPUT_FAILED,
            _ => 2,
        }
    }
}

/// An output the library refuses before the work is named by the flag that
/// gave its path (`--plot: cannot write 'x': ...`); other errors are kept.
pub(super) fn for_flag(e: AmdmError, flag: &str) -> Error {
    match e {
        AmdmError::OutputRefused { path, message } => Error::invalid(flag, format!("cannot write '{path}': {message}")),
        other => Error::Library(other),
    }
}

impl From<AmdmError> for Error {
    fn from(e: AmdmError) -> Error {
        match e {
            AmdmError::DeadlinePassed { allowed } => {
                Error::invalid("--time-limit", time_limit_message(allowed.as_secs()))
            }
            other => Error::Library(other),
        }
    }
}

/// Why a request stopped by `--time-limit` after `seconds` stopped.
pub(super) fn time_limit_message(seconds: u64) -> String {
    format!(
        "the request did not finish within {seconds} s; ask for less (fewer modes, digits, steps or values) or raise --time-limit"
    )
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Library(e) => f.write_str(&line(e)),
            Error::Flag { flag, message } => write!(f, "{flag}: {message}"),
        }
    }
}

/// Result of a command.
pub(super) type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;
    use amdm::error::Message;
    use rug::Rational;

    /// The lines the command line printed when the library named flags
    /// itself (tests/cli*.rs pin several of them end to end).
    #[test]
    fn library_errors_print_with_flags() {
        let cases: Vec<(AmdmError, &str)> = vec![
            (
                amdm::limits::check_modes_and_digits(0, 5).unwrap_err(),
                "--modes: must be at least 1",
            ),
            (
                amdm::exact::parse_rational("0.2.5", Parameter::Beta).unwrap_err(),
                "--beta: '0.2.5' is not an exact number (use forms like 1/4, 0.25 or 25e-2)",
            ),
            (
                "hinged"
                    .parse::<amdm::boundary::EndCondition>()
                    .unwrap_err()
                    .for_parameter(Parameter::Right),
                "--right: unknown end condition 'hinged' (free, clamped, pinned, sliding, spring:kt=A,kr=B)",
            ),
            (
                "cylinder".parse::<amdm::model::Taper>().unwrap_err(),
                "--taper: unknown taper 'cylinder' (cone, wedge, uniform)",
            ),
            (
                "eq19".parse::<amdm::model::ThrustModel>().unwrap_err(),
                "--model: unknown model 'eq19' (eq17, paper-eq18)",
            ),
            (
                AmdmError::OrderOutOfReach {
                    digits: 40,
                    order: 700,
                    beta: Rational::from((19, 20)),
                    max_terms: 400,
                },
                "--digits: 40 digits need about 700 terms at β = 19/20, above --max-terms 400 (limit 1000)",
            ),
            (
                AmdmError::RootsNotFound {
                    order: 90,
                    found: 2,
                    requested: 3,
                    fixed_order: false,
                },
                "--modes: only 2 positive root(s) found up to 90 terms",
            ),
            (
                AmdmError::RootsNotFound {
                    order: 10,
                    found: 1,
                    requested: 2,
                    fixed_order: true,
                },
                "--terms: 10 terms are too few: the truncated determinant has only 1 positive root(s), 2 requested",
            ),
            (
                AmdmError::limit_exceeded(
                    Parameter::ThrustTo,
                    Message::text("at λ2 = 3: ").then_error(&AmdmError::invalid(
                        Parameter::Right,
                        Message::text("only ").name(Parameter::Right).then(" free"),
                    )),
                ),
                "--thrust-to: at λ2 = 3: --right: only --right free",
            ),
            (
                AmdmError::description("line 4, segment[0].length", "must be positive"),
                "line 4, segment[0].length: must be positive",
            ),
        ];
        for (e, want) in cases {
            assert_eq!(Error::from(e).to_string(), want);
        }
    }

    #[test]
    fn every_parameter_has_its_own_flag() {
        // an end condition not yet assigned to an end is never printed
        let printed: Vec<Parameter> = Parameter::ALL
            .iter()
            .copied()
            .filter(|p| *p != Parameter::EndCondition)
            .collect();
        let flags: std::collections::HashSet<&str> = printed.iter().map(|p| flag(*p)).collect();
        assert_eq!(flags.len(), printed.len());
        assert!(flags.iter().all(|f| f.starts_with("--")));
    }

    #[test]
    fn refused_outputs_name_their_flag_and_failed_writes_exit_1() {
        let e = for_flag(
            AmdmError::output_refused("x/y.csv", "directory 'x' does not exist"),
            "--plot",
        );
        assert_eq!(
            e.to_string(),
            "--plot: cannot write 'x/y.csv': directory 'x' does not exist"
        );
        assert_eq!(e.exit_code(), 2);
        let f = Error::from(AmdmError::output_failed("out.json", "no space left on device"));
        assert_eq!(f.to_string(), "cannot write 'out.json': no space left on device");
        assert_eq!(f.exit_code(), super::super::EXIT_OUTPUT_FAILED);
    }
}
