//! The answers: the core's records (`massprop::record::result`, the keys of the Python
//! package's `to_dict`) as JSON, numbers written to round-trip exactly (so JavaScript
//! reads the same doubles); errors as values with the kind of their exception.
use massprop::body::request::Outcome;
use massprop::record::result;
use massprop::record::value::Value;
use massprop::{Error, Remedy};

/// A remedy as the JavaScript options spell it.
fn spelling(r: Remedy) -> Option<String> {
    let s = match r {
        Remedy::PerPart => "perPart: true",
        Remedy::CloseHoles => "closeHoles: true",
        Remedy::Shell => "mode: 'shell'",
        Remedy::Hull => "hull: true",
        Remedy::DeclareUnit => "unit: 'mm'",
        Remedy::WeldTolerance => "weldTolerance: D",
        _ => return None,
    };
    Some(s.to_string())
}

/// The error's kind (as the Python exceptions are named) and message, and the check of
/// the input surface when the refusal made one.
pub(crate) fn error(e: &Error) -> Value {
    let mut d = Value::map([
        ("kind", result::error_kind(e).into()),
        ("message", e.message_with(&spelling).into()),
    ]);
    // the check of the surface as given, which a refusal already made
    if let Error::NotASolid {
        report,
        after: None,
        ..
    }
    | Error::Undefined { report, .. } = e
    {
        d.set("report", result::check_report(report));
    }
    d
}

/// The outcome: the properties, the check report when there is one, the warnings.
pub(crate) fn outcome(out: &Outcome, with_check: bool) -> Value {
    let check = out.report.as_ref().filter(|_| with_check);
    Value::map([
        (
            "properties",
            out.properties
                .as_ref()
                .map_or(Value::Null, |p| result::properties(p, None)),
        ),
        ("check", check.map_or(Value::Null, result::check_report)),
        ("warnings", out.warnings.clone().into()),
    ])
}

/// The equivalent primitive's record, or `{"error": ...}` when the body has none.
pub(crate) fn primitive(
    p: &massprop::MassProperties,
    shape: massprop::Shape,
    m: massprop::Match,
) -> Value {
    result::primitive(p, shape, m).unwrap_or_else(|e| Value::map([("error", error(&e))]))
}

/// A JSON value as the core's value: integers stay whole numbers.
pub(crate) fn from_json(v: serde_json::Value) -> Value {
    match v {
        serde_json::Value::Null => Value::Null,
        serde_json::Value::Bool(b) => Value::Bool(b),
        serde_json::Value::Number(n) => match n.as_i64() {
            Some(i) => Value::Int(i),
            None => Value::Number(n.as_f64().unwrap_or(f64::NAN)),
        },
        serde_json::Value::String(s) => Value::Text(s),
        serde_json::Value::Array(items) => Value::List(items.into_iter().map(from_json).collect()),
        serde_json::Value::Object(map) => {
            Value::Map(map.into_iter().map(|(k, v)| (k, from_json(v))).collect())
        }
    }
}
