//! The Jacobians against exact rational arithmetic: a five-point central difference of
//! the exact volume, centre of mass and inertia (the tests' oracle, `common::Exact`) at a
//! step that is a power of two, so the only error left is the stencil's own (none for the
//! polynomial integrals, O(h⁴) for the ratios); and the invariances (translation,
//! scaling) and the vector–Jacobian product against the Jacobian.
#![allow(clippy::needless_range_loop)]
use crate::common;
use common::*;
use massprop::body::gradients::{gradients, vjp, Cotangents, Gradients};
use massprop::Mesh;
use num_rational::BigRational;

/// The exact volume, centre of mass and inertia (ρ = 1) of `mesh`.
fn exact(mesh: &Mesh) -> (BigRational, [BigRational; 3], [[BigRational; 3]; 3]) {
    let e = Exact::of(mesh);
    let c = e.center();
    (e.m0.clone(), c, e.inertia())
}

/// The exact derivative of each output with respect to coordinate `k` of vertex `v`:
/// the five-point stencil (f(−2h) − 8 f(−h) + 8 f(h) − f(2h)) / 12h.
fn stencil(mesh: &Mesh, v: usize, k: usize, h: f64) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let at = |steps: f64| {
        let mut m = mesh.clone();
        m.vertices[3 * v + k] += steps * h; // exact: h is a power of two at the scale
        exact(&m)
    };
    let (m2, m1, p1, p2) = (at(-2.0), at(-1.0), at(1.0), at(2.0));
    let w = |a: &BigRational, b: &BigRational, c: &BigRational, d: &BigRational| {
        to_f64(&((a - b * rational(8.0) + c * rational(8.0) - d) / rational(12.0 * h)))
    };
    let vol = w(&m2.0, &m1.0, &p1.0, &p2.0);
    let com = std::array::from_fn(|i| w(&m2.1[i], &m1.1[i], &p1.1[i], &p2.1[i]));
    let inertia = std::array::from_fn(|a| {
        std::array::from_fn(|b| w(&m2.2[a][b], &m1.2[a][b], &p1.2[a][b], &p2.2[a][b]))
    });
    (vol, com, inertia)
}

fn meshes() -> Vec<(&'static str, Mesh)> {
    vec![
        (
            "box",
            jittered_box([1.0, 2.0, 0.5], 2, [0.25, -0.5, 1.0], 3),
        ),
        ("blob", blob(4, 7)),
        ("far blob", translate(&blob(3, 11), [1e3, -2e3, 5e2])),
    ]
}

fn close(got: f64, want: f64, scale: f64, what: &str) {
    assert!(
        (got - want).abs() <= 1e-9 * scale,
        "{what}: {got:e} vs {want:e} (scale {scale:e})"
    );
}

#[test]
fn every_jacobian_is_the_exact_derivative() {
    for (name, mesh) in meshes() {
        let g = gradients(&mesh.view(), 1.0).unwrap();
        let (v0, _, i0) = exact(&mesh);
        let size = to_f64(&v0).cbrt();
        let big = (0..3).map(|a| to_f64(&i0[a][a])).fold(0.0, f64::max);
        let h = 2f64.powi(-12) * size.max(1.0).log2().ceil().exp2();
        let n = mesh.vertices.len() / 3;
        for v in [0, n / 3, n / 2, n - 1] {
            for k in 0..3 {
                let (dv, dc, di) = stencil(&mesh, v, k, h);
                let what = format!("{name} vertex {v} coordinate {k}");
                close(g.volume[v][k], dv, size * size, &format!("{what} ∂V"));
                for i in 0..3 {
                    close(
                        g.center_of_mass[v][i][k],
                        dc[i],
                        1.0,
                        &format!("{what} ∂c{i}"),
                    );
                    for j in 0..3 {
                        close(
                            g.inertia[v][i][j][k],
                            di[i][j],
                            big / size,
                            &format!("{what} ∂I{i}{j}"),
                        );
                    }
                }
            }
        }
    }
}

/// Derivatives of the volume, centre of mass and inertia along one motion.
type Along = ([f64; 3], [[f64; 3]; 3], [[[f64; 3]; 3]; 3]);

/// Σ over vertices of `∂/∂v_k` is the derivative under translating every vertex.
fn summed(g: &Gradients) -> Along {
    let mut sv = [0.0; 3];
    let mut sc = [[0.0; 3]; 3];
    let mut si = [[[0.0; 3]; 3]; 3];
    for v in 0..g.volume.len() {
        for k in 0..3 {
            sv[k] += g.volume[v][k];
            for i in 0..3 {
                sc[i][k] += g.center_of_mass[v][i][k];
                for j in 0..3 {
                    si[i][j][k] += g.inertia[v][i][j][k];
                }
            }
        }
    }
    (sv, sc, si)
}

#[test]
fn translation_and_scaling_act_as_they_must() {
    for (name, mesh) in meshes() {
        let view = mesh.view();
        let g = gradients(&view, 2.5).unwrap();
        let p = massprop::MassProperties::from_mesh_unchecked(&view, 2.5).unwrap();
        let (sv, sc, si) = summed(&g);
        let big = p.inertia[0][0].max(p.inertia[1][1]).max(p.inertia[2][2]);
        let size = p.volume.cbrt();
        for k in 0..3 {
            // moving the whole body changes neither its volume nor its central inertia,
            // and moves its centre of mass with it
            assert!(sv[k].abs() <= 1e-12 * size * size, "{name} ΣdV {sv:?}");
            for i in 0..3 {
                let want = if i == k { 1.0 } else { 0.0 };
                assert!((sc[i][k] - want).abs() <= 1e-12, "{name} Σdc {sc:?}");
                for j in 0..3 {
                    assert!(
                        si[i][j][k].abs() <= 1e-10 * big / size,
                        "{name} ΣdI {:?}",
                        si[i][j]
                    );
                }
            }
        }
        // Euler: V is homogeneous of degree 3 in the coordinates about the centre of
        // mass, the inertia of degree 5 (scaling about c): Σ (v − c)·∂ = degree × value
        let mut ev = 0.0;
        let mut ei = [[0.0; 3]; 3];
        for v in 0..g.volume.len() {
            for k in 0..3 {
                let x = mesh.vertices[3 * v + k] - p.center_of_mass[k];
                ev += x * g.volume[v][k];
                for i in 0..3 {
                    for j in 0..3 {
                        ei[i][j] += x * g.inertia[v][i][j][k];
                    }
                }
            }
        }
        assert!(
            (ev - 3.0 * p.volume).abs() <= 1e-11 * p.volume,
            "{name} {ev} vs {}",
            3.0 * p.volume
        );
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (ei[i][j] - 5.0 * p.inertia[i][j]).abs() <= 1e-10 * big,
                    "{name} I{i}{j}"
                );
            }
        }
    }
}

#[test]
fn the_principal_moments_move_as_the_trace_does() {
    // λ₀ + λ₁ + λ₂ = tr I for every mesh, so the derivatives add up to ∂ tr I
    for (name, mesh) in meshes() {
        let g = gradients(&mesh.view(), 1.3).unwrap();
        let scale = g
            .inertia
            .iter()
            .flatten()
            .flatten()
            .flatten()
            .fold(0.0f64, |m, x| m.max(x.abs()));
        for v in 0..g.volume.len() {
            for k in 0..3 {
                let sum: f64 = (0..3).map(|i| g.principal_moments[v][i][k]).sum();
                let trace: f64 = (0..3).map(|a| g.inertia[v][a][a][k]).sum();
                assert!(
                    (sum - trace).abs() <= 1e-9 * scale,
                    "{name} v{v} k{k}: {sum} vs {trace}"
                );
            }
        }
    }
    // a cube's three moments are equal: none has a derivative
    let cube = massprop::shapes::box_mesh([0.0; 3], [1.0; 3]);
    let g = gradients(&cube.view(), 1.0).unwrap();
    assert!(g
        .principal_moments
        .iter()
        .flatten()
        .flatten()
        .all(|x| x.is_nan()));
}

#[test]
fn density_scale_and_rotation_derivatives_are_the_closed_forms() {
    for (name, mesh) in meshes() {
        let view = mesh.view();
        let g = gradients(&view, 2.0).unwrap();
        let p = massprop::MassProperties::from_mesh_unchecked(&view, 2.0).unwrap();
        let m = &g.motions;
        let big = p.inertia[0][0].max(p.inertia[1][1]).max(p.inertia[2][2]);
        assert!(
            (m.density_mass - p.volume).abs() <= 1e-12 * p.volume,
            "{name}"
        );
        assert!(
            (m.scale_volume - 3.0 * p.volume).abs() <= 1e-12 * p.volume,
            "{name}"
        );
        for i in 0..3 {
            let size = p.volume.cbrt() + p.center_of_mass[i].abs();
            assert!((m.scale_center_of_mass[i] - p.center_of_mass[i]).abs() <= 1e-12 * size);
            for j in 0..3 {
                assert!((m.density_inertia[i][j] - p.inertia[i][j] / 2.0).abs() <= 1e-11 * big);
                assert!((m.scale_inertia[i][j] - 5.0 * p.inertia[i][j]).abs() <= 1e-11 * big);
            }
        }
        // the rotation about z: c moves along z × c, and the tensor by the commutator,
        // which keeps its trace
        let c = p.center_of_mass;
        let size = p.volume.cbrt() + c[0].abs() + c[1].abs();
        assert!((m.rotation_center_of_mass[2][0] + c[1]).abs() <= 1e-12 * size);
        assert!((m.rotation_center_of_mass[2][1] - c[0]).abs() <= 1e-12 * size);
        for k in 0..3 {
            let tr: f64 = (0..3).map(|a| m.rotation_inertia[k][a][a]).sum();
            assert!(tr.abs() <= 1e-11 * big, "{name}");
        }
    }
}

#[test]
fn the_vector_jacobian_product_is_the_jacobian_contracted() {
    let mut rng = Rng::new(5);
    for (name, mesh) in meshes() {
        let view = mesh.view();
        let density = 1.7;
        let g = gradients(&view, density).unwrap();
        let w = Cotangents {
            volume: rng.f64() - 0.5,
            mass: rng.f64() - 0.5,
            center_of_mass: std::array::from_fn(|_| rng.f64() - 0.5),
            inertia: std::array::from_fn(|_| std::array::from_fn(|_| rng.f64() - 0.5)),
        };
        let got = vjp(&view, density, &w).unwrap();
        let scale = got.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        for v in 0..got.len() {
            for k in 0..3 {
                let mut want = w.volume * g.volume[v][k] + w.mass * g.mass[v][k];
                for i in 0..3 {
                    want += w.center_of_mass[i] * g.center_of_mass[v][i][k];
                    for j in 0..3 {
                        want += w.inertia[i][j] * g.inertia[v][i][j][k];
                    }
                }
                assert!(
                    (got[v][k] - want).abs() <= 1e-12 * scale,
                    "{name} v{v} k{k}: {} vs {want}",
                    got[v][k]
                );
            }
        }
    }
}

#[test]
fn an_empty_or_inside_out_mesh_and_a_bad_density_are_refused() {
    let cube = massprop::shapes::box_mesh([0.0; 3], [1.0; 3]);
    let err = gradients(&cube.flipped().view(), 1.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("encloses a volume of") && err.contains("inside-out"),
        "{err}"
    );
    assert!(gradients(&cube.view(), 0.0)
        .unwrap_err()
        .to_string()
        .contains("density"));
    assert!(vjp(&cube.view(), f64::NAN, &Cotangents::default()).is_err());
}

#[test]
fn the_moment_jacobians_of_orders_0_to_2_are_those_of_volume_centre_and_tensor() {
    use massprop::body::moment_gradients::moment_gradients;
    for (name, mesh) in meshes() {
        let view = mesh.view();
        let g = gradients(&view, 1.0).unwrap();
        let about = [0.3, -0.2, 0.1];
        let (exps, jac) = moment_gradients(&view, 2, about).unwrap();
        assert_eq!(exps.len(), 10);
        let v0 = g.motions.density_mass;
        let c = g.motions.scale_center_of_mass;
        let d: [f64; 3] = std::array::from_fn(|k| c[k] - about[k]);
        let n = mesh.vertices.len() / 3;
        let scale = v0 * (1.0 + d.iter().map(|x| x.abs()).fold(0.0, f64::max)).powi(2);
        for v in [0, n / 2, n - 1] {
            for k in 0..3 {
                let what = format!("{name} vertex {v} coordinate {k}");
                close(
                    jac[0][v][k],
                    g.volume[v][k],
                    scale,
                    &format!("{what} ∂M000"),
                );
                for i in 0..3 {
                    // M_i = V d_i: ∂M_i = d_i ∂V + V ∂c_i
                    let want = d[i] * g.volume[v][k] + v0 * g.center_of_mass[v][i][k];
                    close(jac[1 + i][v][k], want, scale, &format!("{what} ∂M1{i}"));
                }
                // ∫ (x−P)_a (x−P)_b = Σ_ab + V d_a d_b, and off the diagonal Σ_ab = −I_ab
                let (ia, ib) = (0, 1);
                let sigma = -g.inertia[v][ia][ib][k];
                let want = sigma
                    + g.volume[v][k] * d[ia] * d[ib]
                    + v0 * (g.center_of_mass[v][ia][k] * d[ib]
                        + d[ia] * g.center_of_mass[v][ib][k]);
                close(jac[5][v][k], want, scale, &format!("{what} ∂M110"));
            }
        }
    }
}

#[test]
fn the_area_and_point_inertia_jacobians_are_the_derivatives() {
    use massprop::body::moment_gradients::{area_gradient, inertia_wrt_point_gradient};
    let mesh = blob(4, 3);
    let view = mesh.view();
    let area = |m: &Mesh| {
        let p = massprop::MassProperties::from_mesh_unchecked(&m.view(), 1.0).unwrap();
        p.area
    };
    let ga = area_gradient(&view);
    let point = [0.5, -1.0, 2.0];
    let g = gradients(&view, 2.5).unwrap();
    let gp = inertia_wrt_point_gradient(&g, 2.5, point);
    let about = |m: &Mesh| {
        let p = massprop::MassProperties::from_mesh_unchecked(&m.view(), 2.5).unwrap();
        p.inertia_wrt_point(point)
    };
    let h = 2f64.powi(-14);
    let n = mesh.vertices.len() / 3;
    // the stencil of a float function carries its rounding, u·f/h ≈ 2e-12 f
    let area_scale = area(&mesh);
    let inertia_scale = about(&mesh)
        .iter()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for v in [0, n / 2, n - 1] {
        for k in 0..3 {
            let at = |s: f64| {
                let mut m = mesh.clone();
                m.vertices[3 * v + k] += s * h;
                m
            };
            let (m2, m1, p1, p2) = (at(-2.0), at(-1.0), at(1.0), at(2.0));
            let five = |f: &dyn Fn(&Mesh) -> f64| {
                (f(&m2) - 8.0 * f(&m1) + 8.0 * f(&p1) - f(&p2)) / (12.0 * h)
            };
            close(ga[v][k], five(&area), area_scale, "∂A");
            for a in 0..3 {
                for b in 0..3 {
                    let want = five(&|m: &Mesh| about(m)[a][b]);
                    close(gp[v][a][b][k], want, inertia_scale, &format!("∂I_P{a}{b}"));
                }
            }
        }
    }
}
