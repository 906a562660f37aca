"""``massprop doctor A --against B``: one robot in two descriptions compared link by
link. A planted difference of each kind is found with its cause; the same robot written
as URDF and as MJCF agrees; a renaming is followed through a mapping file; real public
pairs (vendored, data/robots/pairs) show what hand ports and converters do."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from massprop.cli import main

pytestmark = pytest.mark.integration

PAIRS = Path(__file__).resolve().parent.parent / "data" / "robots" / "pairs"

#: (name, mass, com, ixx iyy izz ixy ixz iyz) of the two moving links
ARM = [
    ("upper", 2.0, (0.0, 0.0, 0.15), (0.02, 0.021, 0.004, 0.001, 0.0, 0.0005)),
    ("lower", 1.2, (0.01, 0.0, 0.1), (0.008, 0.0085, 0.0015, 0.0, 0.0002, 0.0)),
]


def urdf(links=ARM, extra=""):
    """A base, two links on revolute joints 0.3 m apart, in URDF."""
    out = ['<robot name="arm"><link name="base"/>']
    parent, z = "base", 0.0
    for name, m, c, (xx, yy, zz, xy, xz, yz) in links:
        out.append(
            f'<link name="{name}"><inertial><origin xyz="{c[0]} {c[1]} {c[2]}"/>'
            f'<mass value="{m}"/><inertia ixx="{xx}" iyy="{yy}" izz="{zz}" ixy="{xy}" '
            f'ixz="{xz}" iyz="{yz}"/></inertial></link>'
            f'<joint name="j_{name}" type="revolute"><parent link="{parent}"/>'
            f'<child link="{name}"/><origin xyz="0 0 {z}"/><axis xyz="0 1 0"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        )
        parent, z = name, 0.3
    return "".join(out) + extra + "</robot>"


def mjcf(links=ARM, body_extra=None, names=None):
    """The same arm in MJCF (fullinertia: ixx iyy izz ixy ixz iyz)."""
    body_extra = body_extra or {}
    names = names or {}
    inner = ""
    for i, (name, m, c, (xx, yy, zz, xy, xz, yz)) in reversed(
        list(enumerate(ARM if links is None else links))
    ):
        z = 0.0 if i == 0 else 0.3
        inertial = body_extra.get(
            name,
            f'<inertial pos="{c[0]} {c[1]} {c[2]}" mass="{m}" '
            f'fullinertia="{xx} {yy} {zz} {xy} {xz} {yz}"/>',
        )
        inner = (
            f'<body name="{names.get(name, name)}" pos="0 0 {z}"><joint axis="0 1 0"/>'
            f"{inertial}{inner}</body>"
        )
    return f"<mujoco><worldbody>{inner}</worldbody></mujoco>"


def against(capsys, tmp_path, a_text, b_text, *flags, a_name="a.urdf", b_name="b.xml"):
    a, b = tmp_path / a_name, tmp_path / b_name
    a.write_text(a_text)
    b.write_text(b_text)
    code = main(["doctor", str(a), "--against", str(b), "--format", "json", *map(str, flags)])
    out = capsys.readouterr()
    rep = json.loads(out.out)
    return rep, code, {p["a"]: p for p in rep["links"]}


def causes(pair):
    return [d["cause"] for d in pair["differences"]]


def test_the_same_arm_in_urdf_and_mjcf_agrees(capsys, tmp_path):
    rep, code, pairs = against(capsys, tmp_path, urdf(), mjcf())
    assert code == 0 and rep["same"], rep
    assert set(pairs) == {"upper", "lower"}
    # 'base' has no inertial in A and no body in B: listed, and it weighs nothing
    assert rep["only_in_a"] == {"base": None}
    assert rep["total_mass"] == [pytest.approx(3.2), pytest.approx(3.2)]


def planted(index, **change):
    links = [list(x) for x in ARM]
    for key, value in change.items():
        links[index][{"mass": 1, "com": 2, "tensor": 3}[key]] = value
    return [tuple(x) for x in links]


@pytest.mark.parametrize(
    "links, cause",
    [
        (planted(0, mass=2000.0, tensor=tuple(1000 * x for x in ARM[0][3])), "units"),
        (planted(0, mass=2.6), "mass_only"),
        (planted(0, mass=2.6, tensor=tuple(1.3 * x for x in ARM[0][3])), "same_shape_other_mass"),
        (planted(1, com=(0.01, 0.0, 0.13)), "center_of_mass"),
        (planted(1, tensor=(0.009, 0.0085, 0.0015, 0.0, 0.0002, 0.0)), "tensor"),
    ],
)
def test_a_planted_difference_is_found_with_its_cause(capsys, tmp_path, links, cause):
    rep, code, pairs = against(capsys, tmp_path, urdf(), mjcf(links))
    assert code == 1 and not rep["same"]
    changed = [p for p in pairs.values() if not p["same"]]
    assert len(changed) == 1 and causes(changed[0])[0] == cause, changed


def test_a_dropped_inertial_rotation_is_told_apart_from_another_tensor(capsys, tmp_path):
    # A's inertial frame is turned 30° about z; B (a converter that dropped the rpy)
    # writes the same diagonal in the link axes
    a = urdf().replace(
        '<origin xyz="0.0 0.0 0.15"/>', '<origin xyz="0.0 0.0 0.15" rpy="0 0 0.5235987755982988"/>'
    )
    a = a.replace('ixy="0.001"', 'ixy="0"').replace('iyz="0.0005"', 'iyz="0"')
    b = mjcf(
        body_extra={"upper": '<inertial pos="0 0 0.15" mass="2" diaginertia="0.02 0.021 0.004"/>'}
    )
    rep, code, pairs = against(capsys, tmp_path, a, b)
    assert code == 1
    assert causes(pairs["upper"]) == ["inertial_rotation"], pairs["upper"]


def test_a_default_density_is_named(capsys, tmp_path):
    # B weighs 'lower' from a box geom at MuJoCo's default 1000 kg/m³
    box = '<geom type="box" size="0.05 0.05 0.1" pos="0 0 0.1"/>'
    rep, code, pairs = against(capsys, tmp_path, urdf(), mjcf(body_extra={"lower": box}))
    assert code == 1
    assert "default_density" in causes(pairs["lower"]), pairs["lower"]
    assert pairs["lower"]["mass"][1] == pytest.approx(1000 * 0.1 * 0.1 * 0.2, rel=1e-12)


def test_links_fused_into_one_body_are_matched_as_merged(capsys, tmp_path):
    # A has a 0.3 kg tool on a fixed joint 0.3 m down 'lower'; B has it fused into 'lower'
    tool = (
        '<link name="tool"><inertial><origin xyz="0 0 0.02"/><mass value="0.3"/>'
        '<inertia ixx="1e-4" iyy="1e-4" izz="5e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>'
        '<joint name="j_tool" type="fixed"><parent link="lower"/><child link="tool"/>'
        '<origin xyz="0 0 0.3"/></joint>'
    )
    m1, c1, t1 = ARM[1][1], np.array(ARM[1][2]), ARM[1][3]
    i1 = np.array([[t1[0], t1[3], t1[4]], [t1[3], t1[1], t1[5]], [t1[4], t1[5], t1[2]]])
    m2, c2 = 0.3, np.array([0.0, 0.0, 0.32])
    i2 = np.diag([1e-4, 1e-4, 5e-5])
    m = m1 + m2
    c = (m1 * c1 + m2 * c2) / m

    def shift(i, mass, p):
        d = p - c
        return i + mass * (d @ d * np.eye(3) - np.outer(d, d))

    t = shift(i1, m1, c1) + shift(i2, m2, c2)
    six = [float(t[i, j]) for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))]
    pos = " ".join(repr(float(x)) for x in c)
    full = " ".join(repr(x) for x in six)
    fused = f'<inertial pos="{pos}" mass="{m!r}" fullinertia="{full}"/>'
    rep, code, pairs = against(
        capsys, tmp_path, urdf(extra=tool), mjcf(body_extra={"lower": fused})
    )
    assert pairs["lower"]["same"] and pairs["lower"]["merged"] == {"side": "A", "links": ["tool"]}
    assert code == 0, rep


def test_renamed_links_follow_a_mapping_file(capsys, tmp_path):
    b = mjcf(names={"upper": "link1", "lower": "link2"})
    rep, code, pairs = against(capsys, tmp_path, urdf(), b)
    assert code == 1 and not pairs and set(rep["only_in_b"]) == {"link1", "link2"}
    mapping = tmp_path / "map.txt"
    mapping.write_text("# A B\nupper link1\nlower link2\n")
    rep, code, pairs = against(capsys, tmp_path, urdf(), b, "--map", mapping)
    assert code == 0 and pairs["upper"]["b"] == "link1"
    mapping.write_text("upper nowhere\n")
    assert (
        main(
            [
                "doctor",
                str(tmp_path / "a.urdf"),
                "--against",
                str(tmp_path / "b.xml"),
                "--map",
                str(mapping),
            ]
        )
        == 1
    )
    assert "'nowhere'" in capsys.readouterr().err


def test_against_usage_errors(capsys, tmp_path):
    (tmp_path / "a.urdf").write_text(urdf())
    a = str(tmp_path / "a.urdf")
    assert main(["doctor", a, "--against", a, "--fix", str(tmp_path / "o.urdf")]) == 2
    assert main(["doctor", a, "--map", a]) == 2
    assert main(["doctor", a, "--against", str(tmp_path / "none.xml")]) == 1
    assert "none.xml" in capsys.readouterr().err


def real(capsys, folder, a, b, *flags):
    code = main(
        [
            "doctor",
            str(PAIRS / folder / a),
            "--against",
            str(PAIRS / folder / b),
            "--format",
            "json",
            *map(str, flags),
        ]
    )
    rep = json.loads(capsys.readouterr().out)
    return rep, code, {p["a"]: p for p in rep["links"]}


def test_unitree_a1_urdf_against_its_menagerie_mjcf(capsys):
    rep, code, pairs = real(capsys, "unitree_a1", "a1.urdf", "a1.xml")
    assert code == 1
    # the trunk: 6.0 kg in the URDF, 4.713 kg in the MJCF, the same six tensor numbers
    assert causes(pairs["trunk"]) == ["mass_only"]
    assert pairs["trunk"]["mass"] == [6.0, 4.713]
    # the MJCF fuses each foot (0.06 kg, fixed joint) into its calf: 0.166 + 0.06 = 0.226
    for leg in ("FR", "FL", "RR", "RL"):
        p = pairs[f"{leg}_calf"]
        assert p["same"] and p["merged"] == {"side": "A", "links": [f"{leg}_foot"]}
        assert p["mass"] == [pytest.approx(0.226), 0.226]
    # the totals differ by the trunk and the URDF-only IMU and base
    ta, tb = rep["total_mass"]
    assert ta - tb == pytest.approx(6.0 - 4.713 + 0.001 + 1e-6)
    assert rep["only_in_a"]["imu_link"] == 0.001


def test_anymal_c_urdf_against_its_menagerie_mjcf(capsys):
    rep, code, pairs = real(capsys, "anymal_c", "anymal.urdf", "anymal_c.xml")
    legs = [p for n, p in pairs.items() if n != "base"]
    # every leg body is the URDF's link with its drive and fixed frames merged in
    assert len(legs) == 12 and all(p["same"] and p["merged"]["side"] == "A" for p in legs)
    # the base: the URDF's base (no inertial) with its shells, cameras, drives... fused
    # weighs 26.37 kg, the MJCF's base 19.20 kg
    base = pairs["base"]
    assert not base["same"] and base["merged"]["side"] == "A"
    assert base["mass"][0] == pytest.approx(26.37317, abs=1e-5) and base["mass"][1] == 19.2035
    assert code == 1


def test_panda_urdf_against_its_menagerie_mjcf_with_the_renames(capsys):
    rep, code, pairs = real(
        capsys, "panda", "panda.urdf", "panda.xml", "--map", PAIRS / "panda" / "panda.map"
    )
    assert code == 0 and rep["same"] and len(pairs) == 12
    assert rep["total_mass"][0] == pytest.approx(rep["total_mass"][1], rel=1e-12)


def plant(tmp_path, body, edit):
    """The Menagerie Panda with one body's <inertial> edited; ``edit`` None: the body
    weighed by MuJoCo from one box geom at its default density instead (its <inertial>
    and its mesh geoms taken out)."""
    import re

    text = (PAIRS / "panda" / "panda.xml").read_text()
    at = text.index(f'<body name="{body}"')
    m = re.compile(r"<inertial[^>]*/>", re.S).search(text, at)
    if edit is None:
        end = text.index("<body", m.end())
        own = re.sub(r"<geom[^>]*/>", "", text[m.end() : end])
        new = '<geom type="box" size="0.05 0.05 0.1"/>' + own
        text = text[: m.start()] + new + text[end:]
    else:
        text = text[: m.start()] + edit(m.group(0)) + text[m.end() :]
    out = tmp_path / "planted.xml"
    out.write_text(text)
    return out


@pytest.mark.parametrize(
    "body, edit, cause",
    [
        ("link3", lambda e: _scale(e, mass=1000, inertia=1000), "units"),
        ("link4", lambda e: _scale(e, mass=1.5), "mass_only"),
        ("link5", lambda e: _scale(e, mass=1.5, inertia=1.5), "same_shape_other_mass"),
        (
            "link6",
            lambda e: e.replace("pos=", 'quat="0.9238795 0 0 0.3826834" pos='),
            "inertial_rotation",
        ),
        ("link2", lambda e: _move(e), "center_of_mass"),
        ("link1", None, "default_density"),
    ],
)
def test_a_difference_planted_in_a_real_pair_is_found(capsys, tmp_path, body, edit, cause):
    b = plant(tmp_path, body, edit)
    code = main(
        [
            "doctor",
            str(PAIRS / "panda" / "panda.urdf"),
            "--against",
            str(b),
            "--map",
            str(PAIRS / "panda" / "panda.map"),
            "--format",
            "json",
        ]
    )
    rep = json.loads(capsys.readouterr().out)
    changed = [p for p in rep["links"] if not p["same"]]
    assert code == 1 and len(changed) == 1 and changed[0]["b"] == body
    assert cause in causes(changed[0]), changed[0]


def _scale(element, mass=1.0, inertia=1.0):
    import re

    def times(m, k):
        return " ".join(repr(float(x) * k) for x in m.split())

    out = re.sub(r'mass="([^"]*)"', lambda m: f'mass="{times(m.group(1), mass)}"', element)
    return re.sub(
        r'fullinertia="([^"]*)"', lambda m: f'fullinertia="{times(m.group(1), inertia)}"', out
    )


def _move(element):
    import re

    def moved(m):
        x, y, z = (float(v) for v in m.group(1).split())
        return f'pos="{x + 0.02!r} {y!r} {z!r}"'

    return re.sub(r'pos="([^"]*)"', moved, element, count=1)


def test_mapping_mistakes_are_said(capsys, tmp_path):
    (tmp_path / "a.urdf").write_text(urdf())
    (tmp_path / "b.xml").write_text(mjcf())
    a, b = str(tmp_path / "a.urdf"), str(tmp_path / "b.xml")
    mapping = tmp_path / "map.txt"
    for text, said in (
        ("nosuch upper\n", "'nosuch', which A has no link called"),
        ("upper lower\nlower lower\n", "maps two links of A to 'lower'"),
    ):
        mapping.write_text(text)
        assert main(["doctor", a, "--against", b, "--map", str(mapping)]) == 1
        assert said in capsys.readouterr().err


def test_what_was_not_compared_is_exit_3_not_agreement(capsys, tmp_path):
    empty = tmp_path / "e.xml"
    empty.write_text("<mujoco><worldbody/></mujoco>")
    assert main(["doctor", str(empty), "--against", str(empty)]) == 3
    assert "not read" in capsys.readouterr().out


def test_a_massless_frame_below_does_not_stop_a_merge(capsys, tmp_path):
    tool = (
        '<link name="tool"><inertial><origin xyz="0 0 0"/><mass value="0.3"/>'
        '<inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>'
        '<joint name="j_tool" type="fixed"><parent link="lower"/><child link="tool"/></joint>'
        '<link name="tcp"/><joint name="j_tcp" type="fixed"><parent link="tool"/>'
        '<child link="tcp"/><origin xyz="0 0 0.1"/></joint>'
    )
    m1, c1, t1 = ARM[1][1], np.array(ARM[1][2]), ARM[1][3]
    m = m1 + 0.3
    c = m1 * c1 / m
    i1 = np.array([[t1[0], t1[3], t1[4]], [t1[3], t1[1], t1[5]], [t1[4], t1[5], t1[2]]])

    def shift(i, mass, p):
        d = p - c
        return i + mass * (d @ d * np.eye(3) - np.outer(d, d))

    t = shift(i1, m1, c1) + shift(np.eye(3) * 1e-4, 0.3, np.zeros(3))
    six = [float(t[i, j]) for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))]
    pos = " ".join(repr(float(x)) for x in c)
    fused = f'<inertial pos="{pos}" mass="{m!r}" fullinertia="{" ".join(map(repr, six))}"/>'
    rep, code, pairs = against(
        capsys, tmp_path, urdf(extra=tool), mjcf(body_extra={"lower": fused})
    )
    assert pairs["lower"]["same"] and pairs["lower"]["merged"]["links"] == ["tool", "tcp"]


def test_a_moved_centre_of_mass_is_not_called_a_unit_when_a_is_at_the_origin(capsys, tmp_path):
    # A's 'upper' centred on its origin; B's in grams (×1000 mass and tensor) and 0.3 m off
    at_origin = planted(0, com=(0.0, 0.0, 0.0))
    grams = planted(0, com=(0.3, 0.0, 0.0), mass=2000.0, tensor=tuple(1000 * x for x in ARM[0][3]))
    rep, code, pairs = against(capsys, tmp_path, urdf(at_origin), mjcf(grams))
    assert "units" not in causes(pairs["upper"]) and "center_of_mass" in causes(pairs["upper"])


def test_a_hull_against_the_mesh_is_named(capsys, tmp_path):
    # A (URDF) authors the OpenMANIPULATOR-X link2 mesh's exact inertial (a part that is
    # not convex); B (MJCF) lets MuJoCo weigh it with inertia="convex": its hull's
    import shutil

    import massprop

    stl = tmp_path / "link2.stl"
    shutil.copy(PAIRS.parent / "open_manipulator_x" / "assets" / "link2.stl", stl)
    p = massprop.mass_properties(massprop.load(stl), density=1000.0, unit="m")
    c, t = [float(x) for x in p.center_of_mass], np.asarray(p.inertia)
    six = dict(
        zip(
            ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"),
            (t[0, 0], t[0, 1], t[0, 2], t[1, 1], t[1, 2], t[2, 2]),
            strict=True,
        )
    )
    values = " ".join(f'{k}="{float(v)!r}"' for k, v in six.items())
    a = (
        '<robot name="r"><link name="base"/><link name="l"><inertial>'
        f'<origin xyz="{c[0]!r} {c[1]!r} {c[2]!r}"/><mass value="{p.mass!r}"/>'
        f'<inertia {values}/></inertial><collision><geometry><mesh filename="link2.stl"/>'
        "</geometry></collision></link>"
        '<joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>'
    )
    b = (
        '<mujoco><asset><mesh name="m" file="link2.stl" inertia="convex"/></asset><worldbody>'
        '<body name="l"><joint/><geom type="mesh" mesh="m"/></body></worldbody></mujoco>'
    )
    rep, code, pairs = against(capsys, tmp_path, a, b)
    assert code == 1 and causes(pairs["l"]) == ["hull_against_mesh"], pairs["l"]["differences"]
