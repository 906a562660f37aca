//! The one entry point every API function and command calls (`compute`), the request's
//! keywords parsed once for it and for `validate_request`.
use massprop::body::request::{compute_arrays, Request};
use massprop::record::request::{options, options_spelled, Spelling, KEYS};
use massprop::record::value::Value;
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{py_result, with_arrays, Faces};
use crate::counters::crossing;
use crate::moments::Moments;
use crate::properties::MassProperties;
use crate::report::CheckReport;
use crate::values::from_py;

/// The request a call's keywords give (see ``massprop.mass_properties``), parsed by
/// the core's one schema (`massprop::record::request`): one parser for `compute`,
/// `compute_file`, `parts` and `validate_request`, and for the JavaScript package.
pub(crate) fn request_from(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Request> {
    py_result(options(&entries(kwargs)?, Spelling::Python).map(|o| o.request))
}

/// The keywords as the core's values.
fn entries(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, Value)>> {
    kwargs
        .into_iter()
        .flat_map(|d| d.iter())
        .map(|(key, v)| Ok((key.extract::<String>()?, from_py(&v)?)))
        .collect()
}

/// request_keys() -> [dict]: every key a request takes (``python``, ``javascript``:
/// its name in each, or None; ``python_type``, ``javascript_type``; ``doc``), as the
/// core defines them, for the tests that hold the stubs to them.
#[pyfunction]
pub(crate) fn request_keys(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    KEYS.iter()
        .map(|k| {
            let d = PyDict::new(py);
            d.set_item("python", k.python)?;
            d.set_item("javascript", k.javascript)?;
            d.set_item("python_type", k.python_type)?;
            d.set_item("javascript_type", k.javascript_type)?;
            d.set_item("doc", k.doc)?;
            Ok(d)
        })
        .collect()
}

/// What `compute` and `compute_file` return: (MassProperties | None, Moments | None,
/// CheckReport | None, warnings).
type Computed = (
    Option<Py<PyAny>>,
    Option<Moments>,
    Option<Py<CheckReport>>,
    Vec<String>,
);

/// compute(vertices, faces, **request) -> (MassProperties | None, Moments | None,
/// CheckReport | None, warnings): the one call behind every API function.
#[pyfunction]
#[pyo3(signature = (vertices, faces, **request))]
pub(crate) fn compute<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    request: Option<&Bound<'py, PyDict>>,
) -> PyResult<Computed> {
    crossing();
    let req = request_from(request)?;
    let out = with_arrays!(py, vertices, faces, |v, f| {
        crate::counters::validated();
        compute_arrays(v, f, &req)
    })?;
    computed(py, out)
}

/// compute_file(path, **request) -> as `compute`, of the mesh in a file, read by the
/// core so that no array crosses to Python (the command line prints numbers without
/// numpy); the file's parts and declared unit stand in for the request's.
#[pyfunction]
#[pyo3(signature = (path, **request))]
pub(crate) fn compute_file<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    request: Option<&Bound<'py, PyDict>>,
) -> PyResult<Computed> {
    crossing();
    let req = request_from(request)?;
    let out = py
        .detach(|| {
            crate::counters::validated();
            massprop::io::compute_file(&path, &req)
        })
        .map_err(crate::errors::to_py)?;
    computed(py, out)
}

/// The Python values of an outcome.
fn computed(py: Python<'_>, out: massprop::Outcome) -> PyResult<Computed> {
    let report = out
        .report
        .map(|r| Py::new(py, CheckReport::from(r)))
        .transpose()?;
    let props = out
        .properties
        .map(|p| MassProperties::new_object(py, p, report.as_ref().map(|r| r.clone_ref(py))))
        .transpose()?;
    let moments = out.moments.map(Moments::from);
    Ok((props, moments, report, out.warnings))
}

/// validate_request(spelling="python", **request): raises for a value `compute` would
/// refuse (a material without a unit passes: the file may declare one); the messages
/// name the keys as Python spells them, or with ``spelling="cli"`` as the command line's
/// flags.
#[pyfunction]
#[pyo3(signature = (spelling = "python", **request))]
pub(crate) fn validate_request(
    spelling: &str,
    request: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    crossing();
    let messages = match spelling {
        "cli" => Spelling::CommandLine,
        _ => Spelling::Python,
    };
    let entries = entries(request)?;
    let parsed = py_result(options_spelled(&entries, Spelling::Python, messages))?;
    py_result(parsed.request.validate())
}
