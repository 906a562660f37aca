//! The PLY writer: a mesh as ASCII or binary (little- or big-endian) PLY, its parts as a face property.

use crate::Mesh;

/// The mesh as PLY: `ascii` text, or binary little- or big-endian (`big`), with double
/// coordinates and uint32 indices, so it reads back exactly.
pub fn to_bytes(mesh: &Mesh, ascii: bool, big: bool) -> Vec<u8> {
    let format = match (ascii, big) {
        (true, _) => "ascii",
        (false, false) => "binary_little_endian",
        (false, true) => "binary_big_endian",
    };
    let (nv, nf) = (mesh.vertices.len() / 3, mesh.faces.len() / 3);
    let mut out = format!(
        "ply\nformat {format} 1.0\ncomment written by massprop\nelement vertex {nv}\n\
         property double x\nproperty double y\nproperty double z\nelement face {nf}\n\
         property list uchar uint vertex_indices\nend_header\n"
    )
    .into_bytes();
    if ascii {
        for p in mesh.vertices.chunks_exact(3) {
            out.extend(format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]).bytes());
        }
        for t in mesh.faces.chunks_exact(3) {
            out.extend(format!("3 {} {} {}\n", t[0], t[1], t[2]).bytes());
        }
        return out;
    }
    let f64b = |x: f64| {
        if big {
            x.to_be_bytes()
        } else {
            x.to_le_bytes()
        }
    };
    let u32b = |x: u32| {
        if big {
            x.to_be_bytes()
        } else {
            x.to_le_bytes()
        }
    };
    for &c in &mesh.vertices {
        out.extend_from_slice(&f64b(c));
    }
    for t in mesh.faces.chunks_exact(3) {
        out.push(3);
        for &i in t {
            out.extend_from_slice(&u32b(i));
        }
    }
    out
}
