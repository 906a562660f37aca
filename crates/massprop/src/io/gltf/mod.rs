//! glTF 2.0, as `.gltf` JSON (buffers in `.bin` files beside it or in `data:` URIs) or
//! binary `.glb`. The JSON is parsed with `serde_json` and every index and byte range is
//! checked here: the `gltf` crate's own validation indexes arrays unchecked and panics
//! on a malformed file (found by this crate's fuzz tests), so it is not used. The nodes
//! of the default scene (or of every scene) are walked with their transforms composed
//! in f64; each node with a mesh becomes a [`crate::Part`] (one per material, named
//! `node [material]`, when its primitives have several). Primitives of mode TRIANGLES,
//! TRIANGLE_STRIP and TRIANGLE_FAN are read; points and lines have no area and are
//! skipped. A transform with a negative determinant (a mirror) reverses the winding,
//! which is undone so faces stay outward. glTF lengths are metres by specification.
use std::path::Path;

use serde_json::Value;

use crate::io::gltf_json::{Document, Fields};
use crate::mesh::affine::{then, Affine, IDENTITY};
use crate::mesh::scene::{Placement, Scene, Shape};
use crate::mesh::units::LengthUnit;
use crate::Mesh;

mod accessors;
mod buffers;
mod nodes;
mod write;
pub use write::to_glb;

use accessors::{add_primitive, primitive_triangles};
use buffers::{load_buffers, split_glb};
use nodes::{check_finite, instances, node_matrix, one_parent_each};

/// Parses a glTF or GLB file's bytes; external buffers are looked up in `dir`.
pub fn parse(bytes: &[u8], dir: Option<&Path>) -> Result<Mesh, String> {
    scene(bytes, dir)?.expand(crate::io::triangle_limit())
}

/// The file's scene: each mesh a node refers to read once, as a [`Shape`] in its own
/// coordinates (its primitives one after the other, each face with its primitive's
/// material), and each node with a mesh a placement of it and an item of its own.
pub fn scene(bytes: &[u8], dir: Option<&Path>) -> Result<Scene, String> {
    let (json, bin) = if bytes.starts_with(b"glTF") {
        split_glb(bytes)?
    } else {
        (bytes, None)
    };
    let doc: Document =
        serde_json::from_slice(json).map_err(|e| format!("invalid glTF JSON: {e}"))?;
    let (nodes, meshes, doc) = doc.split();
    let version = doc["asset"]["version"].as_str().unwrap_or("");
    if !version.starts_with('2') {
        return Err(format!(
            "not a glTF 2.0 asset (asset.version is '{}'; glTF 1.0 is not supported)",
            crate::io::text::excerpt(version)
        ));
    }
    refuse_required_extensions(&doc)?;
    let buffers = load_buffers(&doc, bin, dir)?;
    let mut scene = Scene {
        unit: Some(LengthUnit::M),
        ..Scene::default()
    };
    let scene_roots =
        |s: &Value| -> Result<Vec<usize>, String> { indices(s.get("nodes"), "scene nodes") };
    let scenes = list(&doc, "scenes");
    let roots: Vec<usize> = match doc.get("scene") {
        Some(k) => {
            let k = index(k, scenes.len(), "scene")?;
            scene_roots(&scenes[k])?
        }
        None if scenes.is_empty() => (0..nodes.len()).collect(),
        None => {
            let mut all = Vec::new();
            for s in scenes {
                all.extend(scene_roots(s)?);
            }
            all
        }
    };
    let materials = list(&doc, "materials");
    one_parent_each(&nodes, &roots)?;
    let limit = crate::io::triangle_limit();
    // the shape each glTF mesh became, once read
    let mut shape_of: Vec<Option<usize>> = vec![None; meshes.len()];
    let mut stored: u64 = 0;
    let mut stack: Vec<(usize, Affine, usize)> =
        roots.into_iter().rev().map(|n| (n, IDENTITY, 0)).collect();
    while let Some((n, parent, depth)) = stack.pop() {
        if n >= nodes.len() {
            return Err(format!("node {n} does not exist ({} nodes)", nodes.len()));
        }
        if depth > 256 {
            return Err(format!(
                "node {n} is nested more than 256 deep (a cycle in the node graph?)"
            ));
        }
        let node = &nodes[n];
        let world = then(&node_matrix(node, n)?, &parent);
        if let Some(k) = node.field("mesh") {
            let k = index(k, meshes.len(), &format!("node {n} mesh"))?;
            let shape = match shape_of[k] {
                Some(s) => s,
                None => {
                    // count before reading: the declared counts bound what is allocated
                    stored += meshes[k]
                        .primitives
                        .iter()
                        .map(|prim| primitive_triangles(&doc, prim))
                        .sum::<u64>();
                    if stored > limit {
                        return Err(crate::io::too_many_triangles(stored, "the scene"));
                    }
                    let mut shape = Shape::default();
                    for (j, prim) in meshes[k].primitives.iter().enumerate() {
                        let what = format!("mesh {k} primitive {j}");
                        add_primitive(&mut shape, &doc, prim, &buffers, &what)?;
                        let material = prim.field("material").and_then(|m| m.as_u64()).map(|m| {
                            materials
                                .get(m as usize)
                                .and_then(|x| x["name"].as_str())
                                .map_or_else(|| format!("material {m}"), str::to_string)
                        });
                        let material = material.map(crate::mesh::scene::Material::from);
                        shape.materials.resize(shape.face_count(), material);
                    }
                    scene.shapes.push(shape);
                    shape_of[k] = Some(scene.shapes.len() - 1);
                    scene.shapes.len() - 1
                }
            };
            let name = node
                .field("name")
                .and_then(Value::as_str)
                .or(meshes[k].name.as_ref().and_then(Value::as_str))
                .map(str::to_string)
                .unwrap_or_else(|| format!("node {n}"));
            let item = scene.items.len();
            for m in instances(&doc, node, n, &world, &buffers)? {
                check_finite(&scene.shapes[shape], &m, n, k)?;
                scene.placements.push(Placement {
                    shape,
                    transform: m,
                    item,
                });
            }
            scene.items.push(name);
        }
        for child in indices(node.field("children"), &format!("node {n} children"))?
            .into_iter()
            .rev()
        {
            stack.push((child, world, depth + 1));
        }
    }
    if scene.expanded_triangles() == 0 {
        return Err("no triangles in the scene's nodes".into());
    }
    Ok(scene)
}

/// Extensions a file may require without changing its geometry as massprop reads it
/// (materials, textures, lights, metadata), and the one that does which massprop reads.
const HARMLESS: [&str; 7] = [
    "KHR_materials_",
    "KHR_texture_",
    "EXT_texture_",
    "KHR_lights_punctual",
    "KHR_xmp_json_ld",
    "EXT_lights_image_based",
    "EXT_mesh_gpu_instancing",
];

/// Refuses a file that requires an extension massprop does not read and that may change
/// its geometry (Draco or meshopt compression, quantized positions, an unknown one): a
/// loader must not ignore a required extension (glTF 2.0, section 3.12).
fn refuse_required_extensions(doc: &Value) -> Result<(), String> {
    for e in list(doc, "extensionsRequired") {
        let name = e.as_str().unwrap_or("?");
        if !HARMLESS.iter().any(|h| name.starts_with(h)) {
            let what = match name {
                "KHR_draco_mesh_compression" => " (Draco-compressed geometry)",
                "EXT_meshopt_compression" => " (meshopt-compressed buffers)",
                "KHR_mesh_quantization" => " (positions stored as integers)",
                _ => "",
            };
            return Err(format!(
                "the file requires the glTF extension {}{what}, which massprop does not \
                 read; a copy without it (gltf-transform decompress, or an export without \
                 compression) reads",
                crate::io::text::excerpt(name)
            ));
        }
    }
    Ok(())
}

fn list<'a>(v: &'a Value, key: &str) -> &'a [Value] {
    v.get(key)
        .and_then(Value::as_array)
        .map(Vec::as_slice)
        .unwrap_or(&[])
}

fn index(v: &Value, len: usize, what: &str) -> Result<usize, String> {
    match v.as_u64() {
        Some(i) if (i as usize) < len => Ok(i as usize),
        _ => Err(format!("{what}: index {v} is out of range ({len} defined)")),
    }
}

fn indices(v: Option<&Value>, what: &str) -> Result<Vec<usize>, String> {
    let Some(v) = v else { return Ok(Vec::new()) };
    v.as_array()
        .ok_or_else(|| format!("{what} must be an array"))?
        .iter()
        .map(|x| {
            x.as_u64()
                .map(|i| i as usize)
                .ok_or_else(|| format!("{what}: '{x}' is not an index"))
        })
        .collect()
}

fn uint(v: &impl Fields, key: &str, default: Option<usize>, what: &str) -> Result<usize, String> {
    match v.field(key) {
        None => default.ok_or_else(|| format!("{what} lacks '{key}'")),
        Some(x) => x
            .as_u64()
            .map(|i| i as usize)
            .ok_or_else(|| format!("{what}: '{key}' must be a non-negative integer, got {x}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use base64::Engine;

    #[test]
    fn glb_round_trip_with_a_mirroring_transform() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0, 2.0, 4.0]);
        let m = parse(&to_glb(&b, None), None).unwrap();
        assert_eq!(m.vertices, b.vertices);
        assert_eq!(m.faces, b.faces);
        assert_eq!(
            (m.unit, m.parts[0].name.as_str()),
            (Some(LengthUnit::M), "part")
        );
        // x mirrored and everything moved by (10, 0, 0): faces re-wound to stay outward
        let mut t = [0.0; 16];
        (t[0], t[5], t[10], t[15], t[12]) = (-1.0, 1.0, 1.0, 1.0, 10.0);
        let m = parse(&to_glb(&b, Some(t)), None).unwrap();
        assert_eq!(m.vertices[0], 10.0 - b.vertices[0]);
        let v = crate::kernels::moments::signed_volume(&m.view());
        assert!((v - 8.0).abs() < 1e-12, "{v}");
    }

    #[test]
    fn a_node_whose_primitives_have_two_materials_is_two_parts() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let mut bin: Vec<u8> = b
            .vertices
            .iter()
            .flat_map(|&c| (c as f32).to_le_bytes())
            .collect();
        bin.extend(b.faces.iter().flat_map(|i| i.to_le_bytes()));
        let data = base64::engine::general_purpose::STANDARD.encode(&bin);
        let prim = |offset: usize, m: usize| {
            format!(
                r#"{{"attributes":{{"POSITION":0}},"indices":{},"material":{m}}}"#,
                1 + offset
            )
        };
        let json = format!(
            r#"{{"asset":{{"version":"2.0"}},"nodes":[{{"mesh":0,"name":"hammer"}}],
            "meshes":[{{"primitives":[{},{},{}]}}],
            "materials":[{{"name":"steel"}},{{"name":"rubber"}}],
            "buffers":[{{"byteLength":{},"uri":"data:application/octet-stream;base64,{data}"}}],
            "bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":96}},
                           {{"buffer":0,"byteOffset":96,"byteLength":144}}],
            "accessors":[{{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3"}},
              {{"bufferView":1,"byteOffset":0,"componentType":5125,"count":12,"type":"SCALAR"}},
              {{"bufferView":1,"byteOffset":48,"componentType":5125,"count":12,"type":"SCALAR"}},
              {{"bufferView":1,"byteOffset":96,"componentType":5125,"count":12,"type":"SCALAR"}}]}}"#,
            prim(0, 0),
            prim(1, 1),
            prim(2, 0),
            bin.len()
        );
        let m = parse(json.as_bytes(), None).unwrap();
        let parts: Vec<_> = m
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        assert_eq!(
            parts,
            [("hammer [steel]", 0..8), ("hammer [rubber]", 8..12)]
        );
        assert!((crate::kernels::moments::signed_volume(&m.view()) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn broken_files_say_what_is_wrong() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let glb = to_glb(&b, None);
        assert!(parse(&glb[..glb.len() - 9], None)
            .unwrap_err()
            .contains("GLB"));
        let json =
            r#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"missing.bin"}]}"#;
        let e = parse(json.as_bytes(), Some(Path::new("/nonexistent"))).unwrap_err();
        assert!(e.contains("buffer 0 ('missing.bin'): cannot read"), "{e}");
        assert!(parse(b"{not json", None)
            .unwrap_err()
            .contains("invalid glTF"));
        // a projective node matrix (last row 0 0 0.5 1) names no placement
        let projective = r#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
            "nodes":[{"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0.5, 0,0,0,1]}]}"#;
        let e = parse(projective.as_bytes(), None).unwrap_err();
        assert!(
            e.contains("node 0: 'matrix' is not affine (its last row is 0 0 0.5 1"),
            "{e}"
        );
    }
}
