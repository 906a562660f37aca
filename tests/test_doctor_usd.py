"""The doctor on USD stages: doctored, fixed and filled."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from doctoring import OMX, causes, doctor, flagged, links

from massprop.cli import main

pytestmark = pytest.mark.integration


# --- USD ------------------------------------------------------------------------------


def usd_robot(path, *, arm_factor=1.0):
    """A stage in centimetres: a cube body with a right MassAPI, an arm (OMX's link2 mesh
    as a UsdGeom.Mesh) whose MassAPI is ``arm_factor`` times right, a wheel (a cylinder
    along x) with no MassAPI (the simulator computes it)."""
    pytest.importorskip("pxr")
    from pxr import Gf, Usd, UsdGeom, UsdPhysics

    import massprop

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    UsdGeom.Xform.Define(stage, "/robot")

    def body(name, at):
        x = UsdGeom.Xform.Define(stage, f"/robot/{name}")
        x.AddTranslateOp().Set(Gf.Vec3d(*at))
        UsdPhysics.RigidBodyAPI.Apply(x.GetPrim())
        return x

    def mass_api(prim, mass, com, diag):
        api = UsdPhysics.MassAPI.Apply(prim)
        api.CreateMassAttr(mass)
        api.CreateCenterOfMassAttr(Gf.Vec3f(*com))
        api.CreateDiagonalInertiaAttr(Gf.Vec3f(*diag))
        api.CreatePrincipalAxesAttr(Gf.Quatf(1, 0, 0, 0))

    base = body("base", (0, 0, 0))
    cube = UsdGeom.Cube.Define(stage, "/robot/base/box")
    cube.CreateSizeAttr(20.0)  # 20 cm
    cube.AddTranslateOp().Set(Gf.Vec3d(0, 0, 5))
    UsdPhysics.CollisionAPI.Apply(cube.GetPrim())
    # 0.2 m cube of water: 8 kg, I = 8 (0.04 + 0.04) / 12 kg·m² = 533.33 kg·cm²
    mass_api(base.GetPrim(), 8.0, (0, 0, 5), (8 * 800 / 12,) * 3)

    arm = body("arm", (30, 0, 0))
    mesh = massprop.load(OMX / "assets" / "link2.stl")
    g = UsdGeom.Mesh.Define(stage, "/robot/arm/shell")
    g.CreatePointsAttr([Gf.Vec3f(*(p * 0.1)) for p in mesh.vertices])  # mm → cm
    g.CreateFaceVertexCountsAttr([3] * len(mesh.faces))
    g.CreateFaceVertexIndicesAttr([int(i) for i in mesh.faces.ravel()])
    UsdPhysics.CollisionAPI.Apply(g.GetPrim())
    right = massprop.mass_properties(mesh, unit="mm", density=1000)
    lam, axes = right.principal_moments, right.principal_axes
    api = UsdPhysics.MassAPI.Apply(arm.GetPrim())
    api.CreateMassAttr(right.mass)
    api.CreateCenterOfMassAttr(Gf.Vec3f(*(c * 100 for c in right.center_of_mass)))
    api.CreateDiagonalInertiaAttr(Gf.Vec3f(*(v * 1e4 * arm_factor for v in lam)))
    from massprop._export.robot import quat_from_matrix

    w, x, y, z = quat_from_matrix(np.asarray(axes).T)
    api.CreatePrincipalAxesAttr(Gf.Quatf(w, x, y, z))

    wheel = body("wheel", (0, 30, 0))
    c = UsdGeom.Cylinder.Define(stage, "/robot/wheel/tyre")
    c.CreateRadiusAttr(5.0)
    c.CreateHeightAttr(4.0)
    c.CreateAxisAttr("X")
    UsdPhysics.CollisionAPI.Apply(c.GetPrim())
    del wheel
    stage.GetRootLayer().Save()
    return path, right


def test_usd_stages_are_doctored_fixed_and_filled(capsys, tmp_path):
    pytest.importorskip("pxr")
    from pxr import Usd, UsdPhysics

    path, right = usd_robot(tmp_path / "robot.usda")
    rep, code, _ = doctor(capsys, path)
    assert code == 0, rep
    assert links(rep)["/robot/wheel"]["authored"] is None
    base = links(rep)["/robot/base"]
    assert base["computed"]["mass"] == pytest.approx(8.0, rel=1e-12)
    np.testing.assert_allclose(base["computed"]["center_of_mass"], [0, 0, 0.05], atol=1e-15)
    # MassAPI holds float32: the authored numbers agree to 1e-7
    assert base["authored"]["inertia"][0][0] == pytest.approx(8 * 0.08 / 12, rel=1e-6)

    bad, _ = usd_robot(tmp_path / "bad.usda", arm_factor=1e6)
    rep, code, _ = doctor(capsys, bad)
    assert code == 1 and flagged(rep) == {"/robot/arm"}
    assert "unit_factor" in causes(rep, "/robot/arm")
    fixed = tmp_path / "fixed.usda"
    assert main(["doctor", str(bad), "--fix", str(fixed)]) == 1
    capsys.readouterr()
    rep, code, _ = doctor(capsys, fixed)
    assert code == 0
    # read back with pxr: the arm's MassAPI is the computed inertial, in centimetres
    stage = Usd.Stage.Open(str(fixed))
    api = UsdPhysics.MassAPI(stage.GetPrimAtPath("/robot/arm"))
    assert api.GetMassAttr().Get() == pytest.approx(right.mass, rel=1e-6)
    np.testing.assert_allclose(
        sorted(api.GetDiagonalInertiaAttr().Get()),
        np.asarray(right.principal_moments) * 1e4,
        rtol=1e-6,
    )

    # fill: every body gets a MassAPI, the wheel's from its cylinder along x
    filled = tmp_path / "filled.usdc"
    assert main(["fill", str(path), "-o", str(filled)]) == 0
    capsys.readouterr()
    stage = Usd.Stage.Open(str(filled))
    api = UsdPhysics.MassAPI(stage.GetPrimAtPath("/robot/wheel"))
    m = 1000 * np.pi * 0.05**2 * 0.04
    assert api.GetMassAttr().Get() == pytest.approx(m, rel=1e-6)
    q = api.GetPrincipalAxesAttr().Get()
    from massprop._robot.model import quat_matrix

    r = quat_matrix(q.GetReal(), *q.GetImaginary())
    tensor = r @ np.diag(api.GetDiagonalInertiaAttr().Get()) @ r.T / 1e4
    axial, side = m * 0.05**2 / 2, m * (3 * 0.05**2 + 0.04**2) / 12
    np.testing.assert_allclose(tensor, np.diag([axial, side, side]), rtol=0, atol=1e-6 * side)
    # without the extra, the message says what to install
    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys; sys.modules['pxr'] = None; from massprop.cli import main; "
            "sys.exit(main(['doctor', sys.argv[1]]))",
            str(path),
        ],
        capture_output=True,
        text=True,
    )
    assert (
        r.returncode == 1
        and "pip install 'massprop[usd]'" in r.stderr
        and "Traceback" not in r.stderr
    )
