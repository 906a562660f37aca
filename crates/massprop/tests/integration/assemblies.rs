//! Assemblies: parts touching along faces, edges and corners are closed cycles and get
//! an answer, split into their parts; overlaps are warned about. Values are closed
//! forms (unions of boxes) and exact rational arithmetic on the same float vertices.
#![allow(clippy::needless_range_loop)]
use crate::common;
use common::*;
use massprop::shapes::box_mesh;
use massprop::surface::orient::body_labels;
use massprop::surface::topology::check;
use massprop::{Error, MassProperties, Mesh};

/// The meshes side by side in one vertex list (positions repeat; the check welds them).
fn join(meshes: &[Mesh]) -> Mesh {
    let mut out = Mesh::default();
    for m in meshes {
        let base = (out.vertices.len() / 3) as u32;
        out.vertices.extend(&m.vertices);
        out.faces.extend(m.faces.iter().map(|i| i + base));
    }
    out
}

/// The unit cube with its lowest corner at `at`.
fn cube(at: [f64; 3]) -> Mesh {
    box_mesh(at.map(|x| x + 0.5), [1.0; 3])
}

/// A box from its lowest to its highest corner.
fn block(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    box_mesh(
        std::array::from_fn(|k| 0.5 * (lo[k] + hi[k])),
        std::array::from_fn(|k| hi[k] - lo[k]),
    )
}

fn props(m: &Mesh) -> MassProperties {
    MassProperties::from_mesh(&m.view(), 1.0).unwrap()
}

/// Volume, centre of mass and inertia match the box unions' closed form to rounding.
fn assert_same_body(got: &MassProperties, want: &MassProperties) {
    let scale = want.inertia[0][0].abs().max(want.inertia[2][2].abs());
    assert!(
        (got.volume - want.volume).abs() <= 1e-14 * want.volume,
        "{got:?}"
    );
    for k in 0..3 {
        assert!((got.center_of_mass[k] - want.center_of_mass[k]).abs() < 1e-14);
        for j in 0..3 {
            assert!(
                (got.inertia[k][j] - want.inertia[k][j]).abs() <= 1e-14 * scale,
                "{:?} vs {:?}",
                got.inertia,
                want.inertia
            );
        }
    }
}

#[test]
fn two_cubes_sharing_a_face_are_closed_two_parts_and_one_box() {
    let two = join(&[cube([0.0; 3]), cube([0.0, 0.0, 1.0])]);
    let r = check(&two.view());
    // the shared square: its 4 sides and its diagonal have four faces each
    assert!(r.closed && r.ok() && !r.manifold, "{r:?}");
    assert_eq!((r.nonmanifold_edges, r.unbalanced_edges), (5, 0));
    assert_eq!(r.components, 2, "split along the shared face");
    let p = props(&two);
    assert_same_body(&p, &props(&block([0.0; 3], [1.0, 1.0, 2.0])));
    assert!(
        p.warnings
            .iter()
            .any(|w| w.starts_with("parts touch along 5 edges")),
        "{:?}",
        p.warnings
    );
    let (labels, n) = body_labels(&two.view(), 0.0);
    assert_eq!(n, 2);
    assert!(labels[..12].iter().all(|&l| l == 0) && labels[12..].iter().all(|&l| l == 1));
}

#[test]
fn cubes_sharing_an_edge_or_a_corner_are_closed() {
    let edge = join(&[cube([0.0; 3]), cube([1.0, 1.0, 0.0])]);
    let r = check(&edge.view());
    assert!(r.ok(), "{r:?}");
    assert_eq!((r.nonmanifold_edges, r.components), (1, 2));
    let p = props(&edge);
    assert_eq!(p.volume, 2.0);
    // two unit cubes centred at (½, ½, ½) and (3/2, 3/2, ½): each 1/6 about its own
    // centre, plus 1 × (½)² + (½)² for x and y... about the common centre (1, 1, ½)
    let want_xx = 2.0 * (1.0 / 6.0 + 0.25);
    let want_xy = -2.0 * 0.25;
    assert!((p.inertia[0][0] - want_xx).abs() < 1e-14, "{:?}", p.inertia);
    assert!((p.inertia[0][1] - want_xy).abs() < 1e-14, "{:?}", p.inertia);
    assert!((p.inertia[2][2] - 2.0 * (1.0 / 6.0 + 0.5)).abs() < 1e-14);
    let corner = join(&[cube([0.0; 3]), cube([1.0; 3])]);
    let r = check(&corner.view());
    assert!(r.ok() && r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 1);
    let p = props(&corner);
    assert_eq!(p.volume, 2.0);
    assert!(
        p.warnings
            .iter()
            .any(|w| w.contains("parts touch at 1 vertex")),
        "{:?}",
        p.warnings
    );
}

#[test]
fn a_block_filling_half_a_cavity_is_a_third_part() {
    // a 4-cube with a 2-cube cavity, and a 2 × 2 × 1 block lying on the cavity's floor
    let outer = block([0.0; 3], [4.0; 3]);
    let cavity = block([1.0; 3], [3.0; 3]).flipped();
    let slab = block([1.0; 3], [3.0, 3.0, 2.0]);
    let m = join(&[outer.clone(), cavity.clone(), slab.clone()]);
    let r = check(&m.view());
    assert!(r.ok(), "{r:?}");
    assert_eq!(r.components, 3);
    let p = props(&m);
    assert_eq!(p.volume, 64.0 - 8.0 + 4.0);
    // by superposition: outer − cavity + slab, each a closed-form box
    let (o, c, s) = (props(&outer), props(&cavity.flipped()), props(&slab));
    let com: [f64; 3] = std::array::from_fn(|k| {
        (o.volume * o.center_of_mass[k] - c.volume * c.center_of_mass[k]
            + s.volume * s.center_of_mass[k])
            / p.volume
    });
    let izz = o.inertia_wrt_point(com)[2][2] - c.inertia_wrt_point(com)[2][2]
        + s.inertia_wrt_point(com)[2][2];
    assert!((p.center_of_mass[2] - com[2]).abs() < 1e-14);
    assert!(
        (p.inertia[2][2] - izz).abs() < 1e-13 * izz,
        "{} vs {izz}",
        p.inertia[2][2]
    );
    // turned inside out as a whole, or with faces of the block wound against their
    // neighbours, the same body comes back
    assert_eq!(props(&m.flipped()).volume, p.volume);
    // (away from the floor they share: a face wound against its neighbours right where
    // two parts meet cannot be told from the other part's face)
    let mut scrambled = slab.clone();
    scrambled.faces.swap(7, 8); // one triangle of the top
    let q = props(&join(&[outer, cavity, scrambled]));
    assert_eq!(q.volume, p.volume, "{:?}", q.warnings);
    assert_eq!(q.repairs.faces_reoriented, 1);
    assert!(
        q.warnings
            .iter()
            .any(|w| w.contains("as a solid inside the cavity")),
        "{:?}",
        q.warnings
    );
}

#[test]
fn an_inside_out_part_touching_another_is_turned_on_its_own() {
    let m = join(&[cube([0.0; 3]), cube([1.0, 0.0, 0.0]).flipped()]);
    let r = check(&m.view());
    // a closed cycle (A minus B: winding −1 in B), but not a solid as given
    assert!(r.closed && !r.ok(), "{r:?}");
    let p = props(&m);
    assert_same_body(&p, &props(&block([0.0; 3], [2.0, 1.0, 1.0])));
    assert_eq!(p.repairs.components_flipped, 1, "{:?}", p.warnings);
    // and the whole assembly inside out is turned as a whole
    let p = props(&join(&[cube([0.0; 3]), cube([1.0, 0.0, 0.0])]).flipped());
    assert_eq!(p.volume, 2.0);
}

#[test]
fn overlapping_parts_are_warned_about_and_touching_ones_are_not() {
    let m = join(&[cube([0.0; 3]), cube([0.5, 0.25, 0.0])]);
    let p = props(&m);
    assert_eq!(p.volume, 2.0, "each counted whole");
    assert!(
        p.warnings
            .iter()
            .any(|w| w.contains("component 0 and component 1 overlap")),
        "{:?}",
        p.warnings
    );
    let touching = join(&[cube([0.0; 3]), cube([1.0, 0.25, 0.0])]);
    let p = props(&touching);
    assert!(
        p.warnings.iter().all(|w| !w.contains("overlap")),
        "{:?}",
        p.warnings
    );
}

#[test]
fn touching_parts_far_away_and_rotated_match_exact_arithmetic() {
    // an L of three boxes: two share a face, the third shares an edge with the second
    let l = join(&[
        block([0.0; 3], [2.0, 1.0, 1.0]),
        block([0.0, 0.0, 1.0], [2.0, 1.0, 3.0]),
        block([2.0, 1.0, 1.0], [3.0, 2.5, 3.0]),
    ]);
    let mut rng = Rng::new(11);
    for far in [0.0, 1e6, 1e8] {
        let m = translate(
            &rotate(&l, rotation(&mut rng)),
            [far, -0.7 * far, 0.3 * far],
        );
        let p = props(&m);
        let exact = Exact::of(&m);
        assert!(
            rel_error(p.volume, &exact.m0, p.volume) <= 1e-15,
            "far {far}"
        );
        let err = tensor_error(&p.inertia, &exact.inertia());
        assert!(err <= 1e-15, "far {far}: inertia error {err:e}");
    }
}

#[test]
fn a_fin_and_faces_wound_against_their_neighbours_at_a_shared_edge_are_refused() {
    let a = cube([0.0; 3]);
    let mut fin = join(&[a.clone(), cube([1.0, 1.0, 0.0])]);
    // a single triangle hanging off the shared edge: an odd number of faces there
    let top = [1.0, 1.0, 1.0];
    let base = (fin.vertices.len() / 3) as u32;
    fin.vertices
        .extend([1.0, 1.0, 0.0, top[0], top[1], top[2], 1.5, 0.5, 0.5]);
    fin.faces.extend([base, base + 1, base + 2]);
    let r = check(&fin.view());
    assert!(!r.closed && r.odd_edges == 1, "{r:?}");
    let Err(e @ Error::NotASolid { .. }) = MassProperties::from_mesh(&fin.view(), 1.0) else {
        panic!("a fin was integrated");
    };
    let m = e.to_string();
    assert!(m.contains("odd number of faces"), "{m}");
    // one face of the second cube turned: the shared edge is unbalanced, re-oriented
    let mut turned = join(&[a, cube([1.0, 1.0, 0.0])]);
    turned.faces.swap(12 * 3 + 1, 12 * 3 + 2);
    let r = check(&turned.view());
    assert!(!r.closed && r.unbalanced_edges > 0, "{r:?}");
    let p = props(&turned);
    assert_eq!((p.volume, p.repairs.faces_reoriented), (2.0, 1));
}

mod hammer {
    use super::*;
    use massprop::body::materials::Density;
    use massprop::body::parts::PartRequest;
    use massprop::{compute, Part, Request};
    use num_rational::BigRational;

    /// Head, shaft and grip: the shaft's top is inside the head's bottom face, the grip
    /// shares the shaft's whole bottom face (four faces on each of its edges).
    fn hammer() -> (Mesh, Vec<Mesh>, Vec<Part>) {
        let pieces = vec![
            block([-2.0, -0.5, 4.0], [2.0, 0.5, 5.0]),
            block([-0.25, -0.25, 0.0], [0.25, 0.25, 4.0]),
            block([-0.25, -0.25, -2.0], [0.25, 0.25, 0.0]),
        ];
        let names = ["head", "shaft", "grip"]
            .iter()
            .enumerate()
            .map(|(k, n)| Part {
                name: n.to_string(),
                faces: 12 * k..12 * (k + 1),
            })
            .collect();
        (join(&pieces), pieces, names)
    }

    fn request(parts: Vec<Part>, density: &[(&str, Density)]) -> Request {
        Request {
            parts: PartRequest {
                names: parts,
                density: density
                    .iter()
                    .map(|(n, d)| (n.to_string(), d.clone()))
                    .collect(),
                ..PartRequest::default()
            },
            ..Request::default()
        }
    }

    /// Σ ρ_k × the exact moments of part k.
    fn weighted(pieces: &[Mesh], rho: &[f64]) -> Exact {
        let mut all: Option<Exact> = None;
        for (m, &r) in pieces.iter().zip(rho) {
            let e = Exact::of(m);
            let r = rational(r);
            let scaled = Exact {
                m0: &e.m0 * &r,
                m1: std::array::from_fn(|p| &e.m1[p] * &r),
                m2: std::array::from_fn(|p| std::array::from_fn(|q| &e.m2[p][q] * &r)),
            };
            all = Some(match all {
                None => scaled,
                Some(a) => Exact {
                    m0: &a.m0 + &scaled.m0,
                    m1: std::array::from_fn(|p| &a.m1[p] + &scaled.m1[p]),
                    m2: std::array::from_fn(|p| {
                        std::array::from_fn(|q| &a.m2[p][q] + &scaled.m2[p][q])
                    }),
                },
            });
        }
        all.unwrap()
    }

    #[test]
    fn three_densities_far_away_and_rotated_match_exact_arithmetic() {
        let (_, pieces, parts) = hammer();
        let rho = [7.85, 2.7, 1.1];
        let mut rng = Rng::new(5);
        for far in [0.0, 1e5, 1e8] {
            let r = rotation(&mut rng);
            let t = [far, 0.6 * far, -0.8 * far];
            let moved: Vec<Mesh> = pieces.iter().map(|m| translate(&rotate(m, r), t)).collect();
            let req = request(
                parts.clone(),
                &[
                    ("head", Density::Value(rho[0])),
                    ("shaft", Density::Value(rho[1])),
                    ("grip", Density::Value(rho[2])),
                ],
            );
            let p = compute(&join(&moved).view(), &req)
                .unwrap()
                .properties
                .unwrap();
            let exact = weighted(&moved, &rho);
            assert!(
                rel_error(p.mass, &exact.m0, p.mass) <= 1e-15,
                "far {far}: mass"
            );
            let c = exact.center();
            let size: f64 = 5.0;
            for k in 0..3 {
                let scale = size.max(far);
                assert!(
                    rel_error(p.center_of_mass[k], &c[k], scale) <= 1e-15,
                    "far {far}: com"
                );
            }
            let err = tensor_error(&p.inertia, &exact.inertia());
            assert!(err <= 1e-15, "far {far}: inertia error {err:e}");
            let volume: BigRational = moved.iter().map(|m| Exact::of(m).m0).sum();
            assert!(rel_error(p.volume, &volume, p.volume) <= 1e-15);
            // each part on its own, with its own density
            let names: Vec<&str> = p.parts.iter().map(|q| q.name.as_str()).collect();
            assert_eq!(names, ["head", "shaft", "grip"]);
            for (q, (m, &r)) in p.parts.iter().zip(moved.iter().zip(&rho)) {
                let own = q.properties.as_ref().unwrap();
                assert!(q.closed);
                assert_eq!(own.density, r);
                let v = Exact::of(m).m0;
                assert!(rel_error(own.volume, &v, own.volume) <= 1e-14);
            }
        }
    }

    #[test]
    fn materials_need_the_unit_and_give_si() {
        let (m, pieces, parts) = hammer();
        let mut req = request(
            parts,
            &[
                ("head", Density::Named("steel".into())),
                ("shaft", Density::Named("aluminium".into())),
                ("grip", Density::Named("1100".into())),
            ],
        );
        assert!(matches!(
            compute(&m.view(), &req),
            Err(Error::MaterialNeedsUnit { .. })
        ));
        req.unit = Some("mm".into());
        let p = compute(&m.view(), &req).unwrap().properties.unwrap();
        let v: Vec<f64> = pieces.iter().map(|m| props(m).volume * 1e-9).collect();
        let want = 7850.0 * v[0] + 2700.0 * v[1] + 1100.0 * v[2];
        assert!(
            (p.mass - want).abs() <= 1e-15 * want,
            "{} vs {want}",
            p.mass
        );
        assert_eq!(p.parts[0].material.as_deref(), Some("steel"));
        assert_eq!(p.parts[2].material, None);
        assert!(p.unit.is_some());
        // a known mass instead of a density: the grip weighs 0.5 g
        req.parts.density.pop();
        req.parts.mass.push(("grip".into(), 0.0005));
        let q = compute(&m.view(), &req).unwrap().properties.unwrap();
        let want = 7850.0 * v[0] + 2700.0 * v[1] + 0.0005;
        assert!((q.mass - want).abs() <= 1e-15 * want);
        let grip = q.parts[2].properties.as_ref().unwrap();
        assert!((grip.density - 0.0005 / v[2]).abs() <= 1e-12 * grip.density);
    }

    #[test]
    fn one_density_for_all_parts_is_the_mesh_integrated_as_one() {
        let (m, _, parts) = hammer();
        let mut req = request(parts, &[]);
        req.parts.list = true;
        let p = compute(&m.view(), &req).unwrap().properties.unwrap();
        let whole = props(&m);
        assert_eq!((p.volume, p.inertia), (whole.volume, whole.inertia));
        assert_eq!(p.parts.len(), 3);
        // every part named with one value is the same
        req.parts.density = ["head", "shaft", "grip"]
            .map(|n| (n.to_string(), Density::Value(2.0)))
            .to_vec();
        let q = compute(&m.view(), &req).unwrap().properties.unwrap();
        assert_eq!(q.mass, 2.0 * whole.volume);
    }

    #[test]
    fn wrong_names_and_missing_densities_are_refused_with_the_part_names() {
        let (m, _, parts) = hammer();
        let req = request(parts.clone(), &[("hed", Density::Value(1.0))]);
        let e = compute(&m.view(), &req).unwrap_err().to_string();
        assert!(
            e.contains("no part is named 'hed'") && e.contains("'head', 'shaft', 'grip'"),
            "{e}"
        );
        let req = request(parts.clone(), &[("head", Density::Value(7.0))]);
        let e = compute(&m.view(), &req).unwrap_err().to_string();
        assert!(e.contains("no density for parts 'shaft', 'grip'"), "{e}");
        let mut req = request(parts, &[("head", Density::Value(7.0))]);
        req.parts.default = true;
        let p = compute(&m.view(), &req).unwrap().properties.unwrap();
        assert_eq!(p.parts[1].properties.as_ref().unwrap().density, 1.0);
    }

    #[test]
    fn bodies_are_the_parts_when_the_file_names_none() {
        let (m, pieces, _) = hammer();
        let req = request(
            Vec::new(),
            &[
                ("body 0", Density::Value(3.0)),
                ("body 2", Density::Value(5.0)),
            ],
        );
        let mut req = req;
        req.parts.default = true;
        let p = compute(&m.view(), &req).unwrap().properties.unwrap();
        let v: Vec<f64> = pieces.iter().map(|m| props(m).volume).collect();
        let want = 3.0 * v[0] + v[1] + 5.0 * v[2];
        assert!(
            (p.mass - want).abs() <= 1e-14 * want,
            "{} vs {want}",
            p.mass
        );
    }

    #[test]
    fn overlapping_named_parts_are_warned_by_name() {
        let pieces = [cube([0.0; 3]), cube([0.5, 0.5, 0.5])];
        let parts = vec![
            Part {
                name: "left".into(),
                faces: 0..12,
            },
            Part {
                name: "right".into(),
                faces: 12..24,
            },
        ];
        let mut req = request(parts, &[("left", Density::Value(2.0))]);
        req.parts.default = true;
        let p = compute(&join(&pieces).view(), &req)
            .unwrap()
            .properties
            .unwrap();
        assert!(
            p.warnings
                .iter()
                .any(|w| w.contains("part 'left' and part 'right' overlap")),
            "{:?}",
            p.warnings
        );
    }
}
