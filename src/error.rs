//! The crate's one error type.

use thiserror::Error;

/// Everything that can go wrong in `rotormodes`, each naming the offending
/// field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A numeric input is out of its physical range (negative mass, NaN, …).
    #[error("invalid value for `{field}`: {value} ({expected})")]
    InvalidValue {
        /// Dotted path of the field, e.g. `blade.mass[3]`.
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What was expected instead.
        expected: String,
    },
    /// Arrays that must match in length do not.
    #[error("length mismatch: `{field}` has {got} entries, expected {expected}")]
    LengthMismatch {
        /// The field whose length is wrong.
        field: String,
        /// Its length.
        got: usize,
        /// The length required.
        expected: usize,
    },
    /// An unknown name (parameter, degree of freedom, case, method …).
    #[error("unknown {what} `{name}`; expected one of: {expected}")]
    UnknownName {
        /// What kind of name (e.g. "parameter").
        what: String,
        /// The name given.
        name: String,
        /// The accepted names.
        expected: String,
    },
    /// A malformed input file (syntax, unknown key, wrong type), with its
    /// key path and line.
    #[error("{0}")]
    Input(String),
    /// The requested formulation cannot represent the system.
    #[error("{0}")]
    Unsupported(String),
    /// A numerical failure: singular mass matrix, eigen-solver did not converge …
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidValue`].
    pub fn invalid(field: impl std::fmt::Display, value: impl std::fmt::Display, expected: impl Into<String>) -> Self {
        Error::InvalidValue { field: field.to_string(), value: value.to_string(), expected: expected.into() }
    }
}

/// Checks that `x` is finite and `> 0`.
pub(crate) fn positive(field: impl std::fmt::Display, x: f64) -> Result<()> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, x, "a finite number > 0"))
    }
}

/// Checks that `x` is finite and `>= 0`.
pub(crate) fn non_negative(field: impl std::fmt::Display, x: f64) -> Result<()> {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, x, "a finite number >= 0"))
    }
}

/// Checks that `x` is finite.
pub(crate) fn finite(field: impl std::fmt::Display, x: f64) -> Result<()> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(field, x, "a finite number"))
    }
}

/// Checks that `x` is `>= 0` (infinity allowed: a rigid element).
pub(crate) fn stiffness(field: impl std::fmt::Display, x: f64) -> Result<()> {
    if x >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, x, "a stiffness >= 0 (inf for a rigid element)"))
    }
}
