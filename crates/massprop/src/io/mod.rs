//! Mesh file readers, each behind its cargo feature. They never panic on malformed
//! input: every problem is an [`Error::Format`] naming the file, what is wrong, and where.
use crate::{Error, Mesh, Result};

#[cfg(feature = "obj")]
pub mod obj;
#[cfg(feature = "stl")]
pub mod stl;

/// Reads a mesh, choosing the reader by content and extension.
pub fn load(path: &str) -> Result<Mesh> {
    let bytes = std::fs::read(path).map_err(|e| Error::Io {
        path: path.to_string(),
        reason: e.to_string(),
        not_found: e.kind() == std::io::ErrorKind::NotFound,
    })?;
    parse(path, &bytes)
}

/// Parses the bytes of a file called `path` (the name picks the format).
pub fn parse(path: &str, bytes: &[u8]) -> Result<Mesh> {
    let ext = std::path::Path::new(path)
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    let fail = |reason: String| Error::Format {
        path: path.to_string(),
        reason,
    };
    match ext.as_str() {
        #[cfg(feature = "stl")]
        "stl" => stl::parse(bytes).map_err(fail),
        #[cfg(feature = "obj")]
        "obj" => obj::parse(bytes).map_err(fail),
        _ => Err(fail(format!(
            "unknown mesh format '.{ext}' (readable: {})",
            supported_extensions().join(", ")
        ))),
    }
}

/// The extensions [`load`] reads.
pub fn supported_extensions() -> Vec<&'static str> {
    let mut v = Vec::new();
    if cfg!(feature = "stl") {
        v.push(".stl");
    }
    if cfg!(feature = "obj") {
        v.push(".obj");
    }
    v
}

/// Welds exactly equal points while building an indexed mesh from a triangle soup.
pub(crate) struct Welder {
    index: std::collections::HashMap<[u64; 3], u32>,
    mesh: Mesh,
}

impl Welder {
    pub(crate) fn with_capacity(faces: usize) -> Self {
        Welder {
            index: std::collections::HashMap::with_capacity(faces / 2 + 3),
            mesh: Mesh::default(),
        }
    }

    pub(crate) fn vertex(&mut self, p: [f64; 3]) -> u32 {
        let key = p.map(|c| (c + 0.0).to_bits());
        let next = self.index.len() as u32;
        *self.index.entry(key).or_insert_with(|| {
            self.mesh.vertices.extend_from_slice(&p);
            next
        })
    }

    pub(crate) fn face(&mut self, t: [[f64; 3]; 3]) {
        let ids = t.map(|p| self.vertex(p));
        self.mesh.faces.extend_from_slice(&ids);
    }

    pub(crate) fn finish(self) -> Mesh {
        self.mesh
    }
}
