"""A small software rasterizer for pictures of meshes (numpy only, headless).

Triangles are projected orthographically and covered by a grid of sample points in
barycentric coordinates, dense enough that no pixel inside a triangle is missed; a depth
buffer keeps the nearest sample per pixel, shaded by the triangle's normal (two-sided
Lambert with a little ambient light and depth cueing). Cost is proportional to the
triangles plus the covered pixels, so a 2-million-triangle mesh renders in seconds. The
picture is for display only: the numbers never come from it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

Float = npt.NDArray[np.float64]

BASE = np.array([0.62, 0.70, 0.80])
BACKGROUND = np.array([1.0, 1.0, 1.0])
LIGHT = np.array([0.35, 0.45, 0.82])


def view_rotation(view: str, axes: Float | None = None) -> Float:
    """Rows: the screen's right, up and towards-the-viewer directions in mesh axes.

    ``iso``: azimuth 45° about +z, elevation 35.26° (the (1, 1, 1) direction is towards
    the viewer, +z up). ``p1``, ``p2``, ``p3``: looking along principal axis k (columns
    of ``axes``), so the other two span the picture.
    """
    if view == "iso":
        toward = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
        up_hint = np.array([0.0, 0.0, 1.0])
    else:
        if axes is None:
            raise ValueError("principal views need the principal axes")
        k = int(view[1]) - 1
        toward = axes[:, k]
        up_hint = axes[:, (k + 2) % 3]
    right = np.cross(up_hint, toward)
    right /= np.linalg.norm(right)
    up = np.cross(toward, right)
    return np.vstack([right, up, toward])


@dataclass
class Camera:
    """Mesh coordinates to pixel coordinates (x right, y down) for one picture."""

    rotation: Float
    center: Float  # the point shown at the picture's centre
    scale: float  # pixels per mesh unit
    width: int
    height: int

    @classmethod
    def fit(
        cls, points: Float, rotation: Float, width: int, height: int, margin: float = 0.12
    ) -> Camera:
        q = points @ rotation.T
        lo, hi = q.min(axis=0), q.max(axis=0)
        span = np.maximum(hi - lo, 1e-300)
        scale = (1 - 2 * margin) * min(width / span[0], height / span[1])
        center = rotation.T @ ((lo + hi) / 2)
        return cls(rotation, center, float(scale), width, height)

    def project(self, points: Float) -> Float:
        """(n, 3) mesh points to (n, 3): pixel x, pixel y, depth (larger is nearer)."""
        q = (np.asarray(points, dtype=float) - self.center) @ self.rotation.T
        x = self.width / 2 + self.scale * q[:, 0]
        y = self.height / 2 - self.scale * q[:, 1]
        return np.column_stack([x, y, q[:, 2]])


def rasterize(vertices: Float, faces: npt.NDArray[np.integer], cam: Camera) -> tuple[Float, Float]:
    """The shaded picture (h, w, 3) in [0, 1] and its depth buffer (−inf where empty)."""
    w, h = cam.width, cam.height
    p = cam.project(vertices)
    tri = p[faces]  # (m, 3 corners, 3)
    world = vertices[faces]
    n = np.cross(world[:, 1] - world[:, 0], world[:, 2] - world[:, 0])
    norm = np.linalg.norm(n, axis=1)
    n = np.divide(n, norm[:, None], out=np.zeros_like(n), where=norm[:, None] > 0)
    nv = n @ cam.rotation.T  # normals in view axes
    light = LIGHT / np.linalg.norm(LIGHT)
    shade = 0.25 + 0.75 * np.abs(nv @ light)
    # subdivisions per triangle: sample spacing below 0.7 pixel along every edge
    e = np.stack(
        [
            tri[:, 1, :2] - tri[:, 0, :2],
            tri[:, 2, :2] - tri[:, 1, :2],
            tri[:, 0, :2] - tri[:, 2, :2],
        ],
        1,
    )
    longest = np.sqrt((e**2).sum(-1)).max(axis=1)
    k = np.clip(np.ceil(longest / 0.7), 1, 4096).astype(np.int64)
    best_depth = np.full(w * h, -np.inf)
    best_face = np.full(w * h, -1, dtype=np.int64)
    for kk in np.unique(k):
        ids = np.nonzero(k == kk)[0]
        i, j = np.meshgrid(np.arange(kk), np.arange(kk), indexing="ij")
        keep = i + j < kk
        a = (i[keep] + 1 / 3) / kk
        b = (j[keep] + 1 / 3) / kk
        # for big k, take the triangles in chunks to bound memory
        step = max(1, 4_000_000 // max(len(a), 1))
        for s in range(0, len(ids), step):
            sel = ids[s : s + step]
            t = tri[sel]
            pts = (
                t[:, None, 0] * (1 - a - b)[None, :, None]
                + t[:, None, 1] * a[None, :, None]
                + t[:, None, 2] * b[None, :, None]
            )
            x = np.floor(pts[..., 0]).astype(np.int64)
            y = np.floor(pts[..., 1]).astype(np.int64)
            inside = (x >= 0) & (x < w) & (y >= 0) & (y < h)
            pix = (y * w + x)[inside]
            depth = pts[..., 2][inside]
            face = np.broadcast_to(sel[:, None], x.shape)[inside]
            # one integer sort: pixel in the high bits, nearness (quantized) in the low
            zmin, zspan = float(p[:, 2].min()), max(float(np.ptp(p[:, 2])), 1e-300)
            near = ((zmin + zspan - depth) / zspan * 4e9).astype(np.int64)
            order = np.argsort((pix << 32) | np.clip(near, 0, (1 << 32) - 1))
            pix, depth, face = pix[order], depth[order], face[order]
            first = np.ones(len(pix), dtype=bool)
            first[1:] = pix[1:] != pix[:-1]
            pix, depth, face = pix[first], depth[first], face[first]
            nearer = depth > best_depth[pix]
            best_depth[pix[nearer]] = depth[nearer]
            best_face[pix[nearer]] = face[nearer]
    img = np.tile(BACKGROUND, (w * h, 1))
    hit = best_face >= 0
    if hit.any():
        d = best_depth[hit]
        cue = 0.85 + 0.15 * (d - d.min()) / max(float(np.ptp(d)), 1e-300)
        img[hit] = BASE * (shade[best_face[hit]] * cue)[:, None]
    return img.reshape(h, w, 3), best_depth.reshape(h, w)


def boundary_edges(vertices: Float, faces: npt.NDArray[np.integer]) -> npt.NDArray[np.int64]:
    """(k, 2) vertex index pairs of the edges with one face, after welding equal
    positions (the edges an open mesh's holes are made of), from the core's check."""
    from . import _core

    f = np.ascontiguousarray(faces, dtype=np.int64)
    out: npt.NDArray[np.int64] = _core.boundary_edges(vertices, f).astype(np.int64)
    return out
