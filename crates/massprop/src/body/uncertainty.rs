//! How far each result of a body can be from another value of it, in the result's
//! units, as one record: the certified error bounds (`|returned − exact|` for the
//! vertices given, [`crate::body::error_bounds`]) and the input sensitivity (how far
//! the coordinates' precision moves each result, [`crate::body::sensitivity`]) are
//! both an [`Uncertainty`].

use crate::mesh::storage::Storage;

/// An amount per result of a body, in the result's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Uncertainty {
    /// Volume, `L³`.
    pub volume: f64,
    /// Mass, `M` (an input sensitivity is 0 when the mass was given).
    pub mass: f64,
    /// Each coordinate of the centre of mass, `L`.
    pub center_of_mass: [f64; 3],
    /// Each entry of the inertia tensor about the centre of mass, `M·L²`.
    pub inertia: [[f64; 3]; 3],
    /// Each principal moment (ascending, as returned), `M·L²`.
    pub principal_moments: [f64; 3],
    /// The angle between each returned principal axis and the other one (either sign),
    /// radians; infinite when the moment is not separated from the others by more than
    /// their amounts (a repeated moment has no defined axis). `None` where it is not
    /// measured (the input sensitivity).
    pub principal_axes: Option<[f64; 3]>,
    /// The largest coordinate uncertainty the amounts answer, `L`; `None` for error
    /// bounds, which are about the vertices as given.
    pub coordinate: Option<f64>,
    /// How the coordinates were stored, for an uncertainty that is a storage's
    /// precision (`None`: given as a number, or error bounds).
    pub storage: Option<Storage>,
}

/// Bounds on `|returned − exact|` for each result of a solid.
pub type ErrorBounds = Uncertainty;

/// How far each result can move when the coordinates are uncertain.
pub type InputSensitivity = Uncertainty;
