//! OFF (Object File Format, as Geomview and many geometry tools write it): `OFF` (or
//! `COFF`, `NOFF`, `CNOFF`, `STOFF`...), the counts `nv nf ne`, `nv` vertex lines, then
//! `nf` polygons `k i1 ... ik` (extra values such as colours are ignored). `#` starts a
//! comment. Polygons are fan-triangulated; indices start at 0.
use crate::io::text::excerpt;
use crate::Mesh;

/// Numbers of an OFF file with the line each came from, comments removed.
struct Tokens<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    current: std::str::SplitWhitespace<'a>,
    lineno: usize,
}

impl<'a> Tokens<'a> {
    /// The next non-empty line's tokens.
    fn next_line(&mut self) -> Option<usize> {
        for (i, line) in self.lines.by_ref() {
            let line = line.split('#').next().unwrap_or("");
            if !line.trim().is_empty() {
                self.current = line.split_whitespace();
                self.lineno = i + 1;
                return Some(self.lineno);
            }
        }
        None
    }

    fn number<T: std::str::FromStr>(&mut self, what: &str) -> Result<T, String> {
        let t = self
            .current
            .next()
            .ok_or_else(|| format!("line {}: missing {what}", self.lineno))?;
        t.parse().map_err(|_| {
            format!(
                "line {}: {what} '{}' is not a valid number",
                self.lineno,
                excerpt(t)
            )
        })
    }
}

/// Parses an OFF file's bytes; the error says what is wrong and on which line.
pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    let text = crate::io::text::decode(bytes);
    let mut t = Tokens {
        lines: text.lines().enumerate(),
        current: "".split_whitespace(),
        lineno: 0,
    };
    t.next_line().ok_or("empty file")?;
    let first = t.current.next().unwrap_or("");
    // the keyword, and a vertex count written right after it (`OFF8 6 12`)
    let (magic, glued) = match first.find("OFF") {
        Some(at) => first.split_at(at + 3),
        None => {
            return Err(format!(
                "line {}: not an OFF file (starts with '{}')",
                t.lineno,
                excerpt(first)
            ))
        }
    };
    if !glued.is_empty() && glued.parse::<usize>().is_err() {
        return Err(format!(
            "line {}: not an OFF file (starts with '{}')",
            t.lineno,
            excerpt(first)
        ));
    }
    if magic.contains("4") || magic.contains('n') {
        return Err(format!(
            "line {}: '{magic}' (not 3-D) is not supported",
            t.lineno
        ));
    }
    if t.current.clone().next() == Some("BINARY") {
        return Err(format!("line {}: binary OFF is not supported", t.lineno));
    }
    // the counts may follow the keyword on the same line
    let nv: usize = if glued.is_empty() {
        if t.current.clone().next().is_none() {
            t.next_line()
                .ok_or("the file ends before the counts line")?;
        }
        t.number("vertex count")?
    } else {
        glued.parse().unwrap_or(0)
    };
    let nf: usize = t.number("face count")?;
    let mut mesh = Mesh::default();
    mesh.vertices.reserve(3 * nv.min(1 << 24));
    for v in 0..nv {
        t.next_line().ok_or_else(|| {
            format!("the file ends after {v} of the {nv} vertices the counts line promises")
        })?;
        for _ in 0..3 {
            let c: f64 = t.number("coordinate")?;
            if !c.is_finite() {
                return Err(format!("line {}: non-finite coordinate", t.lineno));
            }
            mesh.vertices.push(c);
        }
    }
    let mut poly = Vec::new();
    for f in 0..nf {
        t.next_line().ok_or_else(|| {
            format!("the file ends after {f} of the {nf} faces the counts line promises")
        })?;
        let k: usize = t.number("polygon size")?;
        if k < 3 {
            return Err(format!(
                "line {}: face {f} has {k} vertices, a face needs at least 3",
                t.lineno
            ));
        }
        poly.clear();
        for _ in 0..k {
            let i: usize = t.number("vertex index")?;
            if i >= nv {
                return Err(format!(
                    "line {}: face {f} refers to vertex {i}, but there are {nv} vertices \
                     (valid indices 0..{nv})",
                    t.lineno
                ));
            }
            poly.push(i as u32);
        }
        for j in 1..k - 1 {
            mesh.faces
                .extend_from_slice(&[poly[0], poly[j], poly[j + 1]]);
        }
    }
    if mesh.faces.is_empty() {
        return Err(format!("no faces among {nv} vertices"));
    }
    Ok(mesh)
}

/// The mesh as OFF text (coordinates printed to round-trip exactly).
pub fn to_text(mesh: &Mesh) -> String {
    let mut s = format!(
        "OFF\n# written by massprop\n{} {} 0\n",
        mesh.vertices.len() / 3,
        mesh.faces.len() / 3
    );
    for p in mesh.vertices.chunks_exact(3) {
        s.push_str(&format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]));
    }
    for f in mesh.faces.chunks_exact(3) {
        s.push_str(&format!("3 {} {} {}\n", f[0], f[1], f[2]));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_variants() {
        let b = crate::mesh::shapes::box_mesh([0.5; 3], [1.0, 2.0, 3.0]);
        assert_eq!(parse(to_text(&b).as_bytes()).unwrap(), b);
        let m = parse(b"COFF 4 1 0\n0 0 0 255 0 0\n1 0 0 1 1 1\n1 1 0 0 0 0\n0 1 0 1 1 1\n4 0 1 2 3 255 0 0\n")
            .unwrap();
        assert_eq!(m.faces, vec![0, 1, 2, 0, 2, 3]);
        // the vertex count glued to the keyword, a Latin-1 comment
        let text = to_text(&b).replacen("OFF\n# written by massprop\n8 ", "OFF8 ", 1);
        let mut bytes = b"# W\xfcrfel\n".to_vec();
        bytes.extend(text.as_bytes());
        assert_eq!(parse(&bytes).unwrap(), b);
        assert!(parse(b"OFFx 8 6 0\n")
            .unwrap_err()
            .contains("not an OFF file"));
    }

    #[test]
    fn errors_name_their_line() {
        let e = parse(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").unwrap_err();
        assert!(e.starts_with("line 6: face 0 refers to vertex 3"), "{e}");
        let e = parse(b"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap_err();
        assert!(e.contains("after 1 of the 2 faces"), "{e}");
        assert!(parse(b"PLY\n").unwrap_err().contains("not an OFF file"));
    }
}
