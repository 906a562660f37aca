"""Many parts, many of them copies of one mesh at one place (bolts, bricks, a part pasted
twice): the right answer, one short overlap warning, in seconds and bounded memory.

n closed, outward copies of one solid at one place are a closed cycle whose integral is
n times the solid's. The values are the unit tetrahedron's closed forms (corners 0, e1,
e2, e3): volume 1/6, centre (1/4, 1/4, 1/4), central inertia 1/80 on the diagonal and
+1/480 off it (−∫xy dV). Each file runs in a process of its own, capped at 1 GiB and
10 s, that reports its own peak memory (conftest.props_capped)."""

from __future__ import annotations

import base64
import json
import struct
import zipfile

import numpy as np
import pytest
from conftest import ROOT, box, props_capped

import massprop

# the tetrahedron's corners and outward faces
CORNERS = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
PEAK_MIB = 256


def copies_obj(path, n: int, shift: float = 0.0) -> None:
    """n tetrahedra as OBJ objects, the k-th moved by k·shift along x."""
    lines = []
    for k in range(n):
        lines.append(f"o t{k}")
        lines += [f"v {x + k * shift!r} {y!r} {z!r}" for x, y, z in CORNERS]
        lines += ["f " + " ".join(str(4 * k + i + 1) for i in f) for f in FACES]
    path.write_text("\n".join(lines) + "\n")


def copies_gltf(
    path, primitives: int = 1, nodes: int = 1, spacing: float = 2.0, materials: int = 0
) -> None:
    """One tetrahedron mesh with ``primitives`` primitives (all the same accessors, one
    place), used by ``nodes`` nodes ``spacing`` apart along x; with ``materials``, the
    primitives take them in turn."""
    positions = struct.pack("<12f", *(c for p in CORNERS for c in p))
    indices = struct.pack("<12H", *(i for f in FACES for i in f))
    data = positions + indices
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    gltf = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 24},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"},
        ],
        "meshes": [
            {
                "primitives": [
                    {"attributes": {"POSITION": 0}, "indices": 1}
                    | ({"material": j % materials} if materials else {})
                    for j in range(primitives)
                ]
            }
        ],
        "materials": [{"name": f"m{k}"} for k in range(materials)],
        "nodes": [{"mesh": 0, "translation": [spacing * i, 0.0, 0.0]} for i in range(nodes)],
        "scenes": [{"nodes": list(range(nodes))}],
        "scene": 0,
    }
    path.write_text(json.dumps(gltf, separators=(",", ":")))


def run(path, *flags):
    code, out, err, peak = props_capped(str(path), "--format", "json", *flags)
    assert code == 0, err[-1000:]
    assert peak < PEAK_MIB, f"{path.name}: peak {peak:.0f} MiB"
    return json.loads(out)


def assert_tetrahedra(p: dict, n: int, centre=(0.25, 0.25, 0.25)) -> None:
    assert p["volume"] == pytest.approx(n / 6, rel=1e-14)
    np.testing.assert_allclose(p["center_of_mass"], centre, rtol=1e-14)


def overlap_warnings(p: dict) -> list[str]:
    return [w for w in p["warnings"] if "overlap" in w]


@pytest.mark.parametrize("n", [2, 3, 10, 100, 3000])
def test_coincident_copies_count_each_copy_and_say_so_once(tmp_path, n):
    f = tmp_path / f"copies{n}.obj"
    copies_obj(f, n)
    p = run(f)
    assert_tetrahedra(p, n)
    want = np.full((3, 3), n / 480)
    np.fill_diagonal(want, n / 80)
    np.testing.assert_allclose(p["inertia"], want, rtol=1e-13)
    (w,) = overlap_warnings(p)
    if n == 2:
        assert w.startswith("component 0 and component 1 overlap: the volume they share")
    else:
        # each copy overlaps the first entirely
        assert w.startswith(f"{n - 1} pairs of parts overlap, among {n} parts (component 0 and ")
    assert len(w) < 300


def test_copies_shifted_a_little_are_one_warning_with_the_count(tmp_path):
    f = tmp_path / "shifted.obj"
    copies_obj(f, 50, shift=0.01)
    p = run(f)
    assert_tetrahedra(p, 50, centre=(0.25 + 0.01 * 49 / 2, 0.25, 0.25))
    (w,) = overlap_warnings(p)
    assert w.startswith(
        "1225 pairs of parts overlap, among 50 parts (component 0 and component 1, "
    )
    assert w.count(" and component ") == 3 and "and 1222 more pairs" in w


@pytest.mark.parametrize("n", [1000, 20_000])
def test_a_gltf_mesh_of_many_coincident_primitives(tmp_path, n):
    f = tmp_path / f"primitives{n}.gltf"
    copies_gltf(f, primitives=n)
    p = run(f)
    assert_tetrahedra(p, n)
    (w,) = overlap_warnings(p)
    assert w.startswith(f"{n - 1} pairs of parts overlap, among {n} parts")


def test_per_part_names_the_overlaps_inside_a_part(tmp_path):
    # the primitives of one node are one part: the overlap is inside it, and both the
    # part and the whole say so
    f = tmp_path / "primitives.gltf"
    copies_gltf(f, primitives=100)
    p = run(f, "--per-part")
    assert_tetrahedra(p, 100)
    (part,) = p["parts"]
    (w,) = overlap_warnings(part)
    assert w.startswith("99 pairs of parts overlap, among 100 parts (component 0 and component 1")
    (w,) = overlap_warnings(p)
    assert w.startswith(
        "99 pairs of parts overlap, among 100 parts (part 'node 0' component 0 and part "
        "'node 0' component 1, "
    )


@pytest.mark.parametrize("n", [20_000, 200_000])
def test_many_instances_side_by_side_do_not_overlap(tmp_path, n):
    # one mesh integrated once and carried to each node: memory follows the nodes
    f = tmp_path / "instances.gltf"
    copies_gltf(f, nodes=n)
    p = run(f)
    assert_tetrahedra(p, n, centre=(0.25 + 2.0 * (n - 1) / 2, 0.25, 0.25))
    assert not overlap_warnings(p)


def test_many_parts_split_by_material_in_linear_time(tmp_path):
    # 20 000 nodes whose two primitives have two materials: 40 000 parts named
    # 'node k [m0]' and 'node k [m1]' (the grouping by name was quadratic in the parts)
    n = 20_000
    f = tmp_path / "materials.gltf"
    copies_gltf(f, primitives=2, nodes=n, materials=2)
    p = run(f)
    assert_tetrahedra(p, 2 * n, centre=(0.25 + 2.0 * (n - 1) / 2, 0.25, 0.25))
    # the two primitives of a node coincide: each node's pair overlaps, nothing else
    (w,) = overlap_warnings(p)
    assert w.startswith(f"{n} pairs of parts overlap, among {2 * n} parts (component 0 and ")
    names = [q.name for q in massprop.load(f).parts]
    assert len(names) == 2 * n and names[:3] == ["node 0 [m0]", "node 0 [m1]", "node 1 [m0]"]


def test_an_obj_of_100_000_objects_reads_in_linear_time(tmp_path):
    # each `o` line looked its name up in a list of the names before: quadratic in the
    # parts (100 000 objects took 16 s to read, past the 10 s cap)
    n = 100_000
    f = tmp_path / "objects.obj"
    copies_obj(f, n, shift=2.0)
    p = run(f)
    assert_tetrahedra(p, n, centre=(0.25 + 2.0 * (n - 1) / 2, 0.25, 0.25))
    assert not overlap_warnings(p)


# A box of three different sides, off its own centre, placed by every kind of map:
# rotations (x, y, z, w quaternions, normalised by the reader), non-uniform scales,
# mirrors. The shifts stay of the size of the box: an expanded vertex is rounded where it
# is placed, a part at distance d by d·2⁻⁵³.
MAPS = [
    ((0, 0, 0, 1), (1, 1, 1), (0, 0, 0)),
    ((0, 0, 0, 1), (1, 1, 1), (2, 0, 0)),
    ((0.3, -0.2, 0.1, 0.9), (1, 1, 1), (0, 2.5, 0.75)),
    ((0, 0, 0, 1), (2, 0.5, 3), (-3, 0, 2)),
    ((0.1, 0.6, -0.3, 0.7), (1.5, 0.25, 1), (1, -3, 0.5)),
    ((0, 0, 0, 1), (-1, 1, 1), (0, 0, -3)),
    ((0.5, 0.5, 0.6, 0.2), (-2, 1, 0.5), (3, 3, 3)),
]


def boxes_gltf(path, shared: bool) -> None:
    """The box placed by one node per map of MAPS: every node using one mesh (shared), or
    each its own copy of it (the same scene, nothing reused)."""
    v, f = box(size=(1.0, 2.0, 0.5), center=(0.25, -0.5, 0.75))
    data = struct.pack(f"<{v.size}f", *v.ravel()) + struct.pack(f"<{f.size}H", *f.ravel())
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    n = len(MAPS)
    gltf = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 4 * v.size},
            {"buffer": 0, "byteOffset": 4 * v.size, "byteLength": 2 * f.size},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(v), "type": "VEC3"},
            {"bufferView": 1, "componentType": 5123, "count": f.size, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}]
        * (1 if shared else n),
        "nodes": [
            {"mesh": 0 if shared else k, "rotation": r, "scale": s, "translation": t}
            for k, (r, s, t) in enumerate(MAPS)
        ],
        "scenes": [{"nodes": list(range(n))}],
        "scene": 0,
    }
    path.write_text(json.dumps(gltf))


def assert_same_body(a: dict, b: dict, rtol: float = 1e-15) -> None:
    """Two results of one body agree to rtol of each quantity's scale."""
    for key in ("volume", "area", "mass"):
        assert a[key] == pytest.approx(b[key], rel=rtol, abs=0), key
    far = max(1.0, *map(abs, b["center_of_mass"]))
    np.testing.assert_allclose(a["center_of_mass"], b["center_of_mass"], rtol=0, atol=rtol * far)
    scale = max(b["principal_moments"])
    np.testing.assert_allclose(a["inertia"], b["inertia"], rtol=0, atol=rtol * scale)
    np.testing.assert_allclose(
        a["principal_moments"], b["principal_moments"], rtol=0, atol=rtol * scale
    )


def test_a_mesh_placed_by_many_nodes_equals_the_same_scene_copied(tmp_path):
    # placed from one mesh integrated once, or each node's copy integrated face by face
    shared, copied = tmp_path / "shared.gltf", tmp_path / "copied.gltf"
    boxes_gltf(shared, shared=True)
    boxes_gltf(copied, shared=False)
    a, b = run(shared, "--per-part"), run(copied, "--per-part")
    # the copies' vertices are rounded where they are placed, up to 5 box sizes away
    # (half an ulp of 5 is 4.4e-16 of the box): the two agree to a few of those
    assert_same_body(a, b, rtol=4e-15)
    assert [p["name"] for p in a["parts"]] == [p["name"] for p in b["parts"]]
    for p, q in zip(a["parts"], b["parts"], strict=True):
        assert p["bounds"] == q["bounds"] and p["faces"] == q["faces"] == 12
        assert_same_body(p, q, rtol=4e-15)
    # the volumes are the box's times |det| of each map: 1 1 1 3 0.375 1 1, each map's
    # rotation a float's width from orthogonal
    assert a["volume"] == pytest.approx(8.375, rel=2e-15)
    # the boxes are apart, and both certify their numbers
    assert not a["warnings"] and not b["warnings"]
    assert 0 < a["volume_error_bound"] < 1e-13


def components_3mf(path, shared: bool) -> None:
    """One build item of three components placing the box (one object used thrice, or
    three copies of it), the third mirrored, in millimetres."""
    v, f = box(size=(1.0, 2.0, 0.5), center=(0.25, -0.5, 0.75))
    mesh = (
        "<mesh><vertices>"
        + "".join(f'<vertex x="{x!r}" y="{y!r}" z="{z!r}"/>' for x, y, z in v.tolist())
        + "</vertices><triangles>"
        + "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>' for a, b, c in f)
        + "</triangles></mesh>"
    )
    maps = ["1 0 0 0 1 0 0 0 1 0 0 0", "0 1 0 -1 0 0 0 0 1 3 0 0", "-1 0 0 0 2 0 0 0 1 0 5 0"]
    ids = [1, 1, 1] if shared else [1, 2, 3]
    objects = "".join(f'<object id="{i}" type="model">{mesh}</object>' for i in sorted(set(ids)))
    components = "".join(
        f'<component objectid="{i}" transform="{m}"/>' for i, m in zip(ids, maps, strict=True)
    )
    model = (
        '<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" '
        'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>'
        f'{objects}<object id="9" type="model" name="bracket"><components>{components}'
        '</components></object></resources><build><item objectid="9"/></build></model>'
    )
    with zipfile.ZipFile(path, "w") as z:
        z.writestr(
            "[Content_Types].xml",
            '<?xml version="1.0"?><Types xmlns="http://schemas.openxmlformats.org/'
            'package/2006/content-types"><Default Extension="model" ContentType='
            '"application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>',
        )
        z.writestr(
            "_rels/.rels",
            '<?xml version="1.0"?><Relationships xmlns="http://schemas.openxmlformats.org/'
            'package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="r0" '
            'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>'
            "</Relationships>",
        )
        z.writestr("3D/3dmodel.model", model)


def test_3mf_components_reusing_one_object_equal_the_same_build_copied(tmp_path):
    shared, copied = tmp_path / "shared.3mf", tmp_path / "copied.3mf"
    components_3mf(shared, shared=True)
    components_3mf(copied, shared=False)
    a, b = run(shared, "--per-part"), run(copied, "--per-part")
    assert_same_body(a, b)
    (p,) = a["parts"]
    (q,) = b["parts"]
    assert p["name"] == q["name"] == "bracket" and p["faces"] == 36
    assert_same_body(p, q)
    # 1 + 1 + 2 times the box's 1 mm³, in m³
    assert a["volume"] == pytest.approx(4e-9, rel=1e-15)


INSTANCES = ROOT / "data" / "instances"


@pytest.mark.parametrize(
    "name",
    [
        "SimpleInstancing.gltf",
        "02_shared_mesh.gltf",
        "multiple_cylinders.3mf",
        "WagonWithWheels.3mf",
    ],
)
def test_real_instanced_files_equal_their_expansion(name):
    # read by the core and integrated mesh by mesh, against massprop.load's flat arrays
    # (the file expanded) integrated face by face, with the same file's unit
    path = INSTANCES / name
    placed = run(path, "--per-part")
    mesh = massprop.load(path)
    flat = massprop.mass_properties(mesh, parts=True).to_dict()
    assert_same_body(placed, flat, rtol=1e-14)
    assert [p["name"] for p in placed["parts"]] == [q.name for q in mesh.parts]
    for p, q in zip(placed["parts"], flat["parts"], strict=True):
        assert p["faces"] == q["faces"] and p["bounds"] == q["bounds"]
        assert_same_body(p, q, rtol=1e-14)


def test_gpu_instancing_places_the_mesh_once_per_instance():
    # 125 unit cubes (the extension's instances), each scaled by 1 or 2 per axis: the
    # volume is the sum of the scales' products, read from the file's own accessors
    p = run(INSTANCES / "SimpleInstancing.gltf")
    gltf = json.loads((INSTANCES / "SimpleInstancing.gltf").read_text())
    scale = gltf["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"]
    view = gltf["bufferViews"][gltf["accessors"][scale]["bufferView"]]
    data = (INSTANCES / "SimpleInstancing_data.bin").read_bytes()
    start = view.get("byteOffset", 0) + gltf["accessors"][scale].get("byteOffset", 0)
    s = np.frombuffer(data, "<f4", 375, start).reshape(125, 3).astype(float)
    cube = 1.0  # the mesh spans 0 to 1 (its POSITION accessor's min and max)
    assert p["volume"] == pytest.approx(cube * np.prod(s, axis=1).sum(), rel=1e-14)
    assert p["mesh"]["faces"] == 125 * 12


def test_a_required_extension_massprop_does_not_read_is_refused_by_name(tmp_path):
    f = tmp_path / "draco.gltf"
    copies_gltf(f)
    gltf = json.loads(f.read_text())
    gltf["extensionsUsed"] = gltf["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    f.write_text(json.dumps(gltf))
    code, _, err, _ = props_capped(str(f))
    assert code == 1
    assert "requires the glTF extension KHR_draco_mesh_compression (Draco-compressed" in err
    # a material extension does not change the geometry: read
    gltf["extensionsUsed"] = gltf["extensionsRequired"] = ["KHR_materials_emissive_strength"]
    f.write_text(json.dumps(gltf))
    assert_tetrahedra(run(f), 1)


def test_per_part_gives_the_full_list_the_warning_summarises(tmp_path):
    # 50 tetrahedra 0.01 apart all overlap one another: 1225 pairs, each part lists the
    # 49 others; the warning names three pairs and counts the rest
    f = tmp_path / "shifted.obj"
    copies_obj(f, 50, shift=0.01)
    p = run(f, "--per-part")
    for k, part in enumerate(p["parts"]):
        assert part["overlaps"] == [j for j in range(50) if j != k]
    assert sum(len(q["overlaps"]) for q in p["parts"]) == 2 * 1225
    # three nodes placing one mesh at one place (integrated once): each copy overlaps
    # the first, as exact copies are compared through it; a fourth node apart overlaps none
    g = tmp_path / "nodes.gltf"
    copies_gltf(g, nodes=4, spacing=0.0)
    doc = json.loads(g.read_text())
    doc["nodes"][3]["translation"] = [5.0, 0.0, 0.0]
    g.write_text(json.dumps(doc))
    q = run(g, "--per-part")
    assert [x["overlaps"] for x in q["parts"]] == [[1, 2], [0], [0], []]
    (w,) = overlap_warnings(q)
    assert w.startswith("2 pairs of parts overlap, among 3 parts (part 'node 0' and part 'node 1'")
