//! The request's keys, once: their names in Python (snake_case) and JavaScript
//! (camelCase), their types as each front end's stubs write them, and the one parser
//! from a [`Value`] tree into a [`Request`]. The PyO3 and the WebAssembly bindings
//! hand their keywords over as values and read nothing themselves; every rule that
//! spans two keys (a mass with a density, `default` without a density per part) is
//! here, checked once for every front end.
//!
//! ```
//! use massprop::record::request::{options, Spelling};
//! use massprop::record::value::Value;
//! let given = [("weldTolerance".to_string(), Value::from(1e-6)), ("perPart".into(), true.into())];
//! let o = options(&given, Spelling::JavaScript).unwrap();
//! assert_eq!(o.request.solid.weld_tolerance, 1e-6);
//! assert!(o.request.parts.list);
//! // the same key in Python's spelling is not a JavaScript option
//! let bad = [("weld_tolerance".to_string(), Value::from(1e-6))];
//! assert!(options(&bad, Spelling::JavaScript).is_err());
//! ```
use crate::body::given::GivenMoments;
use crate::body::materials::Density;
use crate::body::primitives::Match;
use crate::body::request::{About, InputPrecision, Mode, Request};
use crate::mesh::storage::Storage;
use crate::mesh::units::LengthUnit;
use crate::mesh::Part;
use crate::record::value::Value;
use crate::{Error, Result};

/// The front end whose spelling the keys are in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spelling {
    /// Keyword arguments of the Python package (`weld_tolerance`).
    Python,
    /// Options of the JavaScript package (`weldTolerance`).
    JavaScript,
    /// Flags of the command line (`--weld-tolerance`): for messages only, since the
    /// command line hands its request over in Python's spelling.
    CommandLine,
}

/// One key of a request.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// Its name in Python, when Python takes it.
    pub python: Option<&'static str>,
    /// Its name in JavaScript, when JavaScript takes it.
    pub javascript: Option<&'static str>,
    /// The command-line flag that gives it, when one does.
    pub flag: Option<&'static str>,
    /// Its type as `_core.pyi` writes it (`None` is always allowed: not given).
    pub python_type: &'static str,
    /// Its type as `massprop.d.mts` writes it (the key is optional).
    pub javascript_type: &'static str,
    /// What it means, with its unit.
    pub doc: &'static str,
}

impl Key {
    /// Its name in `spelling`.
    pub fn name(&self, spelling: Spelling) -> Option<&'static str> {
        match spelling {
            Spelling::Python => self.python,
            Spelling::JavaScript => self.javascript,
            Spelling::CommandLine => self.flag,
        }
    }
}

const fn both(
    python: &'static str,
    javascript: &'static str,
    python_type: &'static str,
    javascript_type: &'static str,
    doc: &'static str,
) -> Key {
    Key {
        python: Some(python),
        javascript: Some(javascript),
        flag: None,
        python_type,
        javascript_type,
        doc,
    }
}

const fn python_only(python: &'static str, python_type: &'static str, doc: &'static str) -> Key {
    Key {
        python: Some(python),
        javascript: None,
        flag: None,
        python_type,
        javascript_type: "",
        doc,
    }
}

const fn javascript_only(
    javascript: &'static str,
    javascript_type: &'static str,
    doc: &'static str,
) -> Key {
    Key {
        python: None,
        javascript: Some(javascript),
        flag: None,
        python_type: "",
        javascript_type,
        doc,
    }
}

impl Key {
    /// The key, given by the command-line flag `flag`.
    const fn flag(self, flag: &'static str) -> Key {
        Key {
            flag: Some(flag),
            ..self
        }
    }
}

const FLOAT_OR_TEXT_MAP: &str = "float | str | Mapping[str, float | str]";

/// Every key a request takes, in the order the stubs list them.
pub const KEYS: &[Key] = &[
    both(
        "unit",
        "unit",
        "str",
        "string",
        "the mesh's length unit (m, cm, mm, um, in, ft); with one, results are SI",
    )
    .flag("--unit"),
    python_only(
        "declared_unit",
        "str",
        "the unit the mesh's file declares, used when unit is not given",
    ),
    python_only(
        "declared_storage",
        "str",
        "how the mesh's file stored its coordinates (float32, float64, text)",
    ),
    both(
        "density",
        "density",
        FLOAT_OR_TEXT_MAP,
        "number | string | Record<string, number | string>",
        "M/L³ (kg/m³ with a unit) or a material name; or one per part name (default 1)",
    )
    .flag("--density"),
    javascript_only(
        "material",
        "string",
        "a material name, as density takes one (needs a unit)",
    ),
    both(
        "default",
        "default",
        "float | str",
        "number | string",
        "with a density per part: the density of the parts it does not name",
    )
    .flag("--density"),
    both(
        "mass",
        "mass",
        "float | Mapping[str, float]",
        "number | Record<string, number>",
        "the body's mass (M; the density follows), or one per part name",
    )
    .flag("--mass"),
    both(
        "parts",
        "perPart",
        "bool",
        "boolean",
        "also each part on its own (the mesh's named parts, else its solid bodies)",
    )
    .flag("--per-part"),
    python_only(
        "mesh_parts",
        "Sequence[Part | tuple[str, int, int]]",
        "the mesh's named parts as face ranges",
    ),
    python_only(
        "part_moments",
        "Sequence[tuple[str, str, Sequence[float]]]",
        "moments of order ≤ 2 of parts from another source (a B-rep): [name, source, \
         [volume, area, cx, cy, cz, Sxx, Syy, Szz, Sxy, Syz, Szx]] per unit density in L, \
         S = ∫ r rᵀ dV about the centroid",
    ),
    both(
        "mode",
        "mode",
        "str",
        "\"solid\" | \"shell\"",
        "solid (mass in the volume, the default) or shell (mass on the surface)",
    )
    .flag("--mode"),
    both(
        "thickness",
        "thickness",
        "float",
        "number",
        "a shell's wall thickness, L",
    )
    .flag("--thickness"),
    both(
        "areal_density",
        "arealDensity",
        "float",
        "number",
        "a shell's mass per area, M/L² (instead of a thickness)",
    )
    .flag("--areal-density"),
    both(
        "check",
        "check",
        "bool",
        "boolean",
        "check the surface first (default true); false integrates it as given",
    ),
    both(
        "close_holes",
        "closeHoles",
        "bool",
        "boolean",
        "close each hole by a fan of triangles before integrating",
    )
    .flag("--close-holes"),
    both(
        "hull",
        "hull",
        "bool",
        "boolean",
        "integrate the convex hull of the vertices",
    )
    .flag("--hull"),
    both(
        "weld_tolerance",
        "weldTolerance",
        "float",
        "number",
        "vertices closer than this (L) count as one for the checks",
    )
    .flag("--weld-tolerance"),
    both(
        "error_bounds",
        "errorBounds",
        "bool",
        "boolean",
        "also certify the results of a solid (error bounds)",
    ),
    both(
        "input_sensitivity",
        "inputSensitivity",
        "bool | float | str",
        "boolean | number | string",
        "also how far each result moves for the coordinates' precision: true (the file's \
         storage), a storage name, or an uncertainty in L",
    ),
    python_only(
        "properties",
        "bool",
        "return the mass properties (false: the moments only)",
    ),
    both(
        "order",
        "order",
        "int",
        "number",
        "also the moments of every order up to this one (at most 40)",
    )
    .flag("--order"),
    both(
        "about",
        "about",
        "str | Sequence[float]",
        "\"origin\" | \"centroid\" | [number, number, number]",
        "the point the moments are about: origin, centroid or a point (L)",
    ),
    javascript_only(
        "primitives",
        "\"density\" | \"mass\"",
        "also the equivalent box and ellipsoid, matching the density or the mass",
    ),
];

/// A parsed request and what a front end asks besides it.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// What to compute.
    pub request: Request,
    /// Also fit the equivalent box and ellipsoid, matching this (JavaScript).
    pub primitives: Option<Match>,
}

/// The request `entries` give, spelled as `spelling`: every key known, every value of
/// the type its key takes, and the rules between keys checked (a value's domain, such
/// as a positive mass or a known unit, is [`Request::validate`]'s). A key given as
/// [`Value::Null`] is not given.
pub fn options(entries: &[(String, Value)], spelling: Spelling) -> Result<Options> {
    options_spelled(entries, spelling, spelling)
}

/// As [`options`], with the keys in `keys`' spelling and the messages in `messages'`
/// (the command line's request is in Python's, its users typed flags).
pub fn options_spelled(
    entries: &[(String, Value)],
    keys: Spelling,
    messages: Spelling,
) -> Result<Options> {
    let spelling = keys;
    let mut given: Vec<(&'static str, &Value)> = Vec::new();
    for (name, value) in entries {
        let key = KEYS
            .iter()
            .find(|k| k.name(spelling) == Some(name.as_str()))
            .ok_or_else(|| Error::UnknownOption {
                key: name.clone(),
                known: KEYS.iter().filter_map(|k| k.name(spelling)).collect(),
            })?;
        if *value != Value::Null {
            // the Python name is the key's own: one match below for both spellings
            given.push((key.python.or(key.javascript).unwrap_or_default(), value));
        }
    }
    let mut out = Options {
        request: Request::default(),
        primitives: None,
    };
    let spelled = |key: &str| spelled(key, messages);
    for &(key, value) in &given {
        apply(key, value, &mut out, &spelled)?;
    }
    bodies(&given, &mut out.request, messages)?;
    Ok(out)
}

/// `key` as `spelling` names it.
fn spelled(key: &str, spelling: Spelling) -> &'static str {
    KEYS.iter()
        .find(|k| k.python.or(k.javascript) == Some(key))
        .and_then(|k| k.name(spelling).or(k.python))
        .unwrap_or("?")
}

/// One key's value into the request (the keys about the body's mass are [`bodies`]').
fn apply(
    key: &str,
    v: &Value,
    out: &mut Options,
    spelled: &dyn Fn(&str) -> &'static str,
) -> Result<()> {
    let req = &mut out.request;
    let name = spelled(key);
    match key {
        "unit" => req.unit = Some(text(name, v)?.to_string()),
        "declared_unit" => req.declared_unit = Some(LengthUnit::parse(text(name, v)?)?),
        "declared_storage" => req.declared_storage = Some(storage(name, text(name, v)?)?),
        "mode" => req.mode = Mode::parse(text(name, v)?)?,
        "thickness" => req.thickness = Some(number(name, v)?),
        "areal_density" => req.areal_density = Some(number(name, v)?),
        "check" => req.check = flag(name, v)?,
        "close_holes" => req.solid.close_holes = flag(name, v)?,
        "hull" => req.solid.hull = flag(name, v)?,
        "weld_tolerance" => req.solid.weld_tolerance = number(name, v)?,
        "error_bounds" => req.error_bounds = flag(name, v)?,
        "input_sensitivity" => req.input_precision = precision(name, v)?,
        "properties" => req.properties = flag(name, v)?,
        "order" => req.order = Some(whole(name, v)?),
        "about" => req.about = about(name, v)?,
        "parts" => req.parts.list = flag(name, v)?,
        "mesh_parts" => req.parts.names = mesh_parts(name, v)?,
        "part_moments" => req.parts.given = part_moments(name, v)?,
        "primitives" => {
            out.primitives = Some(
                Match::parse(text(name, v)?).map_err(|_| wrong(name, "'density' or 'mass'", v))?,
            )
        }
        "density" | "material" | "default" | "mass" => {}
        other => unreachable!("the key '{other}' of KEYS has no parser"),
    }
    Ok(())
}

/// The density, the material, the default and the mass: one value each, or one per
/// part name, and the rules between them.
fn bodies(given: &[(&'static str, &Value)], req: &mut Request, messages: Spelling) -> Result<()> {
    let spelled = |key: &str| spelled(key, messages);
    let get = |key: &str| given.iter().find(|(k, _)| *k == key).map(|(_, v)| *v);
    let (density, material, default) = (get("density"), get("material"), get("default"));
    if density.is_some() && material.is_some() {
        return Err(Error::InvalidArgument(format!(
            "{} and {} both say what the body is made of: give one",
            spelled("density"),
            spelled("material")
        )));
    }
    let whole_mass = match get("mass") {
        Some(Value::Map(entries)) => {
            req.parts.mass = named(spelled("mass"), entries, number)?;
            None
        }
        Some(v) => Some(number(spelled("mass"), v)?),
        None => None,
    };
    match density.or(material) {
        Some(Value::Map(entries)) => {
            req.parts.density = named(spelled("density"), entries, density_of)?;
            req.parts.default = default.is_some();
            if let Some(d) = default {
                req.density = density_of(spelled("default"), d)?;
            }
        }
        Some(v) => req.density = density_of(spelled("density"), v)?,
        None => {}
    }
    if default.is_some() && req.parts.density.is_empty() {
        return Err(Error::InvalidArgument(format!(
            "{} is the density of the parts a density per part does not name; it goes with \
             {} given as a mapping of part names to densities",
            spelled("default"),
            spelled("density")
        )));
    }
    if let Some(m) = whole_mass {
        let mass = spelled("mass");
        let per_part = per_part_form(mass, messages);
        if !req.parts.density.is_empty() {
            return Err(Error::InvalidArgument(format!(
                "{mass} sets the whole body's mass; with a density per part, give a mass per \
                 part ({per_part})"
            )));
        }
        if density.or(material).is_some() || default.is_some() {
            return Err(Error::InvalidArgument(format!(
                "{mass} sets the density: give {mass} or {}, not both",
                spelled("density")
            )));
        }
        if req.parts.list {
            return Err(Error::InvalidArgument(format!(
                "{mass} sets one body's mass; it cannot go with {} (give a mass per part: \
                 {per_part})",
                spelled("parts")
            )));
        }
        req.mass = Some(m);
    }
    if !req.parts.default && req.parts.density.is_empty() {
        req.parts.default = true;
    }
    Ok(())
}

/// How a value per part name is written in `spelling` (`mass={part: value}`).
fn per_part_form(key: &str, spelling: Spelling) -> String {
    match spelling {
        Spelling::Python => format!("{key}={{part: value}}"),
        Spelling::JavaScript => format!("{key}: {{part: value}}"),
        Spelling::CommandLine => format!("{key} NAME=KG"),
    }
}

fn named<T>(
    key: &str,
    entries: &[(String, Value)],
    each: impl Fn(&str, &Value) -> Result<T>,
) -> Result<Vec<(String, T)>> {
    entries
        .iter()
        .map(|(part, v)| Ok((part.clone(), each(&format!("{key} of '{part}'"), v)?)))
        .collect()
}

fn wrong(key: &str, kind: &str, v: &Value) -> Error {
    Error::InvalidArgument(format!("{key} must be {kind}, got {}", v.to_json()))
}

fn text<'a>(key: &str, v: &'a Value) -> Result<&'a str> {
    v.as_str().ok_or_else(|| wrong(key, "text", v))
}

fn number(key: &str, v: &Value) -> Result<f64> {
    v.as_f64().ok_or_else(|| wrong(key, "a number", v))
}

fn flag(key: &str, v: &Value) -> Result<bool> {
    match v {
        Value::Bool(b) => Ok(*b),
        _ => Err(wrong(key, "true or false", v)),
    }
}

fn whole(key: &str, v: &Value) -> Result<usize> {
    match v {
        Value::Int(n) if *n >= 0 => Ok(*n as usize),
        _ => Err(wrong(key, "a non-negative integer", v)),
    }
}

fn storage(key: &str, name: &str) -> Result<Storage> {
    Storage::parse(name).ok_or_else(|| {
        Error::InvalidArgument(format!(
            "{key}: unknown storage '{name}' (known: float32, float64, text)"
        ))
    })
}

fn density_of(key: &str, v: &Value) -> Result<Density> {
    match v {
        Value::Text(s) => Ok(Density::Named(s.clone())),
        _ => v
            .as_f64()
            .map(Density::Value)
            .ok_or_else(|| wrong(key, "a number or a material name", v)),
    }
}

fn about(key: &str, v: &Value) -> Result<About> {
    let usage = "'origin', 'centroid' or three numbers (a point)";
    match v {
        Value::Text(s) if s == "origin" => Ok(About::Origin),
        Value::Text(s) if s == "centroid" => Ok(About::Centroid),
        Value::List(items) if items.len() == 3 => {
            let p: Vec<f64> = items.iter().filter_map(Value::as_f64).collect();
            <[f64; 3]>::try_from(p.as_slice())
                .map(About::Point)
                .map_err(|_| wrong(key, usage, v))
        }
        _ => Err(wrong(key, usage, v)),
    }
}

fn precision(key: &str, v: &Value) -> Result<Option<InputPrecision>> {
    match v {
        Value::Bool(b) => Ok(b.then_some(InputPrecision::Stored)),
        Value::Text(s) => storage(key, s).map(|s| Some(InputPrecision::Storage(s))),
        _ => v
            .as_f64()
            .map(|d| Some(InputPrecision::Absolute(d)))
            .ok_or_else(|| {
                wrong(
                    key,
                    "true, false, 'float32', 'float64', 'text' or an uncertainty in mesh units",
                    v,
                )
            }),
    }
}

/// The mesh's parts: `[name, start, end]` lists (the first face and one past the last).
fn mesh_parts(key: &str, v: &Value) -> Result<Vec<Part>> {
    let usage = "a list of parts: [name, first face, end face]";
    let Value::List(items) = v else {
        return Err(wrong(key, usage, v));
    };
    items
        .iter()
        .map(|item| match item {
            Value::List(p) => match p.as_slice() {
                [Value::Text(name), Value::Int(a), Value::Int(b)] if 0 <= *a && *a <= *b => {
                    Ok(Part {
                        name: name.clone(),
                        faces: *a as usize..*b as usize,
                    })
                }
                _ => Err(wrong(key, usage, item)),
            },
            _ => Err(wrong(key, usage, item)),
        })
        .collect()
}

/// Parts' moments from another source: `[name, source, [volume, area, cx, cy, cz, Sxx,
/// Syy, Szz, Sxy, Syz, Szx]]` lists.
fn part_moments(key: &str, v: &Value) -> Result<Vec<GivenMoments>> {
    let usage = "a list of [name, source, [volume, area, cx, cy, cz, Sxx, Syy, Szz, Sxy, \
                 Syz, Szx]]";
    let Value::List(items) = v else {
        return Err(wrong(key, usage, v));
    };
    let one = |item: &Value| -> Option<GivenMoments> {
        let Value::List(p) = item else { return None };
        let [Value::Text(name), Value::Text(source), Value::List(x)] = p.as_slice() else {
            return None;
        };
        let x: Vec<f64> = x.iter().map(Value::as_f64).collect::<Option<_>>()?;
        let [volume, area, cx, cy, cz, xx, yy, zz, xy, yz, zx] = x[..] else {
            return None;
        };
        Some(GivenMoments {
            name: name.clone(),
            source: source.clone(),
            volume,
            area,
            center: [cx, cy, cz],
            second: [[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]],
        })
    };
    items
        .iter()
        .map(|item| one(item).ok_or_else(|| wrong(key, usage, item)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn py(entries: &[(&str, Value)]) -> Result<Request> {
        let e: Vec<(String, Value)> = entries
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect();
        options(&e, Spelling::Python).map(|o| o.request)
    }

    #[test]
    fn every_key_has_a_parser_and_null_is_not_given() {
        for spelling in [Spelling::Python, Spelling::JavaScript] {
            let nulls: Vec<(String, Value)> = KEYS
                .iter()
                .filter_map(|k| k.name(spelling))
                .map(|n| (n.to_string(), Value::Null))
                .collect();
            let none = options(&[], spelling).unwrap().request;
            assert_eq!(options(&nulls, spelling).unwrap().request, none);
            // parts not named by a density per part take the body's density
            assert!(none.parts.default);
            let parts = Default::default();
            assert_eq!(Request { parts, ..none }, Request::default());
        }
        for key in KEYS {
            let name = key.python.or(key.javascript).unwrap();
            // a value of the wrong kind is refused by the key's own parser, never unreachable
            let mut out = Options {
                request: Request::default(),
                primitives: None,
            };
            let _ = apply(name, &Value::List(vec![]), &mut out, &|k| {
                spelled(k, Spelling::Python)
            });
        }
    }

    #[test]
    fn a_density_per_part_with_its_default() {
        let r = py(&[
            (
                "density",
                Value::map([("grip", Value::from("steel")), ("shaft", Value::from(7.0))]),
            ),
            ("default", Value::from(2.0)),
        ])
        .unwrap();
        assert_eq!(r.parts.density.len(), 2);
        assert_eq!(r.density, Density::Value(2.0));
        assert!(r.parts.default);
        let strict = py(&[("density", Value::map([("grip", Value::from(1.0))]))]).unwrap();
        assert!(!strict.parts.default);
    }

    #[test]
    fn rules_between_keys_are_refused_in_each_spelling() {
        let both = py(&[("mass", 2.0.into()), ("density", "steel".into())]).unwrap_err();
        assert!(
            both.to_string().contains("give mass or density, not both"),
            "{both}"
        );
        let listed = py(&[("mass", 2.0.into()), ("parts", true.into())]).unwrap_err();
        assert!(
            listed.to_string().contains("cannot go with parts"),
            "{listed}"
        );
        let js = [
            ("mass".to_string(), Value::from(2.0)),
            ("perPart".into(), true.into()),
        ];
        let e = options(&js, Spelling::JavaScript).unwrap_err();
        assert!(e.to_string().contains("cannot go with perPart"), "{e}");
        assert!(e.to_string().contains("mass: {part: value}"), "{e}");
        let per = py(&[
            ("mass", 2.0.into()),
            ("density", Value::map([("grip", 1.0.into())])),
        ]);
        let per = per.unwrap_err().to_string();
        assert!(
            per.contains("give a mass per part (mass={part: value})"),
            "{per}"
        );
        let lone = py(&[("default", 1.0.into())]).unwrap_err();
        assert!(lone.to_string().contains("goes with density"), "{lone}");
        // a whole density with a known mass for one part is a rule of parts, not a clash
        let r = py(&[
            ("density", "steel".into()),
            ("mass", Value::map([("grip", 0.001.into())])),
        ])
        .unwrap();
        assert_eq!(r.parts.mass, vec![("grip".to_string(), 0.001)]);
    }

    #[test]
    fn values_of_the_wrong_kind_name_the_key_as_spelled() {
        let e = py(&[("weld_tolerance", "x".into())]).unwrap_err();
        assert_eq!(e.to_string(), "weld_tolerance must be a number, got \"x\"");
        let js = [("closeHoles".to_string(), Value::from(1.0))];
        let e = options(&js, Spelling::JavaScript).unwrap_err();
        assert_eq!(e.to_string(), "closeHoles must be true or false, got 1.0");
        let e = py(&[("order", Value::from(2.5))]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "order must be a non-negative integer, got 2.5"
        );
        let e = py(&[("colour", Value::from("red"))]).unwrap_err();
        assert!(matches!(e, Error::UnknownOption { ref key, .. } if key == "colour"));
    }
}
