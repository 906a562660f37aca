"""massprop: exact mass properties and 3D moments of any order of solids given as
triangle meshes.

>>> import massprop
>>> props = massprop.mass_properties(massprop.load("part.stl"), density=7850.0)  # doctest: +SKIP

Conventions are in ``docs/conventions.md``: ``I = ∫ (|r|² E − r rᵀ) dm`` about the centre
of mass in the mesh axes (``Ixy = −∫ x y dm``), principal moments ascending, principal
axes the columns of a proper rotation.
"""

import os
from typing import Any


def _public_names() -> dict[str, str]:
    """{name: its module} as ``__init__.pyi`` lists them (``from .M import N as N``, one a
    line): the names are written once, there."""
    stub = os.path.join(os.path.dirname(__file__), "__init__.pyi")
    with open(stub, encoding="utf-8") as f:
        lines = f.read().splitlines()
    where = {}
    for line in lines:
        if line.startswith("from .") and " import " in line:
            module, _, names = line[len("from .") :].partition(" import ")
            where[names.split(" as ")[0].strip()] = module
    return where


# Each name is imported from its module when first used (PEP 562), so that a command
# that only prints numbers starts without numpy (``python -X importtime -m massprop``).
_WHERE = _public_names()
__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    import importlib
    import importlib.util

    where = _WHERE.get(name)
    if where is not None:
        value = getattr(importlib.import_module(f".{where}", __name__), name)
    elif importlib.util.find_spec(f"{__name__}.{name}") is not None:
        value = importlib.import_module(f".{name}", __name__)  # a submodule, as before
    else:
        raise AttributeError(f"module 'massprop' has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
