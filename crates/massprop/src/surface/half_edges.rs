//! The half-edge table the surface checks, the re-orientation and the hole closing
//! walk: every proper edge of every face, bucketed by its smaller welded endpoint and
//! sorted so that the faces sharing an edge are adjacent.
//!
//! A half-edge is one `u32`, `3·face + corner` of the corner where its face's run of
//! the edge starts (its *slot*), plus one bit marking where each edge's group starts.
//! The edge's far endpoint is not stored: it is read back from the face and the weld
//! map, once per half-edge when the table is sorted and once per edge when it is
//! walked. That halves the largest allocation of a check (12 bytes per face instead of
//! 24), so a check of 2 M triangles stays within 64 MiB.
use crate::mesh::weld::Weld;
use crate::mesh::{FaceIndex, MeshView};
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};

/// The half-edges of a mesh after welding, grouped by undirected edge.
pub(crate) struct HalfEdges {
    /// Welded vertex of each input vertex.
    pub weld: Vec<u32>,
    /// Distinct welded vertices.
    pub distinct: usize,
    /// Where each welded vertex's bucket starts in `slots` (one more entry at the end).
    start: Vec<u32>,
    /// The half-edges' slots, bucket after bucket; in a bucket, by far endpoint and
    /// then by slot (so by face).
    slots: Vec<u32>,
    /// One bit per half-edge, set where a group (an undirected edge) starts, so a walk
    /// reads each edge's far endpoint once. (Atomic so that buckets sorted on different
    /// threads can mark bits in a shared word.)
    first: Vec<AtomicU64>,
    /// Faces with a repeated welded vertex: they have no proper edges.
    pub skipped: Vec<bool>,
}

/// The half-edges on one undirected edge `key` (welded endpoints, smaller first), in
/// face order.
#[derive(Clone, Copy)]
pub(crate) struct Group<'a> {
    pub key: [u32; 2],
    slots: &'a [u32],
}

impl Group<'_> {
    /// Faces on the edge.
    pub(crate) fn len(&self) -> usize {
        self.slots.len()
    }

    /// `3·face + corner` of the `i`-th half-edge: where its face's run of the edge
    /// starts, numbered over all corners of the mesh.
    pub(crate) fn slot(&self, i: usize) -> u32 {
        self.slots[i]
    }

    /// The `i`-th face on the edge.
    pub(crate) fn face(&self, i: usize) -> u32 {
        self.slot(i) / 3
    }

    /// The corner of the `i`-th face where its run of the edge starts.
    pub(crate) fn corner(&self, i: usize) -> u8 {
        (self.slot(i) % 3) as u8
    }
}

/// The slot of the corner after `slot` in its face: where the face's run of the edge
/// that starts at `slot` ends.
pub(crate) fn next_corner(slot: u32) -> u32 {
    slot - slot % 3 + (slot % 3 + 1) % 3
}

impl HalfEdges {
    pub(crate) fn new<I: FaceIndex>(mesh: &MeshView<'_, I>, tolerance: f64) -> Self {
        Self::from_weld(mesh, Weld::of(mesh, tolerance))
    }

    /// The table of `mesh` welded by `weld`.
    pub(crate) fn from_weld<I: FaceIndex>(mesh: &MeshView<'_, I>, weld: Weld) -> Self {
        let distinct = weld.distinct;
        let weld = weld.into_map(mesh.vertex_count());
        let m = mesh.face_count();
        assert!(
            m <= u32::MAX as usize / 3,
            "the surface checks take at most {} faces, got {m}",
            u32::MAX / 3
        );
        let welded = |f: usize| mesh.face(f).map(|i| weld[i]);
        let proper = |w: [u32; 3]| w[0] != w[1] && w[1] != w[2] && w[0] != w[2];
        // A counting sort on the smaller endpoint, placing each half-edge straight into
        // its bucket (faces in order within a bucket), then a sort of each small bucket
        // by far endpoint: the order of a comparison sort on (edge, face, corner) in
        // linear time, with no second copy of the edges.
        let mut skipped = vec![false; m];
        let mut start = vec![0u32; weld.len() + 1];
        for f in 0..m {
            let w = welded(f);
            if !proper(w) {
                skipped[f] = true;
                continue;
            }
            for k in 0..3 {
                start[w[k].min(w[(k + 1) % 3]) as usize + 1] += 1;
            }
        }
        for v in 0..weld.len() {
            start[v + 1] += start[v];
        }
        let mut next = start.clone();
        let mut slots = vec![0u32; start[weld.len()] as usize];
        for f in (0..m).filter(|&f| !skipped[f]) {
            let w = welded(f);
            for k in 0..3 {
                let at = &mut next[w[k].min(w[(k + 1) % 3]) as usize];
                slots[*at as usize] = (3 * f + k) as u32;
                *at += 1;
            }
        }
        drop(next);
        let he = HalfEdges {
            weld,
            distinct,
            start,
            slots: Vec::new(),
            first: (0..slots.len().div_ceil(64))
                .map(|_| AtomicU64::new(0))
                .collect(),
            skipped,
        };
        he.sort_buckets(mesh, &mut slots);
        HalfEdges { slots, ..he }
    }

    /// Sorts each bucket of `slots` by far endpoint (then slot), through a small
    /// buffer of `(far, slot)` keys so each far endpoint is read once, and marks where
    /// each group starts; the pieces of buckets on all threads.
    fn sort_buckets<I: FaceIndex>(&self, mesh: &MeshView<'_, I>, slots: &mut [u32]) {
        let mut parts: Vec<(Range<usize>, &mut [u32])> = Vec::new();
        let mut rest = slots;
        for piece in self.pieces() {
            let len = (self.start[piece.end] - self.start[piece.start]) as usize;
            let (part, tail) = rest.split_at_mut(len);
            parts.push((piece, part));
            rest = tail;
        }
        crate::numeric::accumulate::for_each_mut(&mut parts, |_, (vertices, part)| {
            self.sort_piece(mesh, vertices.clone(), part);
        });
    }

    /// [`HalfEdges::sort_buckets`] for the buckets of `vertices`, whose slots are `part`.
    fn sort_piece<I: FaceIndex>(
        &self,
        mesh: &MeshView<'_, I>,
        vertices: Range<usize>,
        part: &mut [u32],
    ) {
        let base = self.start[vertices.start] as usize;
        let mut marks = Marks::new(&self.first, base..base + part.len());
        let mut keyed: Vec<u64> = Vec::new();
        for v in vertices {
            let (lo, hi) = (self.start[v] as usize, self.start[v + 1] as usize);
            keyed.clear();
            keyed.extend(
                part[lo - base..hi - base]
                    .iter()
                    .map(|&s| (u64::from(self.far(mesh, s, v as u32)) << 32) | u64::from(s)),
            );
            keyed.sort_unstable();
            for (i, &k) in keyed.iter().enumerate() {
                part[lo - base + i] = k as u32;
                if i == 0 || k >> 32 != keyed[i - 1] >> 32 {
                    marks.set(lo + i);
                }
            }
        }
        marks.flush();
    }

    /// The welded vertices cut into ranges of about equal numbers of half-edges,
    /// several per thread, in order: the pieces the parallel walks take.
    pub(crate) fn pieces(&self) -> Vec<Range<usize>> {
        balanced_pieces(&self.start)
    }

    fn starts_group(&self, i: usize) -> bool {
        self.first[i / 64].load(Relaxed) >> (i % 64) & 1 == 1
    }

    /// The welded endpoint other than `near` of the half-edge at `slot`.
    fn far<I: FaceIndex>(&self, mesh: &MeshView<'_, I>, slot: u32, near: u32) -> u32 {
        let faces = mesh.faces();
        let end = |s: u32| self.weld[faces[s as usize].to_index().unwrap_or(0)];
        // one of the two endpoints is `near`
        end(slot) ^ end(next_corner(slot)) ^ near
    }

    /// The groups of half-edges on one undirected edge, by edge.
    pub(crate) fn groups<'s, I: FaceIndex>(
        &'s self,
        mesh: &'s MeshView<'_, I>,
    ) -> impl Iterator<Item = Group<'s>> + 's {
        self.groups_in(mesh, 0..self.start.len() - 1)
    }

    /// The groups whose smaller endpoint is in `vertices`, by edge.
    pub(crate) fn groups_in<'s, I: FaceIndex>(
        &'s self,
        mesh: &'s MeshView<'_, I>,
        vertices: Range<usize>,
    ) -> impl Iterator<Item = Group<'s>> + 's {
        vertices.flat_map(move |v| {
            let (mut at, end) = (self.start[v] as usize, self.start[v + 1] as usize);
            std::iter::from_fn(move || {
                if at == end {
                    return None;
                }
                let n = 1 + (at + 1..end).take_while(|&i| !self.starts_group(i)).count();
                let slots = &self.slots[at..at + n];
                at += n;
                Some(Group {
                    key: [v as u32, self.far(mesh, slots[0], v as u32)],
                    slots,
                })
            })
        })
    }

    /// Whether the first two faces of a group run its edge the same way (their
    /// windings disagree across it).
    pub(crate) fn runs_same_way<I: FaceIndex>(
        &self,
        mesh: &MeshView<'_, I>,
        g: &Group<'_>,
    ) -> bool {
        self.start(mesh, g.face(0), g.corner(0)) == self.start(mesh, g.face(1), g.corner(1))
    }

    /// The welded start vertex of the half-edge at `corner` of `face`.
    pub(crate) fn start<I: FaceIndex>(&self, mesh: &MeshView<'_, I>, face: u32, corner: u8) -> u32 {
        // one index read, not the face's three
        let i = mesh.faces()[3 * face as usize + corner as usize];
        self.weld[i.to_index().unwrap_or(0)]
    }
}

/// The buckets of a bucketed array (`start[v]..start[v + 1]` is bucket `v`, one more
/// entry at the end) cut into ranges of about equal numbers of items, several per
/// thread, in order.
pub(crate) fn balanced_pieces(start: &[u32]) -> Vec<Range<usize>> {
    let (n, total) = (start.len() - 1, *start.last().unwrap_or(&0) as usize);
    // a small mesh (three items a face) in one piece, on the calling thread
    let threads = if crate::numeric::accumulate::worth_sharing(total / 3) {
        crate::numeric::accumulate::threads()
    } else {
        0
    };
    let count = (8 * threads).clamp(1, n.max(1));
    let mut cuts: Vec<usize> = (0..=count)
        .map(|k| {
            let target = (k * total / count) as u32;
            start[..n].partition_point(|&s| s < target)
        })
        .collect();
    cuts[count] = n;
    cuts.dedup();
    cuts.windows(2).map(|w| w[0]..w[1]).collect()
}

/// Bits set in increasing order within `range`, gathered a word at a time: a word
/// wholly inside the range is stored plainly, one shared with a neighbouring range is
/// or-ed in (an atomic read-modify-write per group start would cost more than the
/// sort).
struct Marks<'a> {
    words: &'a [AtomicU64],
    range: Range<usize>,
    word: usize,
    bits: u64,
}

impl<'a> Marks<'a> {
    fn new(words: &'a [AtomicU64], range: Range<usize>) -> Self {
        Marks {
            words,
            word: range.start / 64,
            range,
            bits: 0,
        }
    }

    fn set(&mut self, i: usize) {
        if i / 64 != self.word {
            self.flush();
            self.word = i / 64;
        }
        self.bits |= 1 << (i % 64);
    }

    fn flush(&mut self) {
        if self.bits == 0 {
            return;
        }
        let whole = self.range.start <= 64 * self.word && 64 * (self.word + 1) <= self.range.end;
        if whole {
            self.words[self.word].store(self.bits, Relaxed);
        } else {
            self.words[self.word].fetch_or(self.bits, Relaxed);
        }
        self.bits = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn each_edge_of_a_closed_box_has_two_faces_in_face_order() {
        let b = box_mesh([0.5, -1.0, 2.0], [1.0, 2.0, 3.0]);
        let v = b.view();
        let he = HalfEdges::new(&v, 0.0);
        let groups: Vec<_> = he.groups(&v).collect();
        // 12 triangles: 18 edges (12 of the cube's, 6 diagonals), each on two faces
        assert_eq!(groups.len(), 18);
        let mut keys: Vec<[u32; 2]> = groups.iter().map(|g| g.key).collect();
        keys.dedup();
        assert_eq!(keys.len(), 18, "every edge is one group");
        for g in &groups {
            assert_eq!(g.len(), 2);
            assert!(g.key[0] < g.key[1]);
            assert!(g.face(0) < g.face(1));
            for i in 0..2 {
                let (f, k) = (g.face(i), g.corner(i));
                let mut ends = [he.start(&v, f, k), he.start(&v, f, (k + 1) % 3)];
                ends.sort_unstable();
                assert_eq!(ends, g.key, "slot {} runs the group's edge", g.slot(i));
            }
        }
    }
}
