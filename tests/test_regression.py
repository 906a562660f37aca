"""One test per bug fixed so far, each named after what went wrong, so none comes back."""

from __future__ import annotations

import json
from fractions import Fraction

import numpy as np
import pytest
from conftest import MESHES, box, rotation
from oracle import exact_mass_properties
from writers import _gltf_doc

import massprop
from massprop import _core
from massprop._batch.records import Options, process_file


def test_weld_tolerance_was_not_checked_on_the_shell_body_label_and_boundary_paths():
    v, f = box()
    with pytest.raises(massprop.MassPropError, match="weld_tolerance"):
        massprop.mass_properties((v, f), mode="shell", areal_density=1.0, weld_tolerance=-1.0)
    with pytest.raises(massprop.MassPropError, match="weld_tolerance"):
        massprop.split_parts(massprop.Mesh(v, f), weld_tolerance=float("nan"))
    with pytest.raises(massprop.MassPropError, match="weld_tolerance"):
        _core.boundary_edges(v, f.astype(np.int64), -1.0)


def test_a_gltf_accessor_out_of_range_panicked_in_the_reader(tmp_path):
    v, f = box()
    doc, blob = _gltf_doc(v, f, [{"mesh": 0}], None)
    doc["accessors"][1]["count"] = 10_000  # far past the buffer view
    import base64

    doc["buffers"][0]["uri"] = (
        "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    )
    path = tmp_path / "bad.gltf"
    path.write_text(json.dumps(doc))
    with pytest.raises(massprop.MeshFormatError) as err:
        massprop.load(path)
    assert str(path) in str(err.value)


def test_a_thin_rotated_box_lost_a_digit_of_its_volume():
    # before the double-double determinant, a 1000:1 slab turned off the axes lost a
    # digit against exact arithmetic
    v, f = box((1.0, 1.0, 1e-3))
    v = v @ rotation(3).T + [0.3, -0.2, 0.1]
    p = massprop.mass_properties((v, f))
    exact = exact_mass_properties(v, f)["volume"]
    assert abs(float(Fraction(p.volume) - exact)) <= 1e-15 * float(exact)


def test_moments_of_an_open_mesh_were_not_refused():
    v, f = box()
    with pytest.raises(massprop.MeshError, match="boundary edges"):
        massprop.moments((v, f[2:]), 3)
    # unchecked, as asked, they are computed
    assert (0, 0, 0) in massprop.moments((v, f[2:]), 3, check=False)


def test_a_shell_volume_was_zero_in_the_core_and_area_times_thickness_in_python():
    v, f = box((2.0, 3.0, 4.0))
    p = massprop.mass_properties((v, f), mode="shell", thickness=0.5, density=2.0)
    area = 2 * (6 + 8 + 12)
    assert p.area == area and p.volume == area * 0.5 and p.thickness == 0.5
    assert p.with_mass(3.0).volume == p.volume and p.to_dict()["volume"] == p.volume
    assert (p + p).volume == 2 * p.volume
    unknown = massprop.mass_properties((v, f), mode="shell", areal_density=1.0)
    assert unknown.volume is None and (unknown + p).volume is None


def test_a_refused_batch_file_was_checked_twice():
    # the record's check fields come from the refusal itself: one read, one core call
    c0 = _core._counters()[0]
    rec = process_file(str(MESHES / "stanford-bunny.obj"), Options())
    assert _core._counters()[0] - c0 == 1  # read and computed by the core at once
    assert rec["status"] == "refused" and rec["boundary_edges"] == 223
    assert rec["check_ok"] is False


def test_a_closed_surface_with_no_volume_was_refused_without_its_report():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    f = np.array([[0, 1, 2], [0, 2, 3], [1, 0, 3], [1, 3, 2]])
    with pytest.raises(massprop.MeshError, match="zero volume") as err:
        massprop.mass_properties((v, f))
    assert err.value.report.watertight and err.value.remedies == []


def test_the_core_named_command_line_flags_in_its_messages():
    # the same refusal from Rust names no flag (crates/massprop/tests/integration/closed_forms.rs);
    # the Python edge spells each remedy for its users
    v, f = box()
    with pytest.raises(massprop.MeshError) as err:
        massprop.mass_properties((v, f[1:]))
    text = str(err.value)
    assert "close the holes (close_holes / --close-holes)" in text
    assert "put the mass on the surface as a thin shell (mode shell / --mode shell)" in text


def test_mass_was_validated_in_three_layers_with_three_messages():
    v, f = box()
    for call in (
        lambda: massprop.mass_properties((v, f), mass=-1.0),
        lambda: massprop.mass_properties((v, f)).with_mass(-1.0),
    ):
        with pytest.raises(massprop.MassPropError) as err:
            call()
        assert str(err.value) == "mass must be positive and finite, got -1"
