//! The glTF writer: a mesh as a GLB (binary glTF 2.0), with an optional node matrix.

use crate::Mesh;

/// A `.glb` of the mesh, one node with the given column-major `matrix` (or none), f32
/// positions and u32 indices: for tests and for handing a mesh to glTF tools.
pub fn to_glb(mesh: &Mesh, matrix: Option<[f64; 16]>) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    for &c in &mesh.vertices {
        bin.extend_from_slice(&(c as f32).to_le_bytes());
    }
    let pos_len = bin.len();
    for &i in &mesh.faces {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in mesh.vertices.chunks_exact(3) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k] as f32 as f64);
            hi[k] = hi[k].max(p[k] as f32 as f64);
        }
    }
    let node = match matrix {
        Some(m) => format!(
            r#"{{"mesh":0,"name":"part","matrix":[{}]}}"#,
            m.iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join(",")
        ),
        None => r#"{"mesh":0,"name":"part"}"#.to_string(),
    };
    let json = format!(
        r#"{{"asset":{{"version":"2.0","generator":"massprop"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{node}],"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1,"mode":4}}]}}],"buffers":[{{"byteLength":{}}}],"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{pos_len}}},{{"buffer":0,"byteOffset":{pos_len},"byteLength":{}}}],"accessors":[{{"bufferView":0,"componentType":5126,"count":{},"type":"VEC3","min":{lo:?},"max":{hi:?}}},{{"bufferView":1,"componentType":5125,"count":{},"type":"SCALAR"}}]}}"#,
        bin.len(),
        bin.len() - pos_len,
        mesh.vertices.len() / 3,
        mesh.faces.len()
    );
    let mut json = json.into_bytes();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}
