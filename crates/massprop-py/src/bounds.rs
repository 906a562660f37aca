//! Certified error bounds as a frozen Python value around the core's.
use pyo3::prelude::*;

use crate::arrays::{mat3, vec3};

/// Bounds on ``|returned − exact|`` for each result of a solid, in the result's units
/// (see ``massprop.ErrorBounds``).
#[pyclass(frozen, module = "massprop._core", name = "ErrorBounds")]
pub(crate) struct ErrorBounds {
    pub(crate) inner: massprop::ErrorBounds,
}

#[pymethods]
impl ErrorBounds {
    /// Volume, ``L³``.
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.volume
    }
    /// Mass, ``M``.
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
    /// (3,) float: the angle between each returned principal axis and the exact one,
    /// radians; ``inf`` where the moment is not separated from the others.
    #[getter]
    fn principal_axes(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.principal_axes)
    }

    fn __repr__(&self) -> String {
        let b = &self.inner;
        format!(
            "ErrorBounds(volume={:.3e}, mass={:.3e}, center_of_mass={:.3e}, inertia={:.3e}, \
             principal_moments={:.3e}, principal_axes={:.3e})",
            b.volume,
            b.mass,
            b.center_of_mass.iter().fold(0.0f64, |m, x| m.max(*x)),
            b.inertia.iter().flatten().fold(0.0f64, |m, x| m.max(*x)),
            b.principal_moments.iter().fold(0.0f64, |m, x| m.max(*x)),
            b.principal_axes.iter().fold(0.0f64, |m, x| m.max(*x)),
        )
    }
}

/// How far each result can move when every coordinate is uncertain by the precision the
/// file stored it with (see ``massprop.InputSensitivity``).
#[pyclass(frozen, module = "massprop._core", name = "InputSensitivity")]
pub(crate) struct InputSensitivity {
    pub(crate) inner: massprop::body::sensitivity::InputSensitivity,
}

#[pymethods]
impl InputSensitivity {
    /// Volume, ``L³``.
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.volume
    }
    /// Mass, ``M`` (0 when the mass was given).
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// (3,) float: each coordinate of the centre of mass, ``L``.
    #[getter]
    fn center_of_mass(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.center_of_mass)
    }
    /// (3, 3) float: each entry of the inertia tensor, ``M·L²``.
    #[getter]
    fn inertia(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        mat3(py, &self.inner.inertia)
    }
    /// (3,) float: each principal moment, ``M·L²``.
    #[getter]
    fn principal_moments(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.inner.principal_moments)
    }
    /// The largest uncertainty of a coordinate, ``L``.
    #[getter]
    fn coordinate(&self) -> f64 {
        self.inner.coordinate
    }
    /// How the coordinates were stored (``"float32"``, ``"float64"``, ``"text"``), or
    /// None for an uncertainty given as a number.
    #[getter]
    fn storage(&self) -> Option<&'static str> {
        self.inner.storage.map(|s| s.name())
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!(
            "InputSensitivity(coordinate={:.3e}, volume={:.3e}, mass={:.3e}, \
             center_of_mass={:.3e}, inertia={:.3e})",
            s.coordinate,
            s.volume,
            s.mass,
            s.center_of_mass.iter().fold(0.0f64, |m, x| m.max(*x)),
            s.inertia.iter().flatten().fold(0.0f64, |m, x| m.max(*x)),
        )
    }
}
