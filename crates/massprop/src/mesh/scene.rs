//! A file's scene as it is stored: each distinct mesh once ([`Shape`]), and where the
//! file places it ([`Placement`]). glTF nodes, 3MF components and build items, and
//! COLLADA `<instance_geometry>` / `<instance_node>` reuse meshes, so a small file can
//! place one mesh hundreds of thousands of times: the scene keeps the mesh once and the
//! placements as transforms, and [`Scene::expand`] makes the one flat [`Mesh`] the rest
//! of massprop reads when it must (arrays for Python, a repair of the whole surface).
use crate::mesh::affine::{apply, det, Affine};
use crate::mesh::labels::parts_by_material;
use crate::mesh::storage::Storage;
use crate::mesh::units::LengthUnit;
use crate::Mesh;

/// A material's name, shared by the faces that have it.
pub type Material = std::sync::Arc<str>;

/// One distinct mesh of a file, in its own coordinates.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Shape {
    /// Flat coordinates, 3 per vertex.
    pub vertices: Vec<f64>,
    /// Flat vertex indices, 3 per face.
    pub faces: Vec<u32>,
    /// Each face's material name, when the file gives one (shared, not copied per
    /// face).
    pub materials: Vec<Option<Material>>,
}

impl Shape {
    /// Number of triangles.
    pub fn face_count(&self) -> usize {
        self.faces.len() / 3
    }

    /// Whether its faces name more than one material (or some do and some do not).
    pub fn mixes_materials(&self) -> bool {
        self.materials.windows(2).any(|w| w[0] != w[1])
    }
}

/// A shape placed in the scene: its points mapped by `transform`.
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// The index of the shape in [`Scene::shapes`].
    pub shape: usize,
    /// Where the file puts it (the product of the transforms above it).
    pub transform: Affine,
    /// The index of the item (the named piece: a glTF node, a 3MF build item) in
    /// [`Scene::items`] it belongs to; an item's placements are consecutive.
    pub item: usize,
}

/// A file's distinct meshes and their placements.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scene {
    /// Each distinct mesh once.
    pub shapes: Vec<Shape>,
    /// Every placement, in file order.
    pub placements: Vec<Placement>,
    /// The names of the items, each the part of the expanded mesh its placements make
    /// (split by material when its faces have several).
    pub items: Vec<String>,
    /// The length unit the file declares.
    pub unit: Option<LengthUnit>,
    /// How the file stored the coordinates.
    pub storage: Option<Storage>,
}

impl Scene {
    /// The triangles the scene expands to (saturating).
    pub fn expanded_triangles(&self) -> u64 {
        self.placements
            .iter()
            .map(|p| self.shapes[p.shape].face_count() as u64)
            .fold(0u64, u64::saturating_add)
    }

    /// The triangles the scene stores: each distinct shape once (saturating).
    pub fn stored_triangles(&self) -> u64 {
        self.shapes
            .iter()
            .map(|s| s.face_count() as u64)
            .fold(0u64, u64::saturating_add)
    }

    /// Whether some shape is placed more than once.
    pub fn reuses_shapes(&self) -> bool {
        let mut seen = vec![false; self.shapes.len()];
        self.placements
            .iter()
            .any(|p| std::mem::replace(&mut seen[p.shape], true))
    }

    /// The one flat mesh the scene describes: each placement's vertices mapped (faces
    /// wound back under a mirror), a part per item, split by material where an item's
    /// faces have several. `limit` bounds the triangles it may expand to; past it the
    /// refusal says so before anything is allocated.
    pub fn expand(&self, limit: u64) -> Result<Mesh, String> {
        let total = self.expanded_triangles();
        if total > limit {
            return Err(too_many_triangles(total, limit, "the scene"));
        }
        let vertices: usize = self
            .placements
            .iter()
            .map(|p| self.shapes[p.shape].vertices.len())
            .sum();
        // the flat arrays, and a material label per face while the parts are made
        let bytes = crate::mesh::budget::mesh_bytes(vertices as u64 / 3, total)
            .saturating_add(total.saturating_mul(16));
        crate::mesh::budget::reserve(bytes, || {
            format!("the scene's {total} triangles, expanded,")
        })?;
        let mut mesh = Mesh {
            vertices: Vec::with_capacity(vertices),
            faces: Vec::with_capacity(3 * total as usize),
            unit: self.unit,
            storage: self.storage,
            ..Mesh::default()
        };
        let mut material: Vec<Option<Material>> = Vec::with_capacity(total as usize);
        let mut items: Vec<(String, std::ops::Range<usize>)> = Vec::new();
        let mut k = 0;
        while k < self.placements.len() {
            let item = self.placements[k].item;
            let start = mesh.faces.len() / 3;
            while k < self.placements.len() && self.placements[k].item == item {
                let p = &self.placements[k];
                let s = &self.shapes[p.shape];
                place(&mut mesh, s, &p.transform);
                material.extend(s.materials.iter().cloned());
                k += 1;
            }
            let end = mesh.faces.len() / 3;
            if end > start {
                items.push((self.items[item].clone(), start..end));
            }
        }
        if items.len() == 1 && items[0].0.is_empty() {
            items.clear(); // a mesh of no parts stays one
        }
        parts_by_material(&mut mesh, &items, &material);
        Ok(mesh)
    }
}

/// The most triangles a file may expand to (3MF components and glTF nodes reuse
/// meshes, so a small file can describe an exponential number), unless the
/// `MASSPROP_MAX_TRIANGLES` environment variable says otherwise: 100 million, about
/// 5 GB of mesh in memory. A scene integrated without expanding (see
/// [`crate::body::instances`]) is held to it by the triangles it stores.
pub const MAX_TRIANGLES: u64 = 100_000_000;

/// [`MAX_TRIANGLES`], or the `MASSPROP_MAX_TRIANGLES` environment variable's value.
pub fn triangle_limit() -> u64 {
    std::env::var("MASSPROP_MAX_TRIANGLES")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(MAX_TRIANGLES)
}

/// The refusal of `n` triangles past `limit`; `how` names what expands (the scene, the
/// build).
pub fn too_many_triangles(n: u64, limit: u64, how: &str) -> String {
    format!(
        "{how} expands to {n} triangles, past the limit of {limit} (MASSPROP_MAX_TRIANGLES \
         raises it): a file that reuses its meshes this much is refused before it is expanded"
    )
}

/// Appends `shape` mapped by `t` to `mesh`.
fn place(mesh: &mut Mesh, shape: &Shape, t: &Affine) {
    let base = (mesh.vertices.len() / 3) as u32;
    for p in shape.vertices.chunks_exact(3) {
        mesh.vertices
            .extend_from_slice(&apply(t, [p[0], p[1], p[2]]));
    }
    let mirror = det(t) < 0.0;
    for f in shape.faces.chunks_exact(3) {
        let f = if mirror {
            [f[0], f[2], f[1]]
        } else {
            [f[0], f[1], f[2]]
        };
        mesh.faces.extend(f.iter().map(|i| base + i));
    }
}
