"""The three packages of ``make dist``, installed as a user installs them and used as the
README says, in a temporary folder with no source tree beside them.

    .venv/bin/python tools/dist/dist_test.py dist      (make dist-test)

- The wheel: ``twine check`` of its metadata and the sdist's; a fresh venv of the declared
  Python floor (``requires-python``) with no Rust toolchain on PATH, the wheel installed
  under ``pins/dist-py310.txt``; ``massprop --version``; every command and the Python
  snippet of the README's Quickstart, run as written on the examples the wheel ships
  (``massprop examples``); then the ``[view]`` extra and a picture.
- The npm tarball, installed into an empty folder; the README's JavaScript snippet, and
  the package's ``version``.
- The crate, unpacked from its ``.crate`` alone; the README's Rust snippet as a program
  against it, whose mass is the wheel's to the bit.

Fails (exit 1) at the first step that does not hold, naming it and what it printed.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PINS = ROOT / "pins" / "dist-py310.txt"
# the quickstart's commands that are meant to fail, with their exit codes: the rest exit 0
EXPECTED_EXIT = {
    "massprop doctor urdf_tutorial/urdf/07-physics.urdf": 1,  # placeholder inertials
    "massprop props suzanne.obj": 1,  # an open surface, refused
}


class Failed(Exception):
    """A step of the test that did not hold."""


def run(cmd: list[str], *, env: dict[str, str] | None = None, cwd: Path, code: int = 0) -> str:
    """Runs ``cmd``; its stdout, when it exits with ``code`` and prints no traceback."""
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if done.returncode != code or "Traceback" in done.stderr:
        raise Failed(
            f"{' '.join(cmd)} (in {cwd}) exited {done.returncode}, expected {code}\n"
            f"--- stdout\n{done.stdout[-3000:]}\n--- stderr\n{done.stderr[-3000:]}"
        )
    return done.stdout


def version() -> str:
    """The one version: the core crate's, from Cargo.toml's [workspace.package]."""
    cargo = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))
    return str(cargo["workspace"]["package"]["version"])


def floor() -> str:
    """The Python floor the wheel declares (``requires-python = ">=3.10"``)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    m = re.fullmatch(r">=(\d+\.\d+)", project["requires-python"])
    if m is None:
        raise Failed(f"requires-python {project['requires-python']!r} is not '>=X.Y'")
    return m.group(1)


def interpreter(v: str) -> str:
    """A CPython ``v``: one of pyenv's, or on PATH (pyenv's shims excepted: they answer
    only for the version pyenv has selected)."""
    pyenv = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv")) / "versions"
    # the newest patch release first (3.10.14 before 3.10.9)
    for candidate in sorted(
        pyenv.glob(f"{v}.*/bin/python{v}"),
        key=lambda p: [int(x) if x.isdigit() else -1 for x in p.parts[-3].split(".")],
        reverse=True,
    ):
        return str(candidate)
    path = os.pathsep.join(d for d in os.environ["PATH"].split(os.pathsep) if "shims" not in d)
    found = shutil.which(f"python{v}", path=path)
    if found:
        return found
    raise Failed(
        f"no Python {v} (the floor requires-python declares): the wheel must be tested on "
        f"it; install one (python{v} on PATH, or `pyenv install {v}`)"
    )


def quickstart() -> dict[str, list[str]]:
    """The README's Quickstart section: its console commands, and its Python, JavaScript
    and Rust snippets, each as written. Every fenced block is one of these (a block of
    another language fails the test rather than go unrun)."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("\n## Quickstart\n", 1)[1].split("\n## ", 1)[0]
    blocks: dict[str, list[str]] = {"console": [], "python": [], "js": [], "rust": []}
    fences = re.findall(r"^```([^\n]*)\n(.*?)^```$", section, flags=re.M | re.S)
    if section.count("```") != 2 * len(fences):
        raise Failed("the README's Quickstart has a fence this test does not read")
    for info, body in fences:
        lang = info.split(",")[0].strip()
        if lang not in blocks:
            raise Failed(f"the README's Quickstart has a ```{info} block, which is not run")
        if lang == "console":
            blocks[lang] += [ln[2:] for ln in body.splitlines() if ln.startswith("$ ")]
        else:
            blocks[lang].append(body)
    if not all(blocks.values()):
        raise Failed(f"the README's Quickstart lacks a block: {sorted(blocks)}")
    return blocks


def shown_outputs() -> dict[str, str]:
    """{command: the start of its output as the README shows it}, for each console
    command followed by its output (up to the README's `...`, whitespace folded)."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("\n## Quickstart\n", 1)[1].split("\n## ", 1)[0]
    shown: dict[str, str] = {}
    for body in re.findall(r"^```console\n(.*?)^```$", section, flags=re.M | re.S):
        command = None
        for line in body.splitlines():
            if line.startswith("$ "):
                command = line[2:].split("  #")[0].strip()
            elif command is not None:
                shown[command] = f"{shown.get(command, '')} {line}".strip()
    return {c: " ".join(out.split(" ... ")[0].split()) for c, out in shown.items()}


def without_rust() -> dict[str, str]:
    """This environment with no Rust toolchain on PATH and no Python path set."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("CARGO", "RUSTUP"))}
    env.pop("PYTHONPATH", None)
    env.pop("VIRTUAL_ENV", None)
    keep = [d for d in env["PATH"].split(os.pathsep) if d and not (Path(d) / "cargo").exists()]
    env["PATH"] = os.pathsep.join(keep)
    for tool in ("cargo", "rustc", "rustup", "maturin"):
        if shutil.which(tool, path=env["PATH"]):
            raise Failed(f"{tool} is still on PATH: {shutil.which(tool, path=env['PATH'])}")
    return env


def the_commands(commands: list[str], env: dict[str, str], tmp: Path) -> None:
    """Runs the console commands in one shell (a ``cd`` holds for the next), each exit
    code checked against ``EXPECTED_EXIT``."""
    script = ["set -u"]
    for n, cmd in enumerate(commands):
        # the command on a line of its own, so that its comment ends there
        script.append(f"{{\n{cmd}\n}} >{tmp}/cmd{n}.out 2>{tmp}/cmd{n}.err; echo $? >{tmp}/cmd{n}.rc")
    run(["bash", "-c", "\n".join(script)], env=env, cwd=tmp)
    for n, cmd in enumerate(commands):
        line = cmd.split("  #")[0].strip()
        code = int((tmp / f"cmd{n}.rc").read_text())
        err = (tmp / f"cmd{n}.err").read_text()
        out = (tmp / f"cmd{n}.out").read_text()
        if code != EXPECTED_EXIT.get(line, 0) or "Traceback" in err:
            raise Failed(f"$ {cmd}\nexited {code}\n--- stdout\n{out[-2000:]}\n--- stderr\n{err}")
        want = shown_outputs().get(line)
        if want is not None and not " ".join((err + out).split()).startswith(want):
            raise Failed(f"$ {cmd}\nprinted\n{err}{out[:2000]}\nwhere the README shows\n{want}")
        print(f"  ok  $ {line}  (exit {code}{', as the README shows' if want else ''})")


def wheel(dist: Path, tmp: Path, v: str) -> str:
    """Installs the wheel on the floor's Python and runs the quickstart; returns the mass
    of the README's Rust request, as the wheel computes it."""
    (whl,) = dist.glob("massprop-*.whl")
    env = without_rust()
    venv = tmp / "venv"
    run([interpreter(floor()), "-m", "venv", str(venv)], env=env, cwd=tmp)
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env['PATH']}"
    pip = [str(venv / "bin" / "python"), "-m", "pip", "--disable-pip-version-check", "-q"]
    run([*pip, "install", "-c", str(PINS), str(whl)], env=env, cwd=tmp)
    python = str(venv / "bin" / "python")
    where = run([python, "-c", "import massprop; print(massprop.__file__)"], env=env, cwd=tmp)
    if not where.startswith(str(venv)):
        raise Failed(f"massprop was imported from {where.strip()}, not from the installed wheel")
    said = run(["massprop", "--version"], env=env, cwd=tmp).strip()
    if said != f"massprop {v}":
        raise Failed(f"massprop --version says {said!r}, the version is {v}")
    print(f"wheel {whl.name} on Python {floor()}: {said}, imported from the venv")

    blocks = quickstart()
    the_commands(blocks["console"], env, tmp)
    examples = tmp / "massprop-examples"
    for n, snippet in enumerate(blocks["python"]):
        (tmp / f"quickstart{n}.py").write_text(snippet, encoding="utf-8")
        run([python, "-W", "error::DeprecationWarning", str(tmp / f"quickstart{n}.py")], env=env, cwd=examples)
        print(f"  ok  the README's Python snippet {n + 1}")

    run([*pip, "install", "-c", str(PINS), f"{whl}[view]"], env=env, cwd=tmp)
    run(["massprop", "view", "rocker-arm.obj", "-o", "rocker-arm.png"], env=env, cwd=examples)
    if not (examples / "rocker-arm.png").read_bytes().startswith(b"\x89PNG"):
        raise Failed("massprop view with the [view] extra wrote no PNG")
    print("  ok  the [view] extra: massprop view wrote a PNG")

    frozen = run([*pip, "freeze"], env=env, cwd=tmp).splitlines()
    pinned = {ln for ln in PINS.read_text(encoding="utf-8").splitlines() if "==" in ln}
    loose = [d for d in frozen if not d.startswith("massprop @ ") and d not in pinned]
    if loose:
        raise Failed(f"installed but not pinned in {PINS.name}: {loose}")

    mass = run(
        [python, "-c", "import massprop; print(repr(massprop.mass_properties("
         "'rocker-arm.obj', unit='in', density='aluminium').mass))"],
        env=env,
        cwd=examples,
    )
    return mass.strip()


def npm(dist: Path, tmp: Path, v: str) -> None:
    """Installs the npm tarball into an empty folder and runs the README's JS snippet."""
    (tgz,) = dist.glob("massprop-*.tgz")
    env = without_rust()
    folder = tmp / "npm"
    folder.mkdir()
    run(["npm", "install", "--no-audit", "--no-fund", "--loglevel=error", str(tgz)], env=env, cwd=folder)
    said = run(
        ["node", "--input-type=module", "-e", "import { version } from 'massprop'; console.log(version)"],
        env=env,
        cwd=folder,
    ).strip()
    if said != v:
        raise Failed(f"the npm package's version is {said!r}, the version is {v}")
    for n, snippet in enumerate(quickstart()["js"]):
        script = folder / f"quickstart{n}.mjs"
        script.write_text(snippet, encoding="utf-8")
        # run beside the examples (the snippet reads rocker-arm.obj); "massprop" resolves
        # from the script's folder, where it is installed
        run(["node", str(script)], env=env, cwd=tmp / "massprop-examples")
        print(f"  ok  npm {tgz.name}: version {said}, the README's JavaScript snippet {n + 1}")


def crate_build(dist: Path, tmp: Path) -> tuple[subprocess.Popen[str], list[str], dict[str, str]]:
    """Starts building the README's Rust snippet against the crate unpacked from its
    ``.crate`` (it runs beside the wheel's and the npm package's steps, which use one
    core); returns the build and how to run the program."""
    (packed,) = dist.glob("massprop-*.crate")
    with tarfile.open(packed) as tar:
        tar.extractall(tmp / "crate", filter="data")
    (unpacked,) = (tmp / "crate").iterdir()
    program = tmp / "rust"
    (program / "src").mkdir(parents=True)
    (program / "Cargo.toml").write_text(
        '[package]\nname = "quickstart"\nversion = "0.0.0"\nedition = "2021"\npublish = false\n\n'
        f'[dependencies]\nmassprop = {{ path = {json.dumps(str(unpacked))} }}\n',
        encoding="utf-8",
    )
    # the workspace's lock: the crate's dependencies at the versions its tests ran with
    shutil.copy(ROOT / "Cargo.lock", program / "Cargo.lock")
    (snippet,) = quickstart()["rust"]
    body = "\n".join(f"    {ln}" for ln in snippet.splitlines())
    (program / "src" / "main.rs").write_text(
        "fn main() -> Result<(), Box<dyn std::error::Error>> {\n"
        f"{body}\n"
        '    println!("{:?}", p.mass);\n    Ok(())\n}\n',
        encoding="utf-8",
    )
    env = dict(os.environ, CARGO_TARGET_DIR=str(tmp / "rust-target"))
    cargo = ["cargo", "build", "--quiet", "--manifest-path", str(program / "Cargo.toml")]
    build = subprocess.Popen(
        cargo, cwd=tmp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    return build, ["cargo", "run", *cargo[2:]], env


def crate(dist: Path, tmp: Path, mass: str, started: tuple[subprocess.Popen[str], list[str], dict[str, str]]) -> None:
    """The README's Rust snippet, built against the crate alone, gives the wheel's mass."""
    build, command, env = started
    log, _ = build.communicate()
    if build.returncode != 0:
        raise Failed(f"the README's Rust snippet does not build against the packaged crate:\n{log}")
    out = run(command, env=env, cwd=tmp / "massprop-examples").strip()
    if float(out) != float(mass):
        raise Failed(f"the crate's README program gives mass {out}, the wheel {mass}")
    (packed,) = dist.glob("massprop-*.crate")
    print(f"  ok  crate {packed.name}: the README's Rust snippet, mass {out} kg as the wheel's")


def main(argv: list[str]) -> int:
    dist = Path(argv[1] if len(argv) > 1 else ROOT / "dist").resolve()
    v = version()
    tmp = Path(tempfile.mkdtemp(prefix="massprop-dist-test-"))
    try:
        files = sorted(str(p) for p in dist.glob("massprop-*") if p.suffix in (".whl", ".gz"))
        run([sys.executable, "-m", "twine", "check", "--strict", *files], cwd=tmp)
        print(f"twine check --strict: {', '.join(Path(f).name for f in files)}")
        started = crate_build(dist, tmp)
        try:
            mass = wheel(dist, tmp, v)
            npm(dist, tmp, v)
        except BaseException:
            started[0].kill()  # the wheel or the package failed: no need for the crate
            raise
        crate(dist, tmp, mass, started)
    except Failed as failure:
        print(f"massprop: dist-test: {failure}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"dist-test: the wheel, the npm package and the crate {v} hold")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
