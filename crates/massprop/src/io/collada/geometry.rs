//! A `<geometry>`'s triangles: its `<mesh>` primitives (triangles, polylist, polygons,
//! trifans, tristrips) read through their inputs and sources into positions and
//! triangles, and the numbers of the text elements (`<float_array>`, `<p>`, `<matrix>`).
use std::collections::HashMap;

use super::tree::Doc;
use crate::io::text::excerpt;
use crate::mesh::affine::{from_column_vector_rows, Affine};

/// A primitive's triangles (indices into its positions) and its material symbol.
pub(super) struct Polys {
    pub(super) positions: std::rc::Rc<Vec<[f64; 3]>>,
    pub(super) triangles: Vec<[u32; 3]>,
    pub(super) material: Option<String>,
}

/// A geometry's primitives, each with its positions and triangles.
pub(super) fn read_geometry(
    doc: &Doc,
    ids: &HashMap<&str, usize>,
    g: usize,
) -> Result<Vec<Polys>, String> {
    let Some(mesh) = doc.child(g, "mesh") else {
        // <convex_mesh>, <spline>, <brep>: not a triangle mesh
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for &c in &doc.nodes[mesh].children {
        let kind = doc.nodes[c].name.as_str();
        if !["triangles", "polylist", "polygons", "trifans", "tristrips"].contains(&kind) {
            continue;
        }
        let (vertex_offset, stride, source) = inputs(doc, ids, c)?;
        let positions = std::rc::Rc::new(positions(doc, ids, source)?);
        let n = positions.len();
        let index = |k: usize, p: &[u64]| -> Result<u32, String> {
            let i = p
                .get(k * stride + vertex_offset)
                .copied()
                .ok_or_else(|| format!("<{kind}>: <p> ends in the middle of a vertex"))?;
            if i as usize >= n {
                return Err(format!(
                    "<{kind}>: vertex index {i} is past the {n} positions"
                ));
            }
            Ok(i as u32)
        };
        let mut triangles = Vec::new();
        let mut fan = |p: &[u64], from: usize, count: usize| -> Result<(), String> {
            for k in 1..count.saturating_sub(1) {
                triangles.push([
                    index(from, p)?,
                    index(from + k, p)?,
                    index(from + k + 1, p)?,
                ]);
            }
            Ok(())
        };
        match kind {
            "triangles" => {
                let p = indices(doc, doc.child(c, "p"))?;
                let count = p.len() / stride / 3;
                for t in 0..count {
                    fan(&p, 3 * t, 3)?;
                }
            }
            "polylist" => {
                let p = indices(doc, doc.child(c, "p"))?;
                let counts = indices(doc, doc.child(c, "vcount"))?;
                let mut at = 0usize;
                for &k in &counts {
                    let k = usize::try_from(k).unwrap_or(usize::MAX);
                    if at.saturating_add(k).saturating_mul(stride) > p.len() {
                        return Err(
                            "<polylist>: <vcount> asks for more vertices than <p> has".into()
                        );
                    }
                    fan(&p, at, k)?;
                    at += k;
                }
            }
            "polygons" | "trifans" => {
                if doc.child(c, "ph").is_some() {
                    return Err("<polygons> with holes (<ph>) are not read".into());
                }
                for pe in doc.children(c, "p") {
                    let p = indices(doc, Some(pe))?;
                    fan(&p, 0, p.len() / stride)?;
                }
            }
            _ => {
                // tristrips: every other triangle is wound the other way
                for pe in doc.children(c, "p") {
                    let p = indices(doc, Some(pe))?;
                    for k in 0..(p.len() / stride).saturating_sub(2) {
                        let (a, b) = if k % 2 == 0 { (k, k + 1) } else { (k + 1, k) };
                        triangles.push([index(a, &p)?, index(b, &p)?, index(k + 2, &p)?]);
                    }
                }
            }
        }
        out.push(Polys {
            positions,
            triangles,
            material: doc.attr(c, "material").map(str::to_string),
        });
    }
    Ok(out)
}

/// The primitive's VERTEX input: its offset, the number of indices per vertex, and the
/// `<source>` holding the positions.
pub(super) fn inputs(
    doc: &Doc,
    ids: &HashMap<&str, usize>,
    prim: usize,
) -> Result<(usize, usize, usize), String> {
    let kind = &doc.nodes[prim].name;
    let mut stride = 0usize;
    let mut vertex = None;
    for i in doc.children(prim, "input") {
        let offset: usize = doc
            .attr(i, "offset")
            .unwrap_or("0")
            .trim()
            .parse()
            .ok()
            .filter(|o| *o < 64)
            .ok_or_else(|| format!("<{kind}>: an <input> offset is not a small whole number"))?;
        stride = stride.max(offset + 1);
        if doc.attr(i, "semantic") == Some("VERTEX") {
            vertex = Some((offset, doc.attr(i, "source").unwrap_or("")));
        }
    }
    let (offset, url) = vertex.ok_or_else(|| format!("<{kind}> has no VERTEX <input>"))?;
    let target = doc.target_any(ids, url)?;
    // VERTEX names a <vertices>, whose POSITION input names the <source>
    let source = if doc.is(target, "vertices") {
        let pos = doc
            .children(target, "input")
            .find(|&i| doc.attr(i, "semantic") == Some("POSITION"))
            .ok_or_else(|| "<vertices> has no POSITION <input>".to_string())?;
        doc.target(ids, doc.attr(pos, "source").unwrap_or(""), "source")?
    } else if doc.is(target, "source") {
        target
    } else {
        return Err(format!(
            "VERTEX input '{}' names neither <vertices> nor <source>",
            excerpt(url)
        ));
    };
    Ok((offset, stride, source))
}

/// The points of a `<source>`: its `<float_array>` read through its accessor.
pub(super) fn positions(
    doc: &Doc,
    ids: &HashMap<&str, usize>,
    source: usize,
) -> Result<Vec<[f64; 3]>, String> {
    let sid = doc.attr(source, "id").unwrap_or("?");
    let accessor = doc
        .child(source, "technique_common")
        .and_then(|t| doc.child(t, "accessor"))
        .ok_or_else(|| format!("source '{}' has no <accessor>", excerpt(sid)))?;
    let array = match doc.attr(accessor, "source") {
        Some(url) => doc.target(ids, url, "float_array")?,
        None => doc
            .child(source, "float_array")
            .ok_or_else(|| format!("source '{}' has no <float_array>", excerpt(sid)))?,
    };
    let values = floats(doc, array)?;
    let whole = |name: &str, default: usize| -> Result<usize, String> {
        match doc.attr(accessor, name) {
            None => Ok(default),
            Some(v) => v.trim().parse().map_err(|_| {
                format!(
                    "source '{}': accessor {name} '{}' is not a whole number",
                    excerpt(sid),
                    excerpt(v)
                )
            }),
        }
    };
    let stride = whole("stride", 1)?;
    let offset = whole("offset", 0)?;
    let count = whole("count", 0)?;
    if stride < 3 {
        return Err(format!(
            "source '{}': positions with stride {stride} (fewer than x, y, z)",
            excerpt(sid)
        ));
    }
    let fit = values.len().saturating_sub(offset) / stride;
    if count > fit {
        return Err(format!(
            "source '{}': the accessor reads {count} points but the array holds {} numbers",
            excerpt(sid),
            values.len()
        ));
    }
    Ok((0..count)
        .map(|k| {
            let at = offset + k * stride;
            [values[at], values[at + 1], values[at + 2]]
        })
        .collect())
}

pub(super) fn floats(doc: &Doc, e: usize) -> Result<Vec<f64>, String> {
    doc.nodes[e]
        .text
        .split_ascii_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("'{}' is not a finite number", excerpt(w)))
        })
        .collect()
}

pub(super) fn indices(doc: &Doc, e: Option<usize>) -> Result<Vec<u64>, String> {
    let Some(e) = e else {
        return Ok(Vec::new());
    };
    doc.nodes[e]
        .text
        .split_ascii_whitespace()
        .map(|w| {
            w.parse::<u64>()
                .map_err(|_| format!("index '{}' is not a whole number", excerpt(w)))
        })
        .collect()
}

pub(super) fn numbers<const N: usize>(doc: &Doc, e: usize) -> Result<[f64; N], String> {
    let v = floats(doc, e)?;
    v.try_into()
        .map_err(|v: Vec<f64>| format!("<{}> has {} numbers, not {N}", doc.nodes[e].name, v.len()))
}

/// A `<matrix>` (or `<bind_shape_matrix>`): 16 numbers, row by row, the last row 0 0 0 1.
pub(super) fn matrix(doc: &Doc, e: usize) -> Result<Affine, String> {
    let m = numbers::<16>(doc, e)?;
    if m[12..] != [0.0, 0.0, 0.0, 1.0] {
        return Err(format!(
            "<{}>: a projective last row is not read",
            doc.nodes[e].name
        ));
    }
    Ok(from_column_vector_rows([
        [m[0], m[1], m[2], m[3]],
        [m[4], m[5], m[6], m[7]],
        [m[8], m[9], m[10], m[11]],
    ]))
}
