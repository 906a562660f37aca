//! The node graph's transforms: each node's local map (a `matrix`, or translation,
//! rotation and scale), the instances of `EXT_mesh_gpu_instancing`, and the checks that
//! a node has one parent and places its mesh at finite positions.
use serde_json::Value;

use super::accessors::read_accessor;
use super::{index, indices, list};
use crate::io::gltf_json::{Fields, Node};
use crate::mesh::affine::{apply, from_columns, then, Affine, IDENTITY};
use crate::mesh::scene::Shape;

/// The world matrices a node places its mesh with: its own, or one per instance of
/// `EXT_mesh_gpu_instancing` (each instance's translation, rotation and scale after
/// the node's transform).
pub(super) fn instances(
    doc: &Value,
    node: &Node,
    n: usize,
    world: &Affine,
    buffers: &[Vec<u8>],
) -> Result<Vec<Affine>, String> {
    let Some(ext) = node
        .field("extensions")
        .and_then(|e| e.get("EXT_mesh_gpu_instancing"))
    else {
        return Ok(vec![*world]);
    };
    let what = format!("node {n} EXT_mesh_gpu_instancing");
    let accessors = list(doc, "accessors");
    let attribute = |key: &str, comps: usize| -> Result<Option<Vec<f64>>, String> {
        let Some(k) = ext.get("attributes").and_then(|a| a.get(key)) else {
            return Ok(None);
        };
        let a = &accessors[index(k, accessors.len(), &format!("{what} {key}"))?];
        if a["componentType"] != 5126 {
            return Err(format!(
                "{what}: {key} must be float (5126), found {} (normalized integers are not \
                 read)",
                a["componentType"]
            ));
        }
        let v = read_accessor(doc, a, buffers, &format!("{what} {key}"))?;
        if v.len() % comps != 0 {
            return Err(format!("{what}: {key} must have {comps} components"));
        }
        Ok(Some(v))
    };
    let t = attribute("TRANSLATION", 3)?;
    let r = attribute("ROTATION", 4)?;
    let s = attribute("SCALE", 3)?;
    let counts: Vec<usize> = [(&t, 3), (&r, 4), (&s, 3)]
        .iter()
        .filter_map(|(a, c)| a.as_ref().map(|v| v.len() / c))
        .collect();
    let Some(&count) = counts.first() else {
        return Err(format!("{what} has no TRANSLATION, ROTATION or SCALE"));
    };
    if counts.iter().any(|&c| c != count) {
        return Err(format!(
            "{what}: its attributes have different counts ({counts:?})"
        ));
    }
    let mut out = Vec::with_capacity(count);
    for i in 0..count {
        let local = trs(
            t.as_ref()
                .map_or([0.0; 3], |v| [v[3 * i], v[3 * i + 1], v[3 * i + 2]]),
            r.as_ref().map_or([0.0, 0.0, 0.0, 1.0], |v| {
                [v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]]
            }),
            s.as_ref()
                .map_or([1.0; 3], |v| [v[3 * i], v[3 * i + 1], v[3 * i + 2]]),
        )
        .ok_or_else(|| format!("{what}: instance {i} has a zero rotation quaternion"))?;
        out.push(then(&local, world));
    }
    Ok(out)
}

/// Refuses a placement whose transform takes a vertex of the mesh to infinity (or NaN).
pub(super) fn check_finite(
    shape: &Shape,
    world: &Affine,
    n: usize,
    k: usize,
) -> Result<(), String> {
    if world.iter().flatten().any(|x| !x.is_finite()) {
        return Err(format!(
            "node {n} places mesh {k} with a transform that is not finite"
        ));
    }
    let bad = shape.vertices.chunks_exact(3).any(|p| {
        apply(world, [p[0], p[1], p[2]])
            .iter()
            .any(|c| !c.is_finite())
    });
    if bad {
        return Err(format!(
            "node {n} places mesh {k} so that a position is not finite"
        ));
    }
    Ok(())
}

/// Refuses a node that is a child twice, or a child and a scene root: glTF nodes have
/// one parent (section 3.5.3), and a node listed twice would be expanded twice per level.
pub(super) fn one_parent_each(nodes: &[Node], roots: &[usize]) -> Result<(), String> {
    let mut parent: Vec<Option<String>> = vec![None; nodes.len()];
    for &r in roots {
        if let Some(p) = parent.get_mut(r) {
            *p = Some("the scene".into());
        }
    }
    for (n, node) in nodes.iter().enumerate() {
        for child in indices(node.field("children"), &format!("node {n} children"))? {
            let Some(slot) = parent.get_mut(child) else {
                continue; // an index out of range is reported when it is walked
            };
            if let Some(first) = slot {
                return Err(format!(
                    "node {child} has two parents ({first} and node {n}): a glTF node has \
                     one parent, so this file is invalid"
                ));
            }
            *slot = Some(format!("node {n}"));
        }
    }
    Ok(())
}

/// The node's local transform in f64 (glTF stores a `matrix` by columns).
pub(super) fn node_matrix(node: &Node, index: usize) -> Result<Affine, String> {
    let nums = |key: &str, n: usize| -> Result<Option<Vec<f64>>, String> {
        match node.field(key) {
            None => Ok(None),
            Some(v) => {
                let a: Option<Vec<f64>> = v
                    .as_array()
                    .map(|a| a.iter().filter_map(|x| x.as_f64()).collect());
                match a {
                    Some(a) if a.len() == n && a.iter().all(|x| x.is_finite()) => Ok(Some(a)),
                    _ => Err(format!("node {index}: '{key}' must be {n} finite numbers")),
                }
            }
        }
    };
    if let Some(m) = nums("matrix", 16)? {
        let columns = std::array::from_fn(|c| std::array::from_fn(|r| m[4 * c + r]));
        return from_columns(columns).ok_or_else(|| {
            format!(
                "node {index}: 'matrix' is not affine (its last row is {} {} {} {}, not 0 0 0 \
                 1; glTF node matrices are translation, rotation and scale)",
                m[3], m[7], m[11], m[15]
            )
        });
    }
    let t = nums("translation", 3)?.unwrap_or(vec![0.0; 3]);
    let q = nums("rotation", 4)?.unwrap_or(vec![0.0, 0.0, 0.0, 1.0]);
    let s = nums("scale", 3)?.unwrap_or(vec![1.0; 3]);
    trs(
        [t[0], t[1], t[2]],
        [q[0], q[1], q[2], q[3]],
        [s[0], s[1], s[2]],
    )
    .ok_or_else(|| format!("node {index}: the rotation quaternion is zero"))
}

/// `M = T R S` from a translation, a rotation quaternion as glTF stores it (x, y, z, w)
/// and a scale; `None` for a zero quaternion.
pub(super) fn trs(t: [f64; 3], q: [f64; 4], s: [f64; 3]) -> Option<Affine> {
    let r = crate::numeric::orientation::matrix_from_quat([q[3], q[0], q[1], q[2]])?;
    let mut m = IDENTITY;
    for c in 0..3 {
        m[c] = std::array::from_fn(|row| r[row][c] * s[c]);
    }
    m[3] = t;
    Some(m)
}
