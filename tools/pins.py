"""The Python tool and test dependencies, pinned in one place.

pyproject.toml says *what* the project needs (its build requirements, its dependencies and
the ``lint``, ``test``, ``dist`` and ``bench`` dependency groups, with the ranges); this
script turns that into the exact versions that ``make`` installs, kept in
``pins/python.txt`` (every distribution of the environment, transitive ones included), and
checks that an environment holds nothing else.

    python3 tools/pins.py requirements build lint   # the requirements of groups, one a line
    python3 tools/pins.py check                     # this interpreter's environment vs the pins
    python3 tools/pins.py freeze VENV               # a venv's distributions, as pins

``make update-pins`` uses them to refresh every pin at once; moving one pin is an edit of
its line in pins/python.txt (the stamps in the Makefile depend on the file).
"""

from __future__ import annotations

import re
import subprocess
import sys
from datetime import date
from importlib import metadata
from pathlib import Path

import tomllib

ROOT = Path(__file__).resolve().parent.parent
PINS = ROOT / "pins" / "python.txt"
# the venv's own installer, and the package under test (built from this tree)
NOT_PINNED = {"pip", "massprop"}


def canonical(name: str) -> str:
    """The PEP 503 normal form of a distribution name (``Jinja2`` and ``jinja2`` are one)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def groups() -> dict[str, list[str]]:
    """The requirement strings of each group, from pyproject.toml."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    extras = project["dependency-groups"]
    # setuptools comes with every venv at the interpreter's version; pinning it keeps the
    # build environment equal to the test one (torch needs a newer one)
    build = [*project["build-system"]["requires"], *project["project"]["dependencies"]]
    return {
        "build": [*build, "setuptools"],
        "lint": extras["lint"],
        "test": extras["test"],
        "dist": extras["dist"],
        "bench": extras["bench"],
    }


def read_pins(path: Path = PINS) -> dict[str, str]:
    """``{canonical name: version}`` of the pins file."""
    pins = {}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        name, sep, version = line.partition("==")
        if not sep or not version.strip():
            sys.exit(f"{path}:{n}: expected 'name==version', found {line!r}")
        pins[canonical(name)] = version.strip()
    return pins


def check() -> int:
    """Fails (exit 1) when a distribution of this environment is unpinned or at another
    version than its pin, naming each."""
    pins = read_pins()
    problems = []
    for dist in metadata.distributions():
        name = canonical(dist.metadata["Name"])
        if name in NOT_PINNED:
            continue
        if name not in pins:
            problems.append(f"{name}=={dist.version} is installed but not pinned")
        elif pins[name] != dist.version:
            problems.append(f"{name}=={dist.version} is installed, the pin is {pins[name]}")
    for p in sorted(problems):
        print(f"massprop: {PINS.relative_to(ROOT)}: {p}", file=sys.stderr)
    if problems:
        print(
            "massprop: the environment does not match the pins; `make update-pins` refreshes "
            "them all, or edit the line of the one that moved",
            file=sys.stderr,
        )
    return 1 if problems else 0


def freeze(venv: str) -> int:
    """Prints the pins file for the distributions of ``venv`` (what pip resolved there)."""
    out = subprocess.run(
        [f"{venv}/bin/python", "-m", "pip", "freeze", "--all"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    lines = sorted(
        (ln for ln in out.splitlines() if canonical(ln.split("==")[0]) not in NOT_PINNED),
        key=lambda ln: canonical(ln.split("==")[0]),
    )
    bad = [ln for ln in lines if "==" not in ln]
    if bad:
        print(f"massprop: not pinnable (not from an index): {bad}", file=sys.stderr)
        return 1
    python = f"{sys.version_info.major}.{sys.version_info.minor}"
    print(
        f"# Every Python distribution that `make` installs, at its exact version.\n"
        f"# Made by `make update-pins` on {date.today().isoformat()} from the groups of\n"
        f"# tools/pins.py (pyproject.toml's build requirements and its lint, test, dist and\n"
        f"# bench groups), resolved for CPython {python} on Linux x86_64; to move one pin,\n"
        f"# edit its line and run `make test`."
    )
    print("\n".join(lines))
    return 0


def main(argv: list[str]) -> int:
    if argv[:1] == ["requirements"] and len(argv) > 1:
        known = groups()
        unknown = [g for g in argv[1:] if g not in known]
        if unknown:
            sys.exit(f"unknown group(s) {unknown}; the groups are {sorted(known)}")
        print("\n".join(r for g in argv[1:] for r in known[g]))
        return 0
    if argv == ["check"]:
        return check()
    if argv[:1] == ["freeze"] and len(argv) == 2:
        return freeze(argv[1])
    sys.exit(__doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
