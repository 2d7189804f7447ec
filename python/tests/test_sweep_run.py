"""boomsim sweep end to end, through the command a user types: its files, its determinism on one
and on two local workers, taking an interrupted sweep back, failed runs as rows, and its refusals.
"""

import csv
import json
import math
import os
import shutil
import subprocess
import textwrap
import time

import numpy as np
import pytest

import boomsim

# build/python/boomsim/__init__.py -> build/boomsim (ctest names it in BOOMSIM_EXE).
PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(boomsim.__file__)))
BOOMSIM = os.environ.get("BOOMSIM_EXE", os.path.join(os.path.dirname(PACKAGE_PARENT), "boomsim"))
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIO = os.path.join(SOURCE, "scenarios", "latched_thrust_step.yaml")


def sweep_file(tmp_path, axes, extra="", name="s.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(f"""\
        sweep:
          scenario: {SCENARIO}
          set: {{simulation.duration_s: 12}}
        """) + textwrap.indent(textwrap.dedent(axes), "  ") + textwrap.indent(
        textwrap.dedent(extra), "  "))
    return str(p)


def run(*args):
    return subprocess.run([BOOMSIM, *args], capture_output=True, text=True, timeout=600)


GRID = """\
    axes:
      boom.K_x_N_per_m: [1500, 3000]
      boom.B_x_Ns_per_m: {linspace: [10000, 20000, 2]}
    metrics: [surge_excursion_m, boom_force_max_N, time_latched_s, disconnects]
    """


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_a_grid_sweep_gives_the_same_bytes_on_one_and_two_workers(tmp_path):
    f = sweep_file(tmp_path, GRID)
    one, two = tmp_path / "one", tmp_path / "two"
    r1 = run("sweep", f, "--out", str(one), "--workers", "1", "--keep-runs", "--quiet")
    assert r1.returncode == 0, r1.stderr
    r2 = run("sweep", f, "--out", str(two), "--workers", "2", "--quiet")
    assert r2.returncode == 0, r2.stderr
    assert (one / "sweep.csv").read_bytes() == (two / "sweep.csv").read_bytes()
    rows = rows_of(one / "sweep.csv")
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert [(float(r["boom.K_x_N_per_m"]), float(r["boom.B_x_Ns_per_m"])) for r in rows] == [
        (1500, 10000), (1500, 20000), (3000, 10000), (3000, 20000)]
    # Each row's metrics are those of its own run, checked from that run's kept files.
    for r in rows:
        run_dir = one / "runs" / f"{int(r['index']):06d}-{r['run_id']}"
        with open(run_dir / "timeseries.csv", newline="") as fh:
            ts = list(csv.DictReader(fh))
        F = max(math.sqrt(sum(float(row[f"F_OB_boom_{a}_N"]) ** 2 for a in "xyz")) for row in ts)
        assert float(r["boom_force_max_N"]) == pytest.approx(F, rel=1e-9)
        summary = json.loads((run_dir / "summary.json").read_text())
        assert float(r["surge_excursion_m"]) == summary["surge_excursion_m"]
        assert f"K_x_N_per_m={r['boom.K_x_N_per_m']}" in " ".join(
            summary["provenance"]["set_overrides"])
    j = json.loads((one / "sweep.json").read_text())
    assert j["design"]["kind"] == "grid" and j["runs"] == 4
    assert j["statistics"]["surge_excursion_m"]["count"] == 4
    assert j["plots"] and all((one / p).is_file() for p in j["plots"])
    assert (one / "plots" / "heatmap_surge_excursion_m.png").is_file()


def test_an_interrupted_sweep_rerun_skips_the_runs_already_done(tmp_path):
    f = sweep_file(tmp_path, GRID)
    out = tmp_path / "out"
    assert run("sweep", f, "--out", str(out), "--workers", "1", "--quiet").returncode == 0
    full = (out / "sweep.csv").read_bytes()
    # As if stopped after two runs: the journal holds two finished runs and a torn line, and the
    # results file was never written.
    lines = (out / "runs.jsonl").read_text().splitlines()
    (out / "runs.jsonl").write_text("\n".join(lines[:2]) + "\n" + lines[2][:15])
    (out / "sweep.csv").unlink()
    r = run("sweep", f, "--out", str(out), "--workers", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "sweep.json").read_text())["reused_from_journal"] == 2
    assert (out / "sweep.csv").read_bytes() == full


def test_a_run_that_fails_is_a_row_and_the_sweep_goes_on(tmp_path):
    f = sweep_file(tmp_path, """\
        axes:
          boom.K_x_N_per_m: [2000, -5]
        metrics: [surge_excursion_m]
        """)
    out = tmp_path / "out"
    r = run("sweep", f, "--out", str(out), "--workers", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    rows = rows_of(out / "sweep.csv")
    assert rows[0]["status"] == "ok" and float(rows[0]["surge_excursion_m"]) > 0
    assert rows[1]["status"] == "input_error"
    assert "K_x_N_per_m" in rows[1]["message"] and rows[1]["surge_excursion_m"] == "nan"


def test_the_sweep_refuses_a_folder_it_did_not_write_and_a_key_the_scenario_lacks(tmp_path):
    f = sweep_file(tmp_path, GRID)
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    r = run("sweep", f, "--out", str(foreign), "--quiet")
    assert r.returncode == 2
    assert r.stderr.startswith("boomsim: error: --out") and "did not write" in r.stderr
    assert sorted(os.listdir(foreign)) == ["notes.txt"]
    bad = sweep_file(tmp_path, "axes:\n  boom.K_y_N_per_m: [1, 2]\n", name="bad.yaml")
    r = run("sweep", bad, "--out", str(tmp_path / "b"), "--quiet")
    assert r.returncode == 2
    assert f"{bad}:5:" in r.stderr and "sweep.axes.boom.K_y_N_per_m" in r.stderr, r.stderr
    r = run("sweep", bad)
    assert r.returncode == 2 and r.stderr.startswith("boomsim: error:") and len(
        r.stderr.strip().splitlines()) == 1


def test_a_sweep_on_a_dask_cluster_gives_the_local_bytes(tmp_path):
    """The cluster path for real: a scheduler and two workers on the loopback interface."""
    sched_exe = shutil.which("dask-scheduler", path="/usr/bin")
    worker_exe = shutil.which("dask-worker", path="/usr/bin")
    assert sched_exe and worker_exe, "Debian's python3-distributed provides both"
    f = sweep_file(tmp_path, GRID)
    env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT)
    info = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([sched_exe, "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(info)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not (info.exists() and info.read_text().strip()):
            assert procs[0].poll() is None, "dask-scheduler exited"
            assert time.monotonic() < deadline, "dask-scheduler did not start in 60 s"
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for _ in range(2):
            procs.append(subprocess.Popen([worker_exe, address, "--nthreads", "1",
                                           "--no-dashboard", "--host", "127.0.0.1"], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        cluster = tmp_path / "cluster"
        r = run("sweep", f, "--out", str(cluster), "--scheduler", address, "--quiet")
        assert r.returncode == 0, r.stderr
        local = tmp_path / "local"
        assert run("sweep", f, "--out", str(local), "--workers", "2",
                   "--quiet").returncode == 0
        assert (cluster / "sweep.csv").read_bytes() == (local / "sweep.csv").read_bytes()
        j = json.loads((cluster / "sweep.json").read_text())
        assert j["provenance"]["scheduler"] == address
        timing = rows_of(cluster / "sweep_timing.csv")
        assert len({t["worker"] for t in timing}) >= 1
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_lhs_sweep_over_the_nine_parameters_records_every_run(tmp_path):
    f = sweep_file(tmp_path, """\
        design: lhs
        samples: 6
        seed: 42
        axes:
          boom.K_rtheta_Nm_per_rad: {uniform: [0, 2.0e6]}
          boom.B_rtheta_Nms_per_rad: {uniform: [1.0e6, 4.0e6]}
          boom.K_rpsi_Nm_per_rad: {uniform: [0, 2.0e6]}
          boom.B_rpsi_Nms_per_rad: {uniform: [1.0e6, 4.0e6]}
          boom.K_x_N_per_m: {loguniform: [1000, 8000]}
          boom.B_x_Ns_per_m: {loguniform: [5000, 40000]}
          boom.F_rmpinit: {uniform: [0.1, 1.0]}
          boom.M_rmpinit: {uniform: [0.1, 1.0]}
          boom.t_rmp_s: {uniform: [0.5, 4.0]}
        """)
    out = tmp_path / "out"
    r = run("sweep", f, "--out", str(out), "--workers", "2", "--quiet")
    assert r.returncode == 0, r.stderr
    rows = rows_of(out / "sweep.csv")
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    kx = np.array([float(r["boom.K_x_N_per_m"]) for r in rows])
    # One sample per sixth of the log range (the Latin hypercube's strata).
    strata = np.floor((np.log(kx) - math.log(1000)) / (math.log(8000) - math.log(1000)) * 6)
    assert sorted(strata.astype(int)) == list(range(6))
    assert any((out / "plots").glob("parallel_*.png"))


def test_a_scheduler_that_is_not_there_is_a_usage_error_and_nothing_is_written(tmp_path):
    f = sweep_file(tmp_path, GRID)
    out = tmp_path / "out"
    r = run("sweep", f, "--out", str(out), "--scheduler", "tcp://127.0.0.1:1", "--quiet")
    assert r.returncode == 2
    assert r.stderr.startswith("boomsim: error: --scheduler tcp://127.0.0.1:1: found no Dask "
                               "scheduler there"), r.stderr
    assert not out.exists()
