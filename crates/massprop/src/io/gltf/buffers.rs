//! The file's bytes: a `.glb`'s JSON and binary chunks, and the buffers (the GLB chunk,
//! `data:` URIs, or files beside the `.gltf`, which must stay inside its folder).
use std::path::Path;

use base64::Engine;
use serde_json::Value;

use super::{list, uint};

/// The JSON and BIN chunks of a GLB container.
pub(super) fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), String> {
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

pub(super) fn load_buffers(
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

pub(super) fn short(uri: &str) -> String {
    crate::io::text::excerpt(uri)
}

/// A buffer's bytes: a `data:` URI, or a regular file in the glTF's folder (or below
/// it), at most `length` bytes of it, its size checked first.
pub(super) fn read_uri(uri: &str, dir: Option<&Path>, length: usize) -> Result<Vec<u8>, String> {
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
pub(super) fn inside_folder(p: &Path) -> bool {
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

pub(super) fn percent_decode(s: &str) -> String {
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
