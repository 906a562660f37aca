"""Mesh writers, by extension: ``save(mesh, path)`` writes binary STL, OBJ, OFF, ASCII
PLY, GLB or 3MF, and ``WRITABLE`` lists the extensions (see ``massprop._export.mesh``)."""

from ._export.mesh import WRITABLE, save

__all__ = ["WRITABLE", "save"]
