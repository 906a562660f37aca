//! The equivalent box and ellipsoid as a frozen Python value.
use massprop::{EquivalentPrimitive as Fit, Match, Shape};
use pyo3::prelude::*;

use crate::arrays::{mat3, mesh_arrays, py_result, vec3};
use crate::counters::crossing;
use crate::properties::MassProperties;

/// The box (full edges) or ellipsoid (semi-axes) with a body's principal moments,
/// centred at its centre of mass along its principal axes.
#[pyclass(frozen, module = "massprop._core", name = "EquivalentPrimitive")]
pub(crate) struct EquivalentPrimitive {
    fit: Fit,
    mesh: (Py<PyAny>, Py<PyAny>),
}

#[pymethods]
impl EquivalentPrimitive {
    /// ``"box"`` or ``"ellipsoid"``.
    #[getter]
    fn shape(&self) -> &'static str {
        self.fit.shape.name()
    }
    /// ``"density"`` or ``"mass"``: what it shares with the body.
    #[getter]
    fn r#match(&self) -> &'static str {
        self.fit.matched.name()
    }
    /// (3,) float: mesh frame, ``L``.
    #[getter]
    fn center(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.fit.center)
    }
    /// (3, 3) float: columns are the primitive's axes; det +1.
    #[getter]
    fn rotation(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        mat3(py, &self.fit.rotation)
    }
    /// (3,) float: full edges (box) or semi-axes (ellipsoid), descending, ``L``.
    #[getter]
    fn dims(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        vec3(py, &self.fit.dims)
    }
    /// The primitive's mass, ``M``.
    #[getter]
    fn mass(&self) -> f64 {
        self.fit.mass
    }
    /// (3, 3) float: about its centre, mesh axes, ``M·L²``.
    #[getter]
    fn inertia(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        mat3(py, &self.fit.inertia)
    }
    /// ((n, 3) float64, (m, 3) uint32): the primitive as a closed mesh, placed.
    #[getter]
    fn mesh(&self, py: Python<'_>) -> (Py<PyAny>, Py<PyAny>) {
        (self.mesh.0.clone_ref(py), self.mesh.1.clone_ref(py))
    }
}

/// equivalent_primitive(props, shape, match, segments) -> EquivalentPrimitive.
#[pyfunction]
pub(crate) fn equivalent_primitive(
    py: Python<'_>,
    props: PyRef<'_, MassProperties>,
    shape: &str,
    matched: &str,
    segments: usize,
) -> PyResult<EquivalentPrimitive> {
    crossing();
    let shape = py_result(Shape::parse(shape))?;
    let matched = py_result(Match::parse(matched))?;
    let fit = py_result(Fit::fit(&props.inner, shape, matched))?;
    let (v, f) = mesh_arrays(py, fit.to_mesh(segments))?;
    Ok(EquivalentPrimitive {
        fit,
        mesh: (v.unbind(), f.unbind()),
    })
}
