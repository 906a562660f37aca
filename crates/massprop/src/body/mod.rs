//! Layer 4, bodies: mass properties from the moments (density applied last), the
//! principal frame, the equivalent primitives and assemblies of disjoint bodies.
//! Imports every layer below it.
pub mod assembly;
pub mod compute;
pub mod error_bounds;
pub mod given;
pub mod gradients;
pub mod inertia;
pub mod instances;
pub mod materials;
pub mod moment_gradients;
pub mod parts;
pub mod primitives;
pub mod principal;
pub mod request;
pub mod sensitivity;
pub mod uncertainty;
mod unit_names;
