//! The error bounds and the input sensitivity as one frozen Python value around the
//! core's one record (`massprop::body::uncertainty::Uncertainty`); the module exposes
//! it as `Uncertainty`, and as `ErrorBounds` and `InputSensitivity`, the names results
//! have always used.
use pyo3::prelude::*;

use crate::arrays::{mat3, vec3};

/// An amount per result of a body, in the result's units: bounds on
/// ``|returned − exact|`` (``massprop.ErrorBounds``), or how far each result can move
/// with the coordinates uncertain by the precision they were stored with
/// (``massprop.InputSensitivity``).
#[pyclass(frozen, module = "massprop._core", name = "Uncertainty")]
pub(crate) struct Uncertainty {
    pub(crate) inner: massprop::body::uncertainty::Uncertainty,
}

#[pymethods]
impl Uncertainty {
    /// Volume, ``L³``.
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.volume
    }
    /// Mass, ``M`` (an input sensitivity is 0 when the mass was given).
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// (3,) float: each coordinate of the centre of mass, ``L``.
    #[getter]
    fn center_of_mass(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.center_of_mass)
    }
    /// (3, 3) float: each entry of the inertia tensor about the centre of mass, ``M·L²``.
    #[getter]
    fn inertia(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        mat3(py, &self.inner.inertia)
    }
    /// (3,) float: each principal moment, ascending as returned, ``M·L²``.
    #[getter]
    fn principal_moments(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.principal_moments)
    }
    /// (3,) float or None: the angle between each returned principal axis and the exact
    /// one, radians; ``inf`` where the moment is not separated from the others; None
    /// where it is not measured (the input sensitivity).
    #[getter]
    fn principal_axes(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        self.inner.principal_axes.map(|a| vec3(py, &a)).transpose()
    }
    /// The largest uncertainty of a coordinate the amounts answer, ``L`` (None for error
    /// bounds, which are about the vertices as given).
    #[getter]
    fn coordinate(&self) -> Option<f64> {
        self.inner.coordinate
    }
    /// How the coordinates were stored (``"float32"``, ``"float64"``, ``"text"``), or
    /// None for an uncertainty given as a number, and for error bounds.
    #[getter]
    fn storage(&self) -> Option<&'static str> {
        self.inner.storage.map(|s| s.name())
    }

    fn __repr__(&self) -> String {
        let b = &self.inner;
        let largest = |xs: &[f64]| xs.iter().fold(0.0f64, |m, x| m.max(*x));
        let common = format!(
            "volume={:.3e}, mass={:.3e}, center_of_mass={:.3e}, inertia={:.3e}, \
             principal_moments={:.3e}",
            b.volume,
            b.mass,
            largest(&b.center_of_mass),
            largest(&b.inertia.concat()),
            largest(&b.principal_moments),
        );
        match (b.coordinate, b.principal_axes) {
            (Some(c), _) => format!("InputSensitivity(coordinate={c:.3e}, {common})"),
            (None, axes) => format!(
                "ErrorBounds({common}, principal_axes={:.3e})",
                largest(&axes.unwrap_or_default())
            ),
        }
    }
}
