"""Batch runs over a folder of a few hundred meshes, some broken in every way, one that
hangs its reader: serial, parallel and on a Dask LocalCluster give the same records, one
per file; a run killed halfway and resumed gives the same final set."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from conftest import box, lumpy, rotation, write_binary_stl, write_obj
from writers import write_3mf, write_glb, write_off, write_ply

import massprop

TIMEOUT = 3.0


def make_folder(root) -> dict[str, str]:
    """About 240 files; returns the expected status of each."""
    expect: dict[str, str] = {}
    rng = np.random.default_rng(0)
    sub = root / "nested" / "deeper"
    sub.mkdir(parents=True)
    for k in range(200):
        v, f = lumpy(6, seed=k) if k % 2 else box(tuple(rng.uniform(0.5, 3, 3)))
        v = (v @ rotation(k).T + rng.uniform(-100, 100, 3)).astype(np.float32).astype(float)
        folder = sub if k % 3 == 0 else root
        kind = ["stl", "obj", "ply", "off", "glb", "3mf"][k % 6]
        path = folder / f"part{k:03d}.{kind}"
        writer = {
            "stl": write_binary_stl,
            "obj": write_obj,
            "ply": lambda p, v, f: write_ply(p, v, f, "binary_big_endian"),
            "off": write_off,
            "glb": write_glb,
            "3mf": lambda p, v, f: write_3mf(p, [(1, "p", v, f)], [(1, None)], unit="meter"),
        }[kind]
        if k % 17 == 5:
            f = f[:, ::-1]  # inside out: repaired
            expect[str(path)] = "repaired"
        elif k % 17 == 9:
            f = f[2:]  # a hole: refused
            expect[str(path)] = "refused"
        else:
            expect[str(path)] = "ok"
        writer(path, v, f)
    v, f = box()
    broken = {
        "truncated.stl": None,
        "lying.ply": b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999\n"
        b"property float x\nproperty float y\nproperty float z\nelement face 1\n"
        b"property list uchar int vertex_indices\nend_header\n\x00\x00",
        "zero.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
        "past.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
        "nan.off": b"OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        "empty.3mf": b"",
        "nobuffer.gltf": json.dumps(
            {
                "asset": {"version": "2.0"},
                "buffers": [{"byteLength": 10, "uri": "gone.bin"}],
            }
        ).encode(),
    }
    for name, data in broken.items():
        path = root / name
        if data is None:
            write_binary_stl(path, v, f)
            path.write_bytes(path.read_bytes()[:200])
        else:
            path.write_bytes(data)
        expect[str(path)] = "error"
    pipe = root / "zz-pipe.stl"
    os.mkfifo(pipe)  # opening it would block until a writer comes: refused, not read
    expect[str(pipe)] = "error"
    return expect


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    root = tmp_path_factory.mktemp("dataset")
    return root, make_folder(root)


def by_file(records):
    out = {}
    for r in records:
        assert r["file"] not in out, f"two records for {r['file']}"
        out[r["file"]] = massprop._batch.normalized(r, 2)
    return out


@pytest.fixture(scope="module")
def serial(folder):
    root, _ = folder
    return by_file(
        massprop.batch([str(root)], jobs=1, workers="processes", timeout=TIMEOUT, order=2)
    )


def test_every_file_has_one_record_with_the_expected_status(folder, serial):
    _, expect = folder
    assert set(serial) == set(expect)
    assert {f: r["status"] for f, r in serial.items()} == expect
    ok = next(r for r in serial.values() if r["status"] == "ok")
    assert ok["volume"] > 0 and ok["m_0_0_0"] == pytest.approx(ok["volume"])
    assert ok["m_1_0_0"] == pytest.approx(0.0, abs=1e-9 * ok["volume"] ** (4 / 3))
    bad = [r for r in serial.values() if r["status"] == "error"]
    assert all(r["error"] and r["file"] in r["error"] for r in bad)
    refused = next(r for r in serial.values() if r["status"] == "refused")
    assert refused["boundary_edges"] > 0 and refused["volume"] is None


@pytest.mark.parametrize("workers", ["threads", "processes"])
def test_parallel_runs_give_the_same_records(folder, serial, workers):
    root, _ = folder
    run = massprop.batch([str(root)], jobs=2, workers=workers, timeout=TIMEOUT, order=2)
    assert by_file(run) == serial


@pytest.mark.integration
def test_a_dask_cluster_gives_the_same_records(folder, serial):
    distributed = pytest.importorskip("dask.distributed")
    root, _ = folder
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        records = by_file(massprop.batch([str(root)], client=client, timeout=TIMEOUT, order=2))
    assert records == serial


@pytest.mark.parametrize("ext", ["jsonl", "csv", "parquet"])
def test_results_files_hold_the_same_records(folder, serial, tmp_path, ext):
    root, _ = folder
    out = tmp_path / f"results.{ext}"
    counts = massprop.write_batch(
        [str(root)], str(out), jobs=2, timeout=TIMEOUT, order=2, progress=False
    )
    assert sum(counts.values()) == len(serial)
    assert by_file(massprop.read_results(str(out), order=2)) == serial


def test_killed_then_resumed_gives_the_same_set(folder, serial, tmp_path):
    root, _ = folder
    out = tmp_path / "results.jsonl"
    cmd = [
        sys.executable,
        "-m",
        "massprop",
        "batch",
        str(root),
        "--out",
        str(out),
        "--jobs",
        "1",
        "--isolate",
        "--timeout",
        str(TIMEOUT),
        "--order",
        "2",
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        # each file writes a `started` line, then its record
        lines = out.read_bytes().splitlines() if out.exists() else []
        if sum(b'"status": "started"' not in line for line in lines) >= 60:
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    first = massprop.read_results(str(out), order=2)
    # the file in flight when the run was killed is blamed: still `started`
    finished = [r for r in first if r["status"] != "started"]
    assert len(first) - len(finished) <= 1
    assert 60 <= len(finished) < len(serial)
    r = subprocess.run([*cmd, "--resume"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    assert f"{len(serial) - len(finished)} files in" in r.stderr
    assert by_file(massprop.read_results(str(out), order=2)) == serial


def test_progress_and_summary_when_not_a_terminal(folder, tmp_path):
    root, _ = folder
    out = tmp_path / "r.csv"
    r = subprocess.run(
        [sys.executable, "-m", "massprop", "batch", str(root / "nested"), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("massprop: 67 files in ") and "ok" in last
    bad = subprocess.run(
        [sys.executable, "-m", "massprop", "batch", str(root), "--out", str(tmp_path / "r.xlsx")],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 1 and "must be .parquet, .jsonl or .csv" in bad.stderr


@pytest.mark.integration
def test_fsspec_urls_are_read_by_the_workers(tmp_path):
    fsspec = pytest.importorskip("fsspec")
    v, f = box((1.0, 2.0, 3.0))
    local = tmp_path / "cube.stl"
    write_binary_stl(local, v, f)
    with fsspec.open("memory://bucket/cube.stl", "wb") as fh:
        fh.write(local.read_bytes())
    recs = by_file(massprop.batch(["memory://bucket/cube.stl", local.as_uri()], jobs=1))
    assert recs["memory://bucket/cube.stl"]["status"] == "ok"
    assert recs["memory://bucket/cube.stl"]["volume"] == 6.0
    assert recs["memory://bucket/cube.stl"]["size"] == local.stat().st_size
    assert recs[local.as_uri()]["volume"] == 6.0


def test_batch_takes_the_body_flags_of_every_computing_command(tmp_path):
    v, f = box((1.0, 2.0, 3.0))
    cube, opened = tmp_path / "cube.stl", tmp_path / "open.obj"
    write_binary_stl(cube, v, f)
    write_obj(opened, v, f[2:])  # a box without one face: refused as a solid
    out = tmp_path / "r.jsonl"

    def records(*flags):
        out.unlink(missing_ok=True)
        cmd = [sys.executable, "-m", "massprop", "batch", str(cube), str(opened), "--out"]
        r = subprocess.run(
            [*cmd, str(out), "--no-progress", *flags], capture_output=True, text=True
        )
        assert r.returncode == 0, r.stderr
        return {
            os.path.basename(x["file"]): x for x in map(json.loads, out.read_text().splitlines())
        }

    plain = records()
    assert plain["cube.stl"]["volume"] == 6.0 and plain["open.obj"]["status"] == "refused"
    assert plain["open.obj"]["boundary_edges"] == 4  # the refusal's own check
    shell = records("--mode", "shell", "--thickness", "0.5", "--density", "2")
    assert shell["open.obj"]["status"] == "ok"
    assert shell["cube.stl"]["mass"] == pytest.approx(22.0 * 0.5 * 2.0, rel=1e-15)
    hull = records("--hull", "--mass", "3")
    assert hull["open.obj"]["mass"] == pytest.approx(3.0) and hull["open.obj"]["volume"] == 6.0
    assert records("--close-holes", "--weld-tolerance", "1e-9")["open.obj"]["volume"] == 6.0
    # a bad value is a usage error before any file is read
    bad = subprocess.run(
        [sys.executable, "-m", "massprop", "batch", str(cube), "--out", str(out), "--mass", "-1"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "mass must be positive and finite, got -1" in bad.stderr


@pytest.mark.parametrize("ext", ["jsonl", "csv", "parquet"])
def test_resume_after_a_file_changed_keeps_one_record_per_file(tmp_path, ext):
    from massprop._batch.results import read_results, write_batch

    a, b = tmp_path / "a.obj", tmp_path / "b.obj"
    v, f = box()
    write_obj(a, v, f)
    write_obj(b, v, f)
    out = str(tmp_path / f"r.{ext}")
    write_batch([str(a), str(b)], out, progress=False)
    write_obj(b, 2.0 * v, f)  # b changes: size and content
    os.utime(b, (time.time() + 5, time.time() + 5))
    write_batch([str(a), str(b)], out, resume=True, progress=False)
    records = read_results(out)
    assert sorted(r["file"] for r in records) == [str(a), str(b)]
    assert {r["file"]: r["volume"] for r in records}[str(b)] == 8.0
    # the file itself holds one record per path, not only the reading
    if ext == "jsonl":
        assert len(open(out).read().splitlines()) == 2
    elif ext == "csv":
        assert len(open(out).read().splitlines()) == 3
    else:
        import pyarrow.parquet as pq

        assert pq.read_table(out).num_rows == 2


def test_a_run_that_does_nothing_useful_says_so(tmp_path):
    def cli(*args):
        r = subprocess.run(
            [sys.executable, "-m", "massprop", "batch", *map(str, args)],
            capture_output=True,
            text=True,
        )
        assert "Traceback" not in r.stderr
        return r

    v, f = box()
    write_obj(tmp_path / "a.obj", v, f)
    out = tmp_path / "r.jsonl"
    # a pattern that matches nothing is refused, not a successful empty run
    r = cli(tmp_path / "*.stl", "--out", out)
    assert r.returncode == 1 and "matches no file" in r.stderr
    # every file failing (a material without a unit) is exit 1, with the reason
    r = cli(tmp_path / "a.obj", "--out", out, "--density", "steel", "--no-progress")
    assert r.returncode == 1 and "none of the 1 files" in r.stderr and "unit" in r.stderr
    # an existing results file is neither overwritten silently nor appended to
    r = cli(tmp_path / "a.obj", "--out", out, "--no-progress")
    assert r.returncode == 2 and "--resume continues it, --overwrite replaces it" in r.stderr
    r = cli(tmp_path / "a.obj", "--out", out, "--no-progress", "--overwrite")
    assert r.returncode == 0, r.stderr
    # --no-progress still prints the closing summary
    assert "1 files in" in r.stderr and "1 ok" in r.stderr
    assert len(out.read_text().splitlines()) == 1


def test_a_file_past_the_timeout_gets_a_timeout_record(tmp_path, monkeypatch):
    import massprop._batch.records as records

    v, f = box()
    write_obj(tmp_path / "slow.obj", v, f)
    write_obj(tmp_path / "fast.obj", v, f)
    real = records.compute_file

    def slow(path, request):
        if path.endswith("slow.obj"):
            time.sleep(3.0)
        return real(path, request)

    monkeypatch.setattr(records, "compute_file", slow)
    out = {r["file"]: r for r in massprop.batch([str(tmp_path)], jobs=2, timeout=0.5)}
    assert out[str(tmp_path / "slow.obj")]["status"] == "timeout"
    # it says what became of the work: a thread cannot be stopped, only left
    assert "left to finish in the background" in out[str(tmp_path / "slow.obj")]["error"]
    assert out[str(tmp_path / "fast.obj")]["status"] == "ok"


def test_a_run_that_died_blames_its_file_and_resume_retries_it_alone(tmp_path):
    from massprop._batch.records import started_record
    from massprop._batch.results import read_results, write_batch

    v, f = box()
    a, b = tmp_path / "a.obj", tmp_path / "b.obj"
    write_obj(a, v, f)
    write_obj(b, v, f)
    out = tmp_path / "r.jsonl"
    # what a run that died on a.obj leaves: b done, a only started
    done = next(massprop.batch([str(b)]))
    out.write_text(json.dumps(started_record(str(a))) + "\n" + json.dumps(done) + "\n")
    assert {r["file"]: r["status"] for r in read_results(str(out))}[str(a)] == "started"
    counts = write_batch([str(tmp_path)], str(out), resume=True, progress=False)
    assert counts == {"ok": 1}  # a, retried in a process of its own; b skipped
    records = read_results(str(out))
    assert sorted((r["file"], r["status"]) for r in records) == [(str(a), "ok"), (str(b), "ok")]
    # a finished run leaves one line per file (the `started` lines are gone)
    assert len(out.read_text().splitlines()) == 2
