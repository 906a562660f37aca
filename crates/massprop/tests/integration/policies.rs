//! The policies for imperfect meshes, each against an independently derived answer.
use crate::common;

use common::{rotate, rotation, translate, Rng};
use massprop::shapes::{box_mesh, uv_sphere};
use massprop::{Error, MassProperties, Mesh, Region, Remedy, SolidOptions};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

fn max_tensor_rel(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    let scale = (0..3).map(|i| b[i][i].abs()).fold(0.0, f64::max);
    (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (a[i][j] - b[i][j]).abs() / scale)
        .fold(0.0, f64::max)
}

/// A sphere without its north cap, and the same sphere with the cap closed by a fan
/// from one ring vertex (planar, so any triangulation gives the same integrals).
fn capless_sphere() -> (Mesh, Mesh) {
    let (rings, segments) = (24, 40);
    let s = uv_sphere(rings, segments);
    let open = Mesh {
        faces: s
            .faces
            .chunks_exact(3)
            .enumerate()
            .filter(|(k, _)| !(k % 2 == 0 && *k < 2 * segments))
            .flat_map(|(_, t)| t.to_vec())
            .collect(),
        ..s.clone()
    };
    let ring = |j: usize| (1 + j % segments) as u32;
    let mut closed = open.clone();
    for j in 1..segments - 1 {
        closed.faces.extend([ring(0), ring(j), ring(j + 1)]);
    }
    (open, closed)
}

fn close(mesh: &Mesh) -> MassProperties {
    let opts = SolidOptions {
        close_holes: true,
        ..SolidOptions::default()
    };
    MassProperties::from_mesh_with(&mesh.view(), 1.0, &opts)
        .unwrap()
        .0
}

#[test]
fn a_planar_hole_closed_by_centroid_fan_equals_any_other_closing() {
    let (open, closed) = capless_sphere();
    let refused = MassProperties::from_mesh(&open.view(), 1.0).unwrap_err();
    assert!(
        matches!(&refused, Error::NotASolid { report, remedies, .. }
            if report.boundary_edges == 40 && remedies.contains(&Remedy::CloseHoles)),
        "{refused:?}"
    );
    // the core says what would help; the edge says how its users ask for it
    let spelled =
        refused.message_with(&|r| (r == Remedy::CloseHoles).then(|| "--close-holes".into()));
    assert!(
        spelled.contains("40 boundary edges")
            && spelled.contains("close the holes (--close-holes)"),
        "{spelled}"
    );
    let a = close(&open);
    let b = MassProperties::from_mesh(&closed.view(), 1.0).unwrap();
    assert_eq!((a.repairs.holes_closed, a.repairs.faces_added), (1, 40));
    assert!(rel(a.volume, b.volume) < 1e-14, "{} {}", a.volume, b.volume);
    assert!(max_tensor_rel(&a.inertia, &b.inertia) < 1e-14);
    assert!(rel(a.center_of_mass[2], b.center_of_mass[2]) < 1e-13);
    assert!(a.warnings[0].starts_with("1 hole was closed with 40 triangles"));
}

#[test]
fn closing_holes_does_not_depend_on_where_the_part_is() {
    let (open, _) = capless_sphere();
    let here = close(&open);
    let mut rng = Rng::new(7);
    let r = rotation(&mut rng);
    for offset in [1e3, 1e6] {
        let moved = translate(&rotate(&open, r), [offset, -0.5 * offset, 0.25 * offset]);
        let there = close(&moved);
        assert!(rel(there.volume, here.volume) < 1e-12, "{offset}");
        let back: Vec<f64> = there.principal.moments.to_vec();
        for k in 0..3 {
            assert!(
                rel(back[k], here.principal.moments[k]) < 1e-11,
                "{offset} {back:?}"
            );
        }
    }
}

#[test]
fn a_cube_shell_has_the_textbook_inertia() {
    // thin-walled cube of side a: I = 5/18 m a² about any central axis
    let a = 2.0;
    let cube = box_mesh([10.0, -3.0, 7.0], [a; 3]);
    let sigma = 0.25;
    let p = MassProperties::of_shell(&cube.view(), sigma).unwrap();
    assert_eq!(p.region, Region::Surface);
    assert_eq!(p.volume, 0.0);
    assert!(rel(p.mass, sigma * 6.0 * a * a) < 1e-15);
    for k in 0..3 {
        assert!(rel(p.inertia[k][k], 5.0 / 18.0 * p.mass * a * a) < 1e-14);
        assert!(rel(p.center_of_mass[k], [10.0, -3.0, 7.0][k]) < 1e-15);
    }
    // an open box is still a shell: orientation and holes do not matter
    let open = Mesh {
        faces: cube.faces[6..].to_vec(),
        ..cube.clone()
    };
    let q = MassProperties::of_shell(&open.flipped().view(), sigma).unwrap();
    assert!(rel(q.mass, sigma * 5.0 * a * a) < 1e-15);
}

#[test]
fn a_thin_spherical_shell_tends_to_two_thirds_m_r_squared() {
    let s = uv_sphere(200, 400);
    let p = MassProperties::of_shell(&s.view(), 1.0).unwrap();
    // area and inertia of the inscribed polyhedron converge quadratically
    assert!(rel(p.area, 4.0 * std::f64::consts::PI) < 1e-3);
    for k in 0..3 {
        assert!(rel(p.principal.moments[k], 2.0 / 3.0 * p.mass) < 1e-3);
    }
}

#[test]
fn the_hull_of_a_dented_box_is_the_box() {
    let b = box_mesh([0.0; 3], [2.0, 3.0, 4.0]);
    // push one corner inward: no longer convex, smaller
    let dented = b.map_vertices(|p| {
        if p == [1.0, 1.5, 2.0] {
            [0.5, 0.5, 0.5]
        } else {
            p
        }
    });
    let (dent, _) =
        MassProperties::from_mesh_with(&dented.view(), 1.0, &SolidOptions::default()).unwrap();
    assert!(dent.volume < 24.0);
    let mut with_extra = b.clone();
    with_extra.vertices.extend([1.0, 1.5, 2.0]); // the lost corner, as a loose vertex
    with_extra.faces.extend([0, 1, 8]);
    let opts = SolidOptions {
        hull: true,
        ..SolidOptions::default()
    };
    let (h, report) = MassProperties::from_mesh_with(&with_extra.view(), 1.0, &opts).unwrap();
    assert!(!report.watertight);
    let whole = MassProperties::from_mesh(&b.view(), 1.0).unwrap();
    assert!(rel(h.volume, 24.0) < 1e-15);
    assert!(max_tensor_rel(&h.inertia, &whole.inertia) < 1e-15);
    assert_eq!(h.repairs.hull, Some((8, 12)));
    assert!(h.warnings[0].contains("convex hull"));
}

#[test]
fn adding_parts_equals_integrating_them_together() {
    let mut rng = Rng::new(3);
    let r = rotation(&mut rng);
    let a = rotate(&box_mesh([1.0, 2.0, 3.0], [1.0, 2.0, 0.5]), r);
    let b = rotate(&uv_sphere(12, 16), r).map_vertices(|p| [p[0] + 5.0, p[1], p[2] - 1.0]);
    let mut both = a.clone();
    let n = (a.vertices.len() / 3) as u32;
    both.vertices.extend(&b.vertices);
    both.faces.extend(b.faces.iter().map(|i| i + n));
    let pa = MassProperties::from_mesh(&a.view(), 2.0).unwrap();
    let pb = MassProperties::from_mesh(&b.view(), 2.0).unwrap();
    let sum = (&pa + &pb).unwrap();
    let direct = MassProperties::from_mesh(&both.view(), 2.0).unwrap();
    assert!(rel(sum.mass, direct.mass) < 1e-15);
    assert!(max_tensor_rel(&sum.inertia, &direct.inertia) < 1e-14);
    for k in 0..3 {
        assert!((sum.center_of_mass[k] - direct.center_of_mass[k]).abs() < 1e-14);
        let (u, v) = (sum.principal.axis(k), direct.principal.axis(k));
        let dot: f64 = (0..3).map(|i| u[i] * v[i]).sum();
        assert!(dot > 1.0 - 1e-12, "axis {k}: {u:?} vs {v:?}");
    }
    // different densities: the mass and the first moment weigh each part
    let heavy = pb.scaled_density(6.0);
    let mixed = (&pa + &heavy).unwrap();
    assert!(rel(mixed.mass, pa.mass + 3.0 * pb.mass) < 1e-15);
    assert!(rel(mixed.density, mixed.mass / (pa.volume + pb.volume)) < 1e-15);
    let shell = MassProperties::of_shell(&b.view(), 1.0).unwrap();
    assert!(matches!(&pa + &shell, Err(Error::InvalidArgument(_))));
}

#[test]
fn a_weld_tolerance_joins_a_cracked_soup_without_moving_it() {
    // every face with its own vertices, moved by up to 1e-9: no two copies are equal
    let b = box_mesh([0.0; 3], [1.0; 3]);
    let mut rng = Rng::new(11);
    let soup = Mesh {
        vertices: b
            .faces
            .iter()
            .flat_map(|&i| {
                let p = b.view().vertex(i as usize);
                p.map(|c| c + 1e-9 * (rng.f64() - 0.5))
            })
            .collect(),
        faces: (0..36).collect(),
        ..Mesh::default()
    };
    assert!(MassProperties::from_mesh(&soup.view(), 1.0).is_err());
    let opts = SolidOptions {
        weld_tolerance: 1e-6,
        ..SolidOptions::default()
    };
    let (p, report) = MassProperties::from_mesh_with(&soup.view(), 1.0, &opts).unwrap();
    assert!(report.ok() && report.welded_vertices == 8, "{report:?}");
    // the soup's own (cracked) geometry is what was integrated
    let raw = MassProperties::from_mesh_unchecked(&soup.view(), 1.0).unwrap();
    assert_eq!(p.volume, raw.volume);
    assert!(rel(p.volume, 1.0) < 1e-8);
}

#[test]
fn units_scale_every_quantity_by_its_dimension() {
    // a 10 × 20 × 40 mm steel block: 8 cm³ × 7850 kg/m³
    let b = box_mesh([5.0, 10.0, 20.0], [10.0, 20.0, 40.0]);
    let p = MassProperties::from_mesh(&b.view(), 1.0).unwrap();
    let si = p
        .scaled(massprop::LengthUnit::Mm.metres())
        .scaled_density(7850.0);
    assert!(rel(si.mass, 8e-6 * 7850.0) < 1e-15);
    let (m, x, y, z) = (si.mass, 0.01, 0.02, 0.04);
    assert!(rel(si.inertia[0][0], m * (y * y + z * z) / 12.0) < 1e-15);
    assert!(rel(si.inertia[2][2], m * (x * x + y * y) / 12.0) < 1e-15);
    assert!(rel(si.center_of_mass[2], 0.02) < 1e-15);
}
