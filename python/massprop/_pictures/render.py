"""A small software rasterizer for pictures of meshes (numpy only, headless).

Triangles are projected orthographically and filled by scanlines: every pixel whose
centre lies in a triangle gets that triangle's depth there; a depth buffer keeps the
nearest per pixel, shaded by the triangle's normal (two-sided Lambert with a little
ambient light and depth cueing). Cost is proportional to the triangles, the rows they
cross and the pixels they cover, so a 2-million-triangle mesh renders in seconds and a
long thin triangle costs its pixels, not the square of its length. The
picture is for display only: the numbers never come from it.
"""

from __future__ import annotations

from collections.abc import Iterator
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
    best_depth = np.full(w * h, -np.inf)
    best_face = np.full(w * h, -1, dtype=np.int64)
    zmin, zspan = float(p[:, 2].min()), max(float(np.ptp(p[:, 2])), 1e-300)
    # scanlines: the time follows the pixels covered plus the rows crossed, not the
    # square of the longest edge
    for pix, depth, face in _scanline_fragments(tri, w, h):
        # one integer sort: pixel in the high bits, nearness (quantized) in the low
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


#: Fragments (pixels of triangles) handled at once: bounds the memory of a picture.
_FRAGMENTS = 4_000_000


def _scanline_fragments(
    tri: Float, w: int, h: int
) -> Iterator[tuple[npt.NDArray[np.int64], Float, npt.NDArray[np.int64]]]:
    """Every pixel whose centre lies in a triangle (screen x, y, depth per corner), as
    (pixel index, depth there, triangle), in batches of about ``_FRAGMENTS``."""
    xs, ys, zs = tri[:, :, 0], tri[:, :, 1], tri[:, :, 2]
    # the depth plane z = A x + B y + C of each triangle (degenerate ones are skipped)
    x0, y0, z0 = xs[:, 0], ys[:, 0], zs[:, 0]
    dx1, dy1, dz1 = xs[:, 1] - x0, ys[:, 1] - y0, zs[:, 1] - z0
    dx2, dy2, dz2 = xs[:, 2] - x0, ys[:, 2] - y0, zs[:, 2] - z0
    det = dx1 * dy2 - dx2 * dy1
    ok = np.abs(det) > 1e-12
    safe = np.where(ok, det, 1.0)
    A = (dz1 * dy2 - dz2 * dy1) / safe
    B = (dx1 * dz2 - dx2 * dz1) / safe
    C = z0 - A * x0 - B * y0
    # rows whose pixel centres (y + ½) the triangle spans
    y_lo = np.clip(np.ceil(ys.min(axis=1) - 0.5), 0, h).astype(np.int64)
    y_hi = np.clip(np.floor(ys.max(axis=1) - 0.5), -1, h - 1).astype(np.int64)
    rows = np.where(ok, y_hi - y_lo + 1, 0).clip(0)
    ids = np.nonzero(rows)[0]
    start = 0
    while start < len(ids):
        # a batch of triangles whose rows are bounded (each row is at most w pixels)
        take = np.cumsum(rows[ids[start:]]) * min(w, 64) <= _FRAGMENTS
        end = start + max(1, int(take.sum()))
        sel = ids[start:end]
        start = end
        t = np.repeat(sel, rows[sel])
        first = np.cumsum(rows[sel]) - rows[sel]
        y = y_lo[t] + (np.arange(len(t)) - np.repeat(first, rows[sel]))
        yc = y + 0.5
        # where the row crosses the three edges: the span between the outer crossings
        left = np.full(len(t), np.inf)
        right = np.full(len(t), -np.inf)
        for i, j in ((0, 1), (1, 2), (2, 0)):
            ya, yb, xa, xb = ys[t, i], ys[t, j], xs[t, i], xs[t, j]
            lo, hi = np.minimum(ya, yb), np.maximum(ya, yb)
            cross = (yc >= lo) & (yc <= hi) & (hi > lo)
            x = xa + (yc - ya) * (xb - xa) / np.where(hi > lo, yb - ya, 1.0)
            left = np.where(cross, np.minimum(left, x), left)
            right = np.where(cross, np.maximum(right, x), right)
        px_lo = np.clip(np.ceil(left - 0.5), 0, w).astype(np.int64)
        px_hi = np.clip(np.floor(right - 0.5), -1, w - 1).astype(np.int64)
        n = (px_hi - px_lo + 1).clip(0)
        keep = n > 0
        t, y, px_lo, n = t[keep], y[keep], px_lo[keep], n[keep]
        if len(t) == 0:
            continue
        # every pixel of every span, in chunks of spans that fit the fragment budget
        offsets = np.cumsum(n)
        s0 = 0
        while s0 < len(n):
            budget = offsets[s0] - n[s0] + _FRAGMENTS
            s1 = max(s0 + 1, int(np.searchsorted(offsets, budget, side="right")))
            cnt = n[s0:s1]
            span_first = np.cumsum(cnt) - cnt
            rep = np.repeat(np.arange(s0, s1), cnt)
            x = px_lo[rep] + (np.arange(int(cnt.sum())) - np.repeat(span_first, cnt))
            tt = t[rep]
            depth = A[tt] * (x + 0.5) + B[tt] * (y[rep] + 0.5) + C[tt]
            yield y[rep] * w + x, depth, tt
            s0 = s1


def boundary_edges(vertices: Float, faces: npt.NDArray[np.integer]) -> npt.NDArray[np.int64]:
    """(k, 2) vertex index pairs of the edges with one face, after welding equal
    positions (the edges an open mesh's holes are made of), from the core's check."""
    from .. import _core

    f = np.ascontiguousarray(faces, dtype=np.int64)
    out: npt.NDArray[np.int64] = _core.boundary_edges(vertices, f).astype(np.int64)
    return out
