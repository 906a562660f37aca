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

use base64::Engine;
use serde_json::Value;

use crate::io::gltf_json::{Document, Fields, Node, Primitive};
use crate::mesh::affine::{apply, from_columns, then, Affine, IDENTITY};
use crate::mesh::scene::{Placement, Scene, Shape};
use crate::mesh::units::LengthUnit;
use crate::Mesh;

mod write;
pub use write::to_glb;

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

/// The world matrices a node places its mesh with: its own, or one per instance of
/// `EXT_mesh_gpu_instancing` (each instance's translation, rotation and scale after
/// the node's transform).
fn instances(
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
fn check_finite(shape: &Shape, world: &Affine, n: usize, k: usize) -> Result<(), String> {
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
fn one_parent_each(nodes: &[Node], roots: &[usize]) -> Result<(), String> {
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

/// The triangles a primitive declares (its accessor counts), before reading it.
fn primitive_triangles(doc: &Value, prim: &Primitive) -> u64 {
    let accessors = list(doc, "accessors");
    let count = |k: Option<&Value>| {
        k.and_then(Value::as_u64)
            .and_then(|k| accessors.get(k as usize))
            .and_then(|a| a["count"].as_u64())
            .unwrap_or(0)
    };
    let n = match prim.field("indices") {
        Some(k) => count(Some(k)),
        None => count(prim.position()),
    };
    match prim.field("mode").and_then(Value::as_u64).unwrap_or(4) {
        4 => n / 3,
        5 | 6 => n.saturating_sub(2),
        _ => 0,
    }
}

/// The JSON and BIN chunks of a GLB container.
fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), String> {
    let u32_at = |o: usize| -> Option<usize> {
        bytes
            .get(o..o + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
    };
    let length = u32_at(8).ok_or("invalid GLB container: shorter than its 12-byte header")?;
    if length > bytes.len() {
        return Err(format!(
            "invalid GLB container: the header announces {length} bytes but the file has {}",
            bytes.len()
        ));
    }
    let mut at = 12;
    let mut json = None;
    let mut bin = None;
    while at + 8 <= length {
        let (Some(n), Some(kind)) = (u32_at(at), u32_at(at + 4)) else {
            break;
        };
        let body = bytes.get(at + 8..at + 8 + n).ok_or_else(|| {
            format!("invalid GLB container: the chunk at byte {at} runs past the end")
        })?;
        match kind {
            0x4E4F_534A if json.is_none() => json = Some(body),
            0x004E_4942 if bin.is_none() => bin = Some(body),
            _ => {}
        }
        at += 8 + n;
    }
    Ok((json.ok_or("invalid GLB container: no JSON chunk")?, bin))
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

fn load_buffers(
    doc: &Value,
    bin: Option<&[u8]>,
    dir: Option<&Path>,
) -> Result<Vec<Vec<u8>>, String> {
    let mut out = Vec::new();
    for (k, b) in list(doc, "buffers").iter().enumerate() {
        let length = uint(b, "byteLength", None, &format!("buffer {k}"))?;
        let data = match b.get("uri").and_then(Value::as_str) {
            None => bin.map(<[u8]>::to_vec).ok_or_else(|| {
                format!("buffer {k} refers to the GLB binary chunk, which is missing")
            })?,
            Some(uri) => read_uri(uri, dir, length)
                .map_err(|e| format!("buffer {k} ('{}'): {e}", short(uri)))?,
        };
        if data.len() < length {
            return Err(format!(
                "buffer {k} has {} bytes but declares byteLength {length}",
                data.len()
            ));
        }
        out.push(data);
    }
    Ok(out)
}

fn short(uri: &str) -> String {
    crate::io::text::excerpt(uri)
}

/// A buffer's bytes: a `data:` URI, or a regular file in the glTF's folder (or below
/// it), at most `length` bytes of it, its size checked first.
fn read_uri(uri: &str, dir: Option<&Path>, length: usize) -> Result<Vec<u8>, String> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, payload) = rest
            .split_once(";base64,")
            .ok_or("a data URI that is not base64")?;
        return base64::engine::general_purpose::STANDARD
            .decode(payload)
            .map_err(|e| format!("bad base64 data: {e}"));
    }
    if uri.contains("://") {
        return Err("remote buffers are not fetched; download the file first".into());
    }
    let name = percent_decode(uri);
    if !inside_folder(Path::new(&name)) {
        return Err(
            "is outside the glTF's folder: buffers are read only from the glTF's \
                    folder and the folders below it"
                .into(),
        );
    }
    let path = dir.unwrap_or(Path::new(".")).join(&name);
    let shown = || crate::io::text::excerpt(&path.display().to_string());
    let cannot = |e: std::io::Error| format!("cannot read {}: {e}", shown());
    let file = std::fs::File::open(&path).map_err(cannot)?;
    let meta = file.metadata().map_err(cannot)?;
    if !meta.is_file() {
        return Err(format!("{} is not a regular file", shown()));
    }
    if meta.len() < length as u64 {
        return Err(format!(
            "{} has {} bytes but the buffer declares byteLength {length}",
            shown(),
            meta.len()
        ));
    }
    let mut data = Vec::with_capacity(length);
    std::io::Read::read_to_end(&mut std::io::Read::take(file, length as u64), &mut data)
        .map_err(cannot)?;
    Ok(data)
}

/// A relative path that stays in its folder: no root, no drive, and never more `..`
/// than folders before it.
fn inside_folder(p: &Path) -> bool {
    use std::path::Component;
    let mut depth = 0i64;
    for c in p.components() {
        match c {
            Component::Normal(_) => depth += 1,
            Component::CurDir => {}
            Component::ParentDir => {
                depth -= 1;
                if depth < 0 {
                    return false;
                }
            }
            Component::RootDir | Component::Prefix(_) => return false,
        }
    }
    true
}

fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The node's local transform in f64 (glTF stores a `matrix` by columns).
fn node_matrix(node: &Node, index: usize) -> Result<Affine, String> {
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
fn trs(t: [f64; 3], q: [f64; 4], s: [f64; 3]) -> Option<Affine> {
    let r = crate::numeric::orientation::matrix_from_quat([q[3], q[0], q[1], q[2]])?;
    let mut m = IDENTITY;
    for c in 0..3 {
        m[c] = std::array::from_fn(|row| r[row][c] * s[c]);
    }
    m[3] = t;
    Some(m)
}

fn add_primitive(
    mesh: &mut Shape,
    doc: &Value,
    prim: &Primitive,
    buffers: &[Vec<u8>],
    what: &str,
) -> Result<(), String> {
    // 4 TRIANGLES (the default), 5 TRIANGLE_STRIP, 6 TRIANGLE_FAN
    let mode = uint(prim, "mode", Some(4), what)?;
    if !(4..=6).contains(&mode) {
        return Ok(());
    }
    let accessors = list(doc, "accessors");
    let pos = prim
        .position()
        .ok_or_else(|| format!("{what} has no POSITION attribute"))?;
    let pos = &accessors[index(pos, accessors.len(), &format!("{what} POSITION accessor"))?];
    if pos["type"] != "VEC3" || pos["componentType"] != 5126 {
        return Err(format!(
            "{what}: POSITION must be float (5126) VEC3, found {} {}",
            pos["componentType"], pos["type"]
        ));
    }
    let points = read_accessor(doc, pos, buffers, what)?;
    let base = mesh.vertices.len() / 3;
    let n = points.len() / 3;
    if points.iter().any(|c| !c.is_finite()) {
        return Err(format!("{what}: a position is not finite"));
    }
    mesh.vertices.extend_from_slice(&points);
    let idx: Vec<f64> = match prim.field("indices") {
        Some(k) => {
            let a = &accessors[index(k, accessors.len(), &format!("{what} indices accessor"))?];
            if a["type"] != "SCALAR" || ![5121, 5123, 5125].iter().any(|&c| a["componentType"] == c)
            {
                return Err(format!("{what}: indices must be unsigned integer scalars"));
            }
            read_accessor(doc, a, buffers, what)?
        }
        None => (0..n).map(|i| i as f64).collect(),
    };
    if let Some(at) = idx.iter().position(|&i| i >= n as f64) {
        // the position in the accessor, never the value: a buffer may hold anything
        return Err(format!(
            "{what}: index number {at} is past the end of its {n} positions"
        ));
    }
    let idx: Vec<u32> = idx.iter().map(|&i| (base + i as usize) as u32).collect();
    let mut push = |t: [u32; 3]| mesh.faces.extend_from_slice(&t);
    match mode {
        4 => idx.chunks_exact(3).for_each(|t| push([t[0], t[1], t[2]])),
        5 => {
            for k in 2..idx.len() {
                if k % 2 == 0 {
                    push([idx[k - 2], idx[k - 1], idx[k]]);
                } else {
                    push([idx[k - 1], idx[k - 2], idx[k]]);
                }
            }
        }
        _ => {
            for k in 2..idx.len() {
                push([idx[0], idx[k - 1], idx[k]]);
            }
        }
    }
    Ok(())
}

/// The accessor's values as f64, components in order, every byte range checked.
fn read_accessor(
    doc: &Value,
    a: &Value,
    buffers: &[Vec<u8>],
    what: &str,
) -> Result<Vec<f64>, String> {
    if a.get("sparse").is_some() {
        return Err(format!("{what}: sparse accessors are not supported"));
    }
    let views = list(doc, "bufferViews");
    let view = a
        .get("bufferView")
        .ok_or_else(|| format!("{what}: an accessor has no buffer view"))?;
    let view = &views[index(view, views.len(), &format!("{what} bufferView"))?];
    let buffer = index(&view["buffer"], buffers.len(), &format!("{what} buffer"))?;
    let data = &buffers[buffer];
    let comps = match a["type"].as_str() {
        Some("SCALAR") => 1,
        Some("VEC3") => 3,
        Some("VEC4") => 4,
        _ => return Err(format!("{what}: accessor type {} is not read", a["type"])),
    };
    let kind = uint(a, "componentType", None, what)?;
    let size = match kind {
        5120 | 5121 => 1,
        5122 | 5123 => 2,
        5125 | 5126 => 4,
        other => return Err(format!("{what}: unknown componentType {other}")),
    };
    let elem = comps * size;
    let stride = match uint(view, "byteStride", Some(0), what)? {
        0 => elem,
        s => s,
    };
    let view_offset = uint(view, "byteOffset", Some(0), what)?;
    let view_length = uint(view, "byteLength", None, what)?;
    let start = view_offset.checked_add(uint(a, "byteOffset", Some(0), what)?);
    let count = uint(a, "count", None, what)?;
    let need = match (start, count) {
        (s, 0) => s,
        (Some(s), c) => (c - 1)
            .checked_mul(stride)
            .and_then(|x| x.checked_add(s))
            .and_then(|x| x.checked_add(elem)),
        (None, _) => None,
    };
    let view_end = view_offset.checked_add(view_length);
    match (need, view_end) {
        (Some(need), Some(end)) if need <= end && end <= data.len() => {}
        _ => {
            return Err(format!(
                "{what}: an accessor ({count} elements of {elem} bytes) does not fit in its \
                 buffer view of {view_length} bytes (buffer {buffer} has {} bytes)",
                data.len()
            ))
        }
    }
    let start = start.unwrap_or(0);
    let mut out = Vec::with_capacity(count * comps);
    for i in 0..count {
        for c in 0..comps {
            let o = start + i * stride + c * size;
            let b = &data[o..o + size];
            out.push(match kind {
                5120 => b[0] as i8 as f64,
                5121 => b[0] as f64,
                5122 => i16::from_le_bytes([b[0], b[1]]) as f64,
                5123 => u16::from_le_bytes([b[0], b[1]]) as f64,
                5125 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
                _ => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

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
