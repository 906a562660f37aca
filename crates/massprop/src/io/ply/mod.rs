//! PLY (Stanford polygon format), ASCII and binary in both byte orders. The `vertex`
//! element's `x y z` and the `face` element's `vertex_indices` (or `vertex_index`) list
//! are read; other properties and elements are skipped by their declared types.
//! Polygons are fan-triangulated. Faces with colours (`red green blue`, as CAD
//! programs write them to mark bodies) become a part per colour, named `#rrggbb`; faces
//! with an integer part id (`part`, `part_id`, `body`, `object`, `label`, `segment`,
//! `material_index`...) a part per id, named `name value`.
use crate::io::text::excerpt;
use crate::mesh::labels::{group_by_label, hex_colour};
use crate::mesh::storage::Storage;
use crate::Mesh;

mod write;
pub use write::to_bytes;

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

#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug)]
struct Property {
    name: String,
    /// `Some(count type)` for a list property.
    list: Option<Scalar>,
    value: Scalar,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    Little,
    Big,
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Byte offset of the first data byte.
    data_start: usize,
    /// Lines in the header, so ASCII data lines can be numbered.
    lines: usize,
}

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
        e => Box::new(BinaryRows {
            bytes,
            pos: header.data_start,
            big: e == Encoding::Big,
        }),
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

fn parse_header(bytes: &[u8]) -> Result<Header, String> {
    let end_marker = b"end_header";
    let end = bytes
        .windows(end_marker.len())
        .take(1 << 20)
        .position(|w| w == end_marker)
        .ok_or("not a PLY file: no 'end_header' in the first MiB")?;
    let mut data_start = end + end_marker.len();
    // the header ends with the newline after end_header (\n or \r\n)
    if bytes.get(data_start) == Some(&b'\r') {
        data_start += 1;
    }
    if bytes.get(data_start) == Some(&b'\n') {
        data_start += 1;
    }
    // comments may be Latin-1: only the keywords matter
    let text = String::from_utf8_lossy(&bytes[..end]);
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, l)) if l.trim() == "ply" => {}
        _ => return Err("not a PLY file: it does not start with 'ply'".into()),
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut count = 1;
    for (i, line) in lines {
        count = i + 1;
        let lineno = i + 1;
        let tok: Vec<&str> = line.split_whitespace().collect();
        match tok.as_slice() {
            [] | ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => {
                encoding = Some(match *f {
                    "ascii" => Encoding::Ascii,
                    "binary_little_endian" => Encoding::Little,
                    "binary_big_endian" => Encoding::Big,
                    other => {
                        return Err(format!(
                            "line {lineno}: unknown PLY format '{}'",
                            excerpt(other)
                        ))
                    }
                })
            }
            ["element", name, n] => {
                let count = n.parse::<usize>().map_err(|_| {
                    format!(
                        "line {lineno}: element count '{}' is not a number",
                        excerpt(n)
                    )
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                });
            }
            ["property", "list", ct, vt, name] => {
                let el = elements
                    .last_mut()
                    .ok_or(format!("line {lineno}: property before any element"))?;
                let (Some(c), Some(v)) = (Scalar::parse(ct), Scalar::parse(vt)) else {
                    return Err(format!("line {lineno}: unknown list types '{ct} {vt}'"));
                };
                if matches!(c, Scalar::F32 | Scalar::F64) {
                    return Err(format!(
                        "line {lineno}: a list length cannot be '{}'",
                        excerpt(ct)
                    ));
                }
                el.properties.push(Property {
                    name: name.to_string(),
                    list: Some(c),
                    value: v,
                });
            }
            ["property", t, name] => {
                let el = elements
                    .last_mut()
                    .ok_or(format!("line {lineno}: property before any element"))?;
                let v = Scalar::parse(t).ok_or(format!(
                    "line {lineno}: unknown property type '{}'",
                    excerpt(t)
                ))?;
                el.properties.push(Property {
                    name: name.to_string(),
                    list: None,
                    value: v,
                });
            }
            _ => {
                return Err(format!(
                    "line {lineno}: unexpected header line '{}'",
                    excerpt(line)
                ))
            }
        }
    }
    let encoding = encoding.ok_or("the PLY header has no 'format' line")?;
    Ok(Header {
        encoding,
        elements,
        data_start,
        lines: count + 1,
    })
}

/// Reads element rows value by value.
trait Rows {
    fn start_row(&mut self, element: &str, row: usize) -> Result<(), String>;
    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String>;
    fn end_row(&mut self, element: &str, row: usize) -> Result<(), String>;
    fn finish(&mut self) -> Result<(), String>;
}

struct BinaryRows<'a> {
    bytes: &'a [u8],
    pos: usize,
    big: bool,
}

impl Rows for BinaryRows<'_> {
    fn start_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        Ok(())
    }

    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String> {
        let n = t.size();
        let Some(b) = self.bytes.get(self.pos..self.pos + n) else {
            return Err(format!(
                "truncated: the file ends at byte {} inside {element} {row} (the header's \
                 counts promise more data)",
                self.bytes.len()
            ));
        };
        self.pos += n;
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b);
        if self.big {
            a[..n].reverse();
        }
        Ok(match t {
            Scalar::I8 => a[0] as i8 as f64,
            Scalar::U8 => a[0] as f64,
            Scalar::I16 => i16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([a[0], a[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(a),
        })
    }

    fn end_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        let rest = self.bytes.len() - self.pos;
        // a trailing newline or two is common and harmless
        if rest > 2 {
            return Err(format!(
                "{rest} bytes follow the last element declared in the header (from byte {}): \
                 the header's counts are wrong",
                self.pos
            ));
        }
        Ok(())
    }
}

struct AsciiRows<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    first_line: usize,
    lineno: usize,
    tokens: std::str::SplitWhitespace<'a>,
    bad_utf8: Option<usize>,
}

impl<'a> AsciiRows<'a> {
    fn new(bytes: &'a [u8], h: &Header) -> Self {
        let data = &bytes[h.data_start.min(bytes.len())..];
        let (text, bad_utf8) = match std::str::from_utf8(data) {
            Ok(t) => (t, None),
            Err(e) => (
                // read what is valid; report the rest when it is reached
                std::str::from_utf8(&data[..e.valid_up_to()]).unwrap_or(""),
                Some(h.data_start + e.valid_up_to()),
            ),
        };
        AsciiRows {
            lines: text.lines().enumerate(),
            first_line: h.lines + 1,
            lineno: h.lines,
            tokens: "".split_whitespace(),
            bad_utf8,
        }
    }

    fn ended(&self, element: &str, row: usize) -> String {
        match self.bad_utf8 {
            Some(b) => format!("byte {b}: ASCII PLY data is not text (in {element} {row})"),
            None => format!(
                "the file ends at line {} before {element} {row} (the header's counts \
                 promise more rows)",
                self.lineno
            ),
        }
    }
}

impl Rows for AsciiRows<'_> {
    fn start_row(&mut self, element: &str, row: usize) -> Result<(), String> {
        loop {
            let Some((i, line)) = self.lines.next() else {
                return Err(self.ended(element, row));
            };
            self.lineno = self.first_line + i;
            if !line.trim().is_empty() {
                self.tokens = line.split_whitespace();
                return Ok(());
            }
        }
    }

    fn value(&mut self, t: Scalar, element: &str, row: usize) -> Result<f64, String> {
        let lineno = self.lineno;
        let tok = self
            .tokens
            .next()
            .ok_or_else(|| format!("line {lineno}: {element} {row} has too few values"))?;
        let v: f64 = tok
            .parse()
            .map_err(|_| format!("line {lineno}: '{}' is not a number", excerpt(tok)))?;
        if !matches!(t, Scalar::F32 | Scalar::F64) && v.fract() != 0.0 {
            return Err(format!(
                "line {lineno}: '{}' is not an integer",
                excerpt(tok)
            ));
        }
        Ok(v)
    }

    fn end_row(&mut self, _: &str, _: usize) -> Result<(), String> {
        // values past the declared properties (an undeclared colour, say) are skipped,
        // as other readers do; a row is one line
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        for (i, line) in self.lines.by_ref() {
            if !line.trim().is_empty() {
                return Err(format!(
                    "line {}: data after the last element declared in the header: the \
                     header's counts are wrong",
                    self.first_line + i
                ));
            }
        }
        Ok(())
    }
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
