//! Mesh file readers, each behind its cargo feature. They never panic on malformed
//! input: every problem is an [`Error::Format`] naming the file, what is wrong, and where.
use crate::mesh::storage::Storage;
use crate::{Error, Mesh, Result};

#[cfg(feature = "collada")]
pub mod collada;
#[cfg(feature = "gltf")]
pub mod gltf;
#[cfg(feature = "gltf")]
mod gltf_json;
#[cfg(feature = "obj")]
pub mod obj;
#[cfg(feature = "off")]
pub mod off;
#[cfg(feature = "ply")]
pub mod ply;
#[cfg(feature = "stl")]
mod soup;
#[cfg(feature = "stl")]
pub mod stl;
mod text;
#[cfg(feature = "threemf")]
pub mod threemf;

/// Reads a mesh, choosing the reader by content, then by extension. A regular file is
/// memory-mapped and parsed in place (no copy of its bytes); anything else (a pipe, a
/// device) is read into memory.
pub fn load(path: impl AsRef<std::path::Path>) -> Result<Mesh> {
    let path = path.as_ref();
    let shown = path.to_string_lossy();
    flat(&shown, read_file(path)?)
}

/// Reads a mesh file as it is stored: a scene keeps each distinct mesh once with its
/// placements (glTF, 3MF, COLLADA), any other file is one flat mesh.
pub fn load_stored(path: impl AsRef<std::path::Path>) -> Result<Stored> {
    read_file(path.as_ref())
}

/// Reads, then computes `req` on the file (see
/// [`crate::body::request::compute_loaded`]): a scene that places its meshes more than
/// once is integrated mesh by mesh when the request allows
/// ([`crate::body::instances::compute_scene`]), else expanded first.
pub fn compute_file(
    path: impl AsRef<std::path::Path>,
    req: &crate::Request,
) -> Result<crate::Outcome> {
    let path = path.as_ref();
    let shown = path.to_string_lossy();
    let mesh = match read_file(path)? {
        Stored::Scene(scene) => match crate::body::instances::compute_scene(&scene, req)? {
            Some(out) => return Ok(out),
            None => flat(&shown, Stored::Scene(scene))?,
        },
        Stored::Mesh(mesh) => mesh,
    };
    crate::body::request::compute_loaded(&mesh, req)
}

/// What a file holds, as read.
#[derive(Debug, Clone, PartialEq)]
pub enum Stored {
    /// One flat mesh (STL, OBJ, PLY, OFF).
    Mesh(Mesh),
    /// Distinct meshes and their placements (glTF, 3MF, COLLADA).
    Scene(crate::mesh::scene::Scene),
}

/// The flat mesh of what was read: a scene expanded, under the triangle limit.
fn flat(path: &str, stored: Stored) -> Result<Mesh> {
    match stored {
        Stored::Mesh(m) => Ok(m),
        Stored::Scene(s) => s.expand(triangle_limit()).map_err(|reason| Error::Format {
            path: path.to_string(),
            reason,
        }),
    }
}

fn read_file(real: &std::path::Path) -> Result<Stored> {
    // a file name need not be UTF-8 (Linux): it is read as it is, shown as best it can
    let shown = real.to_string_lossy();
    let path = shown.as_ref();
    let io_error = |e: std::io::Error| Error::Io {
        path: path.to_string(),
        reason: e.to_string(),
        not_found: e.kind() == std::io::ErrorKind::NotFound,
    };
    // before opening: opening a FIFO blocks until a writer comes
    let meta = std::fs::metadata(real).map_err(io_error)?;
    if !meta.is_file() {
        // a device (/dev/zero), a FIFO or a folder: reading it has no end, or no mesh
        return Err(Error::Format {
            path: path.to_string(),
            reason: "not a regular file (a device, pipe or folder): massprop reads mesh \
                     files only"
                .into(),
        });
    }
    let file = std::fs::File::open(real).map_err(io_error)?;
    if meta.is_file() && meta.len() > 0 {
        // SAFETY: the map is read-only and dropped before returning; a file truncated
        // or rewritten by another process while it is parsed is outside the contract
        // (as for every reader that maps files).
        // `populate` maps every page in one call instead of one fault per 4 KiB page.
        let map = unsafe { memmap2::MmapOptions::new().populate().map(&file) }.map_err(io_error)?;
        return parse_in(path, real, &map);
    }
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut &file, &mut bytes).map_err(io_error)?;
    parse_in(path, real, &bytes)
}

pub use crate::mesh::scene::{triangle_limit, MAX_TRIANGLES};

/// The refusal of a file past [`triangle_limit`].
pub(crate) fn too_many_triangles(n: u64, how: &str) -> String {
    crate::mesh::scene::too_many_triangles(n, triangle_limit(), how)
}

/// A format [`parse`] can read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// STL, binary or ASCII.
    Stl,
    /// Wavefront OBJ.
    Obj,
    /// Stanford PLY.
    Ply,
    /// Object File Format.
    Off,
    /// glTF 2.0, JSON or binary (GLB).
    Gltf,
    /// 3D Manufacturing Format.
    ThreeMf,
    /// COLLADA (`.dae`).
    Collada,
}

impl Format {
    /// The format named by a file extension (without the dot, any case).
    pub fn from_extension(ext: &str) -> Option<Format> {
        Some(match ext.to_ascii_lowercase().as_str() {
            "stl" => Format::Stl,
            "obj" => Format::Obj,
            "ply" => Format::Ply,
            "off" => Format::Off,
            "gltf" | "glb" => Format::Gltf,
            "3mf" => Format::ThreeMf,
            "dae" => Format::Collada,
            _ => return None,
        })
    }

    /// The format the bytes themselves announce, when they do: magic numbers, the binary
    /// STL size rule, or the first keyword of a text format.
    pub fn sniff(bytes: &[u8]) -> Option<Format> {
        if bytes.len() >= 84 {
            let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
            if 84 + 50 * n == bytes.len() as u64 {
                return Some(Format::Stl);
            }
        }
        if bytes.starts_with(b"glTF") {
            return Some(Format::Gltf);
        }
        if bytes.starts_with(b"PK\x03\x04") {
            return Some(Format::ThreeMf);
        }
        let text = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
        let head = String::from_utf8_lossy(&text[..text.len().min(4096)]);
        let first = head
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))
            .unwrap_or("");
        let word = first.split_whitespace().next().unwrap_or("");
        if word == "ply" {
            Some(Format::Ply)
        } else if word.eq_ignore_ascii_case("solid") {
            Some(Format::Stl)
        } else if word.ends_with("OFF") && word.len() <= 6 {
            Some(Format::Off)
        } else if first.starts_with('<') && head.contains("<COLLADA") {
            Some(Format::Collada)
        } else if first.starts_with('{') && head.contains("\"asset\"") {
            Some(Format::Gltf)
        } else if ["v", "f", "o", "g", "vn", "vt", "mtllib", "usemtl", "s"].contains(&word) {
            Some(Format::Obj)
        } else {
            None
        }
    }
}

/// Parses the bytes of a file called `path`. The content decides the format when it is
/// recognisable (a `.stl` that is really PLY is read as PLY), else the extension does.
/// External glTF buffers are looked up beside `path`.
pub fn parse(path: &str, bytes: &[u8]) -> Result<Mesh> {
    flat(path, parse_in(path, std::path::Path::new(path), bytes)?)
}

/// [`parse`] of a file shown as `path` in messages and found at `p` (its extension, and
/// the folder external glTF buffers are in).
fn parse_in(path: &str, p: &std::path::Path, bytes: &[u8]) -> Result<Stored> {
    let ext = p
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase();
    let fail = |reason: String| Error::Format {
        path: path.to_string(),
        reason,
    };
    if bytes.is_empty() {
        return Err(fail("the file is empty".into()));
    }
    let sniffed = Format::sniff(bytes);
    let format = sniffed
        .or_else(|| Format::from_extension(&ext))
        .ok_or_else(|| {
            let named = if path == "-" {
                "standard input has no file name to tell the format by".to_string()
            } else if ext.is_empty() {
                "the file has no extension".to_string()
            } else {
                format!("'.{ext}' is not a mesh format massprop reads")
            };
            fail(format!(
                "{named}, and its content is not recognisable as a mesh (readable: {})",
                supported_extensions().join(", ")
            ))
        })?;
    // a zip is taken for 3MF, the one zip-based mesh format: say so when it fails
    let zip_note = (sniffed == Some(Format::ThreeMf) && ext != "3mf")
        .then_some("read as 3MF, the zip-based mesh format, since the file is a zip package: ");
    let flat = |m: std::result::Result<Mesh, String>| m.map(Stored::Mesh);
    let scene = |s: std::result::Result<crate::mesh::scene::Scene, String>| s.map(Stored::Scene);
    let read = match format {
        #[cfg(feature = "stl")]
        Format::Stl => flat(stl::parse(bytes)),
        #[cfg(feature = "obj")]
        Format::Obj => flat(obj::parse(bytes)),
        #[cfg(feature = "ply")]
        Format::Ply => flat(ply::parse(bytes)),
        #[cfg(feature = "off")]
        Format::Off => flat(off::parse(bytes)),
        #[cfg(feature = "gltf")]
        Format::Gltf => scene(gltf::scene(bytes, p.parent())),
        #[cfg(feature = "threemf")]
        Format::ThreeMf => scene(threemf::scene(bytes)),
        #[cfg(feature = "collada")]
        Format::Collada => scene(collada::scene_with(bytes, collada::UpAxis::AsStored)),
        #[allow(unreachable_patterns)]
        other => Err(format!(
            "the {other:?} reader is not compiled in (cargo feature)"
        )),
    };
    let mut read =
        read.map_err(|reason| fail(format!("{}{reason}", zip_note.unwrap_or_default())))?;
    // STL and PLY say per file (binary or text, float or double)
    let storage = match &mut read {
        Stored::Mesh(m) => &mut m.storage,
        Stored::Scene(s) => &mut s.storage,
    };
    *storage = storage.or(match format {
        Format::Gltf => Some(Storage::Float32),
        _ => Some(Storage::Text),
    });
    Ok(read)
}

/// The extensions [`load`] reads.
pub fn supported_extensions() -> Vec<&'static str> {
    let all = [
        (cfg!(feature = "stl"), ".stl"),
        (cfg!(feature = "obj"), ".obj"),
        (cfg!(feature = "ply"), ".ply"),
        (cfg!(feature = "off"), ".off"),
        (cfg!(feature = "gltf"), ".gltf"),
        (cfg!(feature = "gltf"), ".glb"),
        (cfg!(feature = "threemf"), ".3mf"),
        (cfg!(feature = "collada"), ".dae"),
    ];
    all.into_iter().filter(|a| a.0).map(|a| a.1).collect()
}

/// The mesh writers, by extension: binary STL, OBJ, ASCII PLY, OFF, GLB, 3MF and COLLADA
/// (metres). Coordinates are written to round-trip exactly where the format allows
/// (STL and glTF store float32).
const WRITERS: [(&str, bool); 7] = [
    (".stl", cfg!(feature = "stl")),
    (".obj", cfg!(feature = "obj")),
    (".ply", cfg!(feature = "ply")),
    (".off", cfg!(feature = "off")),
    (".glb", cfg!(feature = "gltf")),
    (".3mf", cfg!(feature = "threemf")),
    (".dae", cfg!(feature = "collada")),
];

/// The extensions [`encode`] writes.
pub fn writable_extensions() -> Vec<&'static str> {
    WRITERS.iter().filter(|w| w.1).map(|w| w.0).collect()
}

/// The bytes of `mesh` in the format the extension of `path` names (see
/// [`writable_extensions`]).
pub fn encode(mesh: &Mesh, path: &str) -> Result<Vec<u8>> {
    let ext = std::path::Path::new(path)
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| format!(".{}", e.to_ascii_lowercase()))
        .unwrap_or_default();
    let bytes = match ext.as_str() {
        #[cfg(feature = "stl")]
        ".stl" => stl::to_binary(mesh),
        #[cfg(feature = "obj")]
        ".obj" => obj::to_text(mesh).into_bytes(),
        #[cfg(feature = "ply")]
        ".ply" => ply::to_bytes(mesh, true, false),
        #[cfg(feature = "off")]
        ".off" => off::to_text(mesh).into_bytes(),
        #[cfg(feature = "gltf")]
        ".glb" => gltf::to_glb(mesh, None),
        #[cfg(feature = "threemf")]
        ".3mf" => threemf::to_bytes(mesh, crate::LengthUnit::M, None),
        #[cfg(feature = "collada")]
        ".dae" => collada::to_text(mesh).into_bytes(),
        _ => {
            return Err(Error::InvalidArgument(format!(
                "{path}: cannot write '{ext}' files (use {})",
                writable_extensions().join(", ")
            )))
        }
    };
    Ok(bytes)
}

/// Welds exactly equal points while building an indexed mesh from a triangle soup.
pub(crate) struct Welder {
    index: std::collections::HashMap<[u64; 3], u32, crate::mesh::fasthash::FastHash>,
    mesh: Mesh,
}

impl Welder {
    pub(crate) fn with_capacity(faces: usize) -> Self {
        let vertices = faces / 2 + 3; // a closed mesh has about half as many
        Welder {
            index: std::collections::HashMap::with_capacity_and_hasher(
                vertices,
                crate::mesh::fasthash::FastHash,
            ),
            mesh: Mesh {
                vertices: Vec::with_capacity(3 * vertices),
                faces: Vec::with_capacity(3 * faces),
                ..Mesh::default()
            },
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

    pub(crate) fn face_count(&self) -> usize {
        self.mesh.faces.len() / 3
    }

    pub(crate) fn finish(self) -> Mesh {
        self.mesh
    }
}
