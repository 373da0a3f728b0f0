//! The library's single error type.

use std::fmt;

/// Everything that can go wrong in tessera, each variant naming the offending element.
///
/// `Display` gives one lowercase line suitable for a command-line message.
///
/// ```
/// let e = tessera::Error::NonFinite { index: 7 };
/// assert_eq!(e.to_string(), "point 7 has a coordinate that is NaN or infinite");
/// ```
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A point has a NaN or infinite coordinate.
    NonFinite {
        /// Index of the point in the input.
        index: usize,
    },
    /// The input has fewer (distinct) points than the operation needs.
    TooFewPoints {
        /// How many points the operation needs.
        needed: usize,
        /// How many (distinct) points were given.
        found: usize,
    },
    /// More points than `u32` indices can address.
    TooManyPoints {
        /// How many points were given.
        count: usize,
    },
    /// The input is degenerate for this operation (for instance a flat set for a 3D hull).
    Degenerate {
        /// What is degenerate, as a lowercase phrase.
        what: &'static str,
    },
    /// A parameter is out of its valid range.
    InvalidArgument {
        /// Which parameter and why, as a lowercase phrase.
        what: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { index } => {
                write!(f, "point {index} has a coordinate that is NaN or infinite")
            }
            Error::TooFewPoints { needed, found } => write!(
                f,
                "too few distinct points: {found} given, at least {needed} needed"
            ),
            Error::TooManyPoints { count } => write!(
                f,
                "too many points: {count} given, at most {} supported",
                u32::MAX
            ),
            Error::Degenerate { what } => write!(f, "degenerate input: {what}"),
            Error::InvalidArgument { what } => write!(f, "invalid argument: {what}"),
        }
    }
}

impl std::error::Error for Error {}
