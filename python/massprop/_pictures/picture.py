"""Pictures of a mesh with its mass properties: the shaded mesh, the centre of mass, the
principal axes (arrows of 1.5 radii of gyration, labelled with their moments), the
equivalent primitive as a translucent wireframe, the boundary edges of an open mesh in a
warning colour, and a caption. Needs matplotlib (``pip install massprop[view]``); works
headless (Agg)."""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field
from typing import Any, Optional, Union

import numpy as np

from .. import _core
from .._core import MassPropError, MassProperties, MeshError
from .._mesh import MeshLike, as_arrays
from .render import Camera, boundary_edges, rasterize, view_rotation

COM_COLOR = (1.0, 0.0, 0.0)
# the overlays' colours are the core's (the report and the page draw them too); the
# picture's wireframe is darker, under its translucency
_AXES, _BOUNDARY, _ = _core.overlay_colors()
AXIS_COLORS = tuple(tuple(c) for c in _AXES)
BOUNDARY_COLOR = tuple(_BOUNDARY)
PRIMITIVE_COLOR = (0.1, 0.1, 0.1)
CAPTION_PX = 56


@dataclass
class Panel:
    """One view: its camera and where its overlays landed, in picture pixels."""

    view: str
    camera: Camera
    origin: tuple[int, int]  # the panel's top-left corner in the picture
    com_px: Optional[tuple[float, float]] = None
    axis_tips_px: list[Optional[tuple[float, float]]] = field(default_factory=list)


@dataclass
class Picture:
    """A rendered picture: ``image`` (h, w, 3) uint8 RGB, and its panels."""

    image: np.ndarray
    panels: list[Panel]
    properties: Optional[MassProperties]
    boundary_edges: int

    def save(self, path: Union[str, os.PathLike[str]]) -> None:
        """Writes the picture as PNG."""
        import matplotlib.image

        matplotlib.image.imsave(os.fspath(path), self.image)

    def png(self) -> bytes:
        """The picture as PNG bytes."""
        import matplotlib.image

        buf = io.BytesIO()
        matplotlib.image.imsave(buf, self.image, format="png")
        return buf.getvalue()


def center_in_mesh(p: MassProperties) -> np.ndarray:
    """(3,) the centre of mass in mesh coordinates (results with a unit are in metres,
    and the overlays are drawn over the mesh's own coordinates)."""
    return np.array(_core.center_in_mesh(p))


def primitive_match(p: MassProperties) -> str:
    """What the drawn primitive shares with the body: a shell's density is per area."""
    return "mass" if p.mode == "shell" else "density"


def _primitive_segments(p: MassProperties, shape: str) -> list[np.ndarray]:
    """The equivalent primitive's edges (box) or principal ellipses as (k, 3) polylines,
    mesh coordinates: the core's segments, each run of touching ones joined."""
    lines: list[list[list[float]]] = []
    for a, b in _core.primitive_segments(p, shape, primitive_match(p)):
        if lines and lines[-1][-1] == a:
            lines[-1].append(b)
        else:
            lines.append([a, b])
    return [np.array(line) for line in lines]


def arrow_tips(p: Optional[MassProperties]) -> np.ndarray:
    """(k, 3) the tips of the principal-axis arrows: the centre of mass plus 1.5 radii of
    gyration along each axis (the picture is fitted to the mesh and these), mesh
    coordinates."""
    if p is None:
        return np.zeros((0, 3))
    return np.array(_core.arrow_tips(p))


def _units(p: Optional[MassProperties]) -> dict[str, str]:
    if p is None:
        return {"length": "L", "volume": "L^3", "mass": "M", "inertia": "M*L^2"}
    u = p.units()
    return {k: v.split(" ")[0] for k, v in u.items()}


def draw(
    mesh: MeshLike,
    props: Optional[MassProperties],
    failure: Optional[str],
    *,
    out: Optional[Union[str, os.PathLike[str]]] = None,
    shape: str = "ellipsoid",
    size: tuple[int, int] = (900, 700),
    views: str = "iso",
    title: Optional[str] = None,
) -> Picture:
    """The picture of a mesh and its properties (None, with the ``failure`` that says
    why, for a mesh that is not a closed solid); see :func:`massprop.view`."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise MassPropError("pictures need matplotlib: pip install 'massprop[view]'") from None
    if shape not in ("ellipsoid", "box", "none"):
        raise MassPropError(f"shape must be 'ellipsoid', 'box' or 'none', got {shape!r}")
    if views not in ("iso", "three"):
        raise MassPropError(f"views must be 'iso' or 'three', got {views!r}")
    width, height = int(size[0]), int(size[1])
    if width < 64 or height < 64 + CAPTION_PX:
        raise MassPropError(f"size must be at least 64 x {64 + CAPTION_PX} pixels, got {size}")
    v, f = as_arrays(mesh)
    if len(f) == 0:
        raise MeshError("the mesh has no faces: there is nothing to draw")
    used = np.unique(f.reshape(-1))
    p = props
    edges = boundary_edges(v, f)
    names = ["iso"] if views == "iso" else ["iso", "p1", "p2", "p3"]
    if p is None and views == "three":
        names = ["iso"]
    cols = 1 if len(names) == 1 else 2
    rows = (len(names) + cols - 1) // cols
    pw, ph = width // cols, (height - CAPTION_PX) // rows
    dpi = 100
    fig = plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    panels = []
    for n, name in enumerate(names):
        ox, oy = (n % cols) * pw, (n // cols) * ph
        rot = view_rotation(name, p.principal_axes if p is not None else None)
        cam = Camera.fit(np.vstack([v[used], arrow_tips(p)]), rot, pw, ph)
        img, _ = rasterize(v, f, cam)
        ax = fig.add_axes((ox / width, 1 - (oy + ph) / height, pw / width, ph / height))
        ax.imshow(img, extent=(0, pw, ph, 0), interpolation="nearest")
        ax.set_xlim(0, pw)
        ax.set_ylim(ph, 0)
        ax.axis("off")
        panel = Panel(name, cam, (ox, oy))
        _overlays(ax, panel, p, edges, v, shape)
        if len(names) > 1:
            label = "isometric" if name == "iso" else f"along principal axis {name[1]}"
            ax.text(6, 14, label, fontsize=9, color="0.25")
        panels.append(panel)
    fig.text(
        0.01,
        CAPTION_PX / height * 0.55,
        _caption(title, p, failure, len(edges)),
        fontsize=9,
        va="center",
        family="monospace",
    )
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()  # type: ignore[attr-defined]
    plt.close(fig)
    pic = Picture(image, panels, p, len(edges))
    if out is not None:
        pic.save(out)
    return pic


def _overlays(
    ax: Any, panel: Panel, p: Optional[MassProperties], edges: np.ndarray, v: np.ndarray, shape: str
) -> None:
    cam = panel.camera
    if len(edges):
        seg = cam.project(v[edges.reshape(-1)]).reshape(-1, 2, 3)
        from matplotlib.collections import LineCollection

        lines = list(seg[..., :2])
        ax.add_collection(LineCollection(lines, colors=[BOUNDARY_COLOR], linewidths=2.0))
    if p is None:
        return
    if shape != "none":
        try:
            for s in _primitive_segments(p, shape):
                q = cam.project(s)
                ax.plot(
                    q[:, 0],
                    q[:, 1],
                    color=PRIMITIVE_COLOR,
                    alpha=0.45,
                    linewidth=1.0,
                    linestyle="--",
                )
        except MassPropError:
            pass  # a flat body has no equivalent primitive; the rest is still drawn
    c = cam.project(center_in_mesh(p)[None, :])[0]
    units = _units(p)
    for k, tip in enumerate(arrow_tips(p)):
        t = cam.project(tip[None, :])[0]
        d = t[:2] - c[:2]
        if np.hypot(*d) < 4:  # seen end on
            panel.axis_tips_px.append(None)
            continue
        ax.annotate(
            "",
            xy=(t[0], t[1]),
            xytext=(c[0], c[1]),
            annotation_clip=False,
            arrowprops={
                "arrowstyle": "-|>",
                "color": AXIS_COLORS[k],
                "lw": 2.2,
                "shrinkA": 0,
                "shrinkB": 0,
            },
        )
        ax.text(
            t[0] + 4,
            t[1] - 4,
            f"λ{k + 1} = {p.principal_moments[k]:.4g} {units['inertia']}",
            color=AXIS_COLORS[k],
            fontsize=8,
        )
        panel.axis_tips_px.append((panel.origin[0] + t[0], panel.origin[1] + t[1]))
    ax.plot(
        [c[0]],
        [c[1]],
        marker="o",
        markersize=9,
        color=COM_COLOR,
        markeredgecolor="white",
        zorder=5,
        markeredgewidth=1.5,
    )
    panel.com_px = (panel.origin[0] + c[0], panel.origin[1] + c[1])


def _caption(
    title: Optional[str], p: Optional[MassProperties], failure: Optional[str], holes: int
) -> str:
    head = f"{title}   " if title else ""
    if p is None:
        short = (failure or "").split(":")[0]
        return f"{head}not a closed solid ({short}); {holes} boundary edges shown in orange"
    u = _units(p)
    vol = f"volume {p.volume:.6g} {u['volume']}, " if p.volume is not None else ""
    com = ", ".join(f"{x:.4g}" for x in p.center_of_mass)
    hull = " (convex hull)" if p.hull else ""
    line2 = f"\ncentre of mass ({com}) {u['length']}; red dot = centre of mass"
    open_note = f"; {holes} boundary edges in orange" if holes else ""
    return f"{head}{p.mode}{hull}: {vol}mass {p.mass:.6g} {u['mass']}{open_note}{line2}"
