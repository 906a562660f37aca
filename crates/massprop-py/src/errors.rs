//! Each core error as its own Python exception. The message is rendered here, at the
//! edge, from the error's data: this is where a remedy gets its spelling in the Python
//! API and the command line (`close_holes / --close-holes`), so the core names no flag.
//! A refusal of a surface carries its check as `.report` and the remedies as
//! `.remedies` (names: `per_part`, `close_holes`, `shell`, `hull`).
use massprop::{Error, Remedy};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::report::CheckReport;

pyo3::create_exception!(
    massprop._core,
    MassPropError,
    PyValueError,
    "Base of every massprop error (bad density, unit, mode or option)."
);
pyo3::create_exception!(
    massprop._core,
    MeshError,
    MassPropError,
    "Bad mesh arrays, or a surface that does not bound a solid (see .report, .remedies)."
);
pyo3::create_exception!(
    massprop._core,
    MeshFormatError,
    MassPropError,
    "An unreadable mesh file."
);

/// How the Python API and the command line ask for each remedy.
fn spelling(r: Remedy) -> Option<String> {
    let s = match r {
        Remedy::PerPart => "--per-part",
        Remedy::CloseHoles => "close_holes / --close-holes",
        Remedy::Shell => "mode shell / --mode shell",
        Remedy::Hull => "hull / --hull",
        Remedy::DeclareUnit => "unit='mm' / --unit mm",
        Remedy::WeldTolerance => "weld_tolerance=D / --weld-tolerance D",
        _ => return None,
    };
    Some(s.to_string())
}

/// The Python exception of a core error, with `.report` and `.remedies` on every
/// `MeshError` (None and [] when the error is not about the surface).
pub(crate) fn to_py(e: Error) -> PyErr {
    let message = e.message_with(&spelling);
    match e {
        Error::NotASolid {
            report, remedies, ..
        } => with_report(message, *report, &remedies),
        Error::Undefined { report, .. } => with_report(message, *report, &[]),
        Error::InvalidMesh(_) | Error::Topology(_) => mesh_error(message),
        Error::Format { .. } => MeshFormatError::new_err(message),
        Error::Io {
            not_found: true,
            path,
            reason,
        } => PyFileNotFoundError::new_err((2, reason, path)),
        Error::Io { .. } => PyOSError::new_err(message),
        // as Python refuses a keyword a function does not take
        Error::UnknownOption { key, .. } => {
            PyTypeError::new_err(format!("unexpected keyword argument '{key}'"))
        }
        _ => MassPropError::new_err(message),
    }
}

/// A `MeshError` about a checked surface: `.report` and `.remedies` set.
fn with_report(message: String, report: massprop::CheckReport, remedies: &[Remedy]) -> PyErr {
    mesh_error_with(message, Some(report), remedies)
}

/// A `MeshError` about the arrays or the geometry: no report, no remedies.
pub(crate) fn mesh_error(message: impl Into<String>) -> PyErr {
    mesh_error_with(message.into(), None, &[])
}

/// A `MeshError` with its `.report` (None when the surface was not checked) and
/// `.remedies` (their names).
fn mesh_error_with(
    message: String,
    report: Option<massprop::CheckReport>,
    remedies: &[Remedy],
) -> PyErr {
    Python::attach(|py| {
        let err = MeshError::new_err(message);
        let names: Vec<&str> = remedies.iter().map(|r| r.name()).collect();
        let attach = || -> PyResult<()> {
            let v = err.value(py);
            let report = report
                .map(|r| Py::new(py, CheckReport::from(r)))
                .transpose()?;
            v.setattr("report", report)?;
            v.setattr("remedies", names)
        };
        match attach() {
            Ok(()) => err,
            Err(other) => other,
        }
    })
}

/// The `MassPropError` of a bad argument.
pub(crate) fn bad_argument(message: impl Into<String>) -> PyErr {
    MassPropError::new_err(message.into())
}
