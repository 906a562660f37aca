"""Pictures and the HTML report, judged by their pixels: the centre-of-mass marker lands at
the projected centre of mass, the axis arrows point along the principal axes, and the
report's 3D view draws in headless Chromium without console errors."""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from conftest import MESHES, box

import massprop
from massprop._pictures.picture import AXIS_COLORS, COM_COLOR

pytestmark = pytest.mark.integration

pytest.importorskip("matplotlib")


def iso_pixels(points, fit_points, width, height, margin=0.12):
    """The documented isometric view, computed here: (1, 1, 1) towards the viewer, +z up,
    the projected bounding box centred with a 12 % margin."""
    toward = np.ones(3) / math.sqrt(3)
    right = np.cross([0, 0, 1.0], toward)
    right /= np.linalg.norm(right)
    up = np.cross(toward, right)
    q = np.asarray(fit_points) @ np.vstack([right, up]).T
    lo, hi = q.min(0), q.max(0)
    s = (1 - 2 * margin) * min(width / (hi - lo)[0], height / (hi - lo)[1])
    c = (lo + hi) / 2
    p = (np.asarray(points) @ np.vstack([right, up]).T - c) * s
    return np.column_stack([width / 2 + p[:, 0], height / 2 - p[:, 1]])


def pixels_of(image, color, tol=0.12):
    rgb = image.astype(float) / 255
    ys, xs = np.nonzero(np.all(np.abs(rgb - np.asarray(color)) < tol, axis=-1))
    return np.column_stack([xs + 0.5, ys + 0.5])


def torus(R=2.0, r=0.6, nu=64, nv=32, center=(3.0, -1.0, 2.0)):
    u, v = np.meshgrid(
        np.linspace(0, 2 * np.pi, nu, endpoint=False),
        np.linspace(0, 2 * np.pi, nv, endpoint=False),
        indexing="ij",
    )
    pts = np.stack(
        [(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1
    )
    idx = np.arange(nu * nv).reshape(nu, nv)
    a, b = idx, np.roll(idx, -1, 0)
    c, d = np.roll(idx, -1, 1), np.roll(np.roll(idx, -1, 0), -1, 1)
    f = np.concatenate(
        [np.stack([a, b, d], -1).reshape(-1, 3), np.stack([a, d, c], -1).reshape(-1, 3)]
    )
    return pts.reshape(-1, 3) + np.asarray(center), f


def direction_of(pix, origin):
    d = pix - origin
    d = d[np.hypot(*d.T) > 6]  # away from the marker
    w = d / np.hypot(*d.T)[:, None]
    m = w.mean(axis=0)
    return m / np.linalg.norm(m)


@pytest.mark.parametrize("size", [(900, 700), (640, 640)])
def test_box_marker_and_arrows_land_where_the_numbers_say(size):
    v, f = box((3.0, 2.0, 1.0), (5.0, -2.0, 1.0))
    pic = massprop.view((v, f), shape="none", size=size)
    img = pic.image
    assert img.shape == (size[1], size[0], 3)
    assert (img < 250).any(axis=-1).mean() > 0.05  # not blank
    w, h = size[0], size[1] - 56
    # the picture fits the mesh and the arrow tips: 1.5 radii of gyration along x, y, z,
    # r² = (b² + c²) / 12 for a box
    r = np.sqrt(np.array([2.0**2 + 1.0**2, 3.0**2 + 1.0**2, 3.0**2 + 2.0**2]) / 12)
    tips = np.array([5.0, -2.0, 1.0]) + 1.5 * np.diag(r)
    fit = np.vstack([v, tips])
    expect = iso_pixels([[5.0, -2.0, 1.0]], fit, w, h)[0]
    red = pixels_of(img, COM_COLOR)
    assert len(red) > 20
    np.testing.assert_allclose(red.mean(axis=0), expect, atol=1.5)
    # moments ascending: x (3 long... smallest Ixx = 5m/12), then y, then z
    for k, axis in enumerate(np.eye(3)):
        tip = iso_pixels([[5.0, -2.0, 1.0] + axis], fit, w, h)[0]
        want = (tip - expect) / np.linalg.norm(tip - expect)
        got = direction_of(pixels_of(img, AXIS_COLORS[k]), expect)
        assert np.degrees(np.arccos(np.clip(got @ want, -1, 1))) < 4, k


def test_with_a_unit_the_overlays_stay_on_the_mesh():
    # results in metres, the mesh in millimetres: the marker is drawn at the mesh's own
    # coordinates (it was drawn 1000x too close to the origin)
    v, f = box((3.0, 2.0, 1.0), (5.0, -2.0, 1.0))
    p = massprop.mass_properties((v, f), unit="mm")
    np.testing.assert_allclose(p.center_of_mass, [0.005, -0.002, 0.001], rtol=1e-12)
    pic = massprop.view((v, f), p, shape="box", size=(900, 700))
    w, h = 900, 700 - 56
    r = np.sqrt(np.array([2.0**2 + 1.0**2, 3.0**2 + 1.0**2, 3.0**2 + 2.0**2]) / 12)
    fit = np.vstack([v, np.array([5.0, -2.0, 1.0]) + 1.5 * np.diag(r)])
    expect = iso_pixels([[5.0, -2.0, 1.0]], fit, w, h)[0]
    np.testing.assert_allclose(pixels_of(pic.image, COM_COLOR).mean(axis=0), expect, atol=1.5)
    from massprop._pictures.picture import _primitive_segments

    corners = np.vstack(_primitive_segments(p, "box"))
    np.testing.assert_allclose(corners.min(axis=0), v.min(axis=0), atol=1e-9)


def test_an_off_centre_torus_shows_its_axis_and_centre():
    v, f = torus()
    p = massprop.mass_properties((v, f))
    pic = p.plot((v, f), shape="ellipsoid")
    w, h = 900, 700 - 56
    from massprop._pictures.picture import arrow_tips

    fit = np.vstack([v, arrow_tips(p)])
    expect = iso_pixels([[3.0, -1.0, 2.0]], fit, w, h)[0]
    red = pixels_of(pic.image, COM_COLOR)
    np.testing.assert_allclose(red.mean(axis=0), expect, atol=1.5)
    # the largest moment is about the torus's own axis, +z
    tip = iso_pixels([[3.0, -1.0, 3.0]], fit, w, h)[0]
    want = (tip - expect) / np.linalg.norm(tip - expect)
    got = direction_of(pixels_of(pic.image, AXIS_COLORS[2]), expect)
    assert got @ want > math.cos(math.radians(4))


def test_three_views_and_an_open_mesh(tmp_path):
    out = tmp_path / "rocker.png"
    pic = massprop.view(
        massprop.load(MESHES / "rocker-arm.obj"), views="three", out=out, shape="box"
    )
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.view for p in pic.panels] == ["iso", "p1", "p2", "p3"]
    # looking along principal axis k, that axis is seen end on: no arrow for it
    for k, panel in enumerate(pic.panels[1:]):
        assert panel.axis_tips_px[k] is None and panel.com_px is not None
    bunny = massprop.view(massprop.load(MESHES / "stanford-bunny.obj"))
    assert bunny.properties is None and bunny.boundary_edges == 223
    assert len(pixels_of(bunny.image, (1.0, 0.55, 0.0), tol=0.1)) > 50  # holes in orange


def test_view_command(tmp_path):
    out = tmp_path / "v.png"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "massprop",
            "view",
            str(MESHES / "cow.obj"),
            "-o",
            str(out),
            "--size",
            "400x300",
            "--views",
            "three",
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert out.exists() and "400x300 picture" in r.stdout
    bad = subprocess.run(
        [sys.executable, "-m", "massprop", "view", "x.stl", "-o", str(out), "--size", "big"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "WIDTHxHEIGHT" in bad.stderr


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    pytest.skip("no Chromium (make test installs Debian's chromium when it can)")


@pytest.mark.parametrize("name", ["rocker-arm", "stanford-bunny"])
def test_report_opens_in_headless_chromium(tmp_path, name):
    out = tmp_path / f"{name}.html"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "massprop",
            "report",
            str(MESHES / f"{name}.obj"),
            "-o",
            str(out),
            "--close-holes",
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    for fetch in ('src="http', "src='http", 'href="http', "url(http", "import("):
        assert fetch not in text, fetch  # nothing is fetched: it opens offline
    assert "<script src" not in text and "<link " not in text  # self-contained
    browser = [
        chromium(),
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-unsafe-swiftshader",
        "--use-angle=swiftshader",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=8000",
        f"--user-data-dir={tmp_path / 'profile'}",
    ]
    dom = subprocess.run(
        [*browser, "--dump-dom", out.as_uri()], capture_output=True, text=True, timeout=120
    )
    console = [line for line in dom.stderr.splitlines() if "CONSOLE" in line]
    assert not [c for c in console if "Uncaught" in c or ":ERROR:CONSOLE" in c], console
    body = re.search(r"<body[^>]*>", dom.stdout).group(0)
    ink = int(re.search(r'data-ink="(\d+)"', body).group(1))
    assert ink > 0.05 * 560 * 560, body  # the 3D view drew the mesh
    p = massprop.mass_properties(massprop.load(MESHES / f"{name}.obj"), close_holes=True)
    # the volume is shown, as the command line's table writes it (6 significant digits,
    # in mesh units: 0.000755198 for the bunny)
    row = next(r for r in massprop._core.readable(p)["lines"] if r.get("label") == "volume")
    shown = row["figures"][0].strip()
    assert abs(float(shown) - p.volume) <= 5e-6 * p.volume, shown
    assert f'<th>volume</th><td class="num">{shown}</td>' in dom.stdout
    shot = tmp_path / "shot.png"
    subprocess.run(
        [*browser, f"--screenshot={shot}", "--window-size=1500,1100", out.as_uri()],
        capture_output=True,
        timeout=120,
    )
    import matplotlib.image

    img = matplotlib.image.imread(shot)[..., :3]
    assert (img < 0.95).any(axis=-1).mean() > 0.05
    # what a person sees of the 3D view alone (the rest hidden): the mesh's own colour,
    # shaded (0.62, 0.70, 0.80) × light, through the overlay canvas above it
    alone = tmp_path / "alone.html"
    hide = "<style>body > :not(.row), .row > div:first-child, p { display: none }</style>"
    alone.write_text(text.replace("</head>", hide + "</head>"))
    view_shot = tmp_path / "view.png"
    subprocess.run(
        [*browser, f"--screenshot={view_shot}", "--window-size=700,700", alone.as_uri()],
        capture_output=True,
        timeout=120,
    )
    px = matplotlib.image.imread(view_shot)[..., :3].reshape(-1, 3)
    r, g, b = px[:, 0], px[:, 1], px[:, 2]
    # the mesh colour: blue-grey with r < g < b in the shader's ratios, not white
    lit = (b > 0.1) & (b < 0.95)
    rb = np.divide(r, b, out=np.zeros_like(r), where=lit)
    gb = np.divide(g, b, out=np.zeros_like(g), where=lit)
    mesh = lit & (np.abs(rb - 0.62 / 0.80) < 0.05) & (np.abs(gb - 0.70 / 0.80) < 0.05)
    assert mesh.mean() > 0.05, mesh.mean()


def test_long_thin_triangles_are_filled_by_their_pixels():
    from massprop._pictures.render import Camera, rasterize

    # one sliver across the whole picture, 2 pixels wide at its base
    v = np.array([[0.0, 0.0, 0.0], [100.0, 1.0, 0.0], [0.0, 3.0, 0.0]])
    f = np.array([[0, 1, 2]])
    cam = Camera(np.eye(3), np.array([50.0, 1.5, 0.0]), 8.0, 900, 120)
    img, depth = rasterize(v, f, cam)
    covered = np.isfinite(depth).sum()
    # the sliver's area in pixels: ½ · 100 · 3 · 8² = 9600; pixel centres inside it
    # count that to within its perimeter
    assert abs(covered - 9600) < 2 * (100 + 3) * 8
    assert np.isfinite(depth[60, 60]) and not np.isfinite(depth[5, 5])
