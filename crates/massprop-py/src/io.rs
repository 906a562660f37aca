//! Mesh files in and out: the core's readers and writers, the GIL released while they
//! run.
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::arrays::{mesh_arrays, on_view, with_arrays, Faces};
use crate::counters::crossing;
use crate::errors::to_py;
use crate::part::Part;

/// What a reader returns: vertices (n, 3) float64, faces (m, 3) uint32, the parts,
/// the declared unit's symbol or None, how the coordinates were stored (`float32`,
/// `float64`, `text`).
type Loaded<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Vec<Part>,
    Option<&'static str>,
    Option<&'static str>,
);

fn loaded(py: Python<'_>, mesh: massprop::Mesh) -> PyResult<Loaded<'_>> {
    let parts = mesh.parts.iter().map(Part::from).collect();
    let unit = mesh.unit.map(|u| u.symbol());
    let storage = mesh.storage.map(|s| s.name());
    let (v, f) = mesh_arrays(py, mesh)?;
    Ok((v, f, parts, unit, storage))
}

/// load(path) -> (vertices, faces, parts, unit, storage): reads a mesh file.
#[pyfunction]
pub(crate) fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Loaded<'_>> {
    crossing();
    // a PathBuf takes any file name Python has, UTF-8 or not (surrogate escapes)
    let mesh = py.detach(|| massprop::io::load(&path)).map_err(to_py)?;
    loaded(py, mesh)
}

/// parse(name, data) -> as `load`, from the bytes of a file called `name`.
#[pyfunction]
pub(crate) fn parse<'py>(py: Python<'py>, name: &str, data: &[u8]) -> PyResult<Loaded<'py>> {
    crossing();
    let mesh = py
        .detach(|| massprop::io::parse(name, data))
        .map_err(to_py)?;
    loaded(py, mesh)
}

/// encode(vertices, faces, path) -> bytes: the mesh in the format `path`'s extension
/// names (see `writable_extensions`).
#[pyfunction]
pub(crate) fn encode<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    path: &str,
) -> PyResult<Bound<'py, PyBytes>> {
    crossing();
    let bytes = with_arrays!(py, vertices, faces, |v, f| {
        on_view(v, f, |view| massprop::io::encode(&view.to_mesh(), path))
    })?;
    Ok(PyBytes::new(py, &bytes))
}

/// The extensions `load` reads.
#[pyfunction]
pub(crate) fn supported_extensions() -> Vec<&'static str> {
    massprop::io::supported_extensions()
}

/// The extensions `encode` writes.
#[pyfunction]
pub(crate) fn writable_extensions() -> Vec<&'static str> {
    massprop::io::writable_extensions()
}

/// Refuses `bytes` of memory past the budget (`MASSPROP_MAX_MEMORY`) with the core's
/// message, `what` naming what needs them: for readers outside the core (STEP).
#[pyfunction]
pub(crate) fn reserve_memory(bytes: u64, what: String) -> PyResult<()> {
    massprop::mesh::budget::reserve(bytes, || what).map_err(crate::errors::MeshFormatError::new_err)
}
