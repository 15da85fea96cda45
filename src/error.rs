//! The one error type of the library: every failure names the argument or the
//! step it comes from, so the binary can print one line and exit with code 2.

use std::fmt;

/// An error that a user can act on.
///
/// ```
/// use amdm::error::AmdmError;
/// let e = AmdmError::invalid("--beta", "must lie in [0, 1)");
/// assert_eq!(e.to_string(), "--beta: must lie in [0, 1)");
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AmdmError {
    /// A user-supplied value is malformed or out of range.
    Invalid { argument: String, message: String },
    /// The request exceeds a documented limit or cannot be computed as asked.
    TooLarge { argument: String, message: String },
    /// An output path that cannot be written, found before any work was done.
    OutputRefused { path: String, message: String },
    /// Writing a finished result failed (no space left, a broken pipe, ...).
    OutputFailed { path: String, message: String },
}

impl AmdmError {
    /// Bad value for `argument`.
    pub fn invalid(argument: &str, message: impl Into<String>) -> Self {
        AmdmError::Invalid {
            argument: argument.to_string(),
            message: message.into(),
        }
    }

    /// Request beyond a limit for `argument`.
    pub fn too_large(argument: &str, message: impl Into<String>) -> Self {
        AmdmError::TooLarge {
            argument: argument.to_string(),
            message: message.into(),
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

    /// Name the argument an output error belongs to, for errors found before
    /// the work (`OutputRefused` becomes `Invalid`); other errors are kept.
    ///
    /// ```
    /// use amdm::error::AmdmError;
    /// let e = AmdmError::output_refused("x/y.csv", "directory 'x' does not exist").for_argument("--plot");
    /// assert_eq!(e.to_string(), "--plot: cannot write 'x/y.csv': directory 'x' does not exist");
    /// ```
    pub fn for_argument(self, argument: &str) -> Self {
        match self {
            AmdmError::OutputRefused { path, message } => {
                AmdmError::invalid(argument, format!("cannot write '{path}': {message}"))
            }
            other => other,
        }
    }
}

impl fmt::Display for AmdmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AmdmError::Invalid { argument, message } | AmdmError::TooLarge { argument, message } => {
                write!(f, "{argument}: {message}")
            }
            AmdmError::OutputRefused { path, message } | AmdmError::OutputFailed { path, message } => {
                write!(f, "cannot write '{path}': {message}")
            }
        }
    }
}

impl std::error::Error for AmdmError {}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, AmdmError>;
