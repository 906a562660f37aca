//! A primitive's triangles, read through its accessors: positions (float, checked
//! finite), indices (any unsigned width, checked in range), the TRIANGLES, TRIANGLE_STRIP
//! and TRIANGLE_FAN modes.
use serde_json::Value;

use super::{index, list, uint};
use crate::io::gltf_json::{Fields, Primitive};
use crate::mesh::scene::Shape;

/// The triangles a primitive declares (its accessor counts), before reading it.
pub(super) fn primitive_triangles(doc: &Value, prim: &Primitive) -> u64 {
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

pub(super) fn add_primitive(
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
pub(super) fn read_accessor(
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
