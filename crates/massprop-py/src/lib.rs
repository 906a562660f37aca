//! Python bindings of the massprop core: numpy arrays in and out, the GIL released
//! around every computation, each core error mapped to its own Python exception.
//! The user-facing API lives in `python/massprop`; this module is `massprop._core`.
use massprop::body::primitives::Body;
use massprop::{
    io, surface::topology, EquivalentPrimitive, Error, FaceIndex, MassProperties, Match, MeshView,
    Moments, Region, Shape, SolidOptions,
};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

pyo3::create_exception!(
    _core,
    MassPropError,
    PyValueError,
    "Base of every massprop error."
);
pyo3::create_exception!(
    _core,
    MeshError,
    MassPropError,
    "Bad mesh arrays or topology."
);
pyo3::create_exception!(
    _core,
    MeshFormatError,
    MassPropError,
    "An unreadable mesh file."
);

fn to_py(e: Error) -> PyErr {
    match e {
        Error::InvalidMesh(m) | Error::Topology(m) => MeshError::new_err(m),
        Error::Format { .. } => MeshFormatError::new_err(e.to_string()),
        Error::Io {
            not_found: true,
            ref path,
            ref reason,
        } => PyFileNotFoundError::new_err((2, reason.clone(), path.clone())),
        Error::Io { .. } => PyOSError::new_err(e.to_string()),
        Error::InvalidArgument(m) => MassPropError::new_err(m),
    }
}

/// The face array in any integer dtype numpy hands over without a copy.
enum Faces<'py> {
    U32(PyReadonlyArray2<'py, u32>),
    I32(PyReadonlyArray2<'py, i32>),
    I64(PyReadonlyArray2<'py, i64>),
    U64(PyReadonlyArray2<'py, u64>),
}

impl<'py> FromPyObject<'_, 'py> for Faces<'py> {
    type Error = PyErr;
    fn extract(ob: Borrowed<'_, 'py, PyAny>) -> PyResult<Self> {
        if let Ok(a) = ob.extract() {
            return Ok(Faces::I64(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::U32(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::I32(a));
        }
        if let Ok(a) = ob.extract() {
            return Ok(Faces::U64(a));
        }
        Err(MeshError::new_err(
            "faces must be a 2-D integer array of shape (m, 3)",
        ))
    }
}

fn flat<'a, T: numpy::Element>(a: &'a PyReadonlyArray2<'_, T>, what: &str) -> PyResult<&'a [T]> {
    let shape = a.shape();
    if shape[1] != 3 {
        return Err(MeshError::new_err(format!(
            "{what} must have shape (k, 3), got ({}, {})",
            shape[0], shape[1]
        )));
    }
    a.as_slice()
        .map_err(|_| MeshError::new_err(format!("{what} must be C-contiguous")))
}

/// Runs `f` on a checked view of the arrays, without the GIL.
macro_rules! with_view {
    ($py:expr, $vertices:expr, $faces:expr, |$view:ident| $body:expr) => {{
        let v = flat(&$vertices, "vertices")?;
        match &$faces {
            Faces::U32(a) => run($py, v, flat(a, "faces")?, |$view| $body),
            Faces::I32(a) => run($py, v, flat(a, "faces")?, |$view| $body),
            Faces::I64(a) => run($py, v, flat(a, "faces")?, |$view| $body),
            Faces::U64(a) => run($py, v, flat(a, "faces")?, |$view| $body),
        }
    }};
}

fn run<I: FaceIndex, T: Send>(
    py: Python<'_>,
    v: &[f64],
    f: &[I],
    work: impl FnOnce(&MeshView<'_, I>) -> massprop::Result<T> + Send,
) -> PyResult<T> {
    py.detach(|| MeshView::new(v, f).and_then(|view| work(&view)))
        .map_err(to_py)
}

fn mat<'py>(py: Python<'py>, m: &[[f64; 3]; 3]) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_slice(py, m.as_flattened())
        .reshape([3, 3])?
        .into_any())
}

fn vec3<'py>(py: Python<'py>, v: &[f64; 3]) -> Bound<'py, PyAny> {
    PyArray1::from_slice(py, v).into_any()
}

fn report_dict<'py>(py: Python<'py>, r: &topology::CheckReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("vertices", r.vertices)?;
    d.set_item("faces", r.faces)?;
    d.set_item("welded_vertices", r.welded_vertices)?;
    d.set_item("watertight", r.watertight)?;
    d.set_item("consistently_oriented", r.consistently_oriented)?;
    d.set_item("outward", r.outward)?;
    d.set_item("manifold", r.manifold)?;
    d.set_item("boundary_edges", r.boundary_edges)?;
    d.set_item("nonmanifold_edges", r.nonmanifold_edges)?;
    d.set_item("nonmanifold_vertices", r.nonmanifold_vertices)?;
    d.set_item("inconsistent_edges", r.inconsistent_edges)?;
    d.set_item("degenerate_faces", r.degenerate_faces)?;
    d.set_item("components", r.components)?;
    d.set_item("unreferenced_vertices", r.unreferenced_vertices)?;
    d.set_item("signed_volume", r.signed_volume)?;
    d.set_item("ok", r.ok())?;
    d.set_item("problems", r.problems())?;
    d.set_item("boundary_edge_examples", r.boundary_edge_examples.clone())?;
    d.set_item(
        "nonmanifold_edge_examples",
        r.nonmanifold_edge_examples.clone(),
    )?;
    d.set_item(
        "inconsistent_edge_examples",
        r.inconsistent_edge_examples.clone(),
    )?;
    d.set_item(
        "degenerate_face_examples",
        r.degenerate_face_examples.clone(),
    )?;
    Ok(d)
}

/// validate(vertices, faces): raises MeshError for an index out of range or a
/// non-finite coordinate.
#[pyfunction]
fn validate<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
) -> PyResult<()> {
    with_view!(py, vertices, faces, |_view| Ok(()))
}

/// check(vertices, faces, weld_tolerance) -> dict: the surface checks.
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
fn check<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let weld_tolerance = tolerance(weld_tolerance)?;
    let r = with_view!(py, vertices, faces, |view| Ok(topology::check_welded(
        view,
        weld_tolerance
    )))?;
    report_dict(py, &r)
}

/// The welding tolerance, checked by the core (one rule and one message for every call).
fn tolerance(weld_tolerance: f64) -> PyResult<f64> {
    topology::validate_tolerance(weld_tolerance).map_err(to_py)
}

fn solid_options(close_holes: bool, hull: bool, weld_tolerance: f64) -> SolidOptions {
    SolidOptions {
        weld_tolerance,
        close_holes,
        hull,
    }
}

/// mass_properties(vertices, faces, density, check, close_holes, hull, weld_tolerance,
/// shell) -> (dict, check dict or None). With `shell`, `density` is per unit area.
#[pyfunction]
#[pyo3(signature = (vertices, faces, density, check = true, close_holes = false, hull = false, weld_tolerance = 0.0, shell = false))]
#[allow(clippy::too_many_arguments)]
fn mass_properties<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    density: f64,
    check: bool,
    close_holes: bool,
    hull: bool,
    weld_tolerance: f64,
    shell: bool,
) -> PyResult<(Bound<'py, PyDict>, Option<Bound<'py, PyDict>>)> {
    let weld_tolerance = tolerance(weld_tolerance)?;
    let opts = solid_options(close_holes, hull, weld_tolerance);
    let (p, report) = with_view!(py, vertices, faces, |view| {
        if shell {
            let r = topology::check_welded(view, weld_tolerance);
            MassProperties::of_shell(view, density).map(|p| (p, Some(r)))
        } else if check || hull || close_holes {
            MassProperties::from_mesh_with(view, density, &opts).map(|(p, r)| (p, Some(r)))
        } else {
            MassProperties::from_mesh_unchecked(view, density).map(|p| (p, None))
        }
    })?;
    let r = report.map(|r| report_dict(py, &r)).transpose()?;
    Ok((props_dict(py, &p)?, r))
}

fn props_dict<'py>(py: Python<'py>, p: &MassProperties) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(
        "region",
        match p.region {
            Region::Solid => "solid",
            Region::Surface => "shell",
        },
    )?;
    d.set_item("volume", p.volume)?;
    d.set_item("area", p.area)?;
    d.set_item("mass", p.mass)?;
    d.set_item("density", p.density)?;
    d.set_item("center_of_mass", vec3(py, &p.center_of_mass))?;
    d.set_item("inertia", mat(py, &p.inertia)?)?;
    d.set_item("principal_moments", vec3(py, &p.principal.moments))?;
    d.set_item("principal_axes", mat(py, &p.principal.axes)?)?;
    d.set_item("central_third", PyArray1::from_slice(py, &p.central_third))?;
    d.set_item("repeated", p.principal.repeated.to_vec())?;
    let rules: Vec<&str> = p
        .principal
        .sign_rule
        .iter()
        .map(|r| match r {
            massprop::body::principal::SignRule::Skewness => "skewness",
            massprop::body::principal::SignRule::LargestComponent => "largest_component",
            massprop::body::principal::SignRule::Handedness => "handedness",
        })
        .collect();
    d.set_item("sign_rule", rules)?;
    let v = p.validity();
    d.set_item("positive_definite", v.positive_definite)?;
    d.set_item("triangle_inequality", v.triangle_inequality)?;
    d.set_item("warnings", p.warnings.clone())?;
    let r = PyDict::new(py);
    r.set_item("holes_closed", p.repairs.holes_closed)?;
    r.set_item("faces_added", p.repairs.faces_added)?;
    r.set_item("area_added", p.repairs.area_added)?;
    r.set_item("faces_reoriented", p.repairs.faces_reoriented)?;
    r.set_item("components_flipped", p.repairs.components_flipped)?;
    r.set_item("hull", p.repairs.hull)?;
    d.set_item("repairs", r)?;
    Ok(d)
}

fn get<'py, T: for<'a> FromPyObject<'a, 'py>>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<T> {
    d.get_item(key)?
        .ok_or_else(|| MassPropError::new_err(format!("mass properties lack '{key}'")))?
        .extract::<T>()
        .map_err(|_| MassPropError::new_err(format!("mass properties: bad '{key}'")))
}

/// Rebuilds the core object from `props_dict`'s output (the principal frame is
/// recomputed from the same tensor, so it is the same).
fn props_from_dict(d: &Bound<'_, PyDict>) -> PyResult<MassProperties> {
    let region = match get::<String>(d, "region")?.as_str() {
        "shell" => Region::Surface,
        _ => Region::Solid,
    };
    let inertia: Vec<Vec<f64>> = get(d, "inertia")?;
    let com: Vec<f64> = get(d, "center_of_mass")?;
    let third: Vec<f64> = get(d, "central_third")?;
    if inertia.len() != 3
        || inertia.iter().any(|r| r.len() != 3)
        || com.len() != 3
        || third.len() != 10
    {
        return Err(MassPropError::new_err("mass properties: bad array shapes"));
    }
    let inertia: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| inertia[i][j]));
    let r: Bound<'_, PyDict> = get(d, "repairs")?;
    // the stored warnings already hold any validity warning: start from them, not twice
    let mut p = massprop::body::inertia::from_parts(
        region,
        get(d, "volume")?,
        get(d, "area")?,
        get(d, "density")?,
        [com[0], com[1], com[2]],
        inertia,
        std::array::from_fn(|k| third[k]),
        Vec::new(),
    );
    p.warnings = get(d, "warnings")?;
    p.repairs = massprop::Repairs {
        holes_closed: get(&r, "holes_closed")?,
        faces_added: get(&r, "faces_added")?,
        area_added: get(&r, "area_added")?,
        faces_reoriented: get(&r, "faces_reoriented")?,
        components_flipped: get(&r, "components_flipped")?,
        hull: get(&r, "hull")?,
    };
    Ok(p)
}

/// combine(list of dicts) -> dict: the union of disjoint bodies (parallel-axis theorem).
#[pyfunction]
fn combine<'py>(py: Python<'py>, parts: Vec<Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyDict>> {
    let parts: Vec<MassProperties> = parts.iter().map(props_from_dict).collect::<PyResult<_>>()?;
    let p = massprop::body::assembly::combine(&parts).map_err(to_py)?;
    props_dict(py, &p)
}

/// scaled(dict, s, density) -> dict: lengths times `s`, then the given density.
#[pyfunction]
fn rescaled<'py>(
    py: Python<'py>,
    props: Bound<'py, PyDict>,
    s: f64,
    density: f64,
) -> PyResult<Bound<'py, PyDict>> {
    if !(s.is_finite() && s > 0.0) {
        return Err(MassPropError::new_err(format!(
            "length scale must be positive, got {s}"
        )));
    }
    if !(density.is_finite() && density > 0.0) {
        return Err(MassPropError::new_err(format!(
            "density must be positive and finite, got {density}"
        )));
    }
    let p = props_from_dict(&props)?;
    let p = if s == 1.0 { p } else { p.scaled(s) };
    props_dict(py, &p.scaled_density(density))
}

/// unit(name) -> (symbol, metres): a length unit by symbol or name.
#[pyfunction]
fn unit(name: &str) -> PyResult<(&'static str, f64)> {
    let u = massprop::LengthUnit::parse(name).map_err(to_py)?;
    Ok((u.symbol(), u.metres()))
}

/// body_labels(vertices, faces, weld_tolerance) -> (labels (m,) uint32, count): each
/// face's solid body (a connected component with the cavities inside it).
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
fn body_labels<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<(Bound<'py, PyAny>, usize)> {
    let weld_tolerance = tolerance(weld_tolerance)?;
    let (labels, n) = with_view!(py, vertices, faces, |view| Ok(
        massprop::surface::orient::body_labels(view, weld_tolerance)
    ))?;
    Ok((PyArray1::from_vec(py, labels).into_any(), n))
}

/// boundary_edges(vertices, faces, weld_tolerance) -> (k, 2) uint32: the edges with one
/// face, as their face runs them.
#[pyfunction]
#[pyo3(signature = (vertices, faces, weld_tolerance = 0.0))]
fn boundary_edges<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    weld_tolerance: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let weld_tolerance = tolerance(weld_tolerance)?;
    let e = with_view!(py, vertices, faces, |view| Ok(topology::boundary_edges(
        view,
        weld_tolerance
    )))?;
    let n = e.len();
    Ok(PyArray1::from_vec(py, e.into_iter().flatten().collect())
        .reshape([n, 2])?
        .into_any())
}

/// convex_hull(vertices, faces) -> (vertices (k, 3), faces (h, 3) uint32): the convex
/// hull of the vertices the faces use, closed and outward.
#[pyfunction]
fn convex_hull<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let h = with_view!(py, vertices, faces, |view| {
        massprop::surface::hull::convex_hull(view)
    })?;
    mesh_arrays(py, h)
}

/// encode(vertices, faces, format) -> bytes, format one of stl, obj, ply, ply-binary,
/// ply-big, off, glb, 3mf.
#[pyfunction]
fn encode<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    format: &str,
) -> PyResult<Bound<'py, PyBytes>> {
    let mesh = with_view!(py, vertices, faces, |view| Ok(view.to_mesh()))?;
    let bytes = match format {
        "stl" => io::stl::to_binary(&mesh),
        "obj" => io::obj::to_text(&mesh).into_bytes(),
        "ply" => io::ply::to_bytes(&mesh, true, false),
        "ply-binary" => io::ply::to_bytes(&mesh, false, false),
        "ply-big" => io::ply::to_bytes(&mesh, false, true),
        "off" => io::off::to_text(&mesh).into_bytes(),
        "glb" => io::gltf::to_glb(&mesh, None),
        "3mf" => io::threemf::to_bytes(&mesh, massprop::LengthUnit::M, None),
        other => {
            return Err(MassPropError::new_err(format!(
                "cannot write '{other}' (stl, obj, ply, ply-binary, ply-big, off, glb, 3mf)"
            )))
        }
    };
    Ok(PyBytes::new(py, &bytes))
}

/// moments(vertices, faces, order, about, surface, check) -> (exponents (k, 3), values (k,),
/// point, warnings). `about` is "origin", "centroid" or a point (3,). With `check`, solid
/// moments are refused for a mesh that does not bound a solid (see `mass_properties`).
#[pyfunction]
#[pyo3(signature = (vertices, faces, order, about, surface = false, check = true, close_holes = false, hull = false, weld_tolerance = 0.0))]
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
fn moments<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: Faces<'py>,
    order: usize,
    about: &Bound<'py, PyAny>,
    surface: bool,
    check: bool,
    close_holes: bool,
    hull: bool,
    weld_tolerance: f64,
) -> PyResult<(
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Vec<String>,
)> {
    if order > 40 {
        return Err(MassPropError::new_err(format!(
            "order {order} is above the supported maximum of 40"
        )));
    }
    enum About {
        Origin,
        Centroid,
        Point([f64; 3]),
    }
    let about = if let Ok(s) = about.extract::<String>() {
        match s.as_str() {
            "origin" => About::Origin,
            "centroid" => About::Centroid,
            other => {
                return Err(MassPropError::new_err(format!(
                    "about must be 'origin', 'centroid' or a point, got '{other}'"
                )))
            }
        }
    } else {
        let p: Vec<f64> = about
            .extract()
            .map_err(|_| MassPropError::new_err("about must be 'origin', 'centroid' or a point"))?;
        if p.len() != 3 || p.iter().any(|x| !x.is_finite()) {
            return Err(MassPropError::new_err(format!(
                "about point must be 3 finite numbers, got {p:?}"
            )));
        }
        About::Point([p[0], p[1], p[2]])
    };
    let region = if surface {
        Region::Surface
    } else {
        Region::Solid
    };
    let (m, warnings) = with_view!(py, vertices, faces, |view| {
        let opts = solid_options(close_holes, hull, weld_tolerance);
        let (m, warnings) = if (check || hull || close_holes) && region == Region::Solid {
            Moments::of_solid(view, order, &opts)?
        } else {
            (Moments::of_mesh(view, order, region)?, Vec::new())
        };
        let m = match about {
            About::Origin => m.about_point([0.0; 3]),
            About::Centroid => m.central()?,
            About::Point(p) => m.about_point(p),
        };
        Ok((m, warnings))
    })?;
    let exps: Vec<u32> = massprop::kernels::monomials::exponents(order)
        .into_iter()
        .flatten()
        .map(|e| e as u32)
        .collect();
    let exps = PyArray1::from_vec(py, exps)
        .reshape([massprop::kernels::monomials::count(order), 3])?
        .into_any();
    Ok((
        exps,
        PyArray1::from_vec(py, m.values()).into_any(),
        vec3(py, &m.about()),
        warnings,
    ))
}

fn parse_choice<T: Copy>(value: &str, what: &str, options: &[(&str, T)]) -> PyResult<T> {
    options
        .iter()
        .find(|(k, _)| *k == value)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<_> = options.iter().map(|(k, _)| format!("'{k}'")).collect();
            MassPropError::new_err(format!(
                "{what} must be {}, got '{value}'",
                names.join(" or ")
            ))
        })
}

/// equivalent_primitive(moments, axes, center, mass, density, shape, match) -> dict.
#[pyfunction]
#[pyo3(name = "equivalent_primitive")]
#[allow(clippy::too_many_arguments)]
fn equivalent_primitive_py<'py>(
    py: Python<'py>,
    moments: [f64; 3],
    axes: PyReadonlyArray2<'py, f64>,
    center: [f64; 3],
    mass: f64,
    density: f64,
    shape: &str,
    matched: &str,
    segments: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let shape = parse_choice(
        shape,
        "shape",
        &[("box", Shape::Box), ("ellipsoid", Shape::Ellipsoid)],
    )?;
    let matched = parse_choice(
        matched,
        "match",
        &[("density", Match::Density), ("mass", Match::Mass)],
    )?;
    let a = axes.as_array();
    let axes: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| a[[i, j]]));
    let body = Body {
        moments,
        axes,
        center,
        mass,
        density,
    };
    let f = EquivalentPrimitive::fit_body(&body, shape, matched).map_err(to_py)?;
    let mesh = f.to_mesh(segments);
    let d = PyDict::new(py);
    d.set_item("center", vec3(py, &f.center))?;
    d.set_item("rotation", mat(py, &f.rotation)?)?;
    d.set_item("dims", vec3(py, &f.dims))?;
    d.set_item("mass", f.mass)?;
    d.set_item("inertia", mat(py, &f.inertia)?)?;
    let (v, f) = mesh_arrays(py, mesh)?;
    d.set_item("mesh_vertices", v)?;
    d.set_item("mesh_faces", f)?;
    Ok(d)
}

/// inertia_wrt_point(inertia, mass, center, point) -> (3, 3), by the parallel-axis theorem.
#[pyfunction]
fn inertia_wrt_point<'py>(
    py: Python<'py>,
    inertia: PyReadonlyArray2<'py, f64>,
    mass: f64,
    center: [f64; 3],
    point: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let a = inertia.as_array();
    let pt = point.as_array();
    if pt.len() != 3 {
        return Err(MassPropError::new_err(format!(
            "point must have 3 coordinates, got {}",
            pt.len()
        )));
    }
    let props_inertia: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| a[[i, j]]));
    let out =
        massprop::body::inertia::shift_inertia(&props_inertia, mass, center, [pt[0], pt[1], pt[2]]);
    mat(py, &out)
}

/// load(path) -> (vertices (n, 3) float64, faces (m, 3) uint32, parts [(name, first
/// face, end face)], declared unit symbol or None).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn load<'py>(
    py: Python<'py>,
    path: &str,
) -> PyResult<(
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Vec<(String, usize, usize)>,
    Option<&'static str>,
)> {
    let mesh = py.detach(|| io::load(path)).map_err(to_py)?;
    mesh_tuple(py, mesh)
}

#[allow(clippy::type_complexity)]
fn mesh_tuple(
    py: Python<'_>,
    mesh: massprop::Mesh,
) -> PyResult<(
    Bound<'_, PyAny>,
    Bound<'_, PyAny>,
    Vec<(String, usize, usize)>,
    Option<&'static str>,
)> {
    let parts = mesh
        .parts
        .iter()
        .map(|p| (p.name.clone(), p.faces.start, p.faces.end))
        .collect();
    let unit = mesh.unit.map(|u| u.symbol());
    let (v, f) = mesh_arrays(py, mesh)?;
    Ok((v, f, parts, unit))
}

/// A core mesh as numpy arrays: vertices (n, 3) float64, faces (m, 3) uint32 (moved,
/// not copied).
fn mesh_arrays(
    py: Python<'_>,
    mesh: massprop::Mesh,
) -> PyResult<(Bound<'_, PyAny>, Bound<'_, PyAny>)> {
    let (nv, nf) = (mesh.vertices.len() / 3, mesh.faces.len() / 3);
    Ok((
        PyArray1::from_vec(py, mesh.vertices)
            .reshape([nv, 3])?
            .into_any(),
        PyArray1::from_vec(py, mesh.faces)
            .reshape([nf, 3])?
            .into_any(),
    ))
}

/// parse(name, data) -> as `load`, from the bytes of a file called `name` (the name's
/// extension helps pick the format; glTF external buffers are looked up beside it).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn parse<'py>(
    py: Python<'py>,
    name: &str,
    data: &[u8],
) -> PyResult<(
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Vec<(String, usize, usize)>,
    Option<&'static str>,
)> {
    let mesh = py.detach(|| io::parse(name, data)).map_err(to_py)?;
    mesh_tuple(py, mesh)
}

/// The extensions `load` reads.
#[pyfunction]
fn supported_extensions() -> Vec<&'static str> {
    io::supported_extensions()
}

/// The code path of the integration kernel in use: "avx512", "avx2" or "portable"
/// (AVX2 when the CPU has it, unless the MASSPROP_ISA environment variable names another).
#[pyfunction]
fn simd_path() -> &'static str {
    massprop::kernels::simd::Isa::active().name()
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("MassPropError", py.get_type::<MassPropError>())?;
    m.add("MeshError", py.get_type::<MeshError>())?;
    m.add("MeshFormatError", py.get_type::<MeshFormatError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(validate, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(mass_properties, m)?)?;
    m.add_function(wrap_pyfunction!(moments, m)?)?;
    m.add_function(wrap_pyfunction!(equivalent_primitive_py, m)?)?;
    m.add_function(wrap_pyfunction!(inertia_wrt_point, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(parse, m)?)?;
    m.add_function(wrap_pyfunction!(supported_extensions, m)?)?;
    m.add_function(wrap_pyfunction!(simd_path, m)?)?;
    m.add_function(wrap_pyfunction!(combine, m)?)?;
    m.add_function(wrap_pyfunction!(rescaled, m)?)?;
    m.add_function(wrap_pyfunction!(unit, m)?)?;
    m.add_function(wrap_pyfunction!(body_labels, m)?)?;
    m.add_function(wrap_pyfunction!(encode, m)?)?;
    m.add_function(wrap_pyfunction!(convex_hull, m)?)?;
    m.add_function(wrap_pyfunction!(boundary_edges, m)?)?;
    Ok(())
}
