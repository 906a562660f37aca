"""Where a model's mesh files are: ``package://NAME/rel`` (ROS), ``model://NAME/rel``
(Gazebo), ``file://abs`` and paths relative to the model file (or MJCF's ``meshdir``)."""

from __future__ import annotations

import os

from .._core import MassPropError

#: environment variables whose folders hold Gazebo models (``model://NAME``)
_MODEL_PATHS = ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "SDF_PATH", "GAZEBO_MODEL_PATH")


def resolve(uri: str, base: str, packages: dict[str, str]) -> str:
    """The path of a mesh referenced as ``uri`` from a file in folder ``base``."""
    for scheme in ("package://", "model://"):
        if uri.startswith(scheme):
            name, _, rel = uri[len(scheme) :].partition("/")
            return os.path.join(_package(name, scheme, uri, base, packages), rel)
    if uri.startswith("file://"):
        return uri[len("file://") :]
    if "://" in uri:
        raise MassPropError(
            f"mesh '{uri}': only package://, model://, file:// URIs and paths are read"
        )
    return os.path.join(base, uri)


def _package(name: str, scheme: str, uri: str, base: str, packages: dict[str, str]) -> str:
    if name in packages:
        return packages[name]
    if name == "":
        # ROS's resource_retriever refuses `package:///rel`: the package name is empty
        rel = uri[len(scheme) :].lstrip("/")
        raise MassPropError(
            f"mesh '{uri}': a malformed URI: {scheme}NAME/path names its package first, and this one's name is empty (did you mean '{scheme}{rel}'?)"
        )
    if scheme == "model://":
        for var in _MODEL_PATHS:
            for folder in os.environ.get(var, "").split(os.pathsep):
                if folder and os.path.isdir(os.path.join(folder, name)):
                    return os.path.join(folder, name)
    # a package is often the folder the model sits in, or one above it
    for up in (base, os.path.dirname(base), os.path.dirname(os.path.dirname(base))):
        if os.path.basename(up) == name:
            return up
    raise MassPropError(
        f"mesh '{uri}' is in package '{name}': say where it is with --package-path {name}=DIR"
    )
