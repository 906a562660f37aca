//! The batch record's flat columns, as the core lists and fills them
//! (`massprop::record::flat`).
use massprop::record::flat::{columns, fields};
use massprop::record::result::check_report;
use massprop::record::value::Value;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::moments::Moments;
use crate::properties::MassProperties;
use crate::report::CheckReport;

/// batch_columns(order=None) -> list of (name, type): every column of the batch record,
/// in order (types "str", "float", "int", "bool", "list"); with ``order``, the moment
/// columns ``m_p_q_r`` too.
#[pyfunction]
#[pyo3(signature = (order = None))]
pub(crate) fn batch_columns(order: Option<usize>) -> Vec<(String, &'static str)> {
    columns(order)
        .into_iter()
        .map(|c| (c.name, c.kind.name()))
        .collect()
}

/// batch_fields(props=None, report=None, moments=None) -> dict: the columns these give
/// (the properties' with their status and parts, the check's, the moments'), each read
/// from the core's records; the file's own columns are the runner's.
#[pyfunction]
#[pyo3(signature = (props = None, report = None, moments = None))]
pub(crate) fn batch_fields<'py>(
    py: Python<'py>,
    props: Option<PyRef<'_, MassProperties>>,
    report: Option<PyRef<'_, CheckReport>>,
    moments: Option<PyRef<'_, Moments>>,
) -> PyResult<Bound<'py, PyDict>> {
    let order = moments.as_ref().map(|m| m.inner.order());
    let properties = props.as_ref().map(|p| p.record());
    let check = report.as_ref().map(|r| check_report(&r.inner));
    let row = fields(
        &columns(order),
        properties.as_ref(),
        check.as_ref(),
        moments.as_ref().map(|m| &m.inner),
    );
    crate::values::record(py, &Value::Map(row))
}
