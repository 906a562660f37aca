"""STEP files written by OpenCASCADE itself, for tests/test_step.py and bench/step.py:
analytic solids whose mass properties have closed forms, placed, named, coloured, with
a material or validation properties."""

from __future__ import annotations

import math


def write_step(path, parts, *, material=None, props=False):
    """A STEP file of ``parts``: (name, shape, colour or None, [placements]) each; a
    part placed twice is one product instanced twice. ``material``: (name, g/mm³) for
    the first part; ``props``: write the validation properties."""
    from OCP.gp import gp_Trsf, gp_Vec
    from OCP.Quantity import Quantity_Color, Quantity_TOC_RGB
    from OCP.STEPCAFControl import STEPCAFControl_Writer
    from OCP.STEPControl import STEPControl_AsIs
    from OCP.TCollection import TCollection_ExtendedString, TCollection_HAsciiString
    from OCP.TDataStd import TDataStd_Name
    from OCP.TDocStd import TDocStd_Document
    from OCP.TopLoc import TopLoc_Location
    from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool

    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    tool = XCAFDoc_DocumentTool.ShapeTool_s(doc.Main())
    colors = XCAFDoc_DocumentTool.ColorTool_s(doc.Main())
    top = tool.NewShape()
    TDataStd_Name.Set_s(top, TCollection_ExtendedString("assembly"))
    for k, (name, shape, color, placements) in enumerate(parts):
        label = tool.AddShape(shape, False)
        if name:
            TDataStd_Name.Set_s(label, TCollection_ExtendedString(name))
        if color:
            colors.SetColor(
                label, Quantity_Color(*color, Quantity_TOC_RGB), XCAFDoc_ColorType.XCAFDoc_ColorGen
            )
        if material and k == 0:
            mats = XCAFDoc_DocumentTool.MaterialTool_s(doc.Main())
            m = mats.AddMaterial(
                TCollection_HAsciiString(material[0]),
                TCollection_HAsciiString(""),
                material[1],
                TCollection_HAsciiString("density measure"),
                TCollection_HAsciiString("POSITIVE_RATIO_MEASURE"),
            )
            mats.SetMaterial(label, m)
        if props:
            from OCP.BRepGProp import BRepGProp
            from OCP.GProp import GProp_GProps
            from OCP.XCAFDoc import XCAFDoc_Area, XCAFDoc_Centroid, XCAFDoc_Volume

            g, a = GProp_GProps(), GProp_GProps()
            BRepGProp.VolumeProperties_s(shape, g)
            BRepGProp.SurfaceProperties_s(shape, a)
            XCAFDoc_Volume.Set_s(label, g.Mass())
            XCAFDoc_Area.Set_s(label, a.Mass())
            XCAFDoc_Centroid.Set_s(label, g.CentreOfMass())
        for at in placements:
            # (x, y, z), or ((x, y, z), degrees about z), or ((x, y, z), degrees, axis)
            plain = isinstance(at[0], (int, float))
            at, turn, axis = (at, 0.0, (0, 0, 1)) if plain else (*at, (0, 0, 1))[:3]
            t = gp_Trsf()
            if turn:
                from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt

                t.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(*axis)), math.radians(turn))
            t.SetTranslationPart(gp_Vec(*at))
            tool.AddComponent(top, label, TopLoc_Location(t))
    tool.UpdateAssemblies()
    w = STEPCAFControl_Writer()
    w.SetNameMode(True)
    w.SetColorMode(True)
    w.SetMaterialMode(True)
    w.SetPropsMode(props)
    from massprop._step.occt import quiet

    with quiet():
        assert w.Transfer(doc, STEPControl_AsIs)
        w.Write(str(path))
    return str(path)


def sphere(r):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeSphere

    return BRepPrimAPI_MakeSphere(r).Shape()


def cylinder(r, h):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder

    return BRepPrimAPI_MakeCylinder(r, h).Shape()


def cone(r, h):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCone

    return BRepPrimAPI_MakeCone(r, 0.0, h).Shape()


def torus(R, r):
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeTorus

    return BRepPrimAPI_MakeTorus(R, r).Shape()


def box_with_hole(a, b, c, r):
    """An a × b × c box from the origin with a through hole of radius r along z at its
    centre."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    box = BRepPrimAPI_MakeBox(a, b, c).Shape()
    hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(a / 2, b / 2, -1), gp_Dir(0, 0, 1)), r, c + 2)
    return BRepAlgoAPI_Cut(box, hole.Shape()).Shape()


def box(a, b, c):
    """An a × b × c box with its lowest corner at the origin."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    return BRepPrimAPI_MakeBox(a, b, c).Shape()
