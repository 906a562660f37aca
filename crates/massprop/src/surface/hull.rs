//! The convex hull of a point set (quickhull), as a closed outward triangle mesh.
//!
//! Visibility is decided by Shewchuk's exact orientation predicate (`robust` crate), so
//! the hull is combinatorially sound even for nearly coplanar points: every input point
//! ends inside or on the hull, and the mesh is watertight and consistently wound.
//! Faces coplanar with the eye point are rebuilt with the visible ones, which keeps
//! every new face non-degenerate.
use crate::mesh::{FaceIndex, MeshView};
use crate::numeric::vector::{dot, triangle_normal};
use crate::{Error, Mesh, Result};

struct Face {
    v: [u32; 3],
    /// The face across edge `v[k] -> v[k+1]`.
    next: [usize; 3],
    outside: Vec<u32>,
    alive: bool,
}

/// The convex hull of the vertices the faces use.
pub fn convex_hull<I: FaceIndex>(mesh: &MeshView<'_, I>) -> Result<Mesh> {
    let mut used = vec![false; mesh.vertex_count()];
    for f in 0..mesh.face_count() {
        mesh.face(f).iter().for_each(|&i| used[i] = true);
    }
    let mut pts: Vec<[f64; 3]> = (0..mesh.vertex_count())
        .filter(|&i| used[i])
        .map(|i| mesh.vertex(i))
        .collect();
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    pts.dedup();
    hull_of_points(&pts)
}

fn orient(p: &[[f64; 3]], a: u32, b: u32, c: u32, d: u32) -> f64 {
    let k = |i: u32| {
        let q = p[i as usize];
        robust::Coord3D {
            x: q[0],
            y: q[1],
            z: q[2],
        }
    };
    // > 0 when d is below the plane of a, b, c (counter-clockwise seen from above)
    robust::orient3d(k(a), k(b), k(c), k(d))
}

/// The convex hull of distinct points.
pub fn hull_of_points(p: &[[f64; 3]]) -> Result<Mesh> {
    let flat = || {
        Error::Topology(format!(
            "the {} points are coplanar: their convex hull is flat and has no volume",
            p.len()
        ))
    };
    if p.len() < 4 {
        return Err(flat());
    }
    let d2 = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>();
    let i0 = 0u32;
    let i1 = (0..p.len() as u32)
        .max_by(|&a, &b| d2(p[0], p[a as usize]).total_cmp(&d2(p[0], p[b as usize])))
        .unwrap_or(0);
    // squared distance from the line i0-i1, times its length squared
    let line = |i: u32| {
        let n = triangle_normal(p[i0 as usize], p[i1 as usize], p[i as usize]);
        dot(n, n)
    };
    let i2 = (0..p.len() as u32)
        .max_by(|&a, &b| line(a).total_cmp(&line(b)))
        .unwrap_or(0);
    let i3 = (0..p.len() as u32)
        .max_by(|&a, &b| {
            orient(p, i0, i1, i2, a)
                .abs()
                .total_cmp(&orient(p, i0, i1, i2, b).abs())
        })
        .unwrap_or(0);
    if orient(p, i0, i1, i2, i3) == 0.0 {
        return Err(flat());
    }
    let mut faces: Vec<Face> = Vec::new();
    let tet = [i0, i1, i2, i3];
    for skip in 0..4 {
        let mut v: Vec<u32> = (0..4).filter(|&k| k != skip).map(|k| tet[k]).collect();
        if orient(p, v[0], v[1], v[2], tet[skip]) < 0.0 {
            v.swap(1, 2);
        }
        faces.push(Face {
            v: [v[0], v[1], v[2]],
            next: [usize::MAX; 3],
            outside: Vec::new(),
            alive: true,
        });
    }
    link_all(&mut faces);
    for i in 0..p.len() as u32 {
        if tet.contains(&i) {
            continue;
        }
        if let Some(f) = (0..4).find(|&f| visible(p, &faces[f], i)) {
            faces[f].outside.push(i);
        }
    }
    let mut work: Vec<usize> = (0..4).filter(|&f| !faces[f].outside.is_empty()).collect();
    while let Some(f) = work.pop() {
        if !faces[f].alive || faces[f].outside.is_empty() {
            continue;
        }
        let fv = faces[f].v;
        let eye = *faces[f]
            .outside
            .iter()
            .max_by(|&&a, &&b| {
                (-orient(p, fv[0], fv[1], fv[2], a)).total_cmp(&-orient(p, fv[0], fv[1], fv[2], b))
            })
            .unwrap_or(&faces[f].outside[0]);
        let lit = lit_faces(p, &faces, f, eye);
        let horizon = horizon(&faces, &lit)?;
        let first_new = faces.len();
        let h = horizon.len();
        for (k, &(a, b, across, edge)) in horizon.iter().enumerate() {
            let id = first_new + k;
            faces.push(Face {
                v: [a, b, eye],
                next: [across, first_new + (k + 1) % h, first_new + (k + h - 1) % h],
                outside: Vec::new(),
                alive: true,
            });
            faces[across].next[edge] = id;
        }
        let mut orphans = Vec::new();
        for &g in &lit {
            faces[g].alive = false;
            orphans.append(&mut faces[g].outside);
        }
        for q in orphans {
            if q == eye {
                continue;
            }
            if let Some(g) = (first_new..faces.len()).find(|&g| visible(p, &faces[g], q)) {
                faces[g].outside.push(q);
            }
        }
        work.extend((first_new..faces.len()).filter(|&g| !faces[g].outside.is_empty()));
    }
    Ok(to_mesh(p, &faces))
}

fn visible(p: &[[f64; 3]], f: &Face, q: u32) -> bool {
    orient(p, f.v[0], f.v[1], f.v[2], q) < 0.0
}

/// The faces the eye sees or lies in the plane of, connected to `start`.
fn lit_faces(p: &[[f64; 3]], faces: &[Face], start: usize, eye: u32) -> Vec<usize> {
    let mut lit = vec![start];
    let mut seen = std::collections::HashSet::from([start]);
    let mut i = 0;
    while i < lit.len() {
        for &n in &faces[lit[i]].next {
            let g = &faces[n];
            if seen.insert(n) && orient(p, g.v[0], g.v[1], g.v[2], eye) <= 0.0 {
                lit.push(n);
            }
        }
        i += 1;
    }
    lit
}

/// The boundary of the lit region as a cycle of `(a, b, unlit face across, its edge)`.
fn horizon(faces: &[Face], lit: &[usize]) -> Result<Vec<(u32, u32, usize, usize)>> {
    let is_lit: std::collections::HashSet<usize> = lit.iter().copied().collect();
    let mut by_start = std::collections::HashMap::new();
    for &f in lit {
        for k in 0..3 {
            let n = faces[f].next[k];
            if !is_lit.contains(&n) {
                let (a, b) = (faces[f].v[k], faces[f].v[(k + 1) % 3]);
                let edge = (0..3)
                    .find(|&j| faces[n].v[j] == b && faces[n].v[(j + 1) % 3] == a)
                    .ok_or_else(|| Error::Topology("convex hull: broken adjacency".into()))?;
                if by_start.insert(a, (a, b, n, edge)).is_some() {
                    return Err(Error::Topology(
                        "convex hull: the visible region is not a disk (points too close to \
                         coplanar for the hull to be built)"
                            .into(),
                    ));
                }
            }
        }
    }
    let Some(&first) = by_start.keys().min() else {
        return Err(Error::Topology("convex hull: empty horizon".into()));
    };
    let mut out = Vec::with_capacity(by_start.len());
    let mut at = first;
    while let Some(&e) = by_start.get(&at) {
        out.push(e);
        at = e.1;
        if at == first || out.len() > by_start.len() {
            break;
        }
    }
    if out.len() != by_start.len() || at != first {
        return Err(Error::Topology(
            "convex hull: the horizon is not one loop".into(),
        ));
    }
    Ok(out)
}

fn link_all(faces: &mut [Face]) {
    let mut by_edge = std::collections::HashMap::new();
    for (f, face) in faces.iter().enumerate() {
        for k in 0..3 {
            by_edge.insert((face.v[k], face.v[(k + 1) % 3]), f);
        }
    }
    for face in faces.iter_mut() {
        for k in 0..3 {
            let (a, b) = (face.v[k], face.v[(k + 1) % 3]);
            face.next[k] = by_edge[&(b, a)];
        }
    }
}

fn to_mesh(p: &[[f64; 3]], faces: &[Face]) -> Mesh {
    let mut index = vec![u32::MAX; p.len()];
    let mut mesh = Mesh::default();
    for f in faces.iter().filter(|f| f.alive) {
        for &v in &f.v {
            if index[v as usize] == u32::MAX {
                index[v as usize] = (mesh.vertices.len() / 3) as u32;
                mesh.vertices.extend_from_slice(&p[v as usize]);
            }
            mesh.faces.push(index[v as usize]);
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_of_a_cube_with_inner_and_coplanar_points() {
        let mut pts: Vec<[f64; 3]> = Vec::new();
        for i in 0..5 {
            for j in 0..5 {
                for k in 0..5 {
                    pts.push([i as f64, j as f64, k as f64]);
                }
            }
        }
        let h = hull_of_points(&pts).unwrap();
        let r = crate::surface::topology::check(&h.view());
        assert!(r.ok(), "{r:?}");
        assert_eq!(r.signed_volume, 64.0);
        assert_eq!(r.degenerate_faces, 0);
    }

    #[test]
    fn flat_points_have_no_hull() {
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        assert!(hull_of_points(&pts)
            .unwrap_err()
            .to_string()
            .contains("coplanar"));
    }
}
