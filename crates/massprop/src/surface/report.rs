//! The surface check's report: plain data, so the crate's error type can carry it
//! without depending on the check itself.

/// What [`crate::surface::topology::check`] found. Edge examples are pairs of vertex indices of the input mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckReport {
    /// Vertices in the input.
    pub vertices: usize,
    /// Faces in the input.
    pub faces: usize,
    /// Distinct vertex positions after welding equal ones.
    pub welded_vertices: usize,
    /// Every edge has exactly two faces.
    pub watertight: bool,
    /// Every edge with two faces is traversed once in each direction.
    pub consistently_oriented: bool,
    /// Watertight, consistently oriented and the signed volume is positive (normals
    /// point out); false whenever the orientation of the surface is not defined.
    pub outward: bool,
    /// No edge has more than two faces and every vertex has one fan of faces.
    pub manifold: bool,
    /// Edges with a single face (holes, open borders).
    pub boundary_edges: usize,
    /// Edges with three or more faces.
    pub nonmanifold_edges: usize,
    /// Vertices where separate fans of faces meet (a "bow tie").
    pub nonmanifold_vertices: usize,
    /// Edges whose two faces traverse them in the same direction.
    pub inconsistent_edges: usize,
    /// Faces of zero area (repeated vertex or collinear corners).
    pub degenerate_faces: usize,
    /// Groups of faces connected through shared edges.
    pub components: usize,
    /// Vertices no face refers to.
    pub unreferenced_vertices: usize,
    /// The signed volume `Σ det / 6` about the local origin (mesh units³).
    pub signed_volume: f64,
    /// A few boundary edges.
    pub boundary_edge_examples: Vec<[usize; 2]>,
    /// A few non-manifold edges.
    pub nonmanifold_edge_examples: Vec<[usize; 2]>,
    /// A few inconsistently oriented edges.
    pub inconsistent_edge_examples: Vec<[usize; 2]>,
    /// A few degenerate faces.
    pub degenerate_face_examples: Vec<usize>,
}

impl CheckReport {
    /// The mesh bounds a solid whose properties are well defined as given: watertight,
    /// consistently oriented, no edge shared by three faces, positive volume.
    /// (Non-manifold vertices and zero-area faces are reported but harmless.)
    pub fn ok(&self) -> bool {
        self.closed() && self.outward
    }

    /// Watertight, consistently oriented and edge-manifold: the divergence theorem
    /// applies, maybe after turning the whole mesh inside out.
    pub fn closed(&self) -> bool {
        self.watertight && self.consistently_oriented && self.nonmanifold_edges == 0
    }

    /// The problems as sentences, empty when the mesh is fine.
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        let ex = |v: &[[usize; 2]]| {
            v.iter()
                .map(|e| format!("{}-{}", e[0], e[1]))
                .collect::<Vec<_>>()
                .join(", ")
        };
        if self.boundary_edges > 0 {
            out.push(format!(
                "{} boundary edges (edges with one face: the surface has holes), e.g. {}",
                self.boundary_edges,
                ex(&self.boundary_edge_examples)
            ));
        }
        if self.nonmanifold_edges > 0 {
            out.push(format!(
                "{} non-manifold edges (shared by three or more faces), e.g. {}",
                self.nonmanifold_edges,
                ex(&self.nonmanifold_edge_examples)
            ));
        }
        if self.inconsistent_edges > 0 {
            out.push(format!(
                "{} inconsistently oriented edges (neighbouring faces wound opposite ways), e.g. {}",
                self.inconsistent_edges,
                ex(&self.inconsistent_edge_examples)
            ));
        }
        if self.closed() && !self.outward {
            out.push(format!(
                "inside out: signed volume {} ≤ 0 (faces wound clockwise seen from outside)",
                self.signed_volume
            ));
        }
        if self.nonmanifold_vertices > 0 {
            out.push(format!(
                "{} non-manifold vertices (bow ties)",
                self.nonmanifold_vertices
            ));
        }
        if self.degenerate_faces > 0 {
            out.push(format!(
                "{} degenerate (zero-area) faces, e.g. {:?}",
                self.degenerate_faces, self.degenerate_face_examples
            ));
        }
        out
    }
}
