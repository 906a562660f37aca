//! Debug counters that let the tests prove the seam's promises: one crossing into the
//! core per user call, and one validation of the mesh per computation. Relaxed atomic
//! increments: free beside any computation.
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

use pyo3::prelude::*;

static CROSSINGS: AtomicU64 = AtomicU64::new(0);
static VALIDATIONS: AtomicU64 = AtomicU64::new(0);

/// Counts one call from Python into the core (every function and method that computes;
/// attribute reads of a result are not calls).
pub(crate) fn crossing() {
    CROSSINGS.fetch_add(1, Relaxed);
}

/// Counts one validation of mesh arrays (index range, finite coordinates).
pub(crate) fn validated() {
    VALIDATIONS.fetch_add(1, Relaxed);
}

/// _counters() -> (crossings, validations) so far in this process.
#[pyfunction]
pub(crate) fn _counters() -> (u64, u64) {
    (CROSSINGS.load(Relaxed), VALIDATIONS.load(Relaxed))
}
