//! Closed, outward meshes of simple shapes (tests, examples, the equivalent primitives).
use crate::Mesh;

/// An axis-aligned box with full edge lengths `size` centred at `center`: 8 vertices,
/// 12 outward triangles.
pub fn box_mesh(center: [f64; 3], size: [f64; 3]) -> Mesh {
    let h = size.map(|s| 0.5 * s);
    let points: Vec<[f64; 3]> = (0..8)
        .map(|i| {
            let s = |bit: usize| if i >> bit & 1 == 1 { 1.0 } else { -1.0 };
            [
                center[0] + s(0) * h[0],
                center[1] + s(1) * h[1],
                center[2] + s(2) * h[2],
            ]
        })
        .collect();
    // corners by bits (x, y, z); each face counter-clockwise seen from outside
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let tris: Vec<[u32; 3]> = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    Mesh::from_points(&points, &tris)
}

/// A unit sphere with `rings` parallels bands and `segments` meridians (two pole
/// vertices), closed and outward.
pub fn uv_sphere(rings: usize, segments: usize) -> Mesh {
    let (rings, segments) = (rings.max(2), segments.max(3));
    let mut pts = vec![[0.0, 0.0, 1.0]];
    for i in 1..rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / segments as f64;
            pts.push([
                libm::sin(th) * libm::cos(ph),
                libm::sin(th) * libm::sin(ph),
                libm::cos(th),
            ]);
        }
    }
    pts.push([0.0, 0.0, -1.0]);
    let south = (pts.len() - 1) as u32;
    let at = |i: usize, j: usize| (1 + (i - 1) * segments + j % segments) as u32;
    let mut tris = Vec::new();
    for j in 0..segments {
        tris.push([0, at(1, j), at(1, j + 1)]);
        tris.push([south, at(rings - 1, j + 1), at(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
            tris.push([a, c, d]);
            tris.push([a, d, b]);
        }
    }
    Mesh::from_points(&pts, &tris)
}

/// The mesh with every face given its own three vertices, as STL stores it.
#[cfg(test)]
pub(crate) fn soup(mesh: &Mesh) -> Mesh {
    let view = mesh.view();
    Mesh {
        vertices: mesh
            .faces
            .iter()
            .flat_map(|&i| view.vertex(i as usize))
            .collect(),
        faces: (0..mesh.faces.len() as u32).collect(),
        ..Mesh::default()
    }
}
