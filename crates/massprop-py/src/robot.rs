//! Robot descriptions and numbers as text, written by the core
//! (`massprop::record::robot`), so the Python package, its command line and the
//! JavaScript page write the same bytes.
use massprop::record::robot::{self, Collision, Described, Document, Format, Frame};
use pyo3::prelude::*;

use crate::arrays::py_result;
use crate::properties::MassProperties;

/// robot_document(props, format, *, frame="mesh", full=False, collision="mesh",
/// name="part", mesh_file=None) -> str: the inertial element (with its notes), or with
/// ``full`` the one-link file referring to ``mesh_file`` as written.
#[pyfunction]
#[pyo3(signature = (props, format, *, frame = "mesh", full = false, collision = "mesh", name = "part", mesh_file = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn robot_document(
    props: PyRef<'_, MassProperties>,
    format: &str,
    frame: &str,
    full: bool,
    collision: &str,
    name: &str,
    mesh_file: Option<String>,
) -> PyResult<String> {
    let d = Document {
        format: Some(py_result(Format::parse(format))?),
        frame: py_result(Frame::parse(frame))?,
        full,
        collision: py_result(Collision::parse(collision))?,
        name: name.to_string(),
        mesh_file,
    };
    py_result(robot::document(&Described::of(&props.inner), &d))
}

/// inertial_element(format, mass, com, inertia, rpy, indent="") -> str: the
/// ``<inertial>`` of these numbers (``inertia`` in the axes ``rpy`` turns the link frame
/// to, about the centre of mass ``com``; MJCF ignores ``rpy``).
#[pyfunction]
#[pyo3(signature = (format, mass, com, inertia, rpy, indent = ""))]
pub(crate) fn inertial_element(
    format: &str,
    mass: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
    rpy: [f64; 3],
    indent: &str,
) -> PyResult<String> {
    let format = py_result(Format::parse(format))?;
    Ok(robot::element(format, mass, com, &inertia, rpy, indent))
}

/// format_exact(x) -> str: the shortest text that reads back as ``x`` (Python's
/// ``repr`` layout, no ``-0``), as every robot description writes numbers.
#[pyfunction]
pub(crate) fn format_exact(x: f64) -> String {
    massprop::numeric::decimal::exact(x)
}

/// simulator_meshes() -> {format: (extension, ...)}: the mesh files each format's
/// simulators load.
#[pyfunction]
pub(crate) fn simulator_meshes() -> Vec<(&'static str, Vec<&'static str>)> {
    Format::ALL
        .iter()
        .map(|f| (f.name(), f.mesh_extensions().to_vec()))
        .collect()
}
