//! The surface check's report: plain data, so the crate's error type can carry it
//! without depending on the check itself.

/// What [`crate::surface::topology::check`] found. Edge examples are pairs of vertex indices of the input mesh.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CheckReport {
    /// Vertices in the input.
    pub vertices: usize,
    /// Faces in the input.
    pub faces: usize,
    /// Distinct vertex positions after welding equal ones.
    pub welded_vertices: usize,
    /// Every edge has exactly two faces.
    pub watertight: bool,
    /// A closed cycle: every edge is run as often in one direction as in the other, so
    /// the divergence theorem gives a volume that does not depend on the origin.
    /// Parts touching along edges (four faces on an edge) are closed; holes and faces
    /// wound against their neighbours are not.
    pub closed: bool,
    /// Every edge with two faces is traversed once in each direction.
    pub consistently_oriented: bool,
    /// Closed and the signed volume is positive (normals point out); false whenever
    /// the orientation of the surface is not defined.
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
    /// Edges run more often in one direction than in the other: holes (one face),
    /// faces wound against their neighbours, fins. Zero exactly when `closed`.
    pub unbalanced_edges: usize,
    /// Edges with an odd number of faces, three or more (a hole or a fin where parts
    /// meet): no re-orientation balances them.
    pub odd_edges: usize,
    /// Faces of zero area (repeated vertex or collinear corners).
    pub degenerate_faces: usize,
    /// Groups of faces connected through shared edges.
    pub components: usize,
    /// Vertices no face refers to.
    pub unreferenced_vertices: usize,
    /// The signed volume `Σ det / 6` about the local origin (mesh units³).
    pub signed_volume: f64,
    /// When every boundary vertex has another boundary vertex far closer than the
    /// mesh's size (the "holes" are cracks between vertices that should be one, as CAD
    /// exports leave them), the largest such distance, mesh units: welding within a
    /// little more closes them.
    pub weld_gap: Option<f64>,
    /// A few boundary edges.
    pub boundary_edge_examples: Vec<[usize; 2]>,
    /// A few non-manifold edges.
    pub nonmanifold_edge_examples: Vec<[usize; 2]>,
    /// A few inconsistently oriented edges.
    pub inconsistent_edge_examples: Vec<[usize; 2]>,
    /// A few unbalanced edges.
    pub unbalanced_edge_examples: Vec<[usize; 2]>,
    /// A few degenerate faces.
    pub degenerate_face_examples: Vec<usize>,
}

impl CheckReport {
    /// The mesh bounds a solid whose properties are well defined as given: a closed
    /// cycle with positive volume. (Non-manifold edges and vertices, where parts touch,
    /// and zero-area faces are reported but harmless.)
    pub fn ok(&self) -> bool {
        self.closed && self.outward
    }

    /// Why some non-manifold edges leave the surface open, as a clause ("" when none
    /// do).
    fn unbalanced_nonmanifold(&self) -> String {
        let open = self.unbalanced_edges - self.boundary_edges - self.inconsistent_edges;
        if open == 0 {
            return String::new();
        }
        let wound = open.saturating_sub(self.odd_edges);
        let mut why = Vec::new();
        if self.odd_edges > 0 {
            why.push(format!(
                "{} with an odd number of faces (a fin, or a hole where parts meet)",
                self.odd_edges
            ));
        }
        if wound > 0 {
            why.push(format!("{wound} with faces wound against their neighbours"));
        }
        format!(
            "; {open} of them are run more often one way than the other, so the surface is \
             not closed: {}",
            why.join(", ")
        )
    }

    /// The weld tolerance that closes the cracks [`CheckReport::weld_gap`] found: the
    /// power of ten above twice the gap.
    pub fn suggested_weld_tolerance(&self) -> Option<f64> {
        self.weld_gap
            .map(|g| libm::pow(10.0, libm::log10(2.0 * g).ceil()).max(f64::MIN_POSITIVE))
    }

    /// Every edge has an even number of faces, so re-orienting faces can make the
    /// surface a closed cycle (it has no holes and no fins).
    pub fn orientable_to_closed(&self) -> bool {
        self.boundary_edges == 0 && self.odd_edges == 0
    }

    /// The problems as sentences, empty when the mesh is fine.
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        let ex = edge_list;
        if self.boundary_edges > 0 {
            out.push(format!(
                "{} boundary edges (edges with one face: the surface has holes), e.g. {}",
                self.boundary_edges,
                ex(&self.boundary_edge_examples)
            ));
        }
        if let Some(gap) = self.weld_gap {
            out.push(format!(
                "the holes are cracks: every boundary vertex has another within {gap:e}; a \
                 weld tolerance of {:e} would join them",
                self.suggested_weld_tolerance().unwrap_or(gap)
            ));
        }
        if self.nonmanifold_edges > 0 {
            out.push(format!(
                "{} non-manifold edges (shared by three or more faces: parts touch there){}, \
                 e.g. {}",
                self.nonmanifold_edges,
                self.unbalanced_nonmanifold(),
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
        if self.closed && !self.outward {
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

/// Edge examples as messages write them: `a-b, c-d`.
pub(crate) fn edge_list(edges: &[[usize; 2]]) -> String {
    edges
        .iter()
        .map(|e| format!("{}-{}", e[0], e[1]))
        .collect::<Vec<_>>()
        .join(", ")
}
