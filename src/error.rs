//! The crate's one error type.

use thiserror::Error;

/// Everything that can go wrong in `rotormodes`, each naming the offending
/// field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A numeric input is out of its physical range (negative mass, NaN, …).
    #[error("invalid value for `{field}`{}: {value} ({expected})", at_line(*line))]
    InvalidValue {
        /// Dotted path of the field, e.g. `blade.mass[3]`.
        field: String,
        /// The offending value, formatted.
        value: String,
        /// What was expected instead.
        expected: String,
        /// The input file's line (1-based), when the value came from one.
        line: Option<usize>,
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
    #[error("unknown {what} `{name}`{}; expected one of (nearest first): {}", did_you_mean(name, &expected.split(", ").collect::<Vec<_>>()), nearest_first(name, expected))]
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
    #[error("{}{}{message}", if field.is_empty() { String::new() } else { format!("`{field}`") }, at_line_colon(field, *line))]
    Input {
        /// Dotted key path, e.g. `retention[2].k_c` (empty for a syntax
        /// error with no key).
        field: String,
        /// What is wrong.
        message: String,
        /// The file's line (1-based), when known.
        line: Option<usize>,
    },
    /// The requested formulation cannot represent the system.
    #[error("{0}")]
    Unsupported(String),
    /// A failure in one variant of a batch (any kind), with its index.
    #[error("variant {index}: {source}")]
    Variant {
        /// The variant's index in the batch.
        index: usize,
        /// What went wrong there.
        source: Box<Error>,
    },
    /// A derivative that does not exist (the rate of an infinite, rigid
    /// stiffness) or is not formed (a flexbeam with mass): the design
    /// sensitivities mark it undefined with this reason.
    #[error("{field}: {reason}")]
    NoDerivative {
        /// `part.param` (or the part) whose derivative it is.
        field: String,
        /// Why there is none.
        reason: String,
    },
    /// A numerical failure: singular mass matrix, eigen-solver did not converge …
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidValue`] (no line).
    pub fn invalid(field: impl std::fmt::Display, value: impl std::fmt::Display, expected: impl Into<String>) -> Self {
        Error::InvalidValue {
            field: field.to_string(),
            value: value.to_string(),
            expected: expected.into(),
            line: None,
        }
    }

    /// Shorthand for [`Error::Input`].
    pub fn input(field: impl Into<String>, message: impl Into<String>, line: Option<usize>) -> Self {
        Error::Input { field: field.into(), message: message.into(), line }
    }

    /// The error behind a batch variant's index (the error itself otherwise).
    pub fn root(&self) -> &Error {
        match self {
            Error::Variant { source, .. } => source.root(),
            e => e,
        }
    }

    /// The field (dotted key path) the error names, if any.
    pub fn field(&self) -> Option<&str> {
        match self.root() {
            Error::InvalidValue { field, .. } | Error::LengthMismatch { field, .. } => Some(field),
            Error::Input { field, .. } if !field.is_empty() => Some(field),
            Error::UnknownName { what, .. } => Some(what),
            _ => None,
        }
    }

    /// The offending value, formatted, if any.
    pub fn value(&self) -> Option<String> {
        match self.root() {
            Error::InvalidValue { value, .. } => Some(value.clone()),
            Error::LengthMismatch { got, .. } => Some(got.to_string()),
            Error::UnknownName { name, .. } => Some(name.clone()),
            _ => None,
        }
    }

    /// The input file's line (1-based), if the error came from one.
    pub fn line(&self) -> Option<usize> {
        match self.root() {
            Error::InvalidValue { line, .. } | Error::Input { line, .. } => *line,
            _ => None,
        }
    }
}

fn at_line(line: Option<usize>) -> String {
    line.map(|l| format!(" (line {l})")).unwrap_or_default()
}

fn at_line_colon(field: &str, line: Option<usize>) -> String {
    match (field.is_empty(), line) {
        (true, Some(l)) => format!("line {l}: "),
        (false, Some(l)) => format!(" (line {l}): "),
        (false, None) => ": ".into(),
        (true, None) => String::new(),
    }
}

/// `" (did you mean `x`?)"` for the candidate nearest to a misspelt
/// `name` (at most a third of its letters off), else empty.
pub fn did_you_mean(name: &str, candidates: &[&str]) -> String {
    let best = candidates
        .iter()
        .map(|c| (edit_distance(name, c), *c))
        .filter(|(d, c)| *d > 0 && *d <= (name.len().max(c.len()) / 3).max(1))
        .min_by_key(|(d, _)| *d);
    best.map(|(_, c)| format!(" (did you mean `{c}`?)")).unwrap_or_default()
}

/// The comma-separated `candidates` ordered by edit distance to `name`
/// (ties in their given order).
pub fn nearest_first(name: &str, candidates: &str) -> String {
    let mut c: Vec<&str> = candidates.split(", ").collect();
    c.sort_by_key(|x| edit_distance(name, x));
    c.join(", ")
}

/// Levenshtein distance.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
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
