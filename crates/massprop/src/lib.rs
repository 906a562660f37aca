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
//!
//! The entry point the bindings use is [`compute`]: one [`Request`] (unit, density,
//! material or mass, solid or shell, repairs, moment order) in, an [`Outcome`] out, every
//! value validated once; a refusal is an [`Error`] with data ([`Error::NotASolid`]
//! carries the check report and the [`Remedy`]s), rendered for people at the edge.
//!
//! ```
//! use massprop::{compute, Error, Remedy, Request};
//! let cube = massprop::shapes::box_mesh([0.0; 3], [2.0; 3]);
//! let out = compute(&cube.view(), &Request { mass: Some(4.0), ..Request::default() }).unwrap();
//! let p = out.properties.unwrap();
//! assert_eq!((p.mass, p.density), (4.0, 0.5));
//! assert!((p.inertia[2][2] - 4.0 * 8.0 / 12.0).abs() < 1e-15); // m (a² + b²) / 12
//! // without its top two faces the cube is open: refused, with the report and remedies
//! let mut open = cube.clone();
//! open.faces.truncate(30);
//! match compute(&open.view(), &Request::default()) {
//!     Err(Error::NotASolid { report, remedies, .. }) => {
//!         assert_eq!(report.boundary_edges, 4);
//!         assert!(remedies.contains(&Remedy::CloseHoles));
//!     }
//!     other => panic!("{other:?}"),
//! }
//! ```
#![warn(missing_docs)]
// Index loops over x, y, z read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

// The layers, lowest first; a layer imports only the layers before it in this list
// (tests/integration/layering.rs enforces it). `error` sits outside them: every layer returns it.
pub mod body;
mod error;
#[cfg(feature = "io")]
pub mod io;
pub mod kernels;
pub mod mesh;
pub mod numeric;
pub mod record;
pub mod surface;

pub use body::error_bounds::ErrorBounds;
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

/// The version of massprop: this crate's, which the Python package (`massprop
/// --version`, `massprop.__version__`) and the JavaScript package (`version`) report too.
///
/// ```
/// assert_eq!(massprop::VERSION.split('.').count(), 3);
/// ```
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

// the crate's README (its page on crates.io) is tested as the docs are
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
