//! Surface queries that are not mass properties: validation, body labels, boundary
//! edges and the convex hull.
use massprop::surface::{hull, orient, topology};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::arrays::{mesh_arrays, on_view, on_welded_view, with_arrays, Faces};
use crate::counters::crossing;

/// validate(vertices, faces): raises MeshError for an index out of range or a
/// non-finite coordinate.
#[pyfunction]
pub(crate) fn validate<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
) -> PyResult<()> {
    crossing();
    with_arrays!(py, vertices, faces, |v, f| on_view(v, f, |_| Ok(())))
}

/// body_labels(vertices, faces, weld_tolerance) -> (labels (m,) uint32, count): each
/// face's solid body (a connected component with the cavities inside it).
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
pub(crate) fn body_labels<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<(Bound<'py, PyAny>, usize)> {
    crossing();
    let (labels, n) = with_arrays!(py, vertices, faces, |v, f| {
        on_welded_view(v, f, weld_tolerance, orient::body_labels)
    })?;
    Ok((PyArray1::from_vec(py, labels).into_any(), n))
}

/// boundary_edges(vertices, faces, weld_tolerance) -> (k, 2) uint32: the edges with one
/// face, as their face runs them.
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
pub(crate) fn boundary_edges<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<Bound<'py, PyAny>> {
    crossing();
    let e = with_arrays!(py, vertices, faces, |v, f| {
        on_welded_view(v, f, weld_tolerance, topology::boundary_edges)
    })?;
    let n = e.len();
    Ok(PyArray1::from_vec(py, e.into_iter().flatten().collect())
        .reshape([n, 2])?
        .into_any())
}

/// convex_hull(vertices, faces) -> (vertices (k, 3), faces (h, 3) uint32): the convex
/// hull of the vertices the faces use, closed and outward.
#[pyfunction]
pub(crate) fn convex_hull<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    crossing();
    let h = with_arrays!(py, vertices, faces, |v, f| on_view(v, f, hull::convex_hull))?;
    mesh_arrays(py, h)
}
