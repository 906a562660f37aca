//! # massprop
//!
//! Exact mass properties and 3D moments of any order of solids bounded by closed
//! triangle meshes, computed in closed form by the divergence theorem (no sampling,
//! no voxels) and kept accurate to the last digits wherever the part is placed.
//!
//! Geometry is computed per unit density; density (or a given mass) is applied last.
//! Conventions (units, frames, signs) are defined once in `docs/conventions.md` and
//! repeated where they matter:
//!
//! * moments `m_pqr = ∫ x^p y^q z^r dV`, in mesh units^(3+p+q+r);
//! * the inertia tensor `I = ∫ (|r|² E − r rᵀ) dm` about the centre of mass, in the mesh
//!   axes, so the off-diagonal entries are products of inertia with a minus sign,
//!   `Ixy = −∫ x y dm`;
//! * principal moments ascending, principal axes the columns of a proper rotation.
//!
//! ```
//! use massprop::{Mesh, MassProperties};
//! // A unit cube [0, 1]³ as 12 outward triangles.
//! let mesh = massprop::primitives::box_mesh([0.5, 0.5, 0.5], [1.0, 1.0, 1.0]);
//! let props = MassProperties::from_mesh(&mesh.view(), 1.0).unwrap();
//! assert!((props.volume - 1.0).abs() < 1e-15);
//! assert!((props.inertia[0][0] - 1.0 / 6.0).abs() < 1e-15);
//! ```
#![warn(missing_docs)]
// Index loops over x, y, z read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod accumulate;
pub mod assembly;
mod dedup;
mod error;
mod fasthash;
pub mod frame;
mod general;
mod half_edges;
pub mod holes;
pub mod hull;
pub mod inertia;
pub mod io;
mod low_order;
pub mod mesh;
pub mod moments;
pub mod monomials;
pub mod orient;
pub mod primitives;
pub mod principal;
pub mod simd;
pub mod solid;
pub mod topology;
mod union_find;
pub mod units;
mod vector;

pub use error::{Error, Result};
pub use inertia::MassProperties;
pub use mesh::{FaceIndex, Mesh, MeshView, Part};
pub use moments::{Moments, Region};
pub use primitives::{EquivalentPrimitive, Match, Shape};
pub use principal::PrincipalFrame;
pub use solid::{Repairs, SolidOptions};
pub use topology::CheckReport;
pub use units::LengthUnit;
