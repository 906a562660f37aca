//! Coincident and overlapping copies of one part: n closed, outward copies at one place are
//! a closed cycle whose integral is n times the part's; each copy is its own component,
//! and one short warning says how many overlap. Values are the closed forms of the unit
//! tetrahedron (corners 0, e1, e2, e3): volume 1/6, centre (1/4, 1/4, 1/4), central
//! inertia 1/80 on the diagonal and 1/480 off it (−∫xy dV = +1/480).
use massprop::surface::orient::body_labels;
use massprop::surface::topology::check;
use massprop::{MassProperties, Mesh};

/// `n` unit tetrahedra, the k-th moved by `k · shift`, one after the other in one
/// vertex list (positions repeat; the check welds them).
fn tetrahedra(n: usize, shift: [f64; 3]) -> Mesh {
    let mut m = Mesh::default();
    for k in 0..n {
        let base = (m.vertices.len() / 3) as u32;
        for p in [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ] {
            m.vertices
                .extend((0..3).map(|i| p[i] + k as f64 * shift[i]));
        }
        for t in [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
            m.faces.extend(t.map(|i| i + base));
        }
    }
    m
}

fn overlap_warnings(p: &MassProperties) -> Vec<&String> {
    p.warnings
        .iter()
        .filter(|w| w.contains("overlap"))
        .collect()
}

#[test]
fn coincident_copies_are_counted_once_each_and_named_in_one_warning() {
    for n in [2usize, 3, 10, 100, 10_000] {
        let m = tetrahedra(n, [0.0; 3]);
        let r = check(&m.view());
        assert!(r.closed && r.ok(), "{n}: {r:?}");
        assert_eq!(r.components, n, "{n} copies are {n} components");
        let p = MassProperties::from_mesh(&m.view(), 1.0).unwrap();
        let k = n as f64;
        assert!((p.volume - k / 6.0).abs() <= 1e-14 * k, "{n}: {}", p.volume);
        for i in 0..3 {
            assert!((p.center_of_mass[i] - 0.25).abs() < 1e-14, "{n}: {p:?}");
            for j in 0..3 {
                let want = if i == j { k / 80.0 } else { k / 480.0 };
                assert!(
                    (p.inertia[i][j] - want).abs() <= 1e-14 * k,
                    "{n}: {:?}",
                    p.inertia
                );
            }
        }
        let w = overlap_warnings(&p);
        assert_eq!(w.len(), 1, "{n}: {:?}", p.warnings);
        let pairs = n - 1; // each copy overlaps the first entirely
        if n == 2 {
            assert!(
                w[0].starts_with("component 0 and component 1 overlap"),
                "{}",
                w[0]
            );
        } else {
            assert!(
                w[0].starts_with(&format!("{pairs} pairs of parts overlap, among {n} parts")),
                "{}",
                w[0]
            );
        }
        assert!(w[0].len() < 300, "bounded: {}", w[0]);
        assert_eq!(body_labels(&m.view(), 0.0).1, n, "{n} bodies");
    }
}

#[test]
fn copies_shifted_a_little_are_all_found_and_reported_in_one_line() {
    // every pair of the 50 overlaps: 1225 pairs, one warning
    let m = tetrahedra(50, [0.01, 0.0, 0.0]);
    let p = MassProperties::from_mesh(&m.view(), 1.0).unwrap();
    assert!((p.volume - 50.0 / 6.0).abs() < 1e-13);
    let w = overlap_warnings(&p);
    assert_eq!(w.len(), 1, "{:?}", p.warnings);
    assert!(w[0].starts_with("1225 pairs of parts overlap, among 50 parts (component 0 and component 1, component 0 and component 2, component 0 and component 3, and 1222 more pairs)"), "{}", w[0]);
}

#[test]
fn copies_side_by_side_do_not_overlap() {
    // 1000 tetrahedra a unit apart along x touch at no point: no overlap, no warning
    let m = tetrahedra(1000, [2.0, 0.0, 0.0]);
    let p = MassProperties::from_mesh(&m.view(), 1.0).unwrap();
    assert!((p.volume - 1000.0 / 6.0).abs() < 1e-11);
    assert!(overlap_warnings(&p).is_empty(), "{:?}", p.warnings);
}

#[test]
fn an_inside_out_copy_among_copies_is_named_as_cancelling_one_and_turned_outward() {
    for n in [3usize, 100] {
        let mut m = tetrahedra(n, [0.0; 3]);
        let last = 12 * (n - 1);
        for t in m.faces[last..].chunks_exact_mut(3) {
            t.swap(1, 2);
        }
        assert_eq!(check(&m.view()).components, n);
        let p = MassProperties::from_mesh(&m.view(), 1.0).unwrap();
        // the policy for an inside-out component: integrated turned outward, said so
        assert!(
            (p.volume - n as f64 / 6.0).abs() <= 1e-14 * n as f64,
            "{n}: {}",
            p.volume
        );
        let turned: Vec<&String> = p
            .warnings
            .iter()
            .filter(|w| w.contains("inside out"))
            .collect();
        assert_eq!(turned.len(), 1, "{:?}", p.warnings);
        assert!(
            turned[0].starts_with(&format!(
                "component {} (4 faces) is inside out (signed volume -1.6666666666666666e-1) \
                 (it is component 0 turned inside out, at the same place: as given, the two \
                 cancel); it was integrated turned outward",
                n - 1
            )),
            "{}",
            turned[0]
        );
        assert_eq!(overlap_warnings(&p).len(), 1);
    }
}
