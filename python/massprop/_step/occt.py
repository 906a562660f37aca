"""OpenCASCADE, as the ``step`` extra installs it (``cadquery-ocp-novtk``): imported
here only, on first use, with its console output kept off the caller's standard output
and error, and the file's length unit kept (no scaling on reading)."""

from __future__ import annotations

import contextlib
import os
import sys
import threading
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

from .._core import MassPropError, MeshFormatError

T = TypeVar("T")

#: the STEP unit names OpenCASCADE reports (``FileUnits``), with massprop's name and the
#: unit's size in metres
UNITS = {
    "METRE": ("m", 1.0),
    "MILLIMETRE": ("mm", 0.001),
    "CENTIMETRE": ("cm", 0.01),
    "MICROMETRE": ("um", 1e-6),
    "INCH": ("in", 0.0254),
    "FOOT": ("ft", 0.3048),
}


INSTALL = "pip install 'massprop[step]'"


def require(path: str) -> None:
    """Raises a :class:`MeshFormatError` naming the extra when OpenCASCADE is missing."""
    try:
        import OCP.STEPCAFControl  # noqa: F401
    except ImportError:
        raise MeshFormatError(
            f"{path}: STEP files are read by OpenCASCADE, which is not installed: "
            f"{INSTALL} (cadquery-ocp-novtk, about 400 MB)"
        ) from None


#: the unit every length is read in: the document's, set before each transfer, so that
#: OpenCASCADE's process-wide ``xstep.cascade.unit`` (anyone's to change) does not apply
READ_UNIT = "mm"

# descriptors 1 and 2 are the process's: one block of threads at a time redirects them
_QUIET = threading.Lock()


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """OpenCASCADE's messages (the transfer statistics, its warnings) written to the
    process's file descriptors 1 and 2 are dropped while the block runs. Threads take
    turns (the descriptors are shared), and both are restored whatever the block
    raises."""
    with _QUIET:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = [os.dup(1), os.dup(2)]
        try:
            null = os.open(os.devnull, os.O_WRONLY)
            try:
                os.dup2(null, 1)
                os.dup2(null, 2)
                yield
            finally:
                os.dup2(saved[0], 1)
                os.dup2(saved[1], 2)
                os.close(null)
        finally:
            for fd in saved:
                os.close(fd)


def guarded(path: str, what: str, fn: Callable[[], T]) -> T:
    """``fn()``, with an OpenCASCADE exception (``Standard_Failure`` and the like) as a
    :class:`MeshFormatError` naming the file and what was being done."""
    try:
        return fn()
    except MassPropError:
        raise
    except Exception as err:  # noqa: BLE001 - OCP raises its own exception classes
        raise MeshFormatError(
            f"{path}: OpenCASCADE failed while {what}: {type(err).__name__}: {err}"
        ) from None


def read_document(path: str) -> tuple[Any, str | None]:
    """The file's XCAF document (names, colours, materials, validation properties), its
    lengths in millimetres, and the unit the file declares, as massprop names it (None
    when it names none that massprop knows, or several)."""
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.OCP.collections import Sequence_TCollection_AsciiString as Names
    from OCP.STEPCAFControl import STEPCAFControl_Reader
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    reader = STEPCAFControl_Reader()
    for mode in ("SetNameMode", "SetColorMode", "SetMatMode", "SetPropsMode", "SetLayerMode"):
        getattr(reader, mode)(True)
    with quiet():
        status = guarded(path, "reading it", lambda: reader.ReadFile(path))
    if status != IFSelect_RetDone:
        raise MeshFormatError(
            f"{path}: OpenCASCADE cannot read it as STEP (ISO 10303-21): {_status(status)}"
        )
    length, angle, solid_angle = Names(), Names(), Names()
    reader.ChangeReader().FileUnits(length, angle, solid_angle)
    names = {length.Value(i + 1).ToCString().upper() for i in range(length.Length())}
    unit = UNITS.get(names.pop()) if len(names) == 1 else None
    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    # every length in millimetres, the validation properties too, and a material's
    # density in g/mm³ (in a document of another unit OpenCASCADE does not convert
    # densities consistently, so the document is always in millimetres)
    XCAFDoc_DocumentTool.SetLengthUnit_s(doc, 0.001)
    with quiet():
        done = guarded(path, "transferring its shapes", lambda: reader.Transfer(doc))
    if not done:
        raise MeshFormatError(f"{path}: OpenCASCADE read the file but could not transfer it")
    return doc, (unit[0] if unit else None)


def _status(status: Any) -> str:
    from OCP.IFSelect import IFSelect_RetError, IFSelect_RetFail, IFSelect_RetVoid

    if status == IFSelect_RetVoid:
        return "it holds no entity to transfer (empty or not STEP)"
    if status == IFSelect_RetError:
        return "its syntax is wrong (not ISO 10303-21, or cut short)"
    if status == IFSelect_RetFail:
        return "the reader failed on it"
    return f"status {status}"
