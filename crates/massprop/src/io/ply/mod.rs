//! PLY (Stanford polygon format), ASCII and binary in both byte orders. The `vertex`
//! element's `x y z` and the `face` element's `vertex_indices` (or `vertex_index`) list
//! are read; other properties and elements are skipped by their declared types.
//! Polygons are fan-triangulated. Faces with colours (`red green blue`, as CAD
//! programs write them to mark bodies) become a part per colour, named `#rrggbb`; faces
//! with an integer part id (`part`, `part_id`, `body`, `object`, `label`, `segment`,
//! `material_index`...) a part per id, named `name value`.
use crate::mesh::labels::{group_by_label, hex_colour};
use crate::mesh::storage::Storage;
use crate::Mesh;

mod header;
mod rows;
mod write;
pub use write::to_bytes;

use header::{parse_header, Encoding, Header, Scalar};
use rows::{AsciiRows, BinaryRows, Rows};

/// Integer face properties that say which part a face belongs to.
const PART_IDS: [&str; 12] = [
    "part",
    "part_id",
    "partid",
    "body",
    "body_id",
    "object",
    "object_id",
    "label",
    "segment",
    "region",
    "material",
    "material_index",
];

/// How the coordinates are stored: text, or the coarsest of the x, y, z types (integer
/// coordinates are exact: taken as float32's grid at worst would overstate; they count
/// as float64).
fn storage_of(header: &Header, vertex: usize, xyz: [usize; 3]) -> Storage {
    if header.encoding == Encoding::Ascii {
        return Storage::Text;
    }
    let props = &header.elements[vertex].properties;
    if xyz.iter().any(|&k| props[k].value == Scalar::F32) {
        Storage::Float32
    } else {
        Storage::Float64
    }
}

/// Parses a PLY file's bytes; the error says what is wrong and where.
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    let header = parse_header(bytes)?;
    let vertex = header
        .elements
        .iter()
        .position(|e| e.name == "vertex")
        .ok_or("the header declares no 'vertex' element")?;
    let face = header
        .elements
        .iter()
        .position(|e| e.name == "face")
        .ok_or("the header declares no 'face' element (a point cloud has no volume)")?;
    let xyz = ["x", "y", "z"].map(|n| {
        header.elements[vertex]
            .properties
            .iter()
            .position(|p| p.name == n && p.list.is_none())
    });
    let xyz = match xyz {
        [Some(x), Some(y), Some(z)] => [x, y, z],
        _ => return Err("the 'vertex' element lacks scalar x, y and z properties".into()),
    };
    let idx = header.elements[face]
        .properties
        .iter()
        .position(|p| (p.name == "vertex_indices" || p.name == "vertex_index") && p.list.is_some())
        .ok_or("the 'face' element lacks a 'vertex_indices' list property")?;
    let face_props = &header.elements[face].properties;
    let scalar = |names: &[&str]| {
        face_props
            .iter()
            .position(|p| p.list.is_none() && names.contains(&p.name.as_str()))
    };
    let colour = [
        scalar(&["red", "diffuse_red", "r"]),
        scalar(&["green", "diffuse_green", "g"]),
        scalar(&["blue", "diffuse_blue", "b"]),
    ];
    let colour = match colour {
        [Some(r), Some(g), Some(b)] => Some([r, g, b]),
        _ => None,
    };
    let part_id =
        scalar(&PART_IDS).filter(|&k| !matches!(face_props[k].value, Scalar::F32 | Scalar::F64));
    let mut labels: Vec<u32> = Vec::new();
    let mut label = [0u8; 3];
    let mut id = 0u32;
    let mut reader: Box<dyn Rows> = match header.encoding {
        Encoding::Ascii => Box::new(AsciiRows::new(bytes, &header)),
        e => Box::new(BinaryRows::new(bytes, &header, e == Encoding::Big)),
    };
    let mut mesh = Mesh {
        storage: Some(storage_of(&header, vertex, xyz)),
        ..Mesh::default()
    };
    let n_vertices = header.elements[vertex].count;
    let mut row = Vec::new();
    let mut poly = Vec::new();
    for (e, el) in header.elements.iter().enumerate() {
        for r in 0..el.count {
            reader.start_row(&el.name, r)?;
            if e == vertex {
                mesh.vertices.extend_from_slice(&[0.0; 3]);
            }
            for (k, p) in el.properties.iter().enumerate() {
                row.clear();
                match p.list {
                    None => row.push(reader.value(p.value, &el.name, r)?),
                    Some(ct) => {
                        let n = reader.value(ct, &el.name, r)?;
                        if !(0.0..=1e6).contains(&n) || n.fract() != 0.0 {
                            return Err(format!(
                                "{} {r}: list '{}' has an invalid length {n}",
                                el.name, p.name
                            ));
                        }
                        for _ in 0..n as usize {
                            row.push(reader.value(p.value, &el.name, r)?);
                        }
                    }
                }
                if e == vertex {
                    if let Some(c) = xyz.iter().position(|&j| j == k) {
                        if !row[0].is_finite() {
                            return Err(format!("vertex {r} has a non-finite coordinate"));
                        }
                        let at = mesh.vertices.len() - 3 + c;
                        mesh.vertices[at] = row[0];
                    }
                } else if e == face && colour.is_some_and(|c| c.contains(&k)) {
                    let c = colour.map_or(0, |c| c.iter().position(|&j| j == k).unwrap_or(0));
                    label[c] = channel(row[0], p.value);
                } else if e == face && part_id == Some(k) {
                    id = row[0] as u32;
                } else if e == face && k == idx {
                    poly.clear();
                    for &i in &row {
                        if i < 0.0 || i.fract() != 0.0 || i >= n_vertices as f64 {
                            return Err(format!(
                                "face {r} refers to vertex {i}, but there are {n_vertices} \
                                 vertices (valid indices 0..{n_vertices})"
                            ));
                        }
                        poly.push(i as u32);
                    }
                    if poly.len() < 3 {
                        return Err(format!(
                            "face {r} has {} vertices, a face needs at least 3",
                            poly.len()
                        ));
                    }
                    for k in 1..poly.len() - 1 {
                        mesh.faces
                            .extend_from_slice(&[poly[0], poly[k], poly[k + 1]]);
                    }
                }
            }
            if e == face && (colour.is_some() || part_id.is_some()) {
                // a face's properties may come after its indices: label its triangles now
                let key = if colour.is_some() {
                    u32::from_be_bytes([0, label[0], label[1], label[2]])
                } else {
                    id
                };
                labels.resize(mesh.faces.len() / 3, key);
            }
            reader.end_row(&el.name, r)?;
        }
    }
    reader.finish()?;
    if mesh.faces.is_empty() {
        return Err(format!("no faces among {n_vertices} vertices"));
    }
    match (colour, part_id) {
        (Some(_), _) => group_by_label(&mut mesh, &labels, |l| {
            let [_, r, g, b] = l.to_be_bytes();
            hex_colour([r, g, b])
        }),
        (None, Some(k)) => {
            let name = face_props[k].name.clone();
            group_by_label(&mut mesh, &labels, |l| format!("{name} {l}"));
        }
        (None, None) => {}
    }
    Ok(mesh)
}

/// A colour channel as 8 bits: integers as given (clamped), floats as fractions of one.
fn channel(x: f64, t: Scalar) -> u8 {
    let v = match t {
        Scalar::F32 | Scalar::F64 => (x * 255.0).round(),
        _ => x,
    };
    v.clamp(0.0, 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_in_every_encoding() {
        let b = crate::mesh::shapes::box_mesh([0.1, 0.2, 0.3], [1.0, 2.0, 3.0]);
        for (ascii, big) in [(true, false), (false, false), (false, true)] {
            // the writer stores doubles, in text or binary, and the reader says which
            let storage = if ascii {
                Storage::Text
            } else {
                Storage::Float64
            };
            let want = Mesh {
                storage: Some(storage),
                ..b.clone()
            };
            assert_eq!(parse(&to_bytes(&b, ascii, big)).unwrap(), want);
        }
    }

    #[test]
    fn skips_other_properties_and_elements() {
        let text = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float y\nproperty float x\n\
                    property uchar red\nproperty float z\nelement edge 1\nproperty int a\n\
                    property int b\nelement face 1\nproperty uchar flags\n\
                    property list uchar int vertex_index\nproperty list uchar float uv\n\
                    end_header\n1 0 9 0\n0 1 9 0\n1 1 9 0\n0 0 9 1\n0 1\n7 4 0 1 2 3 2 0.5 0.5\n";
        let m = parse(text.as_bytes()).unwrap();
        assert_eq!(&m.vertices[..3], &[0.0, 1.0, 0.0]);
        assert_eq!(m.faces, vec![0, 1, 2, 0, 2, 3]);
    }

    /// A binary PLY as SolidWorks writes one: CRLF header lines, float coordinates,
    /// int indices, then an RGBA colour per face marking the body.
    fn solidworks_style(meshes: &[(&Mesh, [u8; 4])]) -> Vec<u8> {
        let nv: usize = meshes.iter().map(|(m, _)| m.vertices.len() / 3).sum();
        let nf: usize = meshes.iter().map(|(m, _)| m.faces.len() / 3).sum();
        let mut out = format!(
            "ply\r\nformat binary_little_endian 1.0\r\ncomment SOLIDWORKS generated, \
             length unit = Millimeters\r\nelement vertex {nv}\r\nproperty float x\r\n\
             property float y\r\nproperty float z\r\nelement face {nf}\r\n\
             property list uchar int vertex_indices\r\nproperty uchar red\r\n\
             property uchar green\r\nproperty uchar blue\r\nproperty uchar alpha\r\n\
             end_header\r\n"
        )
        .into_bytes();
        for (m, _) in meshes {
            for &c in &m.vertices {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        let mut base = 0i32;
        for (m, rgba) in meshes {
            for t in m.faces.chunks_exact(3) {
                out.push(3);
                for &i in t {
                    out.extend_from_slice(&(i as i32 + base).to_le_bytes());
                }
                out.extend_from_slice(rgba);
            }
            base += (m.vertices.len() / 3) as i32;
        }
        out
    }

    #[test]
    fn face_colours_become_parts_in_a_solidworks_style_file() {
        let head = crate::mesh::shapes::box_mesh([0.0, 0.0, 45.0], [40.0, 10.0, 10.0]);
        let shaft = crate::mesh::shapes::box_mesh([0.0, 0.0, 20.0], [5.0, 5.0, 40.0]);
        let grip = crate::mesh::shapes::box_mesh([0.0, 0.0, -10.0], [5.0, 5.0, 20.0]);
        let steel = [160, 160, 160, 255];
        let bytes =
            solidworks_style(&[(&head, steel), (&shaft, [200, 30, 10, 255]), (&grip, steel)]);
        let m = parse(&bytes).unwrap();
        let parts: Vec<_> = m
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        // the grip has the head's colour: one part, its faces after the head's
        assert_eq!(parts, [("#a0a0a0", 0..24), ("#c81e0a", 24..36)]);
        assert_eq!(
            &m.faces[36..39],
            &[16, 18, 19],
            "grip's first face, shifted by 16"
        );
        // float colours are fractions of one; an integer part id names parts too
        let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                    property float z\nelement face 2\nproperty list uchar int vertex_indices\n\
                    property float red\nproperty float green\nproperty float blue\nend_header\n\
                    0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 0.5 0\n3 0 2 1 0 0 1\n";
        let names = |text: &str| -> Vec<String> {
            let parts = parse(text.as_bytes()).unwrap().parts;
            parts.into_iter().map(|p| p.name).collect()
        };
        assert_eq!(names(text), ["#ff8000", "#0000ff"]);
        let text = text
            .replace(
                "property float red\nproperty float green\nproperty float blue",
                "property int body",
            )
            .replace("1 0.5 0\n", "4\n")
            .replace("0 0 1\n", "9\n");
        assert_eq!(names(&text), ["body 4", "body 9"]);
    }

    #[test]
    fn latin1_comments_and_rows_longer_than_declared_are_read() {
        let mut text = b"ply\nformat ascii 1.0\ncomment W\xfcrfel\nelement vertex 3\n".to_vec();
        text.extend(
            b"property float x\nproperty float y\nproperty float z\nelement face 1\n\
              property list uchar int vertex_indices\nend_header\n0 0 0 9 9\n1 0 0\n\
              0 1 0\n3 0 1 2 255 0 0\n",
        );
        let m = parse(&text).unwrap();
        assert_eq!((m.vertices.len(), m.faces.clone()), (9, vec![0, 1, 2]));
    }

    #[test]
    fn lying_headers_and_bad_indices_are_explained() {
        let b = crate::mesh::shapes::box_mesh([0.0; 3], [1.0; 3]);
        let bin = to_bytes(&b, false, false);
        let e = parse(&bin[..bin.len() - 5]).unwrap_err();
        assert!(e.contains("truncated") && e.contains("face 11"), "{e}");
        let ascii = String::from_utf8(to_bytes(&b, true, false)).unwrap();
        let e = parse(
            ascii
                .replace("element face 12", "element face 13")
                .as_bytes(),
        )
        .unwrap_err();
        assert!(e.contains("before face 12"), "{e}");
        let e = parse(
            ascii
                .replace("element face 12", "element face 11")
                .as_bytes(),
        )
        .unwrap_err();
        assert!(e.contains("line 30: data after the last element"), "{e}");
        let e = parse(ascii.replace("3 0 ", "3 8 ").as_bytes()).unwrap_err();
        assert!(e.contains("refers to vertex 8, but there are 8"), "{e}");
        assert!(parse(b"plx\n").unwrap_err().contains("end_header"));
    }
}
