//! The memory a file may take: readers estimate what the content a file declares
//! needs (vertices, triangles, placements) and refuse it past the budget before
//! allocating, so that one file cannot take a batch run, or the machine, down.
//!
//! The estimate counts the arrays the reader builds (8 bytes per coordinate, 4 per
//! index, [`PLACEMENT_BYTES`] per placement), not the surface check that follows, which
//! [`crate::mesh::scene::triangle_limit`] bounds.

/// The default budget: 4 GiB of mesh arrays (about 100 million triangles with their
/// vertices, the triangle limit's worth).
pub const MAX_MEMORY: u64 = 4 << 30;

/// The bytes a placement of a shape takes (its transform and indices).
pub const PLACEMENT_BYTES: u64 = std::mem::size_of::<crate::mesh::scene::Placement>() as u64;

/// [`MAX_MEMORY`], or the `MASSPROP_MAX_MEMORY` environment variable's value: bytes,
/// or a number with a `K`, `M`, `G` or `T` suffix (powers of 1024: `16G`).
pub fn memory_limit() -> u64 {
    std::env::var("MASSPROP_MAX_MEMORY")
        .ok()
        .and_then(|v| parse_bytes(&v))
        .unwrap_or(MAX_MEMORY)
}

/// `"16G"` → 16 GiB; a plain number is bytes; `None` for anything else.
fn parse_bytes(text: &str) -> Option<u64> {
    let t = text.trim();
    let (digits, shift) = match t.chars().last()?.to_ascii_uppercase() {
        'K' => (&t[..t.len() - 1], 10),
        'M' => (&t[..t.len() - 1], 20),
        'G' => (&t[..t.len() - 1], 30),
        'T' => (&t[..t.len() - 1], 40),
        _ => (t, 0),
    };
    digits.trim().parse::<u64>().ok()?.checked_mul(1 << shift)
}

/// The bytes of `vertices` points and `triangles` triangles as a mesh holds them.
pub fn mesh_bytes(vertices: u64, triangles: u64) -> u64 {
    vertices
        .saturating_mul(24)
        .saturating_add(triangles.saturating_mul(12))
}

/// Refuses `bytes` past [`memory_limit`]; `what` names what needs them ("the file's
/// 2000000000 declared vertices").
pub fn reserve(bytes: u64, what: impl FnOnce() -> String) -> Result<(), String> {
    let limit = memory_limit();
    if bytes <= limit {
        return Ok(());
    }
    Err(format!(
        "{} need about {} of memory, past the budget of {} (MASSPROP_MAX_MEMORY raises \
         it, e.g. MASSPROP_MAX_MEMORY=16G): refused before anything was allocated",
        what(),
        human(bytes),
        human(limit)
    ))
}

/// `bytes` in the largest binary unit that keeps a number of at least 1.
fn human(bytes: u64) -> String {
    let units = ["bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut v = bytes as f64;
    let mut k = 0;
    while v >= 1024.0 && k + 1 < units.len() {
        v /= 1024.0;
        k += 1;
    }
    if k == 0 {
        format!("{bytes} bytes")
    } else {
        format!("{v:.1} {}", units[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_read_with_binary_suffixes() {
        assert_eq!(parse_bytes("16G"), Some(16 << 30));
        assert_eq!(parse_bytes(" 512m "), Some(512 << 20));
        assert_eq!(parse_bytes("1000"), Some(1000));
        assert_eq!(parse_bytes("lots"), None);
        assert_eq!(parse_bytes("99999999999T"), None); // overflows: not a budget
    }

    #[test]
    fn a_refusal_gives_the_need_and_the_budget() {
        let e = reserve(u64::MAX, || "the file's 1 declared vertices".into()).unwrap_err();
        assert!(e.contains("16.0 EiB") && e.contains("4.0 GiB"), "{e}");
        assert!(e.contains("MASSPROP_MAX_MEMORY"), "{e}");
        assert!(reserve(1 << 20, || unreachable!()).is_ok());
    }
}
