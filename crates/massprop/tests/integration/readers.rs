//! The readers: the same solid from every format gives the same numbers, and no input,
//! random or mutated, makes a reader panic. Inputs that once crashed or that the issue
//! names (truncated STL, lying PLY header, OBJ index 0, glTF without its buffer) live in
//! `tests/corpus/`, each with the message it must produce in `tests/corpus/expected.txt`.
use massprop::io::{self, collada, gltf, obj, off, ply, stl, threemf};
use massprop::shapes::uv_sphere;
use massprop::{LengthUnit, MassProperties, Mesh};
use proptest::prelude::*;

/// A sphere whose coordinates are exact in f32, so STL and glTF (f32 formats) hold the
/// very same solid as the f64 formats.
fn f32_exact_sphere() -> Mesh {
    uv_sphere(10, 14).map_vertices(|p| p.map(|c| ((c + 3.0) as f32) as f64))
}

fn every_encoding(m: &Mesh) -> Vec<(&'static str, Vec<u8>)> {
    vec![
        ("a.stl", stl::to_binary(m)),
        ("a.obj", obj::to_text(m).into_bytes()),
        ("a.ply", ply::to_bytes(m, true, false)),
        ("b.ply", ply::to_bytes(m, false, false)),
        ("c.ply", ply::to_bytes(m, false, true)),
        ("a.off", off::to_text(m).into_bytes()),
        ("a.glb", gltf::to_glb(m, None)),
        ("a.3mf", threemf::to_bytes(m, LengthUnit::M, None)),
        ("a.dae", collada::to_text(m).into_bytes()),
    ]
}

#[test]
fn the_same_solid_from_every_format_gives_the_same_numbers() {
    let m = f32_exact_sphere();
    let reference = MassProperties::from_mesh(&m.view(), 1.0).unwrap();
    for (name, bytes) in every_encoding(&m) {
        let back = io::parse(name, &bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let p = MassProperties::from_mesh(&back.view(), 1.0).unwrap();
        // same triangles in the same order: the same sums, bit for bit
        let tol = 0.0;
        assert!(
            (p.volume - reference.volume).abs() <= tol * reference.volume,
            "{name}: {} vs {}",
            p.volume,
            reference.volume
        );
        for i in 0..3 {
            for j in 0..3 {
                let d = (p.inertia[i][j] - reference.inertia[i][j]).abs();
                assert!(d <= tol * reference.inertia[0][0], "{name} I{i}{j}");
            }
        }
    }
}

#[test]
fn content_decides_over_a_lying_extension() {
    let m = f32_exact_sphere();
    for (name, bytes) in every_encoding(&m) {
        let disguised = format!("{name}.stl");
        let back = io::parse(&disguised, &bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(back.faces.len(), m.faces.len(), "{name}");
    }
}

#[test]
fn the_corpus_of_bad_files_gives_its_messages() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let expected = std::fs::read_to_string(dir.join("expected.txt")).unwrap();
    let mut n = 0;
    for line in expected
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
    {
        let (file, want) = line.split_once('\t').expect("file<TAB>message");
        let path = dir.join(file);
        let err = io::load(path.to_str().unwrap())
            .expect_err(file)
            .to_string();
        assert!(
            err.contains(file),
            "{file}: the message names the file: {err}"
        );
        assert!(err.contains(want), "{file}: expected '{want}' in: {err}");
        n += 1;
    }
    assert!(n >= 8, "corpus has {n} entries");
}

fn all_parsers(bytes: &[u8]) {
    for name in [
        "x.stl", "x.obj", "x.ply", "x.off", "x.glb", "x.gltf", "x.3mf", "x.dae", "x.bin",
    ] {
        let _ = io::parse(name, bytes);
    }
    let _ = stl::parse(bytes);
    let _ = obj::parse(bytes);
    let _ = ply::parse(bytes);
    let _ = off::parse(bytes);
    let _ = gltf::parse(bytes, None);
    let _ = threemf::parse(bytes);
    let _ = collada::parse(bytes);
    let _ = collada::parse_with(bytes, collada::UpAxis::ToZ);
}

/// 256 cases per run in `make test`; `FUZZ_CASES=100000 cargo test --test integration
/// readers::` to fuzz for longer.
fn fuzz_cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(fuzz_cases()))]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..2048)) {
        all_parsers(&bytes);
    }

    #[test]
    fn mutated_files_never_panic(
        which in 0usize..9, edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..8),
        cut in any::<prop::sample::Index>(), truncate in any::<bool>()
    ) {
        let m = uv_sphere(3, 4);
        let (_, mut bytes) = every_encoding(&m).swap_remove(which);
        for (at, b) in edits {
            let i = at.index(bytes.len());
            bytes[i] = b;
        }
        if truncate {
            bytes.truncate(cut.index(bytes.len() + 1));
        }
        all_parsers(&bytes);
    }

    #[test]
    fn text_formats_with_random_numbers_never_panic(
        nv in 0usize..6, nf in 0usize..6, vals in prop::collection::vec(-3i64..12, 0..40)
    ) {
        let nums: Vec<String> = vals.iter().map(|v| v.to_string()).collect();
        let body = nums.join(" ");
        let text = [
            format!("OFF\n{nv} {nf} 0\n{body}\n"),
            format!("ply\nformat ascii 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n{body}\n"),
            format!("v {body}\nf {body}\n"),
        ];
        for t in text {
            all_parsers(t.as_bytes());
        }
    }
}
