"""Every corpus file, and hostile files generated here (a zip bomb, a device), through
``massprop props`` under an address-space cap of 1 GiB and 10 s: a clean result or one
message, never a traceback, a crash or a hang, and a peak memory well under the cap."""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest
from conftest import CAP_BYTES, props_capped

CORPUS = Path(__file__).resolve().parent.parent / "crates" / "massprop" / "tests" / "corpus"


def zip_bomb(path: Path) -> None:
    """A 3MF whose model part is one triangle and 300 MiB of spaces (~300 KB zipped)."""
    head = (
        '<?xml version="1.0"?><model unit="millimeter" xmlns="http://schemas.microsoft.com/'
        '3dmanufacturing/core/2015/02"><resources><object id="1" type="model"><mesh>'
    )
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        with z.open("3D/3dmodel.model", "w", force_zip64=True) as fh:
            fh.write(head.encode())
            spaces = b" " * (1 << 20)
            for _ in range(300):
                fh.write(spaces)


def test_every_hostile_file_gets_a_clean_answer_within_the_caps(tmp_path):
    files = [str(p) for p in sorted(CORPUS.iterdir()) if p.name != "expected.txt"]
    bomb = tmp_path / "bomb.3mf"
    zip_bomb(bomb)
    assert bomb.stat().st_size < 2 << 20
    files += [str(bomb), "/dev/zero"]
    for path in files:
        code, _, err, peak_mib = props_capped(path)
        assert code in (0, 1), (path, code, err[-500:])
        assert "Traceback" not in err and "panicked" not in err, (path, err)
        if code == 1:
            assert err.startswith(f"massprop: error: {path}: "), (path, err)
            assert len(err) < 2000, (path, len(err))
        # well under the cap: the budgets stop each file long before it
        assert peak_mib < 0.5 * CAP_BYTES / (1 << 20), f"{path}: peak {peak_mib:.0f} MiB"
    assert "zip bomb" in props_capped(str(bomb))[2]


@pytest.mark.parametrize("name", ["exponential-components.3mf", "two-parents.gltf"])
def test_instancing_bombs_are_refused_fast(name):
    code, _, err, _ = props_capped(str(CORPUS / name))
    # refused before the placements are made: their count, and the budget they break
    assert code == 1 and ("past the budget of" in err or "two parents" in err), err
