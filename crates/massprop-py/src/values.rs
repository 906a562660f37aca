//! The core's value trees (`massprop::record::value::Value`) as Python objects and back:
//! a dict, a list, a float, an int, a bool, text or None. Keys and shapes are the core's
//! (`massprop::record`); nothing here knows a key.
use massprop::record::value::Value;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};

use crate::errors::bad_argument;

/// The value of a Python object: a bool, an int, a float (numpy's too), text, None, a
/// mapping, a sequence, or a `Part` (as `[name, start, end]`).
pub(crate) fn from_py(ob: &Bound<'_, PyAny>) -> PyResult<Value> {
    if ob.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = ob.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if ob.is_instance_of::<PyInt>() {
        return match ob.extract::<i64>() {
            Ok(n) => Ok(Value::Int(n)),
            Err(_) => Ok(Value::Number(ob.extract::<f64>()?)),
        };
    }
    if let Ok(s) = ob.cast::<PyString>() {
        return Ok(Value::Text(s.extract::<String>()?));
    }
    if ob.is_instance_of::<PyFloat>() {
        return Ok(Value::Number(ob.extract::<f64>()?));
    }
    if let Ok(p) = ob.cast::<crate::part::Part>() {
        let p = p.get();
        return Ok(Value::List(vec![
            Value::Text(p.name.clone()),
            Value::from(p.start),
            Value::from(p.end),
        ]));
    }
    if let Ok(d) = ob.cast::<PyDict>() {
        let mut entries = Vec::with_capacity(d.len());
        for (k, v) in d.iter() {
            let key: String = k
                .extract()
                .map_err(|_| bad_argument(format!("a mapping's keys must be text, got {k}")))?;
            entries.push((key, from_py(&v)?));
        }
        return Ok(Value::Map(entries));
    }
    if let Ok(n) = ob.extract::<i64>() {
        // a whole number of another type (numpy.int64: it has __index__)
        return Ok(Value::Int(n));
    }
    if let Ok(x) = ob.extract::<f64>() {
        // a real number of another type (numpy.float32)
        return Ok(Value::Number(x));
    }
    if let Ok(items) = ob.try_iter() {
        return items
            .map(|item| from_py(&item?))
            .collect::<PyResult<Vec<_>>>()
            .map(Value::List);
    }
    Err(bad_argument(format!(
        "{} is not a number, text, bool, list or mapping",
        ob.repr().map(|r| r.to_string()).unwrap_or_default()
    )))
}

/// The Python object of a value: dicts, lists, floats, ints, bools, text and None.
pub(crate) fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Int(n) => n.into_pyobject(py)?.into_any(),
        Value::Number(x) => PyFloat::new(py, *x).into_any(),
        Value::Text(s) => PyString::new(py, s).into_any(),
        Value::List(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Map(entries) => to_dict(py, entries)?.into_any(),
    })
}

/// The dict of a map's entries.
pub(crate) fn to_dict<'py>(
    py: Python<'py>,
    entries: &[(String, Value)],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in entries {
        d.set_item(k, to_py(py, v)?)?;
    }
    Ok(d)
}

/// The dict of a record (a map; another value is a bug of the core).
pub(crate) fn record<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyDict>> {
    match v {
        Value::Map(entries) => to_dict(py, entries),
        other => Err(bad_argument(format!("not a record: {}", other.to_json()))),
    }
}
