//! The main promise: compared with exact rational arithmetic on the same float vertices,
//! relative errors ≤ 1e-15 (volume, centre of mass / size, central inertia, Frobenius)
//! and ≤ 2e-15 (principal moments / largest), for any placement and rotation.
#![allow(clippy::needless_range_loop)]
use crate::common;
use common::*;
use massprop::{MassProperties, Mesh, Moments, Region};
use num_bigint::BigInt;
use num_rational::BigRational;

const DIRECTION: [f64; 3] = [0.6, -0.48, 0.64];

struct Errors {
    volume: f64,
    center: f64,
    inertia: f64,
    principal: Option<f64>,
}

fn errors(mesh: &Mesh, distinct_moments: bool) -> Errors {
    let props = MassProperties::from_mesh(&mesh.view(), 1.0).unwrap();
    let exact = Exact::of(mesh);
    let size = massprop::mesh::frame::half_diagonal(&mesh.view());
    let c = exact.center();
    // A float centre 10⁸ sizes away cannot be nearer than half an ulp of its coordinate:
    // the error is relative to the larger of the size and the distance from the origin.
    let dist = props
        .center_of_mass
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    let center = (0..3)
        .map(|k| rel_error(props.center_of_mass[k], &c[k], size.max(dist)).powi(2))
        .sum::<f64>()
        .sqrt();
    let principal = distinct_moments.then(|| {
        let want = exact.principal_moments(props.principal.moments);
        (0..3)
            .map(|k| (props.principal.moments[k] - want[k]).abs())
            .fold(0.0, f64::max)
            / want[2]
    });
    Errors {
        volume: rel_error(props.volume, &exact.m0, props.volume),
        center,
        inertia: tensor_error(&props.inertia, &exact.inertia()),
        principal,
    }
}

fn check_placements(name: &str, base: &Mesh, distinct_moments: bool) {
    let mut rng = Rng::new(7);
    let size = massprop::mesh::frame::half_diagonal(&base.view());
    for turn in 0..2 {
        let r = if turn == 0 {
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        } else {
            rotation(&mut rng)
        };
        let turned = rotate(base, r);
        for far in [0.0, 1e3, 1e6, 1e8] {
            let mesh = translate(&turned, DIRECTION.map(|d| d * far * size));
            let e = errors(&mesh, distinct_moments);
            eprintln!(
                "{name:>14} rotated={turn} offset={far:>5.0e}·L  volume {:.1e}  center {:.1e}  inertia {:.1e}  principal {}",
                e.volume,
                e.center,
                e.inertia,
                e.principal.map_or("-".into(), |p| format!("{p:.1e}"))
            );
            assert!(
                e.volume <= 1e-15,
                "{name} at {far}: volume error {:e}",
                e.volume
            );
            assert!(
                e.center <= 1e-15,
                "{name} at {far}: centre error {:e}",
                e.center
            );
            assert!(
                e.inertia <= 1e-15,
                "{name} at {far}: inertia error {:e}",
                e.inertia
            );
            if let Some(p) = e.principal {
                assert!(p <= 2e-15, "{name} at {far}: principal error {p:e}");
            }
        }
    }
}

#[test]
fn lumpy_body_anywhere_matches_exact_arithmetic() {
    check_placements("blob 14k", &blob(60, 3), true);
}

#[test]
fn torus_anywhere_matches_exact_arithmetic() {
    check_placements("torus 12.8k", &torus(3.0, 1.0, 80, 80), false);
}

#[test]
fn irregular_box_anywhere_matches_exact_arithmetic() {
    check_placements(
        "box 4.8k",
        &jittered_box([1.0, 0.75, 0.5], 20, [0.0; 3], 5),
        true,
    );
}

fn exact_box(
    size: [f64; 3],
    offset: [f64; 3],
) -> (BigRational, [BigRational; 3], [BigRational; 3]) {
    let s = size.map(rational);
    let v = &s[0] * &s[1] * &s[2];
    let half = BigRational::new(1.into(), 2.into());
    let c = std::array::from_fn(|k| rational(offset[k]) + &s[k] * &half);
    let twelfth = BigRational::new(1.into(), 12.into());
    let diag = std::array::from_fn(|k| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        &v * &twelfth * (&s[i] * &s[i] + &s[j] * &s[j])
    });
    (v, c, diag)
}

/// Nearly 10 million irregular triangles, 10⁸ times its size from the origin: the
/// compensated, chunk-ordered sums keep every digit (closed form: the box itself).
#[test]
fn ten_million_triangles_far_away() {
    let n = 900; // 12 n² = 9.72 M triangles; steps of 2⁻¹⁰, jitter of 2⁻¹⁶: exact floats
    let size = [900.0 / 1024.0, 675.0 / 1024.0, 450.0 / 1024.0];
    let offset = [1e8, -1e8, 5e7];
    let mesh = jittered_box(size, n, offset, 11);
    assert_eq!(mesh.faces.len() / 3, 12 * n * n);
    let p = MassProperties::from_mesh(&mesh.view(), 1.0).unwrap();
    let (v, c, diag) = exact_box(size, offset);
    let scale = massprop::mesh::frame::half_diagonal(&mesh.view());
    let ev = rel_error(p.volume, &v, p.volume);
    let dist = p.center_of_mass.iter().map(|x| x * x).sum::<f64>().sqrt();
    let ec = (0..3)
        .map(|k| rel_error(p.center_of_mass[k], &c[k], scale.max(dist)))
        .fold(0.0, f64::max);
    let zero = BigRational::from_integer(BigInt::from(0));
    let exact_inertia: [[BigRational; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if i == j {
                diag[i].clone()
            } else {
                zero.clone()
            }
        })
    });
    let ei = tensor_error(&p.inertia, &exact_inertia);
    eprintln!("9.72M triangles at 1e8: volume {ev:.1e} center {ec:.1e} inertia {ei:.1e}");
    assert!(
        ev <= 1e-15 && ec <= 1e-15 && ei <= 1e-15,
        "{ev:e} {ec:e} {ei:e}"
    );
    let mut want: Vec<f64> = diag.iter().map(to_f64).collect();
    want.sort_by(f64::total_cmp);
    for k in 0..3 {
        assert!((p.principal.moments[k] - want[k]).abs() <= 2e-15 * want[2]);
    }
}

/// ∫ over [-h, h] of x^p, exactly.
fn centered_1d(half: &BigRational, p: usize) -> BigRational {
    if p % 2 == 1 {
        return BigRational::from_integer(0.into());
    }
    let pow = (0..=p).fold(BigRational::from_integer(1.into()), |a, _| a * half);
    pow * BigRational::new(2.into(), BigInt::from(p + 1))
}

#[test]
fn central_moments_to_order_12_anywhere() {
    let size = [1.0, 0.75, 0.5];
    for far in [0.0, 1e3, 1e6, 1e8] {
        let offset = DIRECTION.map(|d| (d * far).round());
        let mesh = jittered_box(size, 16, offset, 2);
        let v = mesh.view();
        let central = Moments::of_mesh(&v, 12, Region::Solid)
            .unwrap()
            .central()
            .unwrap();
        let l = massprop::mesh::frame::half_diagonal(&v);
        let halves = size.map(|s| rational(s / 2.0));
        let mut worst: f64 = 0.0;
        for (e, got) in central.iter() {
            let n = e[0] + e[1] + e[2];
            let want = centered_1d(&halves[0], e[0])
                * centered_1d(&halves[1], e[1])
                * centered_1d(&halves[2], e[2]);
            let bound = 1e-12 * 0.375 * l.powi(n as i32);
            let err = rel_error(got, &want, 1.0);
            worst = worst.max(err / bound);
            assert!(
                err <= bound,
                "offset {far}: moment {e:?} = {got}, exact {}",
                to_f64(&want)
            );
        }
        eprintln!(
            "order-12 central moments at {far:.0e}: worst error / (1e-12 V L^n) = {worst:.1e}"
        );
    }
}

#[test]
fn results_do_not_depend_on_thread_count() {
    let mesh = blob(150, 9);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let p = MassProperties::from_mesh(&mesh.view(), 2.5).unwrap();
            let m = Moments::of_mesh(&mesh.view(), 6, Region::Solid).unwrap();
            (p, m)
        })
    };
    let one = run(1);
    assert!(mesh.faces.len() / 3 > 10 * massprop::numeric::accumulate::CHUNK);
    for threads in [2, 3, 8] {
        assert_eq!(run(threads), one, "{threads} threads");
    }
}
