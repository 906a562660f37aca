//! The one error type of the core; each variant maps to its own Python exception.
use std::fmt;

/// What can go wrong, with the observed value and the likely cause in the message.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The arrays do not describe a usable mesh (shape, index out of range, NaN...).
    InvalidMesh(String),
    /// The mesh is valid but its topology or geometry makes the asked quantity undefined
    /// (open surface, inconsistent winding, zero volume...).
    Topology(String),
    /// A file could not be parsed: names the file, what is wrong and where.
    Format {
        /// The file's path as given.
        path: String,
        /// What is wrong, with the line or byte offset.
        reason: String,
    },
    /// An I/O failure other than a parse error (missing file, permission).
    Io {
        /// The file's path as given.
        path: String,
        /// The operating system's explanation.
        reason: String,
        /// True when the file does not exist.
        not_found: bool,
    },
    /// An argument out of its domain (negative density, unknown option...).
    InvalidArgument(String),
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, Error>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidMesh(m) | Error::Topology(m) | Error::InvalidArgument(m) => {
                f.write_str(m)
            }
            Error::Format { path, reason } => write!(f, "{path}: {reason}"),
            Error::Io { path, reason, .. } => write!(f, "{path}: {reason}"),
        }
    }
}

impl std::error::Error for Error {}
