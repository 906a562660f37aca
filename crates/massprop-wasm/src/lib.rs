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
//! Options (JSON): `unit`, `density` (number or material name), `mass`, `mode`
//! (`"solid"`/`"shell"`), `thickness`, `arealDensity`, `closeHoles`, `hull`, `check`,
//! `weldTolerance`, `errorBounds`; for the moments `order` and `about` (`"origin"`,
//! `"centroid"` or three numbers); `primitives` (`"density"` or `"mass"`): the answer
//! also carries the equivalent box and ellipsoid fitted with that match; `perPart`:
//! each part's properties too (`parts`), also beside the error when the whole has none.
#![warn(missing_docs)]
use std::cell::RefCell;

use massprop::body::materials::Density;
use massprop::body::request::About;
use massprop::body::request::{compute_loaded, compute_loaded_parts, Mode, Request};
use massprop::Error;
use massprop::{Match, Shape};
use serde_json::{json, Map, Value};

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
    let text = v.to_string().into_bytes();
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
        Ok(v) => json!({ "ok": v }),
        Err(Failure { error, parts: None }) => json!({ "error": answer::error(&error) }),
        Err(Failure {
            error,
            parts: Some(parts),
        }) => json!({ "error": answer::error(&error), "parts": parts }),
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
                    .map(|parts| answer::parts(&parts));
                Failure { error, parts }
            })?;
            let mut v = answer::outcome(&out, opts.check);
            if req.parts.list {
                if let Some(p) = &out.properties {
                    v["parts"] = answer::parts(&p.parts);
                }
            }
            if let (Some(m), Some(p)) = (opts.primitives, &out.properties) {
                v["box"] = answer::primitive(p, Shape::Box, m);
                v["ellipsoid"] = answer::primitive(p, Shape::Ellipsoid, m);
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
                .map(|(e, x)| json!([e[0], e[1], e[2], x]))
                .collect();
            Ok(json!({
                "order": m.order(),
                "about": m.about(),
                "moments": rows,
                "warnings": out.warnings,
            }))
        },
    )
}

/// The mesh of the file `name` for display: the answer is binary, not JSON: the four
/// bytes `MESH`, `u32` vertex count `n`, `u32` face count `m`, then `3n` `f32` positions and `3m`
/// `u32` indices, little-endian, as the file gives them (unwelded for STL). A file that
/// cannot be read answers with the usual JSON error, which starts with `{`.
///
/// # Safety
/// Each (pointer, length) pair must describe initialised memory of this module.
#[no_mangle]
pub unsafe extern "C" fn massprop_display_mesh(
    name: *const u8,
    name_len: usize,
    data: *const u8,
    data_len: usize,
) -> usize {
    let name = String::from_utf8_lossy(bytes(name, name_len)).into_owned();
    match massprop::io::parse(&name, bytes(data, data_len)) {
        Err(e) => answer(json!({ "error": answer::error(&e) })),
        Ok(mesh) => {
            let (v, f) = (&mesh.vertices, &mesh.faces);
            let mut out = Vec::with_capacity(12 + 4 * v.len() + 4 * f.len());
            out.extend(b"MESH");
            out.extend((v.len() as u32 / 3).to_le_bytes());
            out.extend((f.len() as u32 / 3).to_le_bytes());
            for x in v {
                out.extend((*x as f32).to_le_bytes());
            }
            for i in f {
                out.extend(i.to_le_bytes());
            }
            let n = out.len();
            RESULT.with(|r| *r.borrow_mut() = out);
            n
        }
    }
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
            Ok(answer::report(&report))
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

/// The options (JSON object; empty: the defaults).
fn options_of(options: &[u8]) -> Result<Options, Error> {
    let mut req = Request::default();
    if options.is_empty() {
        return Ok(Options {
            req,
            check: false,
            primitives: None,
        });
    }
    let bad = |m: String| Error::InvalidArgument(m);
    let v: Value = serde_json::from_slice(options).map_err(|e| bad(format!("options: {e}")))?;
    let Value::Object(map) = v else {
        return Err(bad("options must be an object".into()));
    };
    let num = |map: &Map<String, Value>, k: &str| -> Result<Option<f64>, Error> {
        match map.get(k) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::Number(n)) => Ok(n.as_f64()),
            Some(other) => Err(bad(format!("{k} must be a number, got {other}"))),
        }
    };
    let flag = |map: &Map<String, Value>, k: &str| -> Result<Option<bool>, Error> {
        match map.get(k) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::Bool(b)) => Ok(Some(*b)),
            Some(other) => Err(bad(format!("{k} must be true or false, got {other}"))),
        }
    };
    for key in map.keys() {
        const KNOWN: [&str; 16] = [
            "unit",
            "density",
            "material",
            "mass",
            "mode",
            "thickness",
            "arealDensity",
            "closeHoles",
            "hull",
            "check",
            "weldTolerance",
            "errorBounds",
            "order",
            "about",
            "primitives",
            "perPart",
        ];
        if !KNOWN.contains(&key.as_str()) {
            return Err(bad(format!(
                "unknown option '{key}' (known: {})",
                KNOWN.join(", ")
            )));
        }
    }
    if let Some(u) = map.get("unit").and_then(Value::as_str) {
        req.unit = Some(u.to_string());
    }
    match (map.get("density"), map.get("material")) {
        (Some(Value::Number(n)), _) => req.density = Density::Value(n.as_f64().unwrap_or(f64::NAN)),
        (Some(Value::String(s)), _) | (None, Some(Value::String(s))) => {
            req.density = Density::Named(s.clone())
        }
        (None | Some(Value::Null), None | Some(Value::Null)) => {}
        (d, m) => {
            return Err(bad(format!(
                "density must be a number or a material name, got {:?}",
                d.or(m)
            )))
        }
    }
    req.mass = num(&map, "mass")?;
    if let Some(m) = map.get("mode").and_then(Value::as_str) {
        req.mode = Mode::parse(m)?;
    }
    req.thickness = num(&map, "thickness")?;
    req.areal_density = num(&map, "arealDensity")?;
    req.solid.close_holes = flag(&map, "closeHoles")?.unwrap_or(false);
    req.solid.hull = flag(&map, "hull")?.unwrap_or(false);
    req.check = flag(&map, "check")?.unwrap_or(true);
    req.solid.weld_tolerance = num(&map, "weldTolerance")?.unwrap_or(0.0);
    req.error_bounds = flag(&map, "errorBounds")?.unwrap_or(false);
    req.parts.list = flag(&map, "perPart")?.unwrap_or(false);
    req.order = match map.get("order") {
        None | Some(Value::Null) => None,
        Some(v) => match v.as_u64() {
            Some(order) => Some(order as usize),
            None => {
                return Err(bad(format!(
                    "order must be a non-negative integer, got {v}"
                )))
            }
        },
    };
    req.about = about(map.get("about"))?;
    let primitives = match map.get("primitives") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) if s == "density" => Some(Match::Density),
        Some(Value::String(s)) if s == "mass" => Some(Match::Mass),
        Some(other) => {
            return Err(bad(format!(
                "primitives (match) must be 'density' or 'mass', got {other}"
            )))
        }
    };
    req.validate()?;
    Ok(Options {
        req,
        check: true,
        primitives,
    })
}

/// The point of the `about` option.
fn about(v: Option<&Value>) -> Result<About, Error> {
    let bad = || {
        Error::InvalidArgument(format!(
            "about must be 'origin', 'centroid' or three numbers, got {}",
            v.map_or("nothing".into(), Value::to_string)
        ))
    };
    match v {
        None | Some(Value::Null) => Ok(About::Origin),
        Some(Value::String(s)) if s == "origin" => Ok(About::Origin),
        Some(Value::String(s)) if s == "centroid" => Ok(About::Centroid),
        Some(Value::Array(a)) if a.len() == 3 => {
            let p: Vec<f64> = a.iter().filter_map(Value::as_f64).collect();
            if p.len() == 3 {
                Ok(About::Point([p[0], p[1], p[2]]))
            } else {
                Err(bad())
            }
        }
        Some(_) => Err(bad()),
    }
}

/// What the page's choices are made of: `{"ok": {"units": [[symbol, metres]],
/// "materials": [[name, kg/m³, source]], "extensions": [...]}}`. Returns the answer's
/// length.
#[no_mangle]
pub extern "C" fn massprop_catalogue() -> usize {
    let units: Vec<Value> = massprop::LengthUnit::ALL
        .iter()
        .map(|u| json!([u.symbol(), u.metres()]))
        .collect();
    let materials: Vec<Value> = massprop::body::materials::MATERIALS
        .iter()
        .map(|m| json!([m.name, m.density, m.source]))
        .collect();
    answer(json!({ "ok": {
        "units": units,
        "materials": materials,
        "extensions": massprop::io::supported_extensions(),
    }}))
}
