//! Closed forms, invariances and refusals of the public API.
#![allow(clippy::needless_range_loop)]
use crate::common;
use common::*;
use massprop::shapes::{box_mesh, uv_sphere};
use massprop::{
    EquivalentPrimitive, Error, MassProperties, Match, Mesh, Moments, Region, Remedy, Shape,
};
use std::f64::consts::PI;

fn props(m: &Mesh) -> MassProperties {
    MassProperties::from_mesh(&m.view(), 1.0).unwrap()
}

#[test]
fn box_with_density_and_mass() {
    let p =
        MassProperties::from_mesh(&box_mesh([1.0, 2.0, 3.0], [2.0, 4.0, 6.0]).view(), 7.0).unwrap();
    assert_eq!(p.volume, 48.0);
    assert_eq!(p.area, 2.0 * (8.0 + 12.0 + 24.0));
    assert_eq!(p.mass, 336.0);
    assert_eq!(p.center_of_mass, [1.0, 2.0, 3.0]);
    let want = [
        336.0 / 12.0 * (16.0 + 36.0),
        336.0 / 12.0 * (4.0 + 36.0),
        336.0 / 12.0 * (4.0 + 16.0),
    ];
    for k in 0..3 {
        assert!((p.inertia[k][k] - want[k]).abs() <= 1e-13 * want[0]);
    }
    // m/12 = 28: principal moments 28 × (4 + 16, 4 + 36, 16 + 36), ascending
    for (got, want) in p.principal.moments.iter().zip([560.0, 1120.0, 1456.0]) {
        assert!(
            (got - want).abs() <= 1e-13 * want,
            "{:?}",
            p.principal.moments
        );
    }
    let q = p.with_mass(48.0).unwrap();
    assert_eq!(q.density, 1.0);
    assert!((q.inertia[2][2] - 20.0 * 4.0).abs() < 1e-12);
    // parallel axis: about a corner of the box
    let at = p.inertia_wrt_point([0.0, 0.0, 0.0]);
    assert!((at[0][0] - (want[0] + 336.0 * (4.0 + 9.0))).abs() < 1e-10);
    assert!((at[0][1] - (-336.0 * 1.0 * 2.0)).abs() < 1e-10);
}

#[test]
fn unit_tetrahedron_exact_values_and_repeated_moments() {
    let tet = Mesh::from_points(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        &[[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    );
    let p = props(&tet);
    assert!((p.volume - 1.0 / 6.0).abs() < 1e-17);
    assert!(p.center_of_mass.iter().all(|c| (c - 0.25).abs() < 1e-16));
    // per unit density: ∫(y²+z²) about the centroid = 1/80, −∫xy = +1/480
    assert!((p.inertia[0][0] - 1.0 / 80.0).abs() < 1e-17);
    assert!((p.inertia[0][1] - 1.0 / 480.0).abs() < 1e-17);
    // eigenvalues 1/96 (twice) and 1/60 along (1,1,1)
    let l = p.principal.moments;
    assert!((l[0] - 1.0 / 96.0).abs() < 1e-17 && (l[1] - 1.0 / 96.0).abs() < 1e-17);
    assert!((l[2] - 1.0 / 60.0).abs() < 1e-17);
    assert_eq!(p.principal.repeated, [true, false]);
    let e = p.principal.axis(2);
    let s = 1.0 / 3f64.sqrt();
    assert!(e.iter().all(|x| (x.abs() - s).abs() < 1e-15));
    // the mass lies towards the origin corner: the third moment along +(1,1,1) is negative
    assert!(e[0] < 0.0, "{e:?}");
}

fn convergence(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| w[0] / w[1]).collect()
}

#[test]
fn spheres_converge_quadratically() {
    let mut ev = Vec::new();
    let mut ei = Vec::new();
    for k in [16, 32, 64, 128] {
        let p = props(&uv_sphere(k, 2 * k));
        ev.push((p.volume - 4.0 * PI / 3.0).abs());
        ei.push((p.principal.moments[2] - 0.4 * 4.0 * PI / 3.0).abs());
    }
    for r in convergence(&ev).into_iter().chain(convergence(&ei)) {
        assert!((3.6..4.4).contains(&r), "ratio {r}: {ev:?} {ei:?}");
    }
}

#[test]
fn tori_converge_to_pappus() {
    let (big, small) = (3.0, 1.0);
    let mut errs = Vec::new();
    for n in [32, 64, 128] {
        let p = props(&torus(big, small, 2 * n, n));
        let v = 2.0 * PI * PI * big * small * small;
        let izz = v * (big * big + 0.75 * small * small);
        let ixx = v * (0.5 * big * big + 0.625 * small * small);
        errs.push(
            ((p.volume - v) / v).abs()
                + ((p.inertia[2][2] - izz) / izz).abs()
                + ((p.inertia[0][0] - ixx) / ixx).abs(),
        );
        assert!(p.principal.repeated[0], "a torus about z has λx = λy");
    }
    for r in convergence(&errs) {
        assert!((3.6..4.4).contains(&r), "{errs:?}");
    }
}

#[test]
fn splitting_a_solid_adds_up() {
    let whole = Moments::of_mesh(
        &box_mesh([0.0, 0.0, 0.0], [2.0, 1.0, 1.0]).view(),
        6,
        Region::Solid,
    )
    .unwrap();
    let a = Moments::of_mesh(
        &box_mesh([-0.5, 0.0, 0.0], [1.0, 1.0, 1.0]).view(),
        6,
        Region::Solid,
    )
    .unwrap();
    let b = Moments::of_mesh(
        &jittered_box([1.0; 3], 5, [0.0, -0.5, -0.5], 1).view(),
        6,
        Region::Solid,
    )
    .unwrap();
    let (w, a, b) = (
        whole.about_point([0.1; 3]),
        a.about_point([0.1; 3]),
        b.about_point([0.1; 3]),
    );
    for ((e, x), (y, z)) in w.iter().zip(a.values().into_iter().zip(b.values())) {
        assert!(
            (x - (y + z)).abs() <= 1e-14 * x.abs().max(1e-3),
            "{e:?}: {x} vs {y} + {z}"
        );
    }
}

#[test]
fn scaling_multiplies_moments_by_s_to_the_3_plus_n() {
    let blob = blob(20, 4);
    let m = Moments::of_mesh(&blob.view(), 8, Region::Solid)
        .unwrap()
        .about_point([0.0; 3]);
    // by a power of two every operation scales exactly
    let m2 = Moments::of_mesh(
        &blob.map_vertices(|p| p.map(|x| 4.0 * x)).view(),
        8,
        Region::Solid,
    )
    .unwrap()
    .about_point([0.0; 3]);
    for ((e, x), (_, y)) in m.iter().zip(m2.iter()) {
        assert_eq!(y, x * 4f64.powi(3 + (e[0] + e[1] + e[2]) as i32), "{e:?}");
    }
    let m3 = Moments::of_mesh(
        &blob.map_vertices(|p| p.map(|x| 3.0 * x)).view(),
        8,
        Region::Solid,
    )
    .unwrap()
    .about_point([0.0; 3]);
    for ((e, x), (_, y)) in m.iter().zip(m3.iter()) {
        let want = x * 3f64.powi(3 + (e[0] + e[1] + e[2]) as i32);
        assert!(
            (y - want).abs() <= 1e-13 * want.abs().max(1e-2 * 3f64.powi(11)),
            "{e:?}"
        );
    }
}

#[test]
fn rotation_turns_the_tensor_and_the_axes() {
    let mut rng = Rng::new(21);
    let body = blob(30, 8);
    let p = props(&body);
    for _ in 0..5 {
        let r = rotation(&mut rng);
        let q = props(&rotate(&body, r));
        let scale = p.principal.moments[2];
        for i in 0..3 {
            for j in 0..3 {
                let want: f64 = (0..3)
                    .flat_map(|a| (0..3).map(move |b| (a, b)))
                    .map(|(a, b)| r[i][a] * p.inertia[a][b] * r[j][b])
                    .sum();
                assert!((q.inertia[i][j] - want).abs() <= 1e-14 * scale);
            }
            // the sign rule follows the body: rotated axis k equals R times axis k
            for k in 0..3 {
                let want: f64 = (0..3).map(|a| r[i][a] * p.principal.axis(k)[a]).sum();
                assert!((q.principal.axis(k)[i] - want).abs() < 1e-9, "axis {k}");
            }
        }
    }
}

#[test]
fn principal_frame_is_a_signed_proper_rotation() {
    let p = props(&blob(30, 2));
    let r = p.principal.axes;
    let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    assert!((det - 1.0).abs() < 1e-14);
    let l = p.principal.moments;
    for i in 0..3 {
        for j in 0..3 {
            let back: f64 = (0..3).map(|k| r[i][k] * l[k] * r[j][k]).sum();
            assert!((back - p.inertia[i][j]).abs() < 1e-15 * l[2]);
        }
    }
    // the blob is skewed along every principal axis: each axis is signed so its third
    // central moment is positive, except that when the three signs make a left-handed
    // frame the least skewed one yields to handedness
    use massprop::body::principal::third_moment_along;
    use massprop::SignRule;
    let rules = p.principal.sign_rule;
    let skewed = rules.iter().filter(|&&r| r == SignRule::Skewness).count();
    assert!(
        skewed >= 2,
        "the skewness rule was not exercised: {rules:?}"
    );
    let t: Vec<f64> = (0..3)
        .map(|k| third_moment_along(p.principal.axis(k), &p.central_third))
        .collect();
    for k in 0..3 {
        match rules[k] {
            SignRule::Skewness => assert!(t[k] > 0.0, "axis {k}: third moment {}", t[k]),
            SignRule::Handedness => {
                assert!(t[k] < 0.0, "axis {k} yielded needlessly");
                assert!((0..3).all(|j| t[k].abs() <= t[j].abs()), "{t:?}");
            }
            other => panic!("axis {k}: {other:?}"),
        }
    }
    assert!(p.validity().positive_definite && p.validity().triangle_inequality);
}

#[test]
fn inside_out_is_flipped_with_a_warning() {
    let b = box_mesh([0.0; 3], [1.0, 2.0, 3.0]);
    let (p, q) = (props(&b), props(&b.flipped()));
    assert_eq!(p.volume, q.volume);
    assert_eq!(p.inertia, q.inertia);
    assert!(p.warnings.is_empty());
    assert!(q.warnings[0].contains("inside out"), "{:?}", q.warnings);
}

#[test]
fn refusals_say_why() {
    let b = box_mesh([0.0; 3], [1.0; 3]);
    let open = Mesh {
        vertices: b.vertices.clone(),
        faces: b.faces[3..].to_vec(),
        ..Mesh::default()
    };
    match MassProperties::from_mesh(&open.view(), 1.0) {
        Err(e @ Error::NotASolid { .. }) => {
            let m = e.to_string();
            assert!(
                m.contains("3 boundary edges") && m.contains("depends on where the origin is"),
                "{m}"
            );
            let Error::NotASolid {
                report, remedies, ..
            } = e
            else {
                unreachable!()
            };
            assert_eq!((report.boundary_edges, report.nonmanifold_edges), (3, 0));
            assert_eq!(remedies, [Remedy::CloseHoles, Remedy::Shell, Remedy::Hull]);
            assert!(!m.contains("--"), "the core names no flag: {m}");
        }
        other => panic!("{other:?}"),
    }
    // one face wound against its neighbours: re-oriented, same body as the box
    let mut wound = b.clone();
    wound.faces.swap(3, 4);
    let p = MassProperties::from_mesh(&wound.view(), 1.0).unwrap();
    assert_eq!((p.volume, p.inertia), (props(&b).volume, props(&b).inertia));
    assert_eq!(p.repairs.faces_reoriented, 1);
    assert!(
        p.warnings[0].contains("re-oriented outward"),
        "{:?}",
        p.warnings
    );
    // a two-sided fin on an edge (four faces there): a closed cycle whose fin
    // encloses nothing, so the box is the answer, with a note; one side only of the
    // fin leaves three faces on the edge, and holes: refused, saying so
    let mut fin = b.clone();
    fin.vertices.extend([0.5, 0.5, 3.0]);
    fin.faces.extend([0, 1, 8, 1, 0, 8]);
    let p = MassProperties::from_mesh(&fin.view(), 1.0).unwrap();
    assert!((p.volume - 1.0).abs() < 1e-15);
    for k in 0..3 {
        assert!(
            (p.inertia[k][k] - 1.0 / 6.0).abs() < 1e-15,
            "{:?}",
            p.inertia
        );
    }
    assert!(
        p.warnings
            .iter()
            .any(|w| w.starts_with("parts touch along 1 edge")),
        "{:?}",
        p.warnings
    );
    fin.faces.truncate(fin.faces.len() - 3);
    match MassProperties::from_mesh(&fin.view(), 1.0) {
        Err(e @ Error::NotASolid { .. }) => {
            let m = e.to_string();
            assert!(m.contains("odd number of faces"), "{m}");
            assert!(m.contains("2 boundary edges"), "{m}");
        }
        other => panic!("{other:?}"),
    }
    let flat = Mesh::from_points(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        &[[0, 1, 2], [0, 2, 3], [1, 0, 3], [1, 3, 2]],
    );
    match MassProperties::from_mesh(&flat.view(), 1.0) {
        Err(Error::Undefined { reason, report }) => {
            assert!(reason.contains("zero volume"), "{reason}");
            // the refusal carries the check: closed, but the faces cancel
            assert!(
                report.watertight && report.boundary_edges == 0,
                "{report:?}"
            );
        }
        other => panic!("{other:?}"),
    }
    let tri = Mesh::from_points(
        &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2], [0, 2, 1]],
    );
    assert!(
        matches!(MassProperties::from_mesh(&tri.view(), 1.0), Err(Error::Undefined { reason, .. }) if reason.contains("at least 4 vertices"))
    );
    let none = Mesh {
        vertices: b.vertices.clone(),
        faces: vec![],
        ..Mesh::default()
    };
    assert!(MassProperties::from_mesh(&none.view(), 1.0).is_err());
    assert!(matches!(
        MassProperties::from_mesh(&b.view(), -1.0),
        Err(Error::BadValue { what: "density", value, .. }) if value == -1.0
    ));
}

#[test]
fn equivalent_primitives_reproduce_the_principal_moments() {
    let p = MassProperties::from_mesh(&blob(30, 5).view(), 2.7).unwrap();
    for shape in [Shape::Box, Shape::Ellipsoid] {
        for matched in [Match::Density, Match::Mass] {
            let f = EquivalentPrimitive::fit(&p, shape, matched).unwrap();
            assert!(f.dims[0] >= f.dims[1] && f.dims[1] >= f.dims[2]);
            for i in 0..3 {
                for j in 0..3 {
                    assert!(
                        (f.inertia[i][j] - p.inertia[i][j]).abs() <= 1e-12 * p.principal.moments[2],
                        "{shape:?} {matched:?}"
                    );
                }
            }
            let vol = match shape {
                Shape::Box => f.dims.iter().product::<f64>(),
                Shape::Ellipsoid => 4.0 * PI / 3.0 * f.dims.iter().product::<f64>(),
            };
            match matched {
                Match::Mass => assert_eq!(f.mass, p.mass),
                Match::Density => assert!((f.mass - 2.7 * vol).abs() < 1e-12 * f.mass),
            }
            // its mesh has the same inertia (box exactly, ellipsoid to tessellation error)
            let mesh = f.to_mesh(256);
            let q = MassProperties::from_mesh(&mesh.view(), f.mass / vol).unwrap();
            let tol = if shape == Shape::Box { 1e-12 } else { 2e-3 };
            for k in 0..3 {
                assert!(
                    (q.principal.moments[k] - p.principal.moments[k]).abs()
                        <= tol * p.principal.moments[2]
                );
                assert!((q.center_of_mass[k] - p.center_of_mass[k]).abs() <= 1e-9);
            }
        }
    }
    // an ellipsoid mesh gives back (nearly) its own semi-axes
    let e = uv_sphere(128, 256).map_vertices(|p| [3.0 * p[0], 2.0 * p[1], p[2]]);
    let f = EquivalentPrimitive::fit(&props(&e), Shape::Ellipsoid, Match::Density).unwrap();
    for (d, want) in f.dims.iter().zip([3.0, 2.0, 1.0]) {
        assert!((d - want).abs() < 1e-3 * want, "{:?}", f.dims);
    }
}

#[test]
fn flat_bodies_get_a_clear_answer() {
    let mut p = props(&box_mesh([0.0; 3], [1.0; 3]));
    p.principal.moments = [1.0, 1.0, 2.0]; // a lamina: β for the thickness is 0
    let f = EquivalentPrimitive::fit(&p, Shape::Box, Match::Mass).unwrap();
    assert_eq!(f.dims[2], 0.0);
    assert!(f.dims.iter().all(|d| d.is_finite()));
    let e = EquivalentPrimitive::fit(&p, Shape::Box, Match::Density).unwrap_err();
    assert!(e.to_string().contains("flat or needle-like"), "{e}");
    p.principal.moments = [1.0, 1.0, 3.0]; // breaks λ0 + λ1 ≥ λ2
    let e = EquivalentPrimitive::fit(&p, Shape::Ellipsoid, Match::Mass).unwrap_err();
    assert!(e.to_string().contains("triangle inequality"), "{e}");
}

#[test]
fn cracks_are_told_from_holes_and_the_weld_tolerance_that_closes_them_suggested() {
    // a CAD export: the faces around one corner refer to a copy of it 3e-12 away
    let b = box_mesh([5.0; 3], [10.0; 3]);
    let mut cracked = b.clone();
    let corner = cracked.faces[0] as usize;
    let copy: Vec<f64> = (0..3).map(|k| b.vertices[3 * corner + k] + 3e-12).collect();
    cracked.vertices.extend(copy);
    let first = cracked
        .faces
        .iter()
        .position(|&i| i as usize == corner)
        .unwrap();
    cracked.faces[first] = 8;
    let e = MassProperties::from_mesh(&cracked.view(), 1.0).unwrap_err();
    let Error::NotASolid {
        ref report,
        ref remedies,
        ..
    } = e
    else {
        panic!("{e:?}")
    };
    // the crack is 3e-12 √3 wide: twice that, rounded up to a power of ten
    let gap = report.weld_gap.unwrap();
    assert!((gap - 3e-12 * 3f64.sqrt()).abs() < 1e-15, "{report:?}");
    assert_eq!(report.suggested_weld_tolerance(), Some(1e-10));
    assert_eq!(remedies[0], Remedy::WeldTolerance);
    assert!(e.to_string().contains("a weld tolerance of 1e-10"), "{e}");
    let opts = massprop::SolidOptions {
        weld_tolerance: 1e-10,
        ..Default::default()
    };
    let (p, _) = MassProperties::from_mesh_with(&cracked.view(), 1.0, &opts).unwrap();
    assert!((p.volume - 1000.0).abs() < 1e-9);
    // a real hole: no such advice
    let open = Mesh {
        faces: b.faces[6..].to_vec(),
        ..b.clone()
    };
    let r = massprop::surface::topology::check(&open.view());
    assert_eq!(r.weld_gap, None);
}

#[test]
fn volumes_out_of_double_range_say_so_instead_of_flat() {
    for (scale, word) in [(1e110, "overflows"), (1e-110, "underflows")] {
        let b = box_mesh([0.0; 3], [scale; 3]);
        for result in [
            MassProperties::from_mesh(&b.view(), 1.0),
            MassProperties::from_mesh_unchecked(&b.view(), 1.0),
        ] {
            let e = result.unwrap_err().to_string();
            assert!(e.contains(word) && !e.contains("flat"), "{scale}: {e}");
        }
    }
    // a cube 1e100 across is fine: its volume 1e300 is a double
    let p = MassProperties::from_mesh(&box_mesh([0.0; 3], [1e100; 3]).view(), 1.0).unwrap();
    assert!((p.volume / 1e300 - 1.0).abs() < 1e-14);
    let bad = Mesh::from_points(&[[0.0; 3]; 3], &[[0, 1, 3]]);
    let e = bad.try_view().unwrap_err().to_string();
    assert!(
        e.contains("there are only 3 vertices (valid indices: 0 to 2)"),
        "{e}"
    );
}
