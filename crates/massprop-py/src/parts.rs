//! An assembly's parts as Python values: one tuple per part, which the package turns
//! into `massprop.PartProperties` (their dicts are the core's record, in `to_dict`).
use massprop::body::parts::PartProperties;
use massprop::body::request::compute_parts;
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{with_arrays, Faces};
use crate::counters::crossing;
use crate::properties::MassProperties;

/// (name, faces, closed, bounds_min, bounds_max, material, properties | None,
/// error | None, overlaps, record): the record is the core's JSON-ready dict of the part
/// (`massprop::record::result::part`), which its `to_dict` returns.
pub(crate) type PartRow = (
    String,
    usize,
    bool,
    [f64; 3],
    [f64; 3],
    Option<String>,
    Option<Py<PyAny>>,
    Option<String>,
    Vec<usize>,
    Py<PyDict>,
);

/// One row per part; each part's properties a `MassProperties` of its own.
pub(crate) fn rows(py: Python<'_>, parts: &[PartProperties]) -> PyResult<Vec<PartRow>> {
    parts
        .iter()
        .map(|p| {
            let (props, error) = match &p.properties {
                Ok(q) => (Some(MassProperties::new_object(py, q.clone(), None)?), None),
                Err(e) => (None, Some(e.clone())),
            };
            Ok((
                p.name.clone(),
                p.faces,
                p.closed,
                p.bounds.0,
                p.bounds.1,
                p.material.clone(),
                props,
                error,
                p.overlaps.clone(),
                crate::values::record(py, &massprop::record::result::part(p))?.unbind(),
            ))
        })
        .collect()
}

/// parts(vertices, faces, **request) -> [PartRow]: each part of the mesh on its own,
/// also when the whole has no answer.
#[pyfunction]
#[pyo3(signature = (vertices, faces, **request))]
pub(crate) fn parts<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    request: Option<&Bound<'py, PyDict>>,
) -> PyResult<Vec<PartRow>> {
    crossing();
    let req = crate::request::request_from(request)?;
    let out = with_arrays!(py, vertices, faces, |v, f| {
        crate::counters::validated();
        compute_parts(v, f, &req)
    })?;
    rows(py, &out)
}
