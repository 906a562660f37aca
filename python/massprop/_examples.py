"""The example files shipped inside the package (``_examples/``): the meshes and the robot
that the README's quickstart uses, so that it runs from an installed wheel alone."""

from __future__ import annotations

import shutil
from pathlib import Path

#: Where the examples are, in the installed package.
_HERE = Path(__file__).resolve().parent / "_examples"


def _files() -> list[Path]:
    """Every shipped example file, relative to the examples folder, in name order."""
    return sorted(p.relative_to(_HERE) for p in _HERE.rglob("*") if p.is_file())


def example(name: str) -> Path:
    """The path of an example file shipped with massprop.

    Parameters
    ----------
    name : str
        The file's name in the examples folder: ``"rocker-arm.obj"`` (a closed solid,
        no unit), ``"suzanne.obj"`` (an open surface), ``"hammer.ply"`` (three parts in
        millimetres) or ``"urdf_tutorial/urdf/07-physics.urdf"`` (a robot with COLLADA
        meshes); ``massprop examples`` lists them.

    Returns
    -------
    pathlib.Path
        The file, inside the installed package (read it; copy it before changing it).

    Raises
    ------
    FileNotFoundError
        For a name that is not one of them; the message lists those that are.

    Examples
    --------
    >>> import massprop
    >>> round(massprop.mass_properties(massprop.example("hammer.ply"), unit="mm").volume, 12)
    5.5e-06
    """
    names = [p.as_posix() for p in _files()]
    if name not in names:
        raise FileNotFoundError(
            f"{name!r} is not an example shipped with massprop (they are: {', '.join(names)})"
        )
    return _HERE / name


def copy_examples(folder: str | Path) -> list[Path]:
    """Copies every example into ``folder`` (made if missing), keeping the robot's folder
    tree, and returns the files written. Refuses (``FileExistsError``, naming them) when a
    file of the same name is already there, before writing any."""
    dest = Path(folder)
    there = [f for f in _files() if (dest / f).exists()]
    if there:
        raise FileExistsError(
            f"{dest}: already holds {', '.join(p.as_posix() for p in there)}; "
            "give another folder or remove them"
        )
    written = []
    for f in _files():
        (dest / f).parent.mkdir(parents=True, exist_ok=True)
        written.append(Path(shutil.copyfile(_HERE / f, dest / f)))
    return written
