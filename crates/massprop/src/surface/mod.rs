//! Layer 3, surfaces: the check of a mesh as the boundary of a solid (half-edges,
//! components, orientation), its repairs (re-orientation, hole closing, convex hull) and
//! the policies that chain them ([`solid::prepare`]). Imports `numeric`, `mesh` and
//! `kernels`.
pub(crate) mod boxes;
pub(crate) mod clean;
pub(crate) mod consistent;
pub(crate) mod copies;
pub(crate) mod half_edges;
pub mod holes;
pub mod hull;
pub mod orient;
pub mod pairing;
pub mod report;
pub mod solid;
pub mod topology;
pub(crate) mod union_find;
pub(crate) mod winding;
