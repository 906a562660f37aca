//! Scenes that place their meshes many times (glTF nodes, 3MF components and build
//! items): each distinct shape checked and integrated once, its moments carried to each
//! placement by the placement's affine map.
//!
//! Under `x = A y + t` a solid's moments of order ≤ 3 are polynomials in the shape's own
//! moments: `∫ xᵝ dV' = |det A| ∫ Πᵢ (Aᵢ·y + tᵢ)^βᵢ dV`. That is exact for rotations,
//! translations, uniform and non-uniform scales and mirrors (a mirror reverses the
//! faces, which the `|det A|` accounts for: the placed solid stays outward). The
//! polynomials are expanded and summed in double-double about a point near each
//! placement, so a part far from the origin keeps its digits, and the placements are
//! summed in their file order, so the whole is reproducible bit for bit. Memory follows
//! the distinct shapes plus the placements, not their product; time follows the
//! placements, plus a pass over each placement's vertices and faces for its exact box
//! and its area (and, when asked, the certified error bounds' reference pass).
//!
//! The request is served this way when every shape is a closed solid on its own and the
//! request asks nothing that needs the expanded surface (a repair of the whole, a shell,
//! moments of a chosen order, densities per part, the input sensitivity); otherwise
//! [`compute_scene`] says so with `None` and the caller expands the scene.
use crate::body::compute::{outcome_in_result_units, UnitGeometry};
use crate::body::error_bounds::Reference;
use crate::body::inertia::{from_moments, MassProperties};
use crate::body::parts::{record_overlaps, surfaces_overlap, PartProperties, MAX_OVERLAP_WORK};
use crate::body::request::{resolve, Mode, Request};
use crate::kernels::low_order::low_order_sums;
use crate::kernels::moments::{Moments, Region};
use crate::kernels::monomials;
use crate::mesh::affine::{apply, det, Affine};
use crate::mesh::frame::exact_origin_on_axis;
use crate::mesh::scene::Scene;
use crate::mesh::{frame, Mesh};
use crate::numeric::accumulate::{map_range, Sum2};
use crate::surface::boxes::{meeting_pairs, Aabb};
use crate::surface::copies::exact_copies;
use crate::surface::report::CheckReport;
use crate::surface::solid::{overlap_warning, prepare, Repairs};
use crate::{Outcome, Result};

/// The 20 monomials of degree ≤ 3, in graded order.
const MONOMIALS: usize = 20;

/// A shape checked, made outward and integrated once, in its own coordinates.
struct Integrated {
    /// The surface as integrated (outward).
    surface: Mesh,
    /// The point its moments are about (its bounding-box centre).
    origin: [f64; 3],
    /// Its moments of order ≤ 3 about `origin`, per unit density.
    sums: [Sum2; MONOMIALS],
    /// Each face's `(b − a) × (c − a)`, to find its area under a linear map.
    normals: Vec<[f64; 3]>,
    area: f64,
    report: CheckReport,
    repairs: Repairs,
    warnings: Vec<String>,
}

/// Placements summed per chunk of this many, the chunks in order: the same bits on
/// any number of threads.
const CHUNK: usize = 4096;

/// The outcome of `req` on `scene` with each distinct shape integrated once, or `None`
/// when the scene places no shape twice or the request needs the expanded surface (see
/// the module's documentation): the caller then expands the scene.
///
/// ```
/// use massprop::mesh::scene::{Placement, Scene, Shape};
/// use massprop::{body::instances::compute_scene, shapes::box_mesh, Request};
/// let cube = box_mesh([0.0; 3], [1.0; 3]); // unit cube about the origin
/// let shape = Shape { materials: vec![None; cube.faces.len() / 3], vertices: cube.vertices, faces: cube.faces };
/// // placed twice: at x = 10, and at x = −10 scaled by 2 along z
/// let at = |x: f64, sz: f64| [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, sz], [x, 0.0, 0.0]];
/// let scene = Scene {
///     shapes: vec![shape],
///     placements: vec![
///         Placement { shape: 0, transform: at(10.0, 1.0), item: 0 },
///         Placement { shape: 0, transform: at(-10.0, 2.0), item: 1 },
///     ],
///     items: vec!["a".into(), "b".into()],
///     ..Scene::default()
/// };
/// let p = compute_scene(&scene, &Request::default()).unwrap().unwrap().properties.unwrap();
/// assert_eq!(p.volume, 3.0);
/// assert!((p.center_of_mass[0] - (10.0 - 20.0) / 3.0).abs() < 1e-14);
/// ```
pub fn compute_scene(scene: &Scene, req: &Request) -> Result<Option<Outcome>> {
    let mut req = req.clone();
    req.declared_unit = req.declared_unit.or(scene.unit);
    req.declared_storage = req.declared_storage.or(scene.storage);
    let r = resolve(&req)?;
    if !scene.reuses_shapes() || !servable(scene, &req) {
        return Ok(None);
    }
    let mut shapes = Vec::with_capacity(scene.shapes.len());
    for s in &scene.shapes {
        match integrate_shape(s) {
            Some(i) => shapes.push(i),
            // not a solid on its own: the whole surface decides (parts may close it)
            None => return Ok(None),
        }
    }
    let n = scene.placements.len();
    // each placement's exact box and area: a pass over its vertices and faces
    let placed: Vec<(Aabb, f64)> = map_range(n, |k| {
        let p = &scene.placements[k];
        let s = &shapes[p.shape];
        (
            placed_bounds(&s.surface, &p.transform),
            placed_area(s, &p.transform),
        )
    });
    let bounds: Vec<Aabb> = placed.iter().map(|p| p.0).collect();
    let areas: Vec<f64> = placed.iter().map(|p| p.1).collect();
    drop(placed);
    let whole_box = bounds.iter().fold(EMPTY, |a, b| union(&a, b));
    let origin: [f64; 3] = std::array::from_fn(|k| {
        let (lo, hi) = (whole_box.0[k], whole_box.1[k]);
        lo + 0.5 * (hi - lo)
    });
    let mut warnings = shape_warnings(scene, &shapes);
    let (overlapping, overlap_warnings) = overlaps(scene, &shapes, &bounds);
    warnings.extend(overlap_warnings);
    // the moments about the whole's origin, chunk by chunk, never one per placement
    let chunks = map_range(n.div_ceil(CHUNK), |c| {
        let range = c * CHUNK..((c + 1) * CHUNK).min(n);
        sum(range.map(|k| {
            let p = &scene.placements[k];
            (carried(&shapes[p.shape], &p.transform, origin), areas[k])
        }))
    });
    let whole = merged(&chunks);
    let moments = Moments::from_parts(3, origin, Region::Solid, whole.0.to_vec());
    let mut props = from_moments(&moments, whole.1, 1.0, warnings.clone())?;
    props.repairs = repairs(scene, &shapes);
    let reference =
        (req.error_bounds && req.properties).then(|| reference(scene, &shapes, &whole_box));
    let g = UnitGeometry {
        props: req.properties.then_some(props),
        reference,
        sensitivity: None,
        moments: None,
        report: Some(report(scene, &shapes)),
        warnings,
    };
    let mut out = outcome_in_result_units(g, &req, &r)?;
    if req.parts.list {
        if let Some(p) = out.properties.as_mut() {
            p.parts = items(
                scene,
                &shapes,
                (&bounds, &areas),
                r.scale,
                p.density,
                p.unit,
            )?;
            record_item_overlaps(scene, &mut p.parts, &overlapping);
        }
    }
    Ok(Some(out))
}

/// Whether the request can be answered from the shapes' moments: a checked solid of one
/// density, without repairs of the whole, moments of a chosen order or the input
/// sensitivity, and no item whose faces name several materials (those are split into
/// parts the shapes do not follow).
fn servable(scene: &Scene, req: &Request) -> bool {
    let plain = req.mode == Mode::Solid
        && req.check
        && !req.solid.hull
        && !req.solid.close_holes
        && req.solid.weld_tolerance == 0.0
        && req.order.is_none()
        && req.input_precision.is_none()
        && req.parts.names.is_empty()
        && req.parts.density.is_empty()
        && req.parts.mass.is_empty();
    plain && !scene.shapes.iter().any(|s| s.mixes_materials()) && !items_mix_materials(scene)
}

/// Whether some item places shapes of different materials.
fn items_mix_materials(scene: &Scene) -> bool {
    let first = |k: usize| scene.shapes[scene.placements[k].shape].materials.first();
    (1..scene.placements.len()).any(|k| {
        scene.placements[k].item == scene.placements[k - 1].item && first(k) != first(k - 1)
    })
}

/// Checks, orients and integrates a shape; `None` when it is not a closed solid on its
/// own (or has no faces).
fn integrate_shape(s: &crate::mesh::scene::Shape) -> Option<Integrated> {
    let view = crate::MeshView::new(&s.vertices, &s.faces).ok()?;
    if view.face_count() == 0 {
        return None;
    }
    let prep = prepare(&view, &Default::default()).ok()?;
    let unit = MassProperties::of_prepared(&view, &prep, 1.0).ok()?;
    let surface = prep.surface(&view);
    let sv = surface.try_view().ok()?;
    let origin = frame::local_origin(&sv);
    let low = low_order_sums(&sv, origin);
    let mut warnings = unit.warnings;
    warnings.extend(crate::body::inertia::overlaps_by_component(&prep));
    let normals = (0..sv.face_count())
        .map(|f| {
            let [a, b, c] = sv.triangle(f);
            let u: [f64; 3] = std::array::from_fn(|k| b[k] - a[k]);
            let v: [f64; 3] = std::array::from_fn(|k| c[k] - a[k]);
            cross(u, v)
        })
        .collect();
    Some(Integrated {
        surface,
        origin,
        sums: low.moments,
        normals,
        area: low.area.value(),
        report: prep.report,
        repairs: prep.repairs,
        warnings,
    })
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

const EMPTY: Aabb = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);

fn union(a: &Aabb, b: &Aabb) -> Aabb {
    (
        std::array::from_fn(|k| a.0[k].min(b.0[k])),
        std::array::from_fn(|k| a.1[k].max(b.1[k])),
    )
}

/// The exact box of a placed surface: its vertices mapped as the expansion maps them.
fn placed_bounds(surface: &Mesh, t: &Affine) -> Aabb {
    surface.vertices.chunks_exact(3).fold(EMPTY, |b, p| {
        let q = apply(t, [p[0], p[1], p[2]]);
        (
            std::array::from_fn(|k| b.0[k].min(q[k])),
            std::array::from_fn(|k| b.1[k].max(q[k])),
        )
    })
}

/// The area of the placed surface: each face's normal mapped by the cofactor matrix of
/// the linear part (`(A u) × (A v) = cof(A) (u × v)`).
fn placed_area(s: &Integrated, t: &Affine) -> f64 {
    if t[..3] == crate::mesh::affine::IDENTITY[..3] {
        return s.area;
    }
    let c = [cross(t[1], t[2]), cross(t[2], t[0]), cross(t[0], t[1])];
    let mut twice = Sum2::default();
    for n in &s.normals {
        let m: [f64; 3] = std::array::from_fn(|k| n[0] * c[0][k] + n[1] * c[1][k] + n[2] * c[2][k]);
        twice.add((m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt());
    }
    0.5 * twice.value()
}

/// A polynomial of degree ≤ 3 in the shape's local coordinates, by graded monomial.
type Poly = [Sum2; MONOMIALS];

/// The moments of order ≤ 3 of the shape placed by `t`, about `point`, per unit
/// density: each `(x − point)ᵝ` written as a polynomial in the local coordinates
/// `y = p − origin` (`x − point = A y + d`, `d = A origin + t − point` in
/// double-double), integrated against the shape's moments, times `|det A|`.
fn carried(s: &Integrated, t: &Affine, point: [f64; 3]) -> [Sum2; MONOMIALS] {
    static EXPONENTS: std::sync::OnceLock<Vec<[usize; 3]>> = std::sync::OnceLock::new();
    let exps = EXPONENTS.get_or_init(|| monomials::exponents(3));
    // the three linear forms x_i − point_i
    let forms: [Poly; 3] = std::array::from_fn(|i| {
        let mut f = [Sum2::default(); MONOMIALS];
        let mut d = Sum2::new(t[3][i]);
        d.merge(Sum2::new(-point[i]));
        for j in 0..3 {
            let (h, l) = crate::numeric::accumulate::two_prod(t[j][i], s.origin[j]);
            d.merge(Sum2 { hi: h, lo: l });
        }
        f[0] = d.normalized();
        for j in 0..3 {
            let mut e = [0; 3];
            e[j] = 1;
            f[monomials::index(e[0], e[1], e[2])] = Sum2::new(t[j][i]);
        }
        f
    });
    let scale = Sum2::new(det(t).abs());
    std::array::from_fn(|b| {
        let beta = exps[b];
        let mut poly = [Sum2::default(); MONOMIALS];
        poly[0] = Sum2::new(1.0);
        for (i, form) in forms.iter().enumerate() {
            for _ in 0..beta[i] {
                poly = times(&poly, form, exps);
            }
        }
        let mut m = Sum2::default();
        for (c, v) in poly.iter().zip(&s.sums) {
            if c.hi != 0.0 {
                m.merge(*c * *v);
            }
        }
        m.normalized() * scale
    })
}

/// `p · f` for a linear form `f`, truncated at degree 3 (never reached by the callers).
fn times(p: &Poly, f: &Poly, exps: &[[usize; 3]]) -> Poly {
    let mut out = [Sum2::default(); MONOMIALS];
    for (a, ca) in p.iter().enumerate() {
        if ca.hi == 0.0 {
            continue;
        }
        let ea = exps[a];
        for (b, cb) in f.iter().enumerate().take(4) {
            if cb.hi == 0.0 {
                continue;
            }
            let eb = exps[b];
            let e = [ea[0] + eb[0], ea[1] + eb[1], ea[2] + eb[2]];
            if e[0] + e[1] + e[2] <= 3 {
                out[monomials::index(e[0], e[1], e[2])].merge(*ca * *cb);
            }
        }
    }
    out.map(Sum2::normalized)
}

/// Sums of chunks, merged in order.
fn merged(chunks: &[([Sum2; MONOMIALS], Sum2)]) -> ([Sum2; MONOMIALS], f64) {
    let mut total = [Sum2::default(); MONOMIALS];
    let mut area = Sum2::default();
    for (m, a) in chunks {
        for (t, x) in total.iter_mut().zip(m) {
            t.merge(*x);
        }
        area.merge(*a);
    }
    (total.map(Sum2::normalized), area.value())
}

/// The moments and areas summed in order.
fn sum(items: impl Iterator<Item = ([Sum2; MONOMIALS], f64)>) -> ([Sum2; MONOMIALS], Sum2) {
    let mut total = [Sum2::default(); MONOMIALS];
    let mut area = Sum2::default();
    for (m, a) in items {
        for (t, x) in total.iter_mut().zip(m) {
            t.merge(x);
        }
        area.add(a);
    }
    (total.map(Sum2::normalized), area)
}

/// Each placement's item and, when the item has several, its number within it.
fn placement_name(scene: &Scene, k: usize) -> String {
    let item = scene.placements[k].item;
    let name = &scene.items[item];
    let first = scene.placements[..k]
        .iter()
        .rposition(|p| p.item != item)
        .map_or(0, |j| j + 1);
    let several = scene
        .placements
        .get(first + 1)
        .is_some_and(|p| p.item == item);
    if several {
        format!("part '{name}' placement {}", k - first)
    } else {
        format!("part '{name}'")
    }
}

/// The warnings of each shape, once, naming where it is placed.
fn shape_warnings(scene: &Scene, shapes: &[Integrated]) -> Vec<String> {
    // each shape's first placement and its number of placements, in one pass (a scan
    // of the placements per shape would be quadratic in a scene of many meshes)
    let mut uses: Vec<(usize, usize)> = vec![(usize::MAX, 0); shapes.len()];
    for (k, p) in scene.placements.iter().enumerate() {
        let u = &mut uses[p.shape];
        u.0 = u.0.min(k);
        u.1 += 1;
    }
    let mut out = Vec::new();
    for (shape, &(first, n)) in shapes.iter().zip(&uses) {
        if shape.warnings.is_empty() || n == 0 {
            continue;
        }
        let name = placement_name(scene, first);
        let placed = match n {
            1 => name,
            n => format!("{name} and {} more placements of its mesh", n - 1),
        };
        out.extend(shape.warnings.iter().map(|w| format!("{placed}: {w}")));
    }
    out
}

/// The pairs of placements whose volumes overlap, and the one warning for them:
/// coincident copies found by their triangles' bits, the others by a sweep over their
/// boxes and a winding-number probe of the pairs whose boxes meet (bounded as for the
/// parts of a flat mesh).
fn overlaps(
    scene: &Scene,
    shapes: &[Integrated],
    boxes: &[Aabb],
) -> (Vec<[usize; 2]>, Vec<String>) {
    let mapped = |k: usize| {
        let p = &scene.placements[k];
        placed_triangles(&shapes[p.shape].surface, p.transform)
    };
    let copies = exact_copies(boxes, mapped);
    let mut pairs: Vec<[usize; 2]> = copies.pairs().map(|(a, b)| [a, b]).collect();
    let strictly = |a: &Aabb, b: &Aabb| (0..3).all(|k| a.0[k] < b.1[k] && b.0[k] < a.1[k]);
    let candidates: Vec<(usize, usize)> = meeting_pairs(&copies.firsts_only(boxes))
        .into_iter()
        .filter(|&(a, b)| strictly(&boxes[a], &boxes[b]))
        .collect();
    let faces = |k: usize| shapes[scene.placements[k].shape].normals.len();
    let work: usize = candidates
        .iter()
        .map(|&(a, b)| 32 * (faces(a) + faces(b)))
        .sum();
    let mut out = Vec::new();
    if work > MAX_OVERLAP_WORK {
        out.push(format!(
            "{} pairs of parts have overlapping bounding boxes, too many to test whether \
             their volumes overlap",
            candidates.len()
        ));
    } else {
        let surface = |k: usize| {
            let mut m = Mesh::default();
            for t in mapped(k) {
                let base = (m.vertices.len() / 3) as u32;
                t.iter().for_each(|p| m.vertices.extend_from_slice(p));
                m.faces.extend([base, base + 1, base + 2]);
            }
            m
        };
        pairs.extend(
            candidates
                .into_iter()
                .filter(|&(a, b)| surfaces_overlap(&surface(a), &surface(b)))
                .map(|(a, b)| [a, b]),
        );
    }
    pairs.sort_unstable();
    let named: Vec<[String; 2]> = pairs
        .iter()
        .map(|pair| pair.map(|k| placement_name(scene, k)))
        .collect();
    out.extend(overlap_warning(&named));
    (pairs, out)
}

/// Each listed item's overlaps with the others, from the pairs of placements (two
/// placements of one item overlapping is that item's own affair, in the warning).
fn record_item_overlaps(scene: &Scene, parts: &mut [PartProperties], pairs: &[[usize; 2]]) {
    // the items in the order `items` lists them: by first placement
    let mut index = vec![usize::MAX; scene.items.len()];
    let mut next = 0;
    for p in &scene.placements {
        if index[p.item] == usize::MAX {
            index[p.item] = next;
            next += 1;
        }
    }
    let by_item: Vec<[usize; 2]> = pairs
        .iter()
        .map(|pair| pair.map(|k| index[scene.placements[k].item]))
        .filter(|[a, b]| a != b)
        .collect();
    record_overlaps(parts, &by_item);
}

/// What was repaired, counted per placement.
fn repairs(scene: &Scene, shapes: &[Integrated]) -> Repairs {
    let mut out = Repairs::default();
    for p in &scene.placements {
        let r = &shapes[p.shape].repairs;
        out.faces_reoriented += r.faces_reoriented;
        out.components_flipped += r.components_flipped;
    }
    out
}

/// The check of the expanded surface as each placement contributes it: counts summed,
/// examples numbered as the expansion numbers faces and vertices.
fn report(scene: &Scene, shapes: &[Integrated]) -> CheckReport {
    let mut out = CheckReport {
        watertight: true,
        closed: true,
        consistently_oriented: true,
        outward: true,
        manifold: true,
        ..CheckReport::default()
    };
    let mut faces = 0usize;
    let mut signed = Sum2::default();
    for p in &scene.placements {
        let r = &shapes[p.shape].report;
        out.vertices += r.vertices;
        out.faces += r.faces;
        out.welded_vertices += r.welded_vertices;
        out.watertight &= r.watertight;
        out.closed &= r.closed;
        out.consistently_oriented &= r.consistently_oriented;
        out.outward &= r.outward;
        out.manifold &= r.manifold;
        out.nonmanifold_vertices += r.nonmanifold_vertices;
        out.degenerate_faces += r.degenerate_faces;
        out.components += r.components;
        out.unreferenced_vertices += r.unreferenced_vertices;
        signed.add(r.signed_volume * det(&p.transform).abs());
        let room = crate::surface::topology::EXAMPLES - out.degenerate_face_examples.len();
        out.degenerate_face_examples.extend(
            r.degenerate_face_examples
                .iter()
                .take(room)
                .map(|f| f + faces),
        );
        faces += r.faces;
    }
    out.signed_volume = signed.value();
    out
}

/// The triangles of `surface` placed by `t`, each corner mapped as the expansion maps
/// it and wound back under a mirror: the expanded surface, one placement at a time.
fn placed_triangles(
    surface: &Mesh,
    t: Affine,
) -> impl ExactSizeIterator<Item = [[f64; 3]; 3]> + '_ {
    let flip = det(&t) < 0.0;
    surface.faces.chunks_exact(3).map(move |f| {
        let c = |i: u32| {
            let v = &surface.vertices[3 * i as usize..3 * i as usize + 3];
            apply(&t, [v[0], v[1], v[2]])
        };
        if flip {
            [c(f[0]), c(f[2]), c(f[1])]
        } else {
            [c(f[0]), c(f[1]), c(f[2])]
        }
    })
}

/// The certified bounds' reference pass over the expanded surface, streamed: each
/// placement's triangles mapped as the expansion maps them, never stored.
fn reference(scene: &Scene, shapes: &[Integrated], whole: &Aabb) -> Reference {
    let o: [f64; 3] = std::array::from_fn(|k| exact_origin_on_axis(whole.0[k], whole.1[k]));
    let n: usize = scene
        .placements
        .iter()
        .map(|p| shapes[p.shape].normals.len())
        .sum();
    let triangles = (scene.placements.iter())
        .flat_map(|p| placed_triangles(&shapes[p.shape].surface, p.transform));
    Reference::of_triangles(o, n, triangles, false)
}

/// Each item on its own, in result units: its placements summed about its first one's
/// point.
fn items(
    scene: &Scene,
    shapes: &[Integrated],
    (boxes, areas): (&[Aabb], &[f64]),
    scale: f64,
    density: f64,
    unit: Option<crate::mesh::units::UnitChoice>,
) -> Result<Vec<PartProperties>> {
    let mut out = Vec::new();
    let mut k = 0;
    while k < scene.placements.len() {
        let item = scene.placements[k].item;
        let start = k;
        while k < scene.placements.len() && scene.placements[k].item == item {
            k += 1;
        }
        let range = start..k;
        let first = &scene.placements[start];
        // about a point near the item: its first placement's mapped origin
        let point = apply(&first.transform, shapes[first.shape].origin);
        let bounds = boxes[range.clone()].iter().fold(EMPTY, |a, b| union(&a, b));
        let faces: usize = range
            .clone()
            .map(|j| shapes[scene.placements[j].shape].normals.len())
            .sum();
        let sums = sum(range.clone().map(|j| {
            let p = &scene.placements[j];
            (carried(&shapes[p.shape], &p.transform, point), areas[j])
        }));
        let moments = Moments::from_parts(3, point, Region::Solid, sums.0.to_vec());
        let properties = from_moments(&moments, sums.1.value(), 1.0, Vec::new()).map(|p| {
            let p = if scale == 1.0 { p } else { p.scaled(scale) };
            let mut p = p.scaled_density(density);
            p.unit = unit;
            p
        });
        out.push(PartProperties {
            name: scene.items[item].clone(),
            faces,
            closed: true,
            bounds: (bounds.0.map(|x| x * scale), bounds.1.map(|x| x * scale)),
            material: None,
            properties: properties.map_err(|e| e.to_string()),
            overlaps: Vec::new(),
        });
    }
    Ok(out)
}
