//! Layer 2, integration kernels: the moments of any order of the region a mesh bounds
//! (or of its surface), by the divergence theorem, in double-double sums, on the
//! instruction set chosen at run time. Imports `numeric` and `mesh` only.
pub(crate) mod general;
pub(crate) mod low_order;
pub mod moments;
pub mod monomials;
pub(crate) mod reference;
pub mod simd;
