//! What the pictures, the report and the page draw, made by the core
//! (`massprop::mesh::display`, `massprop::record::overlay`): the display mesh and the
//! lines over it.
use massprop::body::primitives::{Match, Shape};
use massprop::mesh::MeshView;
use massprop::record::overlay;
use massprop::record::robot::Described;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::arrays::{py_result, with_arrays, Faces};
use crate::properties::MassProperties;

/// One line: (kind, (r, g, b), flat points).
type Line = (&'static str, [f64; 3], Vec<f64>);

/// `box`, `ellipsoid`, or `none` (no wireframe).
fn shape_of(name: &str) -> PyResult<Option<Shape>> {
    match name {
        "none" => Ok(None),
        other => py_result(Shape::parse(other)).map(Some),
    }
}

/// display_mesh(vertices, faces, limit) -> (positions (n, 3) float, indices (m, 3)
/// uint32, simplified): the mesh to draw with about ``limit`` faces at most.
#[pyfunction]
pub(crate) fn display_mesh<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    limit: usize,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>, bool)> {
    let shown = with_arrays!(py, vertices, faces, |v, f| {
        MeshView::new(v, f).map(|m| massprop::mesh::display::display_mesh(&m, limit))
    })?;
    let n = shown.positions.len() / 3;
    let m = shown.indices.len() / 3;
    let positions = PyArray1::from_vec(py, shown.positions)
        .reshape([n, 3])?
        .into_any();
    let indices = PyArray1::from_vec(py, shown.indices)
        .reshape([m, 3])?
        .into_any();
    Ok((positions, indices, shown.simplified))
}

/// overlays(props, shape, match) -> [(kind, (r, g, b), points)]: the principal axes'
/// arrows and the equivalent ``shape``'s wireframe ("box", "ellipsoid" or "none"),
/// mesh coordinates, flat ``x y z x y z`` pairs.
#[pyfunction]
pub(crate) fn overlays(
    props: PyRef<'_, MassProperties>,
    shape: &str,
    r#match: &str,
) -> PyResult<Vec<Line>> {
    let b = Described::of(&props.inner);
    let lines = overlay::overlays(&b, shape_of(shape)?, py_result(Match::parse(r#match))?);
    Ok(lines
        .into_iter()
        .map(|l| (l.kind, l.color, l.points))
        .collect())
}

/// arrow_tips(props) -> (3, 3) list: the tips of the principal-axis arrows (the centre
/// of mass plus 1.5 radii of gyration along each axis), mesh coordinates.
#[pyfunction]
pub(crate) fn arrow_tips(props: PyRef<'_, MassProperties>) -> [[f64; 3]; 3] {
    overlay::arrow_tips(&Described::of(&props.inner))
}

/// center_in_mesh(props) -> (x, y, z): the centre of mass in mesh coordinates.
#[pyfunction]
pub(crate) fn center_in_mesh(props: PyRef<'_, MassProperties>) -> [f64; 3] {
    overlay::center_in_mesh(&Described::of(&props.inner))
}

/// primitive_segments(props, shape, match) -> [((x, y, z), (x, y, z))]: the equivalent
/// primitive's edges or principal ellipses as segments, mesh coordinates.
#[pyfunction]
pub(crate) fn primitive_segments(
    props: PyRef<'_, MassProperties>,
    shape: &str,
    r#match: &str,
) -> PyResult<Vec<[[f64; 3]; 2]>> {
    let Some(shape) = shape_of(shape)? else {
        return Ok(Vec::new());
    };
    let b = Described::of(&props.inner);
    py_result(overlay::primitive_segments(
        &b,
        shape,
        py_result(Match::parse(r#match))?,
    ))
}

/// overlay_colors() -> (axes (3 × rgb), boundary rgb, primitive rgb): the colours the
/// overlays are drawn in.
#[pyfunction]
pub(crate) fn overlay_colors() -> ([[f64; 3]; 3], [f64; 3], [f64; 3]) {
    (
        overlay::AXIS_COLORS,
        overlay::BOUNDARY_COLOR,
        overlay::PRIMITIVE_COLOR,
    )
}
