//! A plain tree of values (a request as a front end gives it, a result as it is
//! written): what a Python dict, a JavaScript object and a JSON document all are, so
//! that the keys and shapes of a record are written once, here, and every binding only
//! translates the tree.
//!
//! ```
//! use massprop::record::value::Value;
//! let v = Value::map([("mass", Value::from(2.5)), ("bounds", Value::from(None::<f64>))]);
//! assert_eq!(v.to_json(), r#"{"mass":2.5,"bounds":null}"#);
//! assert_eq!(v.get("mass").and_then(Value::as_f64), Some(2.5));
//! ```
use std::fmt::Write;

/// One value of a record.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Nothing (`None`, `null`, JSON `null`).
    Null,
    /// True or false.
    Bool(bool),
    /// A whole number (a count, an index, an order).
    Int(i64),
    /// A real number; not finite ones are written to JSON as `null` (JSON has none).
    Number(f64),
    /// Text.
    Text(String),
    /// A sequence (a vector is a list of three numbers, a matrix a list of rows).
    List(Vec<Value>),
    /// Named entries in their order: a record's fields, or a mapping of names (part
    /// names to densities) to values.
    Map(Vec<(String, Value)>),
}

impl Value {
    /// A map of `(key, value)` entries, in their order.
    pub fn map<K: Into<String>>(entries: impl IntoIterator<Item = (K, Value)>) -> Value {
        Value::Map(entries.into_iter().map(|(k, v)| (k.into(), v)).collect())
    }

    /// The value of `key` in a map (`None` for another kind of value).
    pub fn get(&self, key: &str) -> Option<&Value> {
        match self {
            Value::Map(entries) => entries.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    /// Sets `key` in a map, in place when it is there, else at the end (no-op on
    /// another kind of value).
    pub fn set(&mut self, key: &str, value: Value) {
        if let Value::Map(entries) = self {
            match entries.iter_mut().find(|(k, _)| k == key) {
                Some(entry) => entry.1 = value,
                None => entries.push((key.to_string(), value)),
            }
        }
    }

    /// The number, of a number or a whole number.
    pub fn as_f64(&self) -> Option<f64> {
        match *self {
            Value::Number(x) => Some(x),
            Value::Int(n) => Some(n as f64),
            _ => None,
        }
    }

    /// The text, of text.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Text(s) => Some(s),
            _ => None,
        }
    }

    /// The value as JSON: numbers shortest and exact (they read back as the same
    /// doubles), text escaped, not finite numbers as `null`.
    pub fn to_json(&self) -> String {
        let mut out = String::new();
        self.write_json(&mut out);
        out
    }

    fn write_json(&self, out: &mut String) {
        match self {
            Value::Null => out.push_str("null"),
            Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
            Value::Int(n) => {
                let _ = write!(out, "{n}");
            }
            Value::Number(x) => write_number(*x, out),
            Value::Text(s) => write_text(s, out),
            Value::List(items) => {
                out.push('[');
                for (i, v) in items.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    v.write_json(out);
                }
                out.push(']');
            }
            Value::Map(entries) => {
                out.push('{');
                for (i, (k, v)) in entries.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    write_text(k, out);
                    out.push(':');
                    v.write_json(out);
                }
                out.push('}');
            }
        }
    }
}

/// A double as JSON: Rust's shortest representation that reads back exactly; `1e-7`
/// rather than `0.0000001`, and integral values as `2.0` (JSON reads both alike).
fn write_number(x: f64, out: &mut String) {
    if x.is_finite() {
        let _ = write!(out, "{x:?}");
    } else {
        out.push_str("null");
    }
}

fn write_text(s: &str, out: &mut String) {
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

impl From<bool> for Value {
    fn from(b: bool) -> Value {
        Value::Bool(b)
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Value {
        Value::Number(x)
    }
}

impl From<usize> for Value {
    fn from(n: usize) -> Value {
        Value::Int(n as i64)
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Value {
        Value::Text(s.to_string())
    }
}

impl From<String> for Value {
    fn from(s: String) -> Value {
        Value::Text(s)
    }
}

impl<T: Into<Value>> From<Option<T>> for Value {
    fn from(v: Option<T>) -> Value {
        v.map_or(Value::Null, Into::into)
    }
}

impl<T: Into<Value>> From<Vec<T>> for Value {
    fn from(items: Vec<T>) -> Value {
        Value::List(items.into_iter().map(Into::into).collect())
    }
}

impl<T: Into<Value>, const N: usize> From<[T; N]> for Value {
    fn from(items: [T; N]) -> Value {
        Value::List(items.into_iter().map(Into::into).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_as_the_same_doubles() {
        for x in [
            0.1,
            1.0 / 3.0,
            1e-300,
            6.02214076e23,
            -0.0,
            2.0,
            f64::MIN_POSITIVE,
        ] {
            let json = Value::from(x).to_json();
            assert_eq!(
                json.parse::<f64>().unwrap().to_bits(),
                x.to_bits(),
                "{json}"
            );
        }
        assert_eq!(Value::from(f64::INFINITY).to_json(), "null");
        assert_eq!(Value::from(f64::NAN).to_json(), "null");
    }

    #[test]
    fn text_is_escaped() {
        let v = Value::from("a \"b\"\\\n\u{1}é");
        assert_eq!(v.to_json(), r#""a \"b\"\\\n\u0001é""#);
    }

    #[test]
    fn set_replaces_in_place_and_appends() {
        let mut v = Value::map([("a", Value::Int(1)), ("b", Value::Int(2))]);
        v.set("a", Value::Int(3));
        v.set("c", Value::Null);
        assert_eq!(v.to_json(), r#"{"a":3,"b":2,"c":null}"#);
    }
}
