//! Solid moments of any order under the surface policies: the one place where the
//! kernels' moments meet the surface layer's preparation.
use crate::kernels::moments::{Moments, Region};
use crate::mesh::{FaceIndex, MeshView};
use crate::surface::solid::{prepare, SolidOptions};
use crate::Result;

impl Moments {
    /// Solid moments of a mesh that must bound a solid, with the policies of
    /// [`crate::surface::solid`] (re-oriented where needed, holes closed or hull on request,
    /// refused when no policy applies). Returns the moments about the local origin of
    /// the surface integrated, and the warnings.
    pub fn of_solid<I: FaceIndex>(
        mesh: &MeshView<'_, I>,
        order: usize,
        opts: &SolidOptions,
    ) -> Result<(Self, Vec<String>)> {
        let prep = prepare(mesh, opts)?;
        let m = match &prep.mesh {
            Some(fixed) => Moments::of_mesh(&fixed.try_view()?, order, Region::Solid)?,
            None => Moments::of_mesh(mesh, order, Region::Solid)?,
        };
        let m = if prep.negate { m.flipped() } else { m };
        Ok((m, prep.warnings))
    }
}
