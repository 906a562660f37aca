//! Wavefront OBJ: `v` and `f` records (`f 1 2 3`, `1/2`, `1//3`, `1/2/3`, negative
//! relative indices, `\` continued lines; UTF-8 with or without a byte-order mark, or
//! UTF-16); polygons are fan-triangulated. Objects (`o`), groups (`g`) and
//! materials (`usemtl`) become [`Part`]s, named `object/group`, with ` [material]` added
//! where one object or group has several materials (and named by the material alone in a
//! file with materials but no objects or groups); faces are stored part by part, in
//! order of first appearance. Other records are skipped.
use crate::io::text::excerpt;
use crate::mesh::Part;
use crate::Mesh;

/// Faces collected per (object, group), in order of first appearance.
#[derive(Default)]
struct Parts {
    object: String,
    group: String,
    material: String,
    current: usize,
    /// (object/group, material) of each part.
    names: Vec<(String, String)>,
    /// The position of each name in `names` (a search of the list per `o` line would be
    /// quadratic in the parts).
    index: std::collections::HashMap<(String, String), usize>,
    faces: Vec<Vec<u32>>,
}

impl Parts {
    fn switch(&mut self) {
        let name = match (self.object.is_empty(), self.group.is_empty()) {
            (true, true) => String::new(),
            (false, true) => self.object.clone(),
            (true, false) => self.group.clone(),
            (false, false) => format!("{}/{}", self.object, self.group),
        };
        let name = (name, self.material.clone());
        self.current = match self.index.get(&name) {
            Some(&k) => k,
            None => {
                self.index.insert(name.clone(), self.names.len());
                self.names.push(name);
                self.faces.push(Vec::new());
                self.names.len() - 1
            }
        };
    }

    fn push(&mut self, tri: [u32; 3]) {
        if self.faces.is_empty() {
            self.switch();
        }
        self.faces[self.current].extend_from_slice(&tri);
    }

    /// The parts' names: object/group, with the material where one object or group has
    /// several, or the material alone in a file without objects and groups.
    fn part_names(&self) -> Vec<String> {
        let used: Vec<usize> = (0..self.names.len())
            .filter(|&k| !self.faces[k].is_empty())
            .collect();
        let grouped = used.iter().any(|&k| !self.names[k].0.is_empty());
        // each (object/group, material) is one name: an object/group's materials are
        // the used names it has, counted in one pass
        let mut count: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
        for &k in &used {
            *count.entry(self.names[k].0.as_str()).or_default() += 1;
        }
        let materials = |g: &str| count.get(g).copied().unwrap_or(0);
        self.names
            .iter()
            .map(|(g, m)| match (grouped, m.is_empty()) {
                (false, _) => m.clone(),
                (true, false) if materials(g) > 1 => format!("{g} [{m}]"),
                (true, _) => g.clone(),
            })
            .collect()
    }

    /// Concatenates the faces part by part; no parts when the file names none.
    fn finish(self, mesh: &mut Mesh) {
        let names = self.part_names();
        let named = names.iter().any(|n| !n.is_empty());
        for (name, faces) in names.into_iter().zip(self.faces) {
            if faces.is_empty() {
                continue;
            }
            let start = mesh.faces.len() / 3;
            if mesh.faces.is_empty() {
                // the first part's faces are moved, not copied: no second face array
                mesh.faces = faces;
            } else {
                mesh.faces.extend_from_slice(&faces);
            }
            if named {
                let name = if name.is_empty() {
                    "(no object)".to_string()
                } else {
                    name
                };
                mesh.parts.push(Part {
                    name,
                    faces: start..mesh.faces.len() / 3,
                });
            }
        }
    }
}

/// Parses an OBJ file's bytes; the error says what is wrong and on which line.
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    let text = crate::io::text::decode(bytes);
    let mut mesh = Mesh::default();
    let mut n_vertices: i64 = 0;
    // the largest forward index and its line, checked once all vertices are known
    let mut max_ref: (i64, usize) = (0, 0);
    let mut poly: Vec<u32> = Vec::new();
    let mut parts = Parts::default();
    for (lineno, line) in crate::io::text::logical_lines(&text) {
        let mut tok = line.split_whitespace();
        match tok.next() {
            Some("v") => {
                let p = crate::io::text::three_coordinates(&mut tok, "v", lineno)?;
                mesh.vertices.extend_from_slice(&p);
                n_vertices += 1;
            }
            Some("f") => {
                poly.clear();
                for t in tok {
                    let first = t.split('/').next().unwrap_or("");
                    let k: i64 = first.parse().map_err(|_| {
                        format!("line {lineno}: bad vertex reference '{}'", excerpt(t))
                    })?;
                    let idx = match k {
                        0 => {
                            return Err(format!(
                                "line {lineno}: vertex index 0 (OBJ indices start at 1)"
                            ))
                        }
                        k if k < 0 => {
                            let j = n_vertices + k;
                            if j < 0 {
                                return Err(format!(
                                    "line {lineno}: relative index {k} points before the first vertex \
                                     ({n_vertices} defined so far)"
                                ));
                            }
                            j
                        }
                        k => {
                            if k > max_ref.0 {
                                max_ref = (k, lineno);
                            }
                            k - 1
                        }
                    };
                    let idx = u32::try_from(idx)
                        .map_err(|_| format!("line {lineno}: index {k} too large"))?;
                    poly.push(idx);
                }
                if poly.len() < 3 {
                    return Err(format!(
                        "line {lineno}: a face needs at least 3 vertices, found {}",
                        poly.len()
                    ));
                }
                for k in 1..poly.len() - 1 {
                    parts.push([poly[0], poly[k], poly[k + 1]]);
                }
            }
            Some("o") => {
                parts.object = tok.collect::<Vec<_>>().join(" ");
                parts.group.clear();
                parts.switch();
            }
            Some("g") => {
                parts.group = tok.collect::<Vec<_>>().join(" ");
                parts.switch();
            }
            Some("usemtl") => {
                parts.material = tok.collect::<Vec<_>>().join(" ");
                parts.switch();
            }
            _ => {}
        }
    }
    parts.finish(&mut mesh);
    if max_ref.0 > n_vertices {
        return Err(format!(
            "line {}: vertex index {} is past the end (the file defines {n_vertices} vertices)",
            max_ref.1, max_ref.0
        ));
    }
    if mesh.faces.is_empty() {
        return Err(format!(
            "no faces ('f' records) among {n_vertices} vertices"
        ));
    }
    Ok(mesh)
}

/// The mesh as OBJ text (coordinates printed to round-trip exactly).
pub fn to_text(mesh: &Mesh) -> String {
    let mut s = String::from("# written by massprop\n");
    for p in mesh.vertices.chunks_exact(3) {
        s.push_str(&format!("v {:?} {:?} {:?}\n", p[0], p[1], p[2]));
    }
    for t in mesh.faces.chunks_exact(3) {
        s.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygons_slashes_and_relative_indices() {
        let m =
            parse(b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2//2 3/3 4\nf -4 -2 -1\n").unwrap();
        assert_eq!(m.faces, vec![0, 1, 2, 0, 2, 3, 0, 2, 3]);
    }

    #[test]
    fn objects_and_groups_become_parts() {
        let text = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no a\nf 1 2 3\ng g1\nf 1 3 2\n\
                     o b\nf 2 3 1\no a\ng g1\nf 3 2 1\n";
        let m = parse(text).unwrap();
        let names: Vec<_> = m.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["(no object)", "a", "a/g1", "b"]);
        let ranges: Vec<_> = m.parts.iter().map(|p| p.faces.clone()).collect();
        assert_eq!(ranges, [0..1, 1..2, 2..4, 4..5]);
        // the revisited a/g1 keeps its faces together, in file order
        assert_eq!(&m.faces[6..12], &[0, 2, 1, 2, 1, 0]);
        assert!(parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
            .unwrap()
            .parts
            .is_empty());
    }

    #[test]
    fn a_byte_order_mark_utf16_and_continued_lines_are_read() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 \\\n 2\nf 1 2 4\n";
        let want = parse(text.replace(" \\\n", "").as_bytes()).unwrap();
        assert_eq!(want.vertices.len(), 12);
        let mut bom = b"\xef\xbb\xbf".to_vec();
        bom.extend(text.as_bytes());
        let utf16: Vec<u8> = [0xff, 0xfe]
            .into_iter()
            .chain(text.encode_utf16().flat_map(|u| u.to_le_bytes()))
            .collect();
        for bytes in [text.as_bytes().to_vec(), bom, utf16] {
            assert_eq!(parse(&bytes).unwrap(), want);
        }
    }

    #[test]
    fn materials_become_parts_or_split_an_object() {
        // materials only: a part per material, in order of first use
        let text = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl steel\nf 1 2 3\nusemtl rubber\n\
                     f 1 3 2\nusemtl steel\nf 2 3 1\n";
        let m = parse(text).unwrap();
        let names: Vec<_> = m.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["steel", "rubber"]);
        assert_eq!(m.parts[0].faces, 0..2);
        // an object with one material keeps its name; one with two is split
        let text = b"v 0 0 0\nv 1 0 0\nv 0 1 0\no head\nusemtl steel\nf 1 2 3\n\
                     o grip\nusemtl rubber\nf 1 3 2\nusemtl foam\nf 2 3 1\n";
        let m = parse(text).unwrap();
        let names: Vec<_> = m.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["head", "grip [rubber]", "grip [foam]"]);
    }

    #[test]
    fn a_huge_token_is_quoted_as_a_short_excerpt() {
        let mut bytes = b"v 0 0 0\nv 1 0 0\nv ".to_vec();
        bytes.extend(std::iter::repeat_n(b'9', 20_000_000));
        bytes.extend(b"x 0 0\n");
        let e = parse(&bytes).unwrap_err();
        assert!(e.len() < 200, "{} bytes", e.len());
        assert!(e.contains("(20000001 characters)"), "{e}");
    }

    #[test]
    fn bad_indices_name_their_line() {
        assert_eq!(
            parse(b"v 0 0 0\nf 0 1 1\n").unwrap_err(),
            "line 2: vertex index 0 (OBJ indices start at 1)"
        );
        let e = parse(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n").unwrap_err();
        assert!(
            e.starts_with("line 5: vertex index 9 is past the end"),
            "{e}"
        );
        let m = crate::mesh::shapes::box_mesh([0.0; 3], [1.0, 2.0, 3.0]);
        assert_eq!(parse(to_text(&m).as_bytes()).unwrap(), m);
    }
}
