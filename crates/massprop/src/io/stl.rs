//! STL, binary and ASCII (one or several `solid`s), told apart by content: a binary file
//! whose 80-byte header starts with "solid" is still read as binary when its size is
//! exactly `84 + 50 n`. Equal vertices are welded into an indexed mesh.
//!
//! Parts: an ASCII file's `solid`s; a binary file's facet colours, in either 15-bit
//! convention of the attribute bytes. Materialise Magics (the header holds `COLOR=`):
//! bit 15 clear means the facet has its own colour, red in bits 0–4, green 5–9, blue
//! 10–14, and a facet with bit 15 set has the header's colour. VisCAM and SolidView:
//! bit 15 set means a valid colour, blue in bits 0–4, green 5–9, red 10–14. A part per
//! colour, named `#rrggbb` (and `(no colour)`), when the facets have two or more.
use super::Welder;
use crate::io::text::excerpt;
use crate::mesh::labels::{group_by_label, hex_colour};
use crate::Mesh;

/// Parses an STL file's bytes; the error says what is wrong and where.
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        if 84 + 50 * n == bytes.len() as u64 {
            return parse_binary(bytes, n as usize);
        }
    }
    let text = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let head = String::from_utf8_lossy(&text[..text.len().min(512)]);
    let starts_solid = head
        .trim_start()
        .get(..5)
        .is_some_and(|w| w.eq_ignore_ascii_case("solid"));
    if starts_solid && looks_textual(text) {
        return parse_ascii(text);
    }
    if bytes.len() < 84 {
        return Err(format!(
            "not an STL file: {} bytes, shorter than a binary STL header (84 bytes) and not \
             ASCII 'solid ...' text",
            bytes.len()
        ));
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
    let want = 84 + 50 * n;
    Err(if (bytes.len() as u64) < want {
        format!(
            "truncated binary STL: the header announces {n} triangles ({want} bytes) but the \
             file has {} bytes; it ends inside triangle {}",
            bytes.len(),
            (bytes.len() as u64 - 84) / 50
        )
    } else {
        format!(
            "binary STL with {} bytes after its {n} announced triangles (expected exactly \
             {want} bytes): corrupt or not an STL file",
            bytes.len() as u64 - want
        )
    })
}

/// Text as CAD programs write it: no control bytes but tabs and line ends in the first
/// 4 KiB (non-ASCII names such as `Würfel`, in UTF-8 or Latin-1, are fine), NULs only as
/// padding at the very end.
fn looks_textual(bytes: &[u8]) -> bool {
    let body = trim_nuls(bytes);
    body.iter()
        .take(4096)
        .all(|&b| b == b'\n' || b == b'\r' || b == b'\t' || b >= 32 && b != 127)
}

fn trim_nuls(bytes: &[u8]) -> &[u8] {
    let end = bytes.iter().rposition(|&b| b != 0).map_or(0, |i| i + 1);
    &bytes[..end]
}

fn parse_binary(bytes: &[u8], n: usize) -> Result<Mesh, String> {
    let coord = |t: usize, j: usize| {
        let o = 84 + 50 * t + 12 + 4 * j;
        f32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"))
    };
    let finite = crate::numeric::accumulate::reduce_chunks(
        n,
        true,
        |range| range.fold(true, |ok, t| ok & (0..9).all(|j| coord(t, j).is_finite())),
        |acc, ok| *acc &= ok,
    );
    if !finite {
        let t = (0..n)
            .find(|&t| (0..9).any(|j| !coord(t, j).is_finite()))
            .unwrap_or(0);
        return Err(format!(
            "triangle {t} (byte offset {}) has a non-finite coordinate",
            84 + 50 * t + 12
        ));
    }
    let corner = |c: usize| {
        let (t, k) = (c / 3, c % 3);
        [coord(t, 3 * k), coord(t, 3 * k + 1), coord(t, 3 * k + 2)]
    };
    let (vertices, faces) = super::soup::weld_corners(3 * n, corner);
    let mut mesh = Mesh {
        vertices,
        faces,
        storage: Some(crate::mesh::storage::Storage::Float32),
        ..Mesh::default()
    };
    if n == 0 {
        return Err("a binary STL of 0 triangles: there is no surface".into());
    }
    colour_parts(&mut mesh, bytes, n);
    Ok(mesh)
}

/// A facet's colour (`0x00rrggbb`) from its attribute bytes, in the Magics convention
/// or the VisCAM one; `default` for a Magics facet without its own.
fn facet_colour(a: u16, magics: bool, default: u32) -> u32 {
    let five = |v: u16| ((u32::from(v & 31) * 255 + 15) / 31) as u8;
    let valid = a & 0x8000 != 0;
    let rgb = match (magics, valid) {
        (true, false) => [five(a), five(a >> 5), five(a >> 10)],
        (true, true) => return default,
        (false, true) => [five(a >> 10), five(a >> 5), five(a)],
        (false, false) => return NO_COLOUR,
    };
    u32::from_be_bytes([0, rgb[0], rgb[1], rgb[2]])
}

/// The label of a facet without a colour.
const NO_COLOUR: u32 = u32::MAX;

/// Parts by facet colour, when the facets have two colours or more.
fn colour_parts(mesh: &mut Mesh, bytes: &[u8], n: usize) {
    let header = &bytes[..80];
    let magics = header.windows(6).position(|w| w == b"COLOR=");
    let default = magics
        .and_then(|at| header.get(at + 6..at + 9))
        .map_or(NO_COLOUR, |c| u32::from_be_bytes([0, c[0], c[1], c[2]]));
    let labels: Vec<u32> = (0..n)
        .map(|t| {
            let o = 84 + 50 * t + 48;
            facet_colour(
                u16::from_le_bytes([bytes[o], bytes[o + 1]]),
                magics.is_some(),
                default,
            )
        })
        .collect();
    if labels.iter().all(|&l| Some(&l) == labels.first()) {
        return;
    }
    group_by_label(mesh, &labels, |l| {
        if l == NO_COLOUR {
            "(no colour)".to_string()
        } else {
            let [_, r, g, b] = l.to_be_bytes();
            hex_colour([r, g, b])
        }
    });
}

fn parse_ascii(bytes: &[u8]) -> Result<Mesh, String> {
    // names may be Latin-1 or UTF-8: only the keywords and numbers matter
    let text = String::from_utf8_lossy(trim_nuls(bytes));
    let mut w = Welder::with_capacity(text.len() / 200);
    let mut loop_pts: Vec<[f64; 3]> = Vec::new();
    let mut in_loop = false;
    let mut solids: Vec<(String, usize)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let lineno = i + 1;
        let mut tok = line.split_whitespace();
        let Some(word) = tok.next() else { continue };
        let word = word.to_ascii_lowercase();
        match word.as_str() {
            "solid" => {
                let name = tok.collect::<Vec<_>>().join(" ");
                let name = if name.is_empty() {
                    format!("solid {}", solids.len() + 1)
                } else {
                    name
                };
                solids.push((name, w.face_count()));
            }
            "facet" | "endfacet" | "endsolid" => {}
            "outer" => {
                in_loop = true;
                loop_pts.clear();
            }
            "vertex" => {
                if !in_loop {
                    return Err(format!("line {lineno}: 'vertex' outside 'outer loop'"));
                }
                let p = crate::io::text::three_coordinates(&mut tok, "vertex", lineno)?;
                loop_pts.push(p);
            }
            "endloop" => {
                if loop_pts.len() < 3 {
                    return Err(format!(
                        "line {lineno}: a facet needs at least 3 vertices, found {}",
                        loop_pts.len()
                    ));
                }
                for k in 1..loop_pts.len() - 1 {
                    w.face([loop_pts[0], loop_pts[k], loop_pts[k + 1]]);
                }
                in_loop = false;
            }
            other => {
                return Err(format!(
                    "line {lineno}: unexpected '{}' in ASCII STL",
                    excerpt(other)
                ));
            }
        }
    }
    if in_loop {
        return Err("ASCII STL ends inside a facet (missing 'endloop'): truncated file".into());
    }
    if solids.is_empty() {
        return Err("ASCII STL without 'solid'".into());
    }
    let mut mesh = w.finish();
    if mesh.faces.is_empty() {
        return Err("an ASCII STL without facets: there is no surface".into());
    }
    if solids.len() > 1 {
        let ends: Vec<usize> = solids
            .iter()
            .skip(1)
            .map(|s| s.1)
            .chain([mesh.faces.len() / 3])
            .collect();
        mesh.parts = solids
            .into_iter()
            .zip(ends)
            .filter(|((_, start), end)| end > start)
            .map(|((name, start), end)| crate::Part {
                name,
                faces: start..end,
            })
            .collect();
    }
    Ok(mesh)
}

/// A binary STL of the mesh (coordinates rounded to f32, as the format stores them),
/// with unit facet normals (zero for a degenerate face).
pub fn to_binary(mesh: &Mesh) -> Vec<u8> {
    let m = mesh.faces.len() / 3;
    let mut out = vec![b' '; 84];
    out[..30].copy_from_slice(b"binary STL written by massprop");
    out[80..84].copy_from_slice(&(m as u32).to_le_bytes());
    let p = |i: u32| -> [f64; 3] { std::array::from_fn(|k| mesh.vertices[3 * i as usize + k]) };
    for t in mesh.faces.chunks_exact(3) {
        let [a, b, c] = [p(t[0]), p(t[1]), p(t[2])];
        let n = crate::numeric::vector::triangle_normal(a, b, c);
        let len = crate::numeric::vector::dot(n, n).sqrt();
        for k in 0..3 {
            let x = if len > 0.0 { n[k] / len } else { 0.0 };
            out.extend_from_slice(&(x as f32).to_le_bytes());
        }
        for q in [a, b, c] {
            for x in q {
                out.extend_from_slice(&(x as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binary_round_trip_even_with_a_solid_header() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let mut bytes = to_binary(&b);
        bytes[..5].copy_from_slice(b"solid");
        let m = parse(&bytes).unwrap();
        assert_eq!((m.vertices.len(), m.faces.len()), (24, 36));
        let e = parse(&bytes[..bytes.len() - 7]).unwrap_err();
        assert!(
            e.contains("truncated binary STL") && e.contains("triangle 11"),
            "{e}"
        );
    }

    #[test]
    fn ascii_as_cad_programs_write_it() {
        let facet = "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  \
                     vertex 0 1 0\n endloop\nendfacet\n";
        let plain = format!("solid part\n{facet}endsolid part\n");
        let want = parse(plain.as_bytes()).unwrap();
        let utf8 = format!("solid Würfel\n{facet}endsolid Würfel\n").into_bytes();
        let mut latin1 = b"solid W\xfcrfel\n".to_vec();
        latin1.extend(facet.as_bytes());
        let mut bom = b"\xef\xbb\xbf".to_vec();
        bom.extend(plain.as_bytes());
        let upper = plain.to_uppercase().replace("SOLID PART", "SOLID part");
        let mut padded = plain.clone().into_bytes();
        padded.extend([0u8; 37]);
        for bytes in [utf8, latin1, bom, upper.into_bytes(), padded] {
            let m = parse(&bytes)
                .unwrap_or_else(|e| panic!("{e}: {:?}", String::from_utf8_lossy(&bytes)));
            assert_eq!((&m.vertices, &m.faces), (&want.vertices, &want.faces));
        }
    }

    #[test]
    fn facet_colours_become_parts_in_both_conventions() {
        let a = crate::mesh::shapes::box_mesh([0.5; 3], [1.0; 3]);
        let b = crate::mesh::shapes::box_mesh([1.5, 0.5, 0.5], [1.0; 3]);
        let mut both = a.clone();
        both.vertices.extend(&b.vertices);
        both.faces.extend(b.faces.iter().map(|i| i + 8));
        let bytes = to_binary(&both);
        let coloured = |header: &[u8], attr: &dyn Fn(usize) -> u16| {
            let mut out = bytes.clone();
            out[..header.len()].copy_from_slice(header);
            for t in 0..24 {
                out[84 + 50 * t + 48..84 + 50 * t + 50].copy_from_slice(&attr(t).to_le_bytes());
            }
            parse(&out).unwrap()
        };
        // VisCAM: valid bit set, red in the high bits; the second cube pure red
        let m = coloured(b"binary", &|t| if t < 12 { 0 } else { 0x8000 | (31 << 10) });
        let parts: Vec<_> = m
            .parts
            .iter()
            .map(|p| (p.name.as_str(), p.faces.clone()))
            .collect();
        assert_eq!(parts, [("(no colour)", 0..12), ("#ff0000", 12..24)]);
        // Magics: the header's COLOR= for facets with bit 15 set, red in the low bits
        let mut header = b"COLOR=".to_vec();
        header.extend([10, 20, 30, 255]);
        let m = coloured(&header, &|t| if t < 12 { 0x8000 } else { 31 });
        let names: Vec<_> = m.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["#0a141e", "#ff0000"]);
        // one colour for all: no parts
        assert!(coloured(b"binary", &|_| 0x8000 | 31).parts.is_empty());
    }

    #[test]
    fn ascii_with_two_solids_and_errors_with_lines() {
        let one = "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid a\n";
        let m = parse(format!("{one}{}", one.replace("0 1 0", "0 0 1")).as_bytes()).unwrap();
        assert_eq!((m.vertices.len() / 3, m.faces.len() / 3), (4, 2));
        assert_eq!(m.parts.len(), 2);
        assert_eq!(
            (m.parts[1].name.as_str(), m.parts[1].faces.clone()),
            ("a", 1..2)
        );
        let e = parse(one.replace("vertex 1 0 0", "vertex 1 x 0").as_bytes()).unwrap_err();
        assert_eq!(e, "line 5: 'x' is not a number");
        assert!(
            parse(b"solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n")
                .unwrap_err()
                .contains("truncated")
        );
    }
}
