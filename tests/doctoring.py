"""What the doctor's tests share: the vendored robots, running the command and
reading its JSON, and planting a fault in a model (the fixtures r2d2 and omx are in
conftest.py)."""

from __future__ import annotations

import contextlib
import json
import logging
import xml.etree.ElementTree as ET
from pathlib import Path

from massprop._robot.cause import CAUSES
from massprop.cli import main

ROBOTS = Path(__file__).resolve().parent.parent / "data" / "robots"
R2D2 = ROBOTS / "urdf_tutorial"
OMX = ROBOTS / "open_manipulator_x"
SDF = ROBOTS / "sdformat"


def doctor(capsys, *args):
    """The doctor's JSON report and exit code, run in-process."""
    code = main(["doctor", *map(str, args), "--format", "json"])
    out = capsys.readouterr()
    return json.loads(out.out), code, out.err


def links(report):
    return {r["link"]: r for r in report["links"]}


def flagged(report):
    return {r["link"] for r in report["links"] if not (r["valid"] and r["consistent"])}


def causes(report, name):
    found = {c["cause"] for c in links(report)[name]["causes"]}
    assert found <= set(CAUSES), found  # only the documented IDs
    return found


def edit(path: Path, link: str, change, tag="link") -> Path:
    """A copy of the model with ``change(element)`` applied to one link's element."""
    tree = ET.parse(path)
    target = next(e for e in tree.getroot().iter(tag) if e.get("name") == link)
    change(target)
    out = path.with_name(f"planted-{link}-{path.name}")
    tree.write(out)
    return out


def urdf_six(e):
    i = e.find("inertial/inertia")
    return i, [float(i.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]


def set_six(i, six):
    for k, v in zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), six, strict=True):
        i.set(k, repr(float(v)))


def scaled(mass=1.0, tensor=1.0):
    """A plant: the link's mass and inertia multiplied by these factors."""

    def change(e):
        m = e.find("inertial/mass")
        m.set("value", repr(float(m.get("value")) * mass))
        i, six = urdf_six(e)
        set_six(i, [x * tensor for x in six])

    return change


def rewritten(order, signs=(1, 1, 1, 1, 1, 1)):
    """A plant: the six numbers (ixx ixy ixz iyy iyz izz) rewritten as
    ``signs[k] * six[order[k]]``."""

    def change(e):
        i, six = urdf_six(e)
        set_six(i, [s * six[k] for k, s in zip(order, signs, strict=True)])

    return change


def one_link_urdf(path, mass, six, inertial=True):
    """A URDF with one moving link ``l`` (a revolute joint to the base)."""
    values = " ".join(
        f'{k}="{v!r}"' for k, v in zip(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"), six, strict=True)
    )
    ine = f'<inertial><mass value="{mass!r}"/><inertia {values}/></inertial>' if inertial else ""
    path.write_text(
        '<robot name="r"><link name="base"/><joint name="j" type="revolute">'
        '<parent link="base"/><child link="l"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        f'<link name="l">{ine}<collision><geometry><box size="0.1 0.2 0.3"/></geometry>'
        "</collision></link></robot>"
    )
    return path


@contextlib.contextmanager
def drake_warnings():
    """The messages Drake logs meanwhile."""
    records: list[str] = []

    class Keep(logging.Handler):
        def emit(self, record):
            records.append(record.getMessage())

    handler = Keep()
    logging.getLogger("drake").addHandler(handler)
    try:
        yield records
    finally:
        logging.getLogger("drake").removeHandler(handler)
