//! Scenes that place one mesh many times, integrated mesh by mesh
//! (`body::instances`), against the same scenes expanded into one flat mesh and
//! integrated face by face: the whole and every part agree to 1e-15 of their scale for
//! rotations, translations, non-uniform scales and mirrors; and against closed forms
//! for coincident copies.
use massprop::body::instances::compute_scene;
use massprop::body::request::compute_loaded;
use massprop::mesh::affine::{Affine, IDENTITY};
use massprop::mesh::scene::{Placement, Scene, Shape};
use massprop::numeric::orientation::matrix_from_quat;
use massprop::shapes::box_mesh;
use massprop::{MassProperties, Mesh, Request};

fn shape(m: Mesh) -> Shape {
    Shape {
        materials: vec![None; m.faces.len() / 3],
        vertices: m.vertices,
        faces: m.faces,
    }
}

/// The unit tetrahedron (corners 0, e1, e2, e3), outward.
fn tetrahedron() -> Mesh {
    Mesh::from_points(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    )
}

/// `x ↦ R S x + t` (R from a unit quaternion w, x, y, z) as a scene transform.
fn trs(q: [f64; 4], s: [f64; 3], t: [f64; 3]) -> Affine {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let r = matrix_from_quat(q.map(|x| x / n)).unwrap();
    let mut a = IDENTITY;
    for c in 0..3 {
        for row in 0..3 {
            a[c][row] = r[row][c] * s[c];
        }
    }
    a[3] = t;
    a
}

/// Every kind of map: translations, rotations, non-uniform scales, mirrors. The
/// shifts stay of the size of the shapes: an expanded vertex is rounded to a float
/// where it is placed, which moves a part at distance `d` by `d`·2⁻⁵³ (the placed
/// moments are those of the exact map; see the far-away test).
const MAPS: [([f64; 4], [f64; 3], [f64; 3]); 7] = [
    ([1.0, 0.0, 0.0, 0.0], [1.0; 3], [2.0, 0.0, 0.0]),
    ([0.9, 0.3, -0.2, 0.1], [1.0; 3], [0.0, 2.5, 0.75]),
    ([1.0, 0.0, 0.0, 0.0], [2.0, 0.5, 3.0], [-3.0, 0.0, 2.0]),
    ([0.7, 0.1, 0.6, -0.3], [1.5, 0.25, 1.0], [1.0, -3.0, 0.5]),
    ([1.0, 0.0, 0.0, 0.0], [-1.0, 1.0, 1.0], [0.0, 0.0, -3.0]), // a mirror
    ([0.2, 0.5, 0.5, 0.6], [-2.0, 1.0, 0.5], [3.0, 3.0, 3.0]),  // mirror, turned
    ([0.5, -0.5, 0.1, 0.3], [1.0; 3], [-2.5, 2.0, -1.0]),
];

/// Two shapes (a box of three different sides, off its own origin, and a
/// tetrahedron), each placed where it is and by every map of [`MAPS`].
fn scene() -> Scene {
    let mut maps = vec![IDENTITY];
    maps.extend(MAPS.iter().map(|&(q, s, t)| trs(q, s, t)));
    let mut scene = Scene {
        shapes: vec![
            shape(box_mesh([0.3, -0.2, 0.7], [1.0, 2.0, 0.5])),
            shape(tetrahedron()),
        ],
        ..Scene::default()
    };
    for (k, m) in maps.iter().enumerate() {
        for s in 0..2 {
            scene.placements.push(Placement {
                shape: s,
                transform: *m,
                item: scene.items.len(),
            });
            scene.items.push(format!("s{s} m{k}"));
        }
    }
    scene
}

fn listed() -> Request {
    let mut r = Request::default();
    r.parts.list = true;
    r
}

/// `|a − b| ≤ tol · scale` entry by entry, with a message naming the quantity.
fn close(what: &str, a: &[f64], b: &[f64], scale: f64, tol: f64) {
    for (x, y) in a.iter().zip(b) {
        assert!(
            (x - y).abs() <= tol * scale,
            "{what}: {a:?} vs {b:?} (scale {scale:e})"
        );
    }
}

/// The two results of one body agree: volume, area, centre, tensor, third moments and
/// principal moments, each to `tol` of its own scale.
fn agree(what: &str, a: &MassProperties, b: &MassProperties, tol: f64) {
    close(
        &format!("{what} volume"),
        &[a.volume],
        &[b.volume],
        b.volume,
        tol,
    );
    close(&format!("{what} area"), &[a.area], &[b.area], b.area, tol);
    let size = (b.volume).cbrt();
    let far = b.center_of_mass.iter().fold(size, |m, x| m.max(x.abs()));
    close(
        &format!("{what} centre"),
        &a.center_of_mass,
        &b.center_of_mass,
        far,
        tol,
    );
    let norm = b.principal.moments[2];
    for i in 0..3 {
        close(
            &format!("{what} inertia"),
            &a.inertia[i],
            &b.inertia[i],
            norm,
            tol,
        );
    }
    close(
        &format!("{what} principal"),
        &a.principal.moments,
        &b.principal.moments,
        norm,
        tol,
    );
    let third = b.central_third.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    close(
        &format!("{what} third"),
        &a.central_third,
        &b.central_third,
        third.max(norm * size),
        1e3 * tol,
    );
}

#[test]
fn placed_moments_equal_the_expanded_scene_for_every_kind_of_map() {
    let scene = scene();
    let mut scene2 = scene.clone();
    // placed twice each, so the scene reuses its shapes
    assert!(scene2.reuses_shapes());
    scene2.unit = None;
    let flat = scene.expand(u64::MAX).unwrap();
    let expanded = compute_loaded(&flat, &listed())
        .unwrap()
        .properties
        .unwrap();
    let placed = compute_scene(&scene, &listed()).unwrap().expect("served");
    let placed = placed.properties.unwrap();
    agree("whole", &placed, &expanded, 1e-15);
    assert_eq!(placed.parts.len(), expanded.parts.len());
    for (a, b) in placed.parts.iter().zip(&expanded.parts) {
        assert_eq!(a.name, b.name);
        assert_eq!(a.faces, b.faces);
        assert_eq!(
            a.bounds, b.bounds,
            "{}: boxes are the expansion's own",
            a.name
        );
        agree(
            &a.name,
            a.properties.as_ref().unwrap(),
            b.properties.as_ref().unwrap(),
            1e-15,
        );
    }
    // the placements overlap: both say so
    let overlap = |p: &MassProperties| p.warnings.iter().any(|w| w.contains("overlap"));
    assert!(
        overlap(&placed) && overlap(&expanded),
        "{:?}",
        placed.warnings
    );
    // the parts at the identity are the shapes' own results, to the bit
    assert_eq!(
        placed.parts[0].properties.as_ref().unwrap().volume,
        expanded.parts[0].properties.as_ref().unwrap().volume
    );
}

#[test]
fn a_part_placed_far_away_keeps_the_closed_form_where_the_expansion_rounds_it() {
    // a 1 × 2 × 0.5 box turned and moved 3 km away: the placed volume is the box's
    // exactly, the expansion's is that of its vertices rounded at 3000
    let mut s = coincident(0);
    s.shapes = vec![shape(box_mesh([0.3, -0.2, 0.7], [1.0, 2.0, 0.5]))];
    for (k, t) in [[0.0; 3], [1000.5, -2000.25, 3000.0]]
        .into_iter()
        .enumerate()
    {
        s.placements.push(Placement {
            shape: 0,
            transform: trs([0.5, -0.5, 0.1, 0.3], [1.0; 3], t),
            item: k,
        });
        s.items.push(format!("b{k}"));
    }
    let placed = compute_scene(&s, &listed())
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    let far = placed.parts[1].properties.as_ref().unwrap();
    let near = placed.parts[0].properties.as_ref().unwrap();
    assert!(
        (far.volume - 1.0).abs() <= 2.0 * f64::EPSILON,
        "{}",
        far.volume
    );
    // moved and turned the same way: the same tensor
    close("volume", &[far.volume], &[near.volume], 1.0, 1e-15);
    for i in 0..3 {
        close(
            "inertia",
            &far.inertia[i],
            &near.inertia[i],
            near.principal.moments[2],
            1e-15,
        );
    }
    let flat = compute_loaded(&s.expand(u64::MAX).unwrap(), &listed()).unwrap();
    let flat = flat.properties.unwrap();
    let rounded = flat.parts[1].properties.as_ref().unwrap().volume;
    // the expansion moved each corner by up to half an ulp of 3000 (2.3e-13)
    assert!((rounded - 1.0).abs() < 6.0 * 2.3e-13, "{rounded}");
}

#[test]
fn the_error_bounds_of_a_placed_scene_cover_its_distance_to_the_expanded_one() {
    let scene = scene();
    let req = Request {
        error_bounds: true,
        ..Request::default()
    };
    let placed = compute_scene(&scene, &req)
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    let flat = compute_loaded(&scene.expand(u64::MAX).unwrap(), &req)
        .unwrap()
        .properties
        .unwrap();
    let (pb, fb) = (placed.error_bounds.unwrap(), flat.error_bounds.unwrap());
    // both are bounds on the distance to the exact integral of the expanded vertices
    assert!((placed.volume - flat.volume).abs() <= pb.volume + fb.volume);
    for k in 0..3 {
        let d = (placed.center_of_mass[k] - flat.center_of_mass[k]).abs();
        assert!(
            d <= pb.center_of_mass[k] + fb.center_of_mass[k],
            "{k}: {d:e}"
        );
        for j in 0..3 {
            let d = (placed.inertia[k][j] - flat.inertia[k][j]).abs();
            assert!(d <= pb.inertia[k][j] + fb.inertia[k][j], "{k}{j}: {d:e}");
        }
    }
    // and they stay tight: within a few hundred ulps of the tensor
    assert!(
        pb.inertia[0][0] < 1e-12 * placed.principal.moments[2],
        "{pb:?}"
    );
}

/// `n` placements of the unit tetrahedron at one place, each its own item.
fn coincident(n: usize) -> Scene {
    Scene {
        shapes: vec![shape(tetrahedron())],
        placements: (0..n)
            .map(|k| Placement {
                shape: 0,
                transform: IDENTITY,
                item: k,
            })
            .collect(),
        items: (0..n).map(|k| format!("t{k}")).collect(),
        ..Scene::default()
    }
}

#[test]
fn coincident_placements_count_n_times_with_one_overlap_warning() {
    for n in [2usize, 3, 10, 100, 10_000] {
        let p = compute_scene(&coincident(n), &Request::default())
            .unwrap()
            .unwrap()
            .properties
            .unwrap();
        // the closed forms of n unit tetrahedra: V = n/6, centre (1/4, 1/4, 1/4),
        // central Ixx = n · 1/80 (n/6 · 3/40... as the tetrahedron's 1/80 per copy)
        let v = n as f64 / 6.0;
        assert!(
            (p.volume - v).abs() <= 4.0 * f64::EPSILON * v,
            "{n}: {}",
            p.volume
        );
        close("centre", &p.center_of_mass, &[0.25; 3], 1.0, 1e-15);
        close(
            "Ixx",
            &[p.inertia[0][0]],
            &[n as f64 / 80.0],
            n as f64 / 80.0,
            1e-14,
        );
        close(
            "Ixy",
            &[p.inertia[0][1]],
            &[n as f64 / 480.0],
            n as f64 / 80.0,
            1e-14,
        );
        let overlap: Vec<_> = p
            .warnings
            .iter()
            .filter(|w| w.contains("overlap"))
            .collect();
        assert_eq!(overlap.len(), 1, "{n}: {:?}", p.warnings);
        assert!(
            overlap[0].contains(&format!("{} pairs", n - 1)) || n == 2,
            "{}",
            overlap[0]
        );
        assert!(overlap[0].len() < 600, "bounded text: {}", overlap[0].len());
    }
}

#[test]
fn placements_that_overlap_without_coinciding_are_found_and_touching_ones_are_not() {
    // the second tetrahedron shifted by 0.1 overlaps the first; the third, 5 away, not
    let mut s = coincident(3);
    s.placements[1].transform[3] = [0.1, 0.0, 0.0];
    s.placements[2].transform[3] = [5.0, 0.0, 0.0];
    let p = compute_scene(&s, &Request::default())
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    let w: Vec<_> = p
        .warnings
        .iter()
        .filter(|w| w.contains("overlap"))
        .collect();
    assert_eq!(w.len(), 1, "{:?}", p.warnings);
    assert!(
        w[0].contains("'t0'") && w[0].contains("'t1'") && !w[0].contains("'t2'"),
        "{}",
        w[0]
    );
    // two unit boxes side by side share a face: they touch, they do not overlap
    let cube = Scene {
        shapes: vec![shape(box_mesh([0.5; 3], [1.0; 3]))],
        placements: (0..2)
            .map(|k| Placement {
                shape: 0,
                transform: [
                    [1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                    [0.0, 0.0, 1.0],
                    [k as f64, 0.0, 0.0],
                ],
                item: k,
            })
            .collect(),
        items: vec!["a".into(), "b".into()],
        ..Scene::default()
    };
    let p = compute_scene(&cube, &Request::default())
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    assert_eq!(p.volume, 2.0);
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
}

#[test]
fn an_inside_out_shape_is_turned_once_and_said_once() {
    let mut s = coincident(0);
    s.shapes = vec![shape(tetrahedron().flipped())];
    for k in 0..4 {
        s.placements.push(Placement {
            shape: 0,
            transform: [
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
                [3.0 * k as f64, 0.0, 0.0],
            ],
            item: k,
        });
        s.items.push(format!("t{k}"));
    }
    let p = compute_scene(&s, &Request::default())
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    assert!((p.volume - 4.0 / 6.0).abs() < 1e-15);
    assert_eq!(p.repairs.components_flipped, 4);
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert!(
        p.warnings[0].starts_with("part 't0' and 3 more placements of its mesh: "),
        "{}",
        p.warnings[0]
    );
}

#[test]
fn what_the_shapes_cannot_answer_is_left_to_the_expanded_surface() {
    // an open shape: the whole surface decides (its placements may close it)
    let mut open = coincident(2);
    open.shapes[0].faces.truncate(9);
    open.shapes[0].materials.truncate(3);
    assert!(compute_scene(&open, &Request::default()).unwrap().is_none());
    // repairs of the whole, moments, shells, densities per part: expanded
    let s = coincident(2);
    let mut holes = Request::default();
    holes.solid.close_holes = true;
    assert!(compute_scene(&s, &holes).unwrap().is_none());
    let moments = Request {
        order: Some(2),
        ..Request::default()
    };
    assert!(compute_scene(&s, &moments).unwrap().is_none());
    let mut parts = Request::default();
    parts.parts.mass.push(("t0".into(), 2.0));
    assert!(compute_scene(&s, &parts).unwrap().is_none());
    // a scene placing nothing twice is the flat path's already
    assert!(compute_scene(&coincident(1), &Request::default())
        .unwrap()
        .is_none());
    // a bad request is refused as it would be expanded
    let bad = Request {
        mass: Some(-1.0),
        ..Request::default()
    };
    assert!(compute_scene(&s, &bad).is_err());
}

#[test]
fn collada_instance_nodes_are_placements_of_one_geometry() {
    // a tetrahedron geometry in a node instanced three times: moved, scaled 2 along z,
    // and mirrored in x (its faces wound back)
    let dae = br##"<COLLADA><asset><unit meter="1"/></asset>
      <library_geometries><geometry id="tet"><mesh>
        <source id="p"><float_array id="a" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
          <technique_common><accessor source="#a" count="4" stride="3"/></technique_common>
        </source>
        <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
        <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/>
          <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
      </mesh></geometry></library_geometries>
      <library_nodes><node id="part" name="part"><instance_geometry url="#tet"/></node></library_nodes>
      <library_visual_scenes><visual_scene id="s">
        <node name="a"><translate>3 0 0</translate><instance_node url="#part"/></node>
        <node name="b"><scale>1 1 2</scale><instance_node url="#part"/></node>
        <node name="c"><translate>-3 0 0</translate><scale>-1 1 1</scale><instance_node url="#part"/></node>
      </visual_scene></library_visual_scenes>
      <scene><instance_visual_scene url="#s"/></scene></COLLADA>"##;
    use massprop::io::collada::{scene_with, UpAxis};
    let scene = scene_with(dae, UpAxis::AsStored).unwrap();
    assert_eq!((scene.shapes.len(), scene.placements.len()), (1, 3));
    let placed = compute_scene(&scene, &listed())
        .unwrap()
        .unwrap()
        .properties
        .unwrap();
    let flat = compute_loaded(&scene.expand(u64::MAX).unwrap(), &listed())
        .unwrap()
        .properties
        .unwrap();
    agree("whole", &placed, &flat, 1e-15);
    // 1/6 + 2/6 + 1/6, the mirrored one outward
    assert!((placed.volume - 4.0 / 6.0).abs() < 1e-15);
    for (a, b) in placed.parts.iter().zip(&flat.parts) {
        agree(
            &a.name,
            a.properties.as_ref().unwrap(),
            b.properties.as_ref().unwrap(),
            1e-15,
        );
    }
}

#[test]
fn a_placed_scene_gives_the_same_bits_on_any_number_of_threads() {
    // 10 000 placements (several chunks of the summation) of the box, each turned and
    // moved differently
    let mut s = coincident(0);
    s.shapes = vec![shape(box_mesh([0.3, -0.2, 0.7], [1.0, 2.0, 0.5]))];
    for k in 0..10_000 {
        let x = k as f64;
        s.placements.push(Placement {
            shape: 0,
            transform: trs(
                [1.0, 0.1 * x, 0.01 * x, -0.3],
                [1.0, 1.0 + 1e-3 * x, 1.0],
                [3.0 * x, 0.5, x.sqrt()],
            ),
            item: k,
        });
        s.items.push(format!("b{k}"));
    }
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            compute_scene(&s, &listed())
                .unwrap()
                .unwrap()
                .properties
                .unwrap()
        })
    };
    let one = run(1);
    for threads in [2, 3, 8] {
        assert_eq!(run(threads), one, "{threads} threads");
    }
}
