"""Every corpus file, and hostile files generated here (a zip bomb, a device), through
``massprop props`` under an address-space cap of 1 GiB and 10 s: a clean result or one
message, never a traceback, a crash or a hang, and a peak memory well under the cap."""

from __future__ import annotations

import resource
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

CORPUS = Path(__file__).resolve().parent.parent / "crates" / "massprop" / "tests" / "corpus"
CAP = 1 << 30


def _capped() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (CAP, CAP))


# massprop props in a process that reports its own peak memory on its last line. The
# peak is VmHWM, this process image's own: getrusage's ru_maxrss keeps the peak of the
# image before exec, the forked copy of the test runner, which is hundreds of MiB once
# the simulators and frameworks are imported, and so measures the runner, not massprop.
LAUNCH = """
import sys
from massprop.cli import main
try:
    code = main(["props", sys.argv[1]])
finally:
    with open("/proc/self/status") as status:
        peak = next(int(line.split()[1]) for line in status if line.startswith("VmHWM:"))
    print(f"peak-rss-kib {peak}", file=sys.stderr)
sys.exit(code)
"""


def props(path: str) -> tuple[int, str, float]:
    """Exit code, stderr and peak memory (MiB) of ``massprop props path``, capped."""
    r = subprocess.run(
        [sys.executable, "-c", LAUNCH, path],
        capture_output=True,
        text=True,
        timeout=10,
        preexec_fn=_capped,
    )
    *lines, last = r.stderr.rstrip("\n").split("\n")
    assert last.startswith("peak-rss-kib "), r.stderr[-500:]
    return r.returncode, "\n".join(lines), int(last.split()[1]) / 1024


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
        code, err, peak_mib = props(path)
        assert code in (0, 1), (path, code, err[-500:])
        assert "Traceback" not in err and "panicked" not in err, (path, err)
        if code == 1:
            assert err.startswith(f"massprop: error: {path}: "), (path, err)
            assert len(err) < 2000, (path, len(err))
        # well under the cap: the budgets stop each file long before it
        assert peak_mib < 0.5 * CAP / (1 << 20), f"{path}: peak {peak_mib:.0f} MiB"
    assert "zip bomb" in props(str(bomb))[1]


@pytest.mark.parametrize("name", ["exponential-components.3mf", "two-parents.gltf"])
def test_instancing_bombs_are_refused_fast(name):
    code, err, _ = props(str(CORPUS / name))
    assert code == 1 and ("expands to" in err or "two parents" in err)
