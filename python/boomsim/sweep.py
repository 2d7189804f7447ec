"""boomsim sweep SWEEP.yaml --out DIR: many runs of one scenario over axes of its keys, on Dask.

The sweep file (docs/tuning.md):

    sweep:
      scenario: ../scenarios/latched_thrust_step.yaml   # relative to the sweep file
      set: {simulation.duration_s: 60}                  # fixed overrides (optional)
      design: lhs                                       # grid (default) | lhs | monte_carlo
      samples: 1000                                     # lhs and monte_carlo
      seed: 7                                           # lhs and monte_carlo
      axes:
        boom.K_x_N_per_m: {loguniform: [500, 8000]}
        boom.B_x_Ns_per_m: {uniform: [5000, 30000]}
      metrics: [surge_excursion_m, boom_force_max_N]    # optional (default: all)
      modes: [surge, heave]                             # optional: latched modes' omega_n, zeta

Each run is identified by the hash of its resolved scenario (the text `boomsim run` writes as
scenario.resolved.yaml). Finished runs go to DIR/runs.jsonl as they come back, so an interrupted
sweep rerun with the same --out skips them. DIR/sweep.csv (a row per run, in the design's order:
inputs, status, message, metrics) is written once every run is done, with numbers in their
shortest round-trip form: the same sweep gives the same bytes on one worker, on all local cores or
on a cluster. Wall times are kept out of it (they differ from run to run) and go to
DIR/sweep_timing.csv and DIR/sweep.json.

Runs go to Dask: by default a local cluster of one single-threaded worker process per core; with
--scheduler tcp://HOST:PORT to an existing cluster whose workers can import boomsim (PYTHONPATH)
and see the same paths. Each worker runs scenarios in-process through the boomsim module, which
keeps wake tables and meshes loaded between runs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import math
import os
import signal
import sys
import time
from dataclasses import dataclass, field

from . import metrics as metric_defs
from .design import Design, read_design
from .strict_yaml import SpecError, load

MARKER = ".boomsim-sweep"
JOURNAL = "runs.jsonl"


@dataclass
class SweepSpec:
    file: str
    name: str
    scenario: str               # absolute path of the base scenario
    base_set: list[str]         # fixed overrides, key=value
    design: Design
    metrics: list[str]
    modes: list[str]
    axis_nodes: dict = field(default_factory=dict)  # axis key -> its node (for located errors)


def set_value(v) -> str:
    """A value as `--set key=value` text: shortest round-trip numbers, quoted number-like texts."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    text = str(v)
    try:
        float(text)
        return json.dumps(text)
    except ValueError:
        return text if text not in ("true", "false", "null", "~", "") else json.dumps(text)


def read_base(m, path: str) -> tuple[str, list[str]]:
    """A workbench file's base scenario (absolute path) and its fixed overrides (key=value), from
    the keys `scenario` (relative to the file) and `set`."""
    base_dir = os.path.dirname(os.path.abspath(path))
    scen_node = m.required("scenario", "the base scenario, relative to this file")
    scenario = os.path.normpath(os.path.join(base_dir, scen_node.string("a scenario file")))
    if not os.path.isfile(scenario):
        raise scen_node.error(repr(scen_node.node.value) + " (no such file: " + scenario + ")",
                              "a scenario file, relative to this file")
    base_set = []
    s = m.get("set")
    if s is not None:
        sm = s.map("a map of scenario keys to values")
        for k in sm.keys():
            base_set.append(f"{k}={set_value(_scalar_value(sm.get(k)))}")
        sm.finish()
    return scenario, base_set


def read_sweep(path: str) -> SweepSpec:
    body = load(path, "sweep")
    m = body.map()
    scenario, base_set = read_base(m, path)
    name_node = m.get("name")
    name = name_node.string() if name_node else os.path.splitext(os.path.basename(path))[0]
    axes_node = m.required("axes", "the scenario keys to vary")
    design = read_design(m, axes_node)
    amap = axes_node.map()
    axis_nodes = {k: amap.key_node(k) for k in amap.keys()}
    names = metric_defs.DEFAULT_METRICS
    mn = m.get("metrics")
    if mn is not None:
        names = []
        for item in mn.items("a list of metric names"):
            n = item.string()
            if n not in metric_defs.METRICS:
                raise item.error(repr(n), "one of the metrics: " + " ".join(metric_defs.METRICS))
            if n in names:
                raise item.error(f"{n!r} a second time", "each metric once")
            names.append(n)
    modes = []
    mo = m.get("modes")
    if mo is not None:
        modes = [i.string("a mode name (surge, heave, ...)") for i in mo.items("a list of modes")]
    m.finish(["name", "scenario", "set", "design", "samples", "seed", "axes", "metrics", "modes"])
    return SweepSpec(path, name, scenario, base_set, design, names, modes, axis_nodes)


def _scalar_value(node):
    if not node.is_scalar():
        raise node.error("a list or map", "a number, a text or true/false")
    text = node.scalar_text()
    if node.node.style is None:
        for conv in (int, float):
            try:
                return conv(text)
            except ValueError:
                pass
    return text


# ------------------------------------------------------------------------------------------
# The runs


def run_case(case: dict) -> dict:
    """One run on a worker: the metrics of the scenario with the case's overrides."""
    import boomsim  # the worker's own copy of the module (and its asset cache)

    t0 = time.perf_counter()
    out = {"index": case["index"], "run_id": case["run_id"], "status": "ok", "message": "",
           "metrics": {}}
    try:
        r = boomsim.run(case["scenario"], case["set"], out=case.get("keep_dir"))
        out["metrics"] = metric_defs.evaluate(r, case["metrics"])
        if case["modes"]:
            report = boomsim.modes(case["scenario"], case["set"])
            out["metrics"].update(metric_defs.mode_metrics(report, case["modes"]))
    except boomsim.InputError as e:
        out["status"] = "input_error"
        out["message"] = str(e)
    except Exception as e:  # a divergence or any other failure of this run: a row, not an abort
        out["status"] = "failed"
        out["message"] = f"{type(e).__name__}: {e}"
    out["wall_time_s"] = time.perf_counter() - t0
    out["worker"] = f"{os.uname().nodename}:{os.getpid()}"
    return out


def run_cases(cases: list[dict]) -> list[dict]:
    """A chunk of runs on one worker, in order (one task for several runs keeps the scheduler's
    share of the cores small)."""
    return [run_case(c) for c in cases]


def chunks_of(todo: list[dict], workers: int) -> list[list[dict]]:
    """Chunks of about a fiftieth of each worker's share (so the progress and the journal stay
    fine-grained), of one run at least and 20 at most."""
    size = max(1, min(20, len(todo) // max(1, 50 * workers)))
    return [todo[i:i + size] for i in range(0, len(todo), size)]


def run_id_of(resolved_text: str) -> str:
    return hashlib.sha256(resolved_text.encode("utf-8")).hexdigest()[:16]


def resolve_ids(batch: list[tuple[str, list[str]]]) -> list[tuple[str, str]]:
    """The run ids of (scenario, overrides) pairs, or the loader's message: ("", message)."""
    import boomsim

    out = []
    for scenario, sets in batch:
        try:
            # The identity needs the text only: the run itself refuses what the build would.
            out.append((run_id_of(boomsim.resolve(scenario, sets, check=False)), ""))
        except boomsim.InputError as e:
            out.append(("", str(e)))
    return out


def check_axes(spec: SweepSpec) -> None:
    """Each axis key must be a key of the base scenario: checked once, located in the sweep
    file, before any run."""
    import boomsim

    first = spec.design.points()[:1]
    for ax, v in zip(spec.design.axes, first[0] if first else []):
        try:
            boomsim.resolve(spec.scenario, spec.base_set + [f"{ax.key}={set_value(v)}"])
        except boomsim.InputError as e:
            if "unknown key" in str(e) or "no such key" in str(e):
                raise spec.axis_nodes[ax.key].error(f"a key the scenario does not have ({e})",
                                                    "a key of the base scenario") from None


def build_cases(spec: SweepSpec, out_dir: str, keep_runs: bool, resolve_many):
    """The design's runs with their overrides and identities (resolve_many maps batches of
    (scenario, overrides) to run ids, on the workers); the ones that do not resolve come back as
    finished rows of status input_error (nothing to run)."""
    points = spec.design.points()
    sets_of = [spec.base_set + [f"{a.key}={set_value(v)}" for a, v in zip(spec.design.axes, p)]
               for p in points]
    ids = resolve_many([(spec.scenario, s) for s in sets_of])
    cases, done_rows = [], []
    seen: dict[str, int] = {}
    for i, (point, sets, (rid, message)) in enumerate(zip(points, sets_of, ids)):
        if not rid:
            done_rows.append({"index": i, "inputs": point, "run_id": "", "status": "input_error",
                              "message": message, "metrics": {}, "wall_time_s": 0.0,
                              "worker": ""})
            continue
        case = {"index": i, "run_id": rid, "scenario": spec.scenario, "set": sets,
                "metrics": spec.metrics, "modes": spec.modes, "inputs": point}
        if keep_runs:
            case["keep_dir"] = os.path.join(out_dir, "runs", f"{i:06d}-{rid}")
        if rid in seen:
            case["duplicate_of"] = seen[rid]
        seen.setdefault(rid, i)
        cases.append(case)
    return cases, done_rows


def distributed_resolver(client, batch_size: int = 50):
    def resolve_many(pairs):
        batches = [pairs[i:i + batch_size] for i in range(0, len(pairs), batch_size)]
        out = []
        for part in client.gather(client.map(resolve_ids, batches, pure=False)):
            out.extend(part)
        return out
    return resolve_many


# ------------------------------------------------------------------------------------------
# The output folder


def prepare_out(out_dir: str) -> None:
    """Creates DIR, or takes a sweep folder back; refuses a folder boomsim did not write."""
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise UsageError(f"--out {out_dir}: found a file that is not a folder, expected a folder "
                         "for the sweep's outputs")
    if os.path.isdir(out_dir) and os.listdir(out_dir) and \
            not os.path.isfile(os.path.join(out_dir, MARKER)):
        raise UsageError(f"--out {out_dir}: found a folder with files boomsim did not write, "
                         "expected a new folder or one a sweep wrote (it holds " + MARKER + ")")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, MARKER), "w", encoding="utf-8") as f:
        f.write("boomsim sweep folder: runs.jsonl is the journal of finished runs\n")


def read_journal(out_dir: str) -> dict[str, dict]:
    """Finished runs by run_id (a truncated last line, from an interruption, is ignored)."""
    done = {}
    path = os.path.join(out_dir, JOURNAL)
    if not os.path.isfile(path):
        return done
    with open(path, encoding="utf-8") as f:
        for line in f:
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(r, dict) and r.get("run_id"):
                done[r["run_id"]] = r
    return done


def _atomic_write(path: str, text: str) -> None:
    tmp = path + ".partial"
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def number_text(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else repr(v)
    return str(v)


def csv_field(text: str) -> str:
    if any(c in text for c in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def metric_columns(spec: SweepSpec) -> list[str]:
    return spec.metrics + metric_defs.mode_columns(spec.modes)


def sweep_csv(spec: SweepSpec, rows: list[dict]) -> str:
    cols = metric_columns(spec)
    header = ["index", "run_id", "status"] + [a.key for a in spec.design.axes] + cols + ["message"]
    lines = [",".join(csv_field(h) for h in header)]
    for r in sorted(rows, key=lambda r: r["index"]):
        m = r.get("metrics", {})
        fields = [str(r["index"]), r["run_id"], r["status"]]
        fields += [number_text(v) for v in r["inputs"]]
        fields += [number_text(m.get(c, float("nan"))) if not metric_defs.is_text(c)
                   else str(m.get(c, "")) for c in cols]
        fields.append(r.get("message", ""))
        lines.append(",".join(csv_field(f) for f in fields))
    return "\n".join(lines) + "\n"


def statistics(spec: SweepSpec, rows: list[dict]) -> dict:
    import numpy as np

    out = {}
    for c in metric_columns(spec):
        if metric_defs.is_text(c):
            continue
        v = np.array([r["metrics"].get(c, float("nan")) for r in rows if r["status"] == "ok"],
                     dtype=float)
        v = v[np.isfinite(v)]
        if not len(v):
            out[c] = {"count": 0}
            continue
        out[c] = {"count": int(len(v)), "min": float(v.min()), "max": float(v.max()),
                  "mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
                  "p5": float(np.percentile(v, 5)), "p50": float(np.percentile(v, 50)),
                  "p95": float(np.percentile(v, 95))}
    return out


# ------------------------------------------------------------------------------------------
# Progress


class Progress:
    def __init__(self, total: int, quiet: bool):
        self.total, self.quiet = total, quiet
        self.done = self.failed = 0
        self.t0 = time.monotonic()
        self.last = 0.0
        self.tty = sys.stderr.isatty()

    def add(self, failed: bool, count: int = 1) -> None:
        self.done += count
        self.failed += count if failed else 0
        self.show()

    def show(self, final: bool = False) -> None:
        if self.quiet:
            return
        now = time.monotonic()
        if not final and not self.tty and now - self.last < 5.0:
            return
        if not final and self.tty and now - self.last < 0.1:
            return
        self.last = now
        elapsed = now - self.t0
        left = "" if self.done == 0 else \
            f", {_clock(elapsed / self.done * (self.total - self.done))} left"
        width = 30
        filled = width * self.done // max(self.total, 1)
        bar = "[" + "#" * filled + "." * (width - filled) + "] "
        text = (f"sweep: {bar}{self.done}/{self.total} runs, {self.failed} failed"
                f"{left if not final else ''}, {_clock(elapsed)} elapsed")
        if self.tty:
            sys.stderr.write("\r" + text + ("\n" if final else ""))
        else:
            sys.stderr.write(text + "\n")
        sys.stderr.flush()


def _clock(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


# ------------------------------------------------------------------------------------------
# Dask


def make_client(scheduler: str | None, workers: int | None):
    """A Dask client: on the cluster at `scheduler`, or on a local cluster of single-threaded
    worker processes (one per core unless told)."""
    import dask
    from distributed import Client, LocalCluster

    for name in ("distributed", "distributed.nanny", "distributed.scheduler", "distributed.worker",
                 "distributed.core", "distributed.http.proxy", "tornado"):
        logging.getLogger(name).setLevel(logging.ERROR)
    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), None, scheduler
        except (OSError, TimeoutError, ValueError) as e:
            raise UsageError(f"--scheduler {scheduler}: found no Dask scheduler there ({e}), "
                             "expected the address of a running scheduler, tcp://HOST:PORT") \
                from None
    # The local workers are new processes: they import boomsim from where this process did.
    pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    paths = [pkg_parent] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    os.environ["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
    n = workers or os.cpu_count() or 1
    dask.config.set({"distributed.worker.daemon": False,
                     "distributed.admin.tick.limit": "60s"})
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster, f"local:{n}"


def close_client(client, cluster) -> None:
    """Closes what make_client opened: the client, and the local cluster if it made one."""
    client.close()
    if cluster is not None:
        cluster.close()


class UsageError(Exception):
    pass


class Interrupted(Exception):
    pass


def run_sweep(spec: SweepSpec, out_dir: str, *, scheduler=None, workers=None, keep_runs=False,
              quiet=False) -> dict:
    """Runs the sweep into out_dir and returns sweep.json's content."""
    t_start = time.monotonic()
    phases = {}
    check_axes(spec)
    client, cluster, scheduler_text = make_client(scheduler, workers)
    try:
        prepare_out(out_dir)
    except UsageError:
        close_client(client, cluster)
        raise
    phases["start_s"] = time.monotonic() - t_start
    try:
        cases, rows = build_cases(spec, out_dir, keep_runs, distributed_resolver(client))
        phases["identities_s"] = time.monotonic() - t_start - sum(phases.values())
        journal = read_journal(out_dir)
        todo, reused = [], 0
        for c in cases:
            prev = journal.get(c["run_id"])
            if prev is not None and (not keep_runs or os.path.isdir(c["keep_dir"]) or
                                     prev["status"] != "ok"):
                rows.append({**prev, "index": c["index"], "inputs": c["inputs"]})
                reused += 1
            elif "duplicate_of" in c:
                rows.append({"index": c["index"], "inputs": c["inputs"],
                             "duplicate_of": c["duplicate_of"], "run_id": c["run_id"]})
            else:
                todo.append(c)
        n_unresolved = len(rows) - reused - sum(1 for r in rows if "duplicate_of" in r)
        progress = Progress(len(cases) + n_unresolved, quiet)
        progress.add(False, count=len(rows) - n_unresolved)
        progress.add(True, count=n_unresolved)
        if todo:
            from distributed import as_completed

            n_workers = max(1, len(client.scheduler_info().get("workers", {})))
            futures = client.map(run_cases, chunks_of(todo, n_workers), pure=False)
            by_index = {c["index"]: c for c in todo}
            with open(os.path.join(out_dir, JOURNAL), "a", encoding="utf-8") as jf:
                for fut in as_completed(futures):
                    for r in fut.result():
                        jf.write(json.dumps({k: r[k] for k in ("run_id", "status", "message",
                                                               "metrics", "wall_time_s",
                                                               "worker")},
                                            allow_nan=True) + "\n")
                        rows.append({**r, "inputs": by_index[r["index"]]["inputs"]})
                        progress.add(r["status"] != "ok")
                    jf.flush()
        phases["runs_s"] = time.monotonic() - t_start - sum(phases.values())
        # Duplicates (two design points resolving to the same scenario) share their twin's
        # result.
        by_id = {r["run_id"]: r for r in rows if "status" in r and r.get("run_id")}
        for r in rows:
            if "duplicate_of" in r:
                twin = by_id[r["run_id"]]
                r.update({k: twin[k] for k in ("status", "message", "metrics")})
                r["wall_time_s"], r["worker"] = 0.0, twin.get("worker", "")
        progress.show(final=True)
        rows.sort(key=lambda r: r["index"])
        _atomic_write(os.path.join(out_dir, "sweep.csv"), sweep_csv(spec, rows))
        timing = ["index,run_id,wall_time_s,worker"] + [
            f"{r['index']},{r['run_id']},{number_text(float(r.get('wall_time_s', 0.0)))},"
            f"{csv_field(r.get('worker', ''))}" for r in rows]
        _atomic_write(os.path.join(out_dir, "sweep_timing.csv"), "\n".join(timing) + "\n")
        from . import plots

        # The plots are drawn on the workers too, each a task.
        t_plots = time.monotonic()
        drawn = plots.sweep_plots(spec, rows, os.path.join(out_dir, "plots"),
                                  mapper=lambda f, jobs: client.gather(client.map(f, jobs,
                                                                                  pure=False)))
        phases["plots_s"] = time.monotonic() - t_plots
    except KeyboardInterrupt:
        raise Interrupted() from None
    finally:
        close_client(client, cluster)
    summary = sweep_json(spec, rows, scheduler_text, reused, time.monotonic() - t_start)
    summary["plots"] = drawn
    summary["phase_wall_time_s"] = phases
    _atomic_write(os.path.join(out_dir, "sweep.json"), json.dumps(summary, indent=2) + "\n")
    return summary


def sweep_json(spec: SweepSpec, rows, scheduler_text, reused, wall_s) -> dict:
    import boomsim

    with open(spec.file, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    walls = sorted(float(r.get("wall_time_s", 0.0)) for r in rows if r.get("worker"))
    counts: dict[str, int] = {}
    for r in rows:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    return {
        "kind": "boomsim sweep",
        "name": spec.name,
        "sweep_file": os.path.abspath(spec.file),
        "sweep_file_sha256": sha,
        "base_scenario": spec.scenario,
        "base_set": spec.base_set,
        "design": spec.design.describe(),
        "metrics": {c: (metric_defs.METRICS[c][0] if c in metric_defs.METRICS else c)
                    for c in metric_columns(spec)},
        "runs": len(rows),
        "status_counts": counts,
        "reused_from_journal": reused,
        "statistics": statistics(spec, rows),
        "provenance": {"boomsim_version": getattr(boomsim, "__version__", "unknown"),
                       "python": sys.version.split()[0], "scheduler": scheduler_text},
        "wall_time_s": wall_s,
        "run_wall_time_s": {"median": walls[len(walls) // 2] if walls else 0.0,
                            "max": walls[-1] if walls else 0.0},
    }


# ------------------------------------------------------------------------------------------
# Command line


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f"boomsim: error: {message} (see boomsim {self.prog.split()[-1]} "
                         "--help)\n")
        sys.exit(2)

    def add_dask_options(self) -> None:
        """--scheduler and --workers, which the sweep and the fit share."""
        self.add_argument("--scheduler", help="address of a running Dask scheduler, "
                          "tcp://HOST:PORT (default: a local cluster)")
        self.add_argument("--workers", type=int,
                          help="local worker processes (default: one per core)")

    def parse_workbench_args(self, argv):
        """The arguments, --workers checked; SIGTERM then stops the command as Ctrl-C does."""
        a = self.parse_args(argv)
        if a.workers is not None and a.workers < 1:
            self.error(f"--workers: found {a.workers}, expected 1 or more")
        signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
        return a


def main(argv=None) -> int:
    p = _Parser(prog="boomsim sweep",
                description="Run a scenario over axes of its keys (grid, Latin hypercube or "
                            "Monte-Carlo) on Dask and record the metrics of every run.",
                epilog="Exit status: 0 success (failed runs are rows of sweep.csv), 2 bad input "
                       "or usage, 130 interrupted (rerun the same command to continue).")
    p.add_argument("sweep_file", help="sweep file (YAML)")
    p.add_argument("--out", required=True, help="output folder (created; a sweep folder is "
                   "taken back and its finished runs skipped)")
    p.add_dask_options()
    p.add_argument("--keep-runs", action="store_true",
                   help="keep each run's folder in OUT/runs (default: metrics only)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    a = p.parse_workbench_args(argv)
    try:
        spec = read_sweep(a.sweep_file)
        s = run_sweep(spec, a.out, scheduler=a.scheduler, workers=a.workers,
                      keep_runs=a.keep_runs, quiet=a.quiet)
    except (SpecError, UsageError) as e:
        sys.stderr.write(f"boomsim: error: {e}\n")
        return 2
    except Interrupted:
        sys.stderr.write(f"\nboomsim: sweep interrupted; the finished runs are in {a.out}/"
                         f"{JOURNAL}: rerun the same command to continue\n")
        return 130
    except KeyboardInterrupt:
        sys.stderr.write("\nboomsim: sweep interrupted\n")
        return 130
    if not a.quiet:
        c = s["status_counts"]
        print(f"{s['name']}: {s['runs']} runs ({', '.join(f'{v} {k}' for k, v in c.items())}) "
              f"in {s['wall_time_s']:.1f} s; {a.out}/sweep.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
