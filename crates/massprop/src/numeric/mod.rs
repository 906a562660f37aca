//! Layer 0, numbers: compensated (double-double) sums, the parallel reductions in a fixed
//! order, and 3-vectors. Imports nothing else of the crate.
pub mod accumulate;
pub mod orientation;
pub(crate) mod vector;
