"""STEP files (ISO 10303-21: AP203, AP214, AP242) through OpenCASCADE, the optional
``step`` extra: the assembly tree's solids become a mesh with a part per solid, and each
solid's B-rep mass properties stand beside the mesh's (``docs/step.md``)."""

from __future__ import annotations

import os
import stat
from typing import Any

#: the extensions read as STEP
EXTENSIONS = (".step", ".stp")

#: the tessellation's default linear deflection, a fraction of each solid's size (the
#: diagonal of its bounding box), and its angular deflection (rad)
DEFLECTION = 1e-4
ANGULAR = 0.1
#: where the volume, area, centre of mass and inertia come from
SOURCES = ("brep", "mesh")

#: how this process reads STEP files where a path is all it is given (``load``, the
#: commands): ``read_step``'s keywords, set by ``--from`` and ``--deflection``
_OPTIONS: dict[str, Any] = {}


def read_options() -> dict[str, Any]:
    """``read_step``'s keywords for a STEP file given by its path alone."""
    return dict(_OPTIONS)


def set_read_options(**options: Any) -> None:
    """Sets them (None: the default) for the rest of the process."""
    _OPTIONS.clear()
    _OPTIONS.update({k: v for k, v in options.items() if v is not None})


def is_step(path: object) -> bool:
    """Whether ``path`` (a str or os.PathLike) names a STEP file by its extension, or
    by its first bytes (``ISO-10303-21;``) when it has another."""
    if not isinstance(path, (str, os.PathLike)):
        return False
    name = os.fspath(path)
    if name == "-":
        return False
    if name.lower().endswith(EXTENSIONS):
        return True
    try:
        if not stat.S_ISREG(os.stat(name).st_mode):
            return False  # a pipe or a device: never opened to be sniffed
        with open(name, "rb") as fh:
            return fh.read(32).lstrip().startswith(b"ISO-10303-21")
    except OSError:
        return False
