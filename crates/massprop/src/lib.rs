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
//! let mesh = massprop::shapes::box_mesh([0.5, 0.5, 0.5], [1.0, 1.0, 1.0]);
//! let props = MassProperties::from_mesh(&mesh.view(), 1.0).unwrap();
//! assert!((props.volume - 1.0).abs() < 1e-15);
//! assert!((props.inertia[0][0] - 1.0 / 6.0).abs() < 1e-15);
//! ```
#![warn(missing_docs)]
// Index loops over x, y, z read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

// The layers, lowest first; a layer imports only the layers above it in this list
// (tests/layering.rs enforces it). `error` sits outside them: every layer returns it.
pub mod body;
mod error;
#[cfg(feature = "io")]
pub mod io;
pub mod kernels;
pub mod mesh;
pub mod numeric;
pub mod surface;

pub use body::inertia::MassProperties;
pub use body::primitives::{EquivalentPrimitive, Match, Shape};
pub use body::principal::{PrincipalFrame, SignRule, Validity};
pub use body::request::{compute, Outcome, Request};
pub use error::{Error, Remedy, Result};
pub use kernels::moments::{Moments, Region};
pub use mesh::shapes;
pub use mesh::units::LengthUnit;
pub use mesh::{FaceIndex, Mesh, MeshView, Part};
pub use surface::report::CheckReport;
pub use surface::solid::{Repairs, SolidOptions};
