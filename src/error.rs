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
}

impl fmt::Display for AmdmError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AmdmError::Invalid { argument, message } | AmdmError::TooLarge { argument, message } => {
                write!(f, "{argument}: {message}")
            }
        }
    }
}

impl std::error::Error for AmdmError {}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, AmdmError>;
