//! The library's one error type. Every variant carries the offending value and
//! what would have been accepted, so a message can be acted on without reading code.

use thiserror::Error;

/// Errors of the `esfq` library.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A parameter lies outside its documented range.
    #[error("invalid value for `{field}`: {value} (allowed: {allowed})")]
    InvalidParameter {
        field: String,
        value: String,
        allowed: String,
    },
    /// Two pieces of data that must agree in size do not.
    #[error("dimension mismatch in {what}: expected {expected}, got {actual}")]
    Dimension {
        what: String,
        expected: usize,
        actual: usize,
    },
    /// A rescaling to a spectral radius > 0 was asked of a matrix whose spectral
    /// radius is zero (e.g. everything was masked out): no factor can reach it.
    #[error(
        "reservoir matrix has spectral radius 0 after masking, cannot rescale to {target}; lower `reservoir_sparsity` or use a larger `size`"
    )]
    DegenerateReservoir { target: f64 },
    /// A configuration text could not be read (syntax, unknown key, wrong type).
    #[error("{0}")]
    Parse(String),
    /// A linear solve failed (the regularised Gram matrix was not positive definite).
    #[error("linear algebra failure: {0}")]
    LinearAlgebra(String),
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(field: &str, value: impl ToString, allowed: &str) -> Self {
        Error::InvalidParameter {
            field: field.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

/// Result with the library's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
