"""The core's keywords for a request given as :func:`massprop.mass_properties`' options:
the options as given, with what the mesh itself declares (its unit, its storage, its
named parts). Every rule about them (a mass with a density, ``default=`` without a
density per part, a unit's name) is the core's (``massprop::record::request``), checked
once for the API, the command line, the batch workers and the JavaScript package."""

from __future__ import annotations

from typing import Any, Union

Density = Union[float, str]


def request_of(mesh: Any, **options: Any) -> dict[str, Any]:
    """The core's keywords for :func:`mass_properties`' ``options`` on ``mesh`` (None: a
    request checked before any mesh is read, or a path the core reads itself)."""
    file_options = getattr(mesh, "with_file_options", None)
    if file_options is not None:
        options = file_options(options)  # a STEP file's materials and B-rep moments
    return {
        **options,
        "declared_unit": getattr(mesh, "unit", None),
        "declared_storage": getattr(mesh, "storage", None),
        "mesh_parts": list(getattr(mesh, "parts", None) or []) or None,
    }
