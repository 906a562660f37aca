//! The massprop core as WebAssembly, behind a plain C ABI: no generated glue, one
//! small hand-written loader (`web/massprop.mjs`), the same code and so the same bits
//! as the Python package (the reduction order is fixed; one thread gives the bits of
//! any number).
//!
//! Protocol: the caller copies its inputs into memory from [`massprop_alloc`], calls an
//! entry point with (pointer, length) pairs, and reads the answer, JSON in UTF-8, from
//! [`massprop_result_ptr`] / [`massprop_result_len`]. The answer is
//! `{"ok": {...}}` or `{"error": {"kind": ..., "message": ...}}`: errors are values, never
//! traps, so a broken file cannot bring the module down.
//!
//! Options (JSON): the JavaScript spelling of the core's request keys
//! (`massprop::record::request::KEYS`: `unit`, `density`, `material`, `mass`, `mode`,
//! `weldTolerance`, `perPart`, ...); `primitives` (`"density"` or `"mass"`): the answer
//! also carries the equivalent box and ellipsoid fitted with that match; `perPart`:
//! each part's properties too (`parts`), also beside the error when the whole has none.
#![warn(missing_docs)]
use std::cell::RefCell;

use massprop::body::request::{compute_loaded, compute_loaded_parts, Request};
use massprop::record::{self, request::Spelling, result, robot, value::Value};
use massprop::Error;
use massprop::{Match, Shape};

mod answer;

thread_local! {
    static RESULT: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

/// `len` bytes the caller may write its inputs into (free them with [`massprop_free`]).
#[no_mangle]
pub extern "C" fn massprop_alloc(len: usize) -> *mut u8 {
    let mut v = Vec::<u8>::with_capacity(len.max(1));
    let p = v.as_mut_ptr();
    std::mem::forget(v);
    p
}

/// Frees what [`massprop_alloc`] gave.
///
/// # Safety
/// `ptr` and `len` must be those of one earlier [`massprop_alloc`], freed once.
#[no_mangle]
pub unsafe extern "C" fn massprop_free(ptr: *mut u8, len: usize) {
    drop(Vec::from_raw_parts(ptr, 0, len.max(1)));
}

/// The last answer's bytes.
#[no_mangle]
pub extern "C" fn massprop_result_ptr() -> *const u8 {
    RESULT.with(|r| r.borrow().as_ptr())
}

/// The last answer's length.
#[no_mangle]
pub extern "C" fn massprop_result_len() -> usize {
    RESULT.with(|r| r.borrow().len())
}

/// The bytes of a (pointer, length) pair.
///
/// # Safety
/// The pair must describe initialised memory of this module.
unsafe fn bytes<'a>(ptr: *const u8, len: usize) -> &'a [u8] {
    if len == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(ptr, len)
    }
}

fn answer(v: Value) -> usize {
    let text = v.to_json().into_bytes();
    let n = text.len();
    RESULT.with(|r| *r.borrow_mut() = text);
    n
}

/// Parses the file `name` whose bytes are given, with the options (JSON), and answers
/// with what `work` makes of the mesh and the request (or the error). Returns the
/// answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
unsafe fn on_file(
    name: (*const u8, usize),
    data: (*const u8, usize),
    options: (*const u8, usize),
    work: impl FnOnce(&massprop::Mesh, &Options) -> Result<Value, Failure>,
) -> usize {
    let name = String::from_utf8_lossy(bytes(name.0, name.1)).into_owned();
    let result = options_of(bytes(options.0, options.1))
        .map_err(Failure::from)
        .and_then(|opts| {
            let mesh = massprop::io::parse(&name, bytes(data.0, data.1))?;
            work(&mesh, &opts)
        });
    answer(match result {
        Ok(v) => Value::map([("ok", v)]),
        Err(Failure { error, parts }) => {
            let mut d = Value::map([("error", answer::error(&error))]);
            if let Some(parts) = parts {
                d.set("parts", parts);
            }
            d
        }
    })
}

/// An error, and with `perPart` the parts that have an answer of their own when the
/// whole has none.
struct Failure {
    error: Error,
    parts: Option<Value>,
}

impl From<Error> for Failure {
    fn from(error: Error) -> Self {
        Failure { error, parts: None }
    }
}

/// Mass properties of the file `name` (its extension names the format when the content
/// does not) whose bytes are given, with the options (JSON). Returns the answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_mass_properties(
    name: *const u8,
    name_len: usize,
    data: *const u8,
    data_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    on_file(
        (name, name_len),
        (data, data_len),
        (options, options_len),
        |mesh, opts| {
            let req = &opts.req;
            let out = compute_loaded(mesh, req).map_err(|error| {
                // the whole has no answer: each part on its own still may
                let parts = req
                    .parts
                    .list
                    .then(|| compute_loaded_parts(mesh, req))
                    .and_then(Result::ok)
                    .map(|parts| result::parts(&parts));
                Failure { error, parts }
            })?;
            let mut v = answer::outcome(&out, opts.check);
            if req.parts.list {
                if let Some(p) = &out.properties {
                    v.set("parts", result::parts(&p.parts));
                }
            }
            if let (Some(m), Some(p)) = (opts.primitives, &out.properties) {
                v.set("box", answer::primitive(p, Shape::Box, m));
                v.set("ellipsoid", answer::primitive(p, Shape::Ellipsoid, m));
            }
            Ok(v)
        },
    )
}

/// The moments `∫ (x − P)^α dV`, `|α| ≤ order`, of the file `name` whose bytes are
/// given, with the options (JSON: `order`, `about` and the surface policies). The answer
/// is `{"order", "about", "moments": [[p, q, r, value], ...], "warnings"}`, graded order,
/// mesh units. Returns the answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_moments(
    name: *const u8,
    name_len: usize,
    data: *const u8,
    data_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    on_file(
        (name, name_len),
        (data, data_len),
        (options, options_len),
        |mesh, opts| {
            if opts.req.order.is_none() {
                return Err(Error::InvalidArgument("the moments need an order".into()).into());
            }
            let mut req = opts.req.clone();
            req.properties = false;
            let out = compute_loaded(mesh, &req)?;
            let m = out.moments.as_ref().expect("an order asks for the moments");
            let rows: Vec<Value> = m
                .iter()
                .map(|(e, x)| {
                    let [p, q, r] = e.map(Value::from);
                    Value::List(vec![p, q, r, x.into()])
                })
                .collect();
            Ok(Value::map([
                ("order", m.order().into()),
                ("about", m.about().into()),
                ("moments", Value::List(rows)),
                ("warnings", out.warnings.into()),
            ]))
        },
    )
}

/// The mesh of the file `name` for display, as the core simplifies it past `limit`
/// faces (the report draws the same), with its boundary edges when `boundary` is not 0.
/// The answer is binary, not JSON: the four bytes `MESH`, then `u32` vertex count `n`,
/// face count `m`, the file's face count, 1 when simplified, boundary segment count
/// `b`; then `3n` `f32` positions, `3m` `u32` indices and `6b` `f32` segment ends,
/// little-endian. A file that cannot be read answers with the usual JSON error, which
/// starts with `{`.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_display_mesh(
    name: *const u8,
    name_len: usize,
    data: *const u8,
    data_len: usize,
    limit: usize,
    boundary: u32,
) -> usize {
    let name = String::from_utf8_lossy(bytes(name, name_len)).into_owned();
    let drawn = massprop::io::parse(&name, bytes(data, data_len)).and_then(|mesh| {
        let view = mesh.try_view()?;
        let shown = massprop::mesh::display::display_mesh(&view, limit);
        let edges = if boundary != 0 {
            // on positions, so the edges of an unwelded STL meet
            massprop::surface::topology::boundary_edges(&view, 0.0)
        } else {
            Vec::new()
        };
        let lines = massprop::record::overlay::boundary(view.vertices(), &edges);
        Ok((shown, view.face_count(), lines.points))
    });
    match drawn {
        Err(e) => answer(Value::map([("error", answer::error(&e))])),
        Ok((shown, given, segments)) => {
            let (v, f) = (&shown.positions, &shown.indices);
            let mut out = Vec::with_capacity(24 + 4 * (v.len() + f.len() + segments.len()));
            out.extend(b"MESH");
            for n in [
                v.len() / 3,
                f.len() / 3,
                given,
                usize::from(shown.simplified),
                segments.len() / 6,
            ] {
                out.extend((n as u32).to_le_bytes());
            }
            out.extend(v.iter().flat_map(|x| (*x as f32).to_le_bytes()));
            out.extend(f.iter().flat_map(|i| i.to_le_bytes()));
            out.extend(segments.iter().flat_map(|x| (*x as f32).to_le_bytes()));
            let n = out.len();
            RESULT.with(|r| *r.borrow_mut() = out);
            n
        }
    }
}

/// The lines drawn over a result's mesh: the principal axes' arrows and the equivalent
/// primitive's wireframe. Inputs: the result's record (JSON) and the options (JSON:
/// `shape` "box", "ellipsoid" or "none"; `match` "density" or "mass"). The answer is
/// `{"ok": {"lines": [{"kind", "color", "points"}], "center": [x, y, z]}}`, mesh
/// coordinates (`center`: the centre of mass). Returns its length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_overlays(
    record: *const u8,
    record_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    on_record((record, record_len), (options, options_len), |b, o| {
        let shape = o
            .get("shape")
            .and_then(Value::as_str)
            .and_then(|s| Shape::parse(s).ok());
        let matched = o
            .get("match")
            .and_then(Value::as_str)
            .and_then(|s| Match::parse(s).ok())
            .unwrap_or(Match::Density);
        let lines = massprop::record::overlay::overlays(b, shape, matched);
        let lines = lines.into_iter().map(|l| {
            Value::map([
                ("kind", l.kind.into()),
                ("color", l.color.into()),
                ("points", l.points.into()),
            ])
        });
        Ok(Value::map([
            ("lines", Value::List(lines.collect())),
            (
                "center",
                massprop::record::overlay::center_in_mesh(b).into(),
            ),
        ]))
    })
}

/// The surface check of the file `name` whose bytes are given, with the options'
/// `weldTolerance`. Returns the answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_check(
    name: *const u8,
    name_len: usize,
    data: *const u8,
    data_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    on_file(
        (name, name_len),
        (data, data_len),
        (options, options_len),
        |mesh, opts| {
            let tolerance = opts.req.solid.weld_tolerance;
            let report = massprop::surface::topology::check_welded(&mesh.try_view()?, tolerance);
            Ok(result::check_report(&report))
        },
    )
}

/// The options of a call, read once.
struct Options {
    /// The core's request.
    req: Request,
    /// Whether the check report is wanted in the answer.
    check: bool,
    /// The match of the equivalent primitives to fit too (`primitives`), if any.
    primitives: Option<Match>,
}

/// The options (a JSON object, spelled as `massprop.d.mts` says; empty: the defaults),
/// read by the core's one request schema (`massprop::record::request`) and validated.
fn options_of(options: &[u8]) -> Result<Options, Error> {
    if options.is_empty() {
        return Ok(Options {
            req: Request::default(),
            check: false,
            primitives: None,
        });
    }
    let v: serde_json::Value = serde_json::from_slice(options)
        .map_err(|e| Error::InvalidArgument(format!("options: {e}")))?;
    let Value::Map(entries) = answer::from_json(v) else {
        return Err(Error::InvalidArgument("options must be an object".into()));
    };
    let parsed = record::request::options(&entries, Spelling::JavaScript)?;
    parsed.request.validate()?;
    Ok(Options {
        req: parsed.request,
        check: true,
        primitives: parsed.primitives,
    })
}

/// A robot description of a result: the result's record (JSON, as
/// `massprop_mass_properties` answered it) and the options (JSON: `format` "urdf", "sdf"
/// or "mjcf"; `frame` "mesh" or "principal"; `full`; `collision`; `name`; `meshFile`,
/// written as given). The answer is `{"ok": text}`, written by the core as the Python
/// package writes it. Returns the answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_robot(
    record: *const u8,
    record_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    on_record((record, record_len), (options, options_len), |b, o| {
        let text = |key: &str, default: &str| -> Result<String, Error> {
            match o.get(key) {
                None | Some(Value::Null) => Ok(default.to_string()),
                Some(Value::Text(s)) => Ok(s.clone()),
                Some(other) => Err(Error::InvalidArgument(format!(
                    "{key} must be text, got {}",
                    other.to_json()
                ))),
            }
        };
        let document = robot::Document {
            format: Some(robot::Format::parse(&text("format", "urdf")?)?),
            frame: robot::Frame::parse(&text("frame", "mesh")?)?,
            full: matches!(o.get("full"), Some(Value::Bool(true))),
            collision: robot::Collision::parse(&text("collision", "mesh")?)?,
            name: text("name", "part")?,
            mesh_file: o
                .get("meshFile")
                .and_then(Value::as_str)
                .map(str::to_string),
        };
        robot::document(b, &document).map(Value::from)
    })
}

/// A result as a person reads it: the core's table (`record::readable`) of a result's
/// record (JSON; a record with only `parts`: the table of the parts alone), with the
/// options (JSON: `reportUnits` such as "mm,g", `digits`, `ascii`). The answer is
/// `{"ok": {"length", "mass", "lines", "text", "tsv", "html"}}`. Returns its length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_readable(
    record: *const u8,
    record_len: usize,
    options: *const u8,
    options_len: usize,
) -> usize {
    use massprop::record::readable::{parts_table, table, Style};
    let made = json_value(bytes(record, record_len), "the result").and_then(|r| {
        let o = json_value(bytes(options, options_len), "options")?;
        let units = match o.get("reportUnits") {
            None | Some(Value::Null) => None,
            Some(Value::Text(s)) => Some(s.clone()),
            Some(other) => {
                return Err(Error::InvalidArgument(format!(
                    "reportUnits must be text such as \"mm,g\", got {}",
                    other.to_json()
                )))
            }
        };
        let style = Style::of(!matches!(o.get("ascii"), Some(Value::Bool(true))));
        let digits = matches!(o.get("digits"), Some(Value::Bool(true)));
        let t = match (r.get("mass"), r.get("parts")) {
            (None, Some(Value::List(parts))) => parts_table(parts, units.as_deref(), style)?,
            _ => table(&r, units.as_deref(), digits, style)?,
        };
        Ok(t.to_value())
    });
    answer(match made {
        Ok(v) => Value::map([("ok", v)]),
        Err(e) => Value::map([("error", answer::error(&e))]),
    })
}

/// Reads a result's record and the options (JSON), and answers with what `work` makes
/// of the body and the options (or the error). Returns the answer's length.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
unsafe fn on_record(
    record: (*const u8, usize),
    options: (*const u8, usize),
    work: impl FnOnce(&robot::Described, &Value) -> Result<Value, Error>,
) -> usize {
    let made = json_value(bytes(record.0, record.1), "the result").and_then(|r| {
        let o = json_value(bytes(options.0, options.1), "options")?;
        work(&robot::Described::from_record(&r)?, &o)
    });
    answer(match made {
        Ok(v) => Value::map([("ok", v)]),
        Err(e) => Value::map([("error", answer::error(&e))]),
    })
}

/// JSON bytes as the core's value (`what` names them in the error).
fn json_value(text: &[u8], what: &str) -> Result<Value, Error> {
    serde_json::from_slice(text)
        .map(answer::from_json)
        .map_err(|e| Error::InvalidArgument(format!("{what}: {e}")))
}

/// What the page's choices are made of: `{"ok": {"version": "0.1.0", "units": [[symbol, metres]],
/// "materials": [[name, kg/m³, source]], "extensions": [...], "colors": {"axes",
/// "boundary", "primitive"}}}` (the overlays' colours). Returns the answer's length.
#[no_mangle]
pub extern "C" fn massprop_catalogue() -> usize {
    let units: Vec<Value> = massprop::LengthUnit::ALL
        .iter()
        .map(|u| Value::List(vec![u.symbol().into(), u.metres().into()]))
        .collect();
    let materials: Vec<Value> = massprop::body::materials::MATERIALS
        .iter()
        .map(|m| Value::List(vec![m.name.into(), m.density.into(), m.source.into()]))
        .collect();
    let extensions: Vec<Value> = massprop::io::supported_extensions()
        .iter()
        .map(|&e| e.into())
        .collect();
    answer(Value::map([(
        "ok",
        Value::map([
            ("version", massprop::VERSION.into()),
            ("units", Value::List(units)),
            ("materials", Value::List(materials)),
            ("extensions", Value::List(extensions)),
            (
                "colors",
                Value::map([
                    ("axes", massprop::record::overlay::AXIS_COLORS.into()),
                    ("boundary", massprop::record::overlay::BOUNDARY_COLOR.into()),
                    (
                        "primitive",
                        massprop::record::overlay::PRIMITIVE_COLOR.into(),
                    ),
                ]),
            ),
        ]),
    )]))
}
