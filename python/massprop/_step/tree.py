"""The solids of a STEP document's assembly tree: each placed once per instance, named
from the tree (product names, then instance names, then colours), with its colour, its
material and the validation properties the exporting system wrote."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Optional


@dataclass
class Declared:
    """What the file itself says of a solid (its "geometric validation properties"):
    volume (L³), area (L²), centroid (L, the solid's placement applied)."""

    volume: Optional[float] = None
    area: Optional[float] = None
    centroid: Optional[tuple[float, float, float]] = None


@dataclass
class Solid:
    """One solid of the file, placed: ``shape`` is the located OpenCASCADE solid, the
    placement of ``prototype`` (the product's own solid, shared by its instances, named
    by ``key``) by ``location``."""

    name: str
    path: str
    shape: Any
    prototype: Any
    location: Any
    key: str
    #: the name of the instance nearest above it (the assembly's component)
    instance: Optional[str] = None
    #: False for a shape with faces but no solid (a sheet, an open shell)
    solid: bool = True
    color: Optional[str] = None
    material: Optional[str] = None
    #: g/mm³, as OpenCASCADE keeps it (None: the file gives none)
    density: Optional[float] = None
    declared: Optional[Declared] = None


def solids(doc: Any) -> list[Solid]:
    """Every solid of the document, in the tree's order, placements composed by
    OpenCASCADE's locations (instances of one product are placed copies of its shape)."""
    from OCP.OCP.collections import Sequence_TDF_Label as Labels
    from OCP.TopLoc import TopLoc_Location
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    free = Labels()
    tool.GetFreeShapes(free)
    out: list[Solid] = []
    for i in range(free.Length()):
        _walk(free.Value(i + 1), TopLoc_Location(), [], None, out)
    _distinct(out)
    return out


def _walk(
    label: Any,
    loc: Any,
    path: list[str],
    color: Optional[str],
    out: list[Solid],
    fallback: Optional[str] = None,
    instance: Optional[str] = None,
) -> None:
    """``fallback``: the name of the product that wraps this shape alone (a product of
    one solid), for a solid the file left unnamed."""
    from OCP.OCP.collections import Sequence_TDF_Label as Labels
    from OCP.TDF import TDF_Label
    from OCP.XCAFDoc import XCAFDoc_ShapeTool as Tool

    name = _meaningful(_name(label))
    color = _color(label) or color
    if Tool.IsComponent_s(label):
        ref = TDF_Label()
        if not Tool.GetReferredShape_s(label, ref):
            return  # a component that places nothing
        inner = loc.Multiplied(Tool.GetLocation_s(label))
        _walk(ref, inner, path + ([name] if name else []), color, out, fallback, name)
        return
    if Tool.IsAssembly_s(label):
        comps = Labels()
        Tool.GetComponents_s(label, comps)
        bodies = sum(_has_solid(comps.Value(i + 1)) for i in range(comps.Length()))
        alone = name if bodies == 1 else None
        for i in range(comps.Length()):
            _walk(comps.Value(i + 1), loc, path + ([name] if name else []), color, out, alone)
        return
    _leaf(label, loc, path, name or fallback, color, out, instance)


def _leaf(
    label: Any,
    loc: Any,
    path: list[str],
    name: Optional[str],
    color: Optional[str],
    out: list[Solid],
    instance: Optional[str] = None,
) -> None:
    """A simple shape: each solid in it (a part may hold several, or a compound of
    them); a shape with no solid (a sheet, a wireframe) is kept as itself, so the mesh
    check says it is open."""
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer
    from OCP.XCAFDoc import XCAFDoc_ShapeTool as Tool

    shape = Tool.GetShape_s(label)
    material, density = _material(label)
    declared = _declared(label)
    pieces = []
    it = TopExp_Explorer(shape, TopAbs_SOLID)
    while it.More():
        pieces.append(it.Current())
        it.Next()
    sheet = not pieces
    if sheet:
        if not TopExp_Explorer(shape, TopAbs_FACE).More():
            return  # construction geometry (points, curves): no surface, no body
        pieces = [shape]
    from OCP.TCollection import TCollection_AsciiString
    from OCP.TDF import TDF_Tool

    entry = TCollection_AsciiString()
    TDF_Tool.Entry_s(label, entry)
    for k, piece in enumerate(pieces):
        base = name or color or "solid"
        out.append(
            Solid(
                name=base if len(pieces) == 1 else f"{base} solid {k + 1}",
                path="/".join([*path, name or ""]).strip("/"),
                shape=piece.Moved(loc),
                prototype=piece,
                location=loc,
                key=f"{entry.ToCString()}#{k}",
                instance=instance,
                solid=not sheet,
                color=color,
                material=material,
                density=density,
                # the file's figures are of the product, not of one of its solids
                declared=_declared_at(declared, loc) if len(pieces) == 1 else None,
            )
        )


def _has_solid(component: Any) -> bool:
    """Whether an assembly's component places a solid (not construction geometry)."""
    from OCP.TDF import TDF_Label
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer
    from OCP.XCAFDoc import XCAFDoc_ShapeTool as Tool

    ref = TDF_Label()
    if Tool.IsComponent_s(component):
        if not Tool.GetReferredShape_s(component, ref):
            return False
    else:
        ref = component
    return bool(TopExp_Explorer(Tool.GetShape_s(ref), TopAbs_SOLID).More())


def _declared_at(d: Optional[Declared], loc: Any) -> Optional[Declared]:
    """The declared figures of a placed instance: its centroid moved with it."""
    if d is None or d.centroid is None:
        return d
    from OCP.gp import gp_Pnt

    p = gp_Pnt(*d.centroid).Transformed(loc.Transformation())
    return Declared(d.volume, d.area, (p.X(), p.Y(), p.Z()))


def _distinct(out: list[Solid]) -> None:
    """Repeated names (instances of one product): each instance's own name where the
    file gives them all a different one (``bolt_3``, ``bolt_4``), else ``NAME``,
    ``NAME (2)``, ``NAME (3)``... in the tree's order."""
    by_name: dict[str, list[Solid]] = {}
    for s in out:
        by_name.setdefault(s.name, []).append(s)
    taken = set(by_name)
    for name, group in by_name.items():
        own = [s.instance for s in group]
        if (
            len(group) > 1
            and all(i is not None and i != name for i in own)
            and len(set(own)) == len(own)
            and not taken.intersection(own)
        ):
            for s in group:
                s.name = str(s.instance)
            taken.update(str(i) for i in own)
    seen: dict[str, int] = {}
    for s in out:
        seen[s.name] = seen.get(s.name, 0) + 1
    taken = {s.name for s in out}
    first: set[str] = set()
    for s in out:
        if seen[s.name] > 1:
            if s.name not in first:
                first.add(s.name)  # the first keeps the name
                continue
            # the next free NAME (k): a product may be named "bolt (2)" already
            k = 2
            while f"{s.name} ({k})" in taken:
                k += 1
            s.name = f"{s.name} ({k})"
            taken.add(s.name)


#: the names OpenCASCADE gives shapes the file left unnamed: not a part's name
_GENERIC = {"SOLID", "COMPOUND", "SHELL", "COMPSOLID", "FACE", "OPEN CASCADE STEP TRANSLATOR"}


def _meaningful(name: Optional[str]) -> Optional[str]:
    """The name, unless it is one OpenCASCADE made up (``SOLID``, ``=>[0:1:1:3]``)."""
    if name is None or name.upper() in _GENERIC or name.startswith("=>["):
        return None
    return name


def _name(label: Any) -> Optional[str]:
    from OCP.TDataStd import TDataStd_Name

    # FindAttribute on a label without the attribute crashes the binding: ask first
    if not label.IsAttribute(TDataStd_Name.GetID_s()):
        return None
    attr = TDataStd_Name()
    label.FindAttribute(TDataStd_Name.GetID_s(), attr)
    text = str(attr.Get().ToExtString()).strip()
    return text or None


def _color(label: Any) -> Optional[str]:
    from OCP.Quantity import Quantity_Color, Quantity_TOC_sRGB
    from OCP.XCAFDoc import XCAFDoc_ColorTool, XCAFDoc_ColorType

    c = Quantity_Color()
    for kind in (XCAFDoc_ColorType.XCAFDoc_ColorSurf, XCAFDoc_ColorType.XCAFDoc_ColorGen):
        if XCAFDoc_ColorTool.GetColor_s(label, kind, c):
            r, g, b = c.Values(Quantity_TOC_sRGB)
            return "#" + "".join(f"{round(255 * x):02x}" for x in (r, g, b))
    return None


def _material(label: Any) -> tuple[Optional[str], Optional[float]]:
    from OCP.TDataStd import TDataStd_TreeNode
    from OCP.XCAFDoc import XCAFDoc, XCAFDoc_Material

    ref = XCAFDoc.MaterialRefGUID_s()
    if not label.IsAttribute(ref):
        return None, None
    node = TDataStd_TreeNode()
    label.FindAttribute(ref, node)
    if not node.HasFather():
        return None, None
    mat = node.Father().Label()
    if not mat.IsAttribute(XCAFDoc_Material.GetID_s()):
        return None, None
    attr = XCAFDoc_Material()
    mat.FindAttribute(XCAFDoc_Material.GetID_s(), attr)
    name = attr.GetName().ToCString().strip() if attr.GetName() is not None else ""
    density = attr.GetDensity()
    return (name or None), (density if density > 0 else None)


def _declared(label: Any) -> Optional[Declared]:
    from OCP.XCAFDoc import XCAFDoc_Area, XCAFDoc_Centroid, XCAFDoc_Volume

    d = Declared()
    if label.IsAttribute(XCAFDoc_Volume.GetID_s()):
        v = XCAFDoc_Volume()
        label.FindAttribute(XCAFDoc_Volume.GetID_s(), v)
        d.volume = v.Get()
    if label.IsAttribute(XCAFDoc_Area.GetID_s()):
        a = XCAFDoc_Area()
        label.FindAttribute(XCAFDoc_Area.GetID_s(), a)
        d.area = a.Get()
    if label.IsAttribute(XCAFDoc_Centroid.GetID_s()):
        c = XCAFDoc_Centroid()
        label.FindAttribute(XCAFDoc_Centroid.GetID_s(), c)
        p = c.Get()
        d.centroid = (p.X(), p.Y(), p.Z())
    return d if (d.volume, d.area, d.centroid) != (None, None, None) else None
