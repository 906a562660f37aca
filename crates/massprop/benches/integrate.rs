//! Criterion benchmarks of the core kernels on a 200 k-triangle closed body (`make bench`).
//! Side-by-side timings against other tools are in `bench/` (Python). The kernel path is
//! the run-time choice (AVX2 where available); `MASSPROP_ISA=portable cargo bench` times
//! the baseline path.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use massprop::shapes::uv_sphere;
use massprop::{compute, surface::topology, MassProperties, Moments, Region, Request};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mesh = uv_sphere(317, 317); // ≈ 200 k triangles
    let view = mesh.view();
    let faces = view.face_count() as u64;
    let mut g = c.benchmark_group("sphere-200k");
    g.throughput(Throughput::Elements(faces));
    g.sample_size(20);
    g.bench_function("mass_properties (unchecked)", |b| {
        b.iter(|| MassProperties::from_mesh_unchecked(black_box(&view), 1.0).unwrap())
    });
    g.bench_function("mass_properties (checked)", |b| {
        b.iter(|| MassProperties::from_mesh(black_box(&view), 1.0).unwrap())
    });
    let req = Request::default();
    g.bench_function("compute (the bindings' entry point)", |b| {
        b.iter(|| compute(black_box(&view), &req).unwrap())
    });
    g.bench_function("check", |b| b.iter(|| topology::check(black_box(&view))));
    let stl = massprop::io::stl::to_binary(&mesh);
    g.bench_function("read binary STL (welded)", |b| {
        b.iter(|| massprop::io::parse("sphere.stl", black_box(&stl)).unwrap())
    });
    for order in [3, 8] {
        g.bench_function(format!("moments order {order}"), |b| {
            b.iter(|| Moments::of_mesh(black_box(&view), order, Region::Solid).unwrap())
        });
    }
    g.finish();
}

/// Many disjoint bodies (a 3D grid of unit cubes): the nesting analysis and the overlap
/// test compare only boxes that meet, so the checked path grows near-linearly.
fn many_bodies(c: &mut Criterion) {
    let mut g = c.benchmark_group("disjoint-cubes");
    g.sample_size(10);
    for side in [10usize, 20, 30] {
        let mut mesh = massprop::Mesh::default();
        for k in 0..side * side * side {
            let at = [k % side, k / side % side, k / (side * side)].map(|x| 2.0 * x as f64);
            let cube = massprop::shapes::box_mesh(at, [1.0; 3]);
            let base = (mesh.vertices.len() / 3) as u32;
            mesh.vertices.extend(&cube.vertices);
            mesh.faces.extend(cube.faces.iter().map(|i| i + base));
        }
        let view = mesh.view();
        g.throughput(Throughput::Elements((side * side * side) as u64));
        g.bench_function(
            format!("mass_properties (checked), {} cubes", side.pow(3)),
            |b| b.iter(|| MassProperties::from_mesh(black_box(&view), 1.0).unwrap()),
        );
    }
    g.finish();
}

criterion_group!(benches, bench, many_bodies);
criterion_main!(benches);
