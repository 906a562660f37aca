//! Parts whose moments of order ≤ 2 come from another source (a STEP file's B-rep): the
//! results are those moments, with the part's density or mass, the unit and the
//! assembly's composition applied as to a mesh's. The values asserted are closed forms
//! of boxes and spheres, not the meshes' integrals.
use massprop::body::given::GivenMoments;
use massprop::body::materials::Density;
use massprop::body::parts::PartRequest;
use massprop::shapes::{box_mesh, uv_sphere};
use massprop::{compute, Error, MassProperties, Mesh, Part, Request};

/// The meshes in one vertex list, each a named part.
fn parts(named: &[(&str, Mesh)]) -> (Mesh, Vec<Part>) {
    let mut out = Mesh::default();
    let mut list = Vec::new();
    for (name, m) in named {
        let base = (out.vertices.len() / 3) as u32;
        let start = out.faces.len() / 3;
        out.vertices.extend(&m.vertices);
        out.faces.extend(m.faces.iter().map(|i| i + base));
        list.push(Part {
            name: name.to_string(),
            faces: start..out.faces.len() / 3,
        });
    }
    (out, list)
}

/// The exact moments of a solid sphere of radius `r` at `c`: `S = V r²/5 E`.
fn sphere(name: &str, c: [f64; 3], r: f64) -> GivenMoments {
    let v = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let s = v * r * r / 5.0;
    GivenMoments {
        name: name.into(),
        volume: v,
        area: 4.0 * std::f64::consts::PI * r * r,
        center: c,
        second: [[s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, s]],
        source: "the B-rep".into(),
    }
}

/// A uv sphere of radius `r` at `c` (its volume is a few per cent short of the ball's).
fn sphere_mesh(c: [f64; 3], r: f64) -> Mesh {
    let mut m = uv_sphere(16, 32);
    for p in m.vertices.chunks_exact_mut(3) {
        for k in 0..3 {
            p[k] = c[k] + r * p[k];
        }
    }
    m
}

fn request(names: Vec<Part>, given: Vec<GivenMoments>) -> Request {
    Request {
        parts: PartRequest {
            names,
            given,
            list: true,
            ..PartRequest::default()
        },
        ..Request::default()
    }
}

/// The parts' properties with the given moments, and with the meshes' own.
fn with_and_without(
    mesh: &Mesh,
    names: Vec<Part>,
    given: GivenMoments,
) -> (MassProperties, MassProperties) {
    let with = compute(&mesh.view(), &request(names.clone(), vec![given]));
    let without = compute(&mesh.view(), &request(names, Vec::new()));
    (
        with.unwrap().properties.unwrap(),
        without.unwrap().properties.unwrap(),
    )
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn a_part_takes_the_given_moments_and_its_density() {
    let (mesh, names) = parts(&[("ball", sphere_mesh([1.0, 2.0, 3.0], 2.0))]);
    let mut req = request(names, vec![sphere("ball", [1.0, 2.0, 3.0], 2.0)]);
    req.density = Density::Value(7.5);
    let p = compute(&mesh.view(), &req).unwrap().properties.unwrap();
    let v = 4.0 / 3.0 * std::f64::consts::PI * 8.0;
    let m = 7.5 * v;
    assert!(close(p.volume, v, 1e-15), "{}", p.volume);
    assert!(close(p.mass, m, 1e-15));
    for k in 0..3 {
        assert!(
            close(p.inertia[k][k], 0.4 * m * 4.0, 1e-14),
            "{:?}",
            p.inertia
        );
        assert!(close(p.center_of_mass[k], [1.0, 2.0, 3.0][k], 1e-15));
    }
    assert!(close(p.area, 16.0 * std::f64::consts::PI, 1e-15));
    let part = p.parts[0].properties.as_ref().unwrap();
    assert!(close(part.volume, v, 1e-15));
    let said = "volume, area, centre of mass and inertia are the B-rep's (1 of 1 parts)";
    assert!(
        p.warnings.iter().any(|w| w.starts_with(said)),
        "{:?}",
        p.warnings
    );
}

#[test]
fn the_whole_is_composed_from_the_given_parts_in_result_units() {
    // two balls in millimetres, one of steel by density, one of known mass
    let (a, b) = ([0.0, 0.0, 0.0], [30.0, 0.0, 0.0]);
    let (mesh, names) = parts(&[("a", sphere_mesh(a, 10.0)), ("b", sphere_mesh(b, 5.0))]);
    let mut req = request(names, vec![sphere("a", a, 10.0), sphere("b", b, 5.0)]);
    req.unit = Some("mm".into());
    req.parts.density = vec![("a".into(), Density::Value(8000.0))];
    req.parts.mass = vec![("b".into(), 0.25)];
    let p = compute(&mesh.view(), &req).unwrap().properties.unwrap();
    let va = 4.0 / 3.0 * std::f64::consts::PI * 0.01_f64.powi(3);
    let vb = va / 8.0;
    let (ma, mb) = (8000.0 * va, 0.25);
    assert!(close(p.volume, va + vb, 1e-14), "{}", p.volume);
    assert!(close(p.mass, ma + mb, 1e-14), "{}", p.mass);
    let x = mb * 0.03 / (ma + mb);
    assert!(close(p.center_of_mass[0], x, 1e-14));
    // parallel axes about the joint centre: Iyy = Σ (2/5 m r² + m d²)
    let iyy = 0.4 * ma * 1e-4 + ma * x * x + 0.4 * mb * 25e-6 + mb * (0.03 - x).powi(2);
    assert!(
        close(p.inertia[1][1], iyy, 1e-13),
        "{} {iyy}",
        p.inertia[1][1]
    );
    assert!(close(
        p.inertia[0][0],
        0.4 * ma * 1e-4 + 0.4 * mb * 25e-6,
        1e-13
    ));
    let b = p.parts[1].properties.as_ref().unwrap();
    assert!(close(b.density, 0.25 / vb, 1e-14), "{}", b.density);
}

#[test]
fn moments_equal_to_the_meshes_give_the_meshes_answer() {
    let cube = box_mesh([4.0, -1.0, 2.0], [2.0, 3.0, 5.0]);
    let (mesh, names) = parts(&[("box", cube.clone())]);
    let (v, c) = (30.0, [4.0, -1.0, 2.0]);
    let s = |l: f64| v * l * l / 12.0;
    let given = GivenMoments {
        name: "box".into(),
        volume: v,
        area: 2.0 * (6.0 + 10.0 + 15.0),
        center: c,
        second: [[s(2.0), 0.0, 0.0], [0.0, s(3.0), 0.0], [0.0, 0.0, s(5.0)]],
        source: "the B-rep".into(),
    };
    let (with, without) = with_and_without(&mesh, names, given);
    assert!(close(with.volume, without.volume, 1e-15));
    for i in 0..3 {
        assert!(close(
            with.principal.moments[i],
            without.principal.moments[i],
            1e-14
        ));
        for j in 0..3 {
            let scale = without.inertia[2][2];
            assert!((with.inertia[i][j] - without.inertia[i][j]).abs() <= 1e-14 * scale);
            // the axes' signs come from the mesh's third moments in both
            let (a, b) = (with.principal.axes[i][j], without.principal.axes[i][j]);
            assert!(
                (a - b).abs() < 1e-12,
                "{:?} {:?}",
                with.principal,
                without.principal
            );
        }
    }
}

#[test]
fn given_moments_that_are_no_solid_or_of_no_part_are_refused() {
    let (mesh, names) = parts(&[("ball", sphere_mesh([0.0; 3], 1.0))]);
    let mut inside_out = sphere("ball", [0.0; 3], 1.0);
    inside_out.volume = -inside_out.volume;
    let mut nan = sphere("ball", [0.0; 3], 1.0);
    nan.center[1] = f64::NAN;
    for (given, says) in [
        (inside_out, "not positive: the solid is inside out"),
        (nan, "not finite"),
        (sphere("other", [0.0; 3], 1.0), "no part has that name"),
    ] {
        let err = compute(&mesh.view(), &request(names.clone(), vec![given])).unwrap_err();
        assert!(matches!(err, Error::InvalidArgument(_)), "{err}");
        assert!(err.to_string().contains(says), "{err}");
    }
    let twice = vec![sphere("ball", [0.0; 3], 1.0), sphere("ball", [0.0; 3], 1.0)];
    let err = compute(&mesh.view(), &request(names.clone(), twice)).unwrap_err();
    assert!(err.to_string().contains("more than once"), "{err}");
    let (two, same) = parts(&[
        ("ball", sphere_mesh([0.0; 3], 1.0)),
        ("ball", sphere_mesh([5.0, 0.0, 0.0], 1.0)),
    ]);
    let err = compute(
        &two.view(),
        &request(same, vec![sphere("ball", [0.0; 3], 1.0)]),
    );
    assert!(err
        .unwrap_err()
        .to_string()
        .contains("2 parts have that name"));
    let mut req = request(names, vec![sphere("ball", [0.0; 3], 1.0)]);
    req.solid.hull = true;
    let err = compute(&mesh.view(), &req).unwrap_err();
    assert!(
        err.to_string().contains("convex hull is the mesh's"),
        "{err}"
    );
}

#[test]
fn an_open_tessellation_is_refused_whatever_the_given_moments_say() {
    let mut ball = sphere_mesh([0.0; 3], 1.0);
    ball.faces.truncate(ball.faces.len() - 3); // one face gone: a hole
    let (mesh, names) = parts(&[("ball", ball)]);
    let p = compute(
        &mesh.view(),
        &request(names, vec![sphere("ball", [0.0; 3], 1.0)]),
    );
    // the part has no properties, so the whole has none
    let why = match p {
        Ok(out) => out.properties.unwrap().parts[0]
            .properties
            .clone()
            .unwrap_err(),
        Err(e) => e.to_string(),
    };
    assert!(why.contains("boundary") || why.contains("open"), "{why}");
}

#[test]
fn a_tetrahedron_far_away_with_its_exact_moments_gives_the_meshes_answer_and_axes() {
    // a generic tetrahedron 1000 units from the origin: its second moments have
    // products, its third moments fix the axes' signs, and the moments are the closed
    // form ∫ x xᵀ dV = V/20 (Σ vᵢvᵢᵀ + s sᵀ), s = Σ vᵢ
    let o = [1000.0, -700.0, 300.0];
    let corners = [
        [0.0, 0.0, 0.0],
        [3.0, 0.5, 0.2],
        [0.4, 2.0, 0.3],
        [0.7, 0.6, 1.5],
    ]
    .map(|p: [f64; 3]| std::array::from_fn::<f64, 3, _>(|k| p[k] + o[k]));
    let mesh = Mesh {
        vertices: corners.iter().flatten().copied().collect(),
        faces: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
        ..Mesh::default()
    };
    let (mesh, names) = parts(&[("tet", mesh)]);
    // the closed form about the centroid, from the corners relative to it
    let c: [f64; 3] = std::array::from_fn(|k| corners.iter().map(|p| p[k]).sum::<f64>() / 4.0);
    let r: Vec<[f64; 3]> = corners
        .iter()
        .map(|p| std::array::from_fn(|k| p[k] - c[k]))
        .collect();
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let e = |i: usize| std::array::from_fn::<f64, 3, _>(|k| r[i][k] - r[0][k]);
    let n = cross(e(1), e(2));
    let v = (0..3).map(|k| n[k] * e(3)[k]).sum::<f64>() / 6.0;
    let second: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| v / 20.0 * r.iter().map(|p| p[i] * p[j]).sum::<f64>())
    });
    let area = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
        .iter()
        .map(|&(a, b, d)| {
            let u = std::array::from_fn(|k| r[b][k] - r[a][k]);
            let w = std::array::from_fn(|k| r[d][k] - r[a][k]);
            let x = cross(u, w);
            0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
        })
        .sum();
    let given = GivenMoments {
        name: "tet".into(),
        volume: v.abs(),
        area,
        center: c,
        second: second.map(|row| row.map(|x| x * v.signum())),
        source: "the B-rep".into(),
    };
    let (with, without) = with_and_without(&mesh, names, given);
    assert!(
        close(with.volume, without.volume, 1e-12),
        "{} {}",
        with.volume,
        without.volume
    );
    let scale = without.principal.moments[2];
    assert!(
        without.inertia[0][1].abs() > 1e-3 * scale,
        "products there are"
    );
    for i in 0..3 {
        assert!((with.center_of_mass[i] - without.center_of_mass[i]).abs() < 1e-12);
        for j in 0..3 {
            assert!((with.inertia[i][j] - without.inertia[i][j]).abs() <= 1e-10 * scale);
            let (a, b) = (with.principal.axes[i][j], without.principal.axes[i][j]);
            assert!(
                (a - b).abs() < 1e-8,
                "{:?} {:?}",
                with.principal,
                without.principal
            );
        }
    }
}
