"""boomsim fit FIT.yaml --out DIR: the values of chosen scenario parameters that reach a target.

The fit file (docs/tuning.md):

    fit:
      scenario: ../scenarios/latched_thrust_step.yaml   # relative to the fit file
      set: {simulation.duration_s: 60}                  # fixed overrides (optional)
      parameters:                                       # the free parameters: any numeric keys
        boom.K_x_N_per_m: {start: 3000, min: 500, max: 20000}
        boom.B_x_Ns_per_m: {start: 10000, min: 1000, max: 100000}
      target:                                           # one of:
        modes:                                          #   latched-mode properties
          surge: {wn_radps: 0.25, zeta: 0.7}            #     equal to
          heave: {zeta_min: 0.5}                        #     at least (also wn_min_radps, ...)
        history:                                        #   a recorded time history
          file: flight_test.csv                         #     boomsim's column names, t_s first
          channels: {dp_TB_uarrsi_x_m: 1.0, F_OB_boom_x_N: 1.0e-4}   # weight per channel
          from_s: 5                                     #     (optional) the window compared
          to_s: 60

The residuals: for an equality mode target (value - target) / target; for a bound, how far the
value is on the wrong side of it, relative to it (zero when met); for a history, each channel's
simulated value at the record's times (linear interpolation) minus the recorded one, times its
weight, over the square root of the number of samples. Solved by scipy.optimize.least_squares
(trust-region reflective, within the bounds), on the parameters scaled by their starts. The
Jacobian is a forward difference whose evaluations run in parallel on Dask.

Reported: the fitted values, the residual of every target, and, from the Jacobian at the solution,
the parameters' standard errors (for a history: s^2 (J^T J)^-1 with s^2 the residual variance per
degree of freedom) and their correlation matrix, which shows the knobs the data cannot separate.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from .strict_yaml import Node, SpecError, load
from .sweep import (UsageError, _atomic_write, _Parser, close_client, make_client, read_base,
                    set_value)

_MODE_FIELDS = {"wn_radps": ("wn_radps", "eq"), "zeta": ("zeta", "eq"),
                "wn_min_radps": ("wn_radps", "min"), "wn_max_radps": ("wn_radps", "max"),
                "zeta_min": ("zeta", "min"), "zeta_max": ("zeta", "max")}


@dataclass
class Parameter:
    key: str
    start: float
    lo: float
    hi: float


@dataclass
class ModeTarget:
    mode: str
    field: str    # wn_radps | zeta
    kind: str     # eq | min | max
    value: float

    @property
    def name(self) -> str:
        suffix = {"eq": "", "min": " (at least)", "max": " (at most)"}[self.kind]
        return f"{self.mode}.{self.field}{suffix}"


@dataclass
class History:
    file: str
    t_s: np.ndarray
    channels: dict[str, np.ndarray]
    weights: dict[str, float]


@dataclass
class FitSpec:
    file: str
    scenario: str
    base_set: list[str]
    parameters: list[Parameter]
    mode_targets: list[ModeTarget] = field(default_factory=list)
    history: History | None = None


def read_fit(path: str) -> FitSpec:
    body = load(path, "fit")
    m = body.map()
    base_dir = os.path.dirname(os.path.abspath(path))
    scenario, base_set = read_base(m, path)
    pn = m.required("parameters", "the free parameters").map("a map of scenario keys")
    if not pn.keys():
        raise pn.owner.error("an empty map", "one free parameter or more")
    params = []
    for k in pn.keys():
        pm = pn.get(k).map("a map with start, min and max")
        start = pm.required("start", "the first guess").number()
        lo = pm.required("min", "the lower bound").number()
        hi = pm.required("max", "the upper bound").number()
        pm.finish(["start", "min", "max"])
        if not lo < hi:
            raise pm.get("max").error(repr(hi), f"a maximum above the minimum {lo!r}")
        if not lo <= start <= hi:
            raise pm.get("start").error(repr(start), f"a start within [{lo!r}, {hi!r}]")
        if start == 0.0:
            raise pm.get("start").error("0", "a non-zero start (the parameters are scaled by it)")
        params.append(Parameter(k, start, lo, hi))
    pn.finish()
    tn = m.required("target", "modes or history")
    tm = tn.map("a map with modes or history")
    spec = FitSpec(path, scenario, base_set, params)
    if tm.has("modes") == tm.has("history"):
        raise tn.error("a target with " + (" and ".join(tm.keys()) or "no key"),
                       "exactly one of modes, history")
    if tm.has("modes"):
        mm = tm.get("modes").map("a map of mode names to their targets")
        for mode in mm.keys():
            fm = mm.get(mode).map("a map of wn_radps, zeta, wn_min_radps, ... to numbers")
            for f in fm.keys():
                if f not in _MODE_FIELDS:
                    raise fm.key_node(f).error(f"unknown key '{f}'",
                                               "one of the known keys: " + " ".join(_MODE_FIELDS))
                field_name, kind = _MODE_FIELDS[f]
                spec.mode_targets.append(ModeTarget(mode, field_name, kind,
                                                    fm.get(f).number(0.0, lo_open=True)))
            fm.finish()
        mm.finish()
    else:
        spec.history = _read_history(tm.get("history"), base_dir)
    tm.finish(["modes", "history"])
    n_res = len(spec.mode_targets) if spec.mode_targets else sum(
        len(spec.history.t_s) for _ in spec.history.channels)
    if n_res == 0:
        raise tn.error("no targets", "one target or more")
    m.finish(["scenario", "set", "parameters", "target"])
    return spec


def _read_history(node: Node, base_dir: str) -> History:
    hm = node.map("a map with file and channels")
    fn = hm.required("file", "the recorded time history (CSV)")
    path = os.path.normpath(os.path.join(base_dir, fn.string("a CSV file")))
    cn = hm.required("channels", "the channels to match, with their weights").map(
        "a map of column names to weights")
    weights = {k: cn.get(k).number(0.0, lo_open=True) for k in cn.keys()}
    cn.finish()
    if not weights:
        raise cn.owner.error("an empty map", "one channel or more")
    lo = hm.get("from_s")
    hi = hm.get("to_s")
    t_lo = lo.number() if lo is not None else -math.inf
    t_hi = hi.number() if hi is not None else math.inf
    hm.finish(["file", "channels", "from_s", "to_s"])
    table = _read_csv(path, fn, list(weights), cn)
    t = table["t_s"]
    keep = (t >= t_lo) & (t <= t_hi)
    if keep.sum() < 2:
        raise (hi or lo or fn).error(f"{int(keep.sum())} samples in the window",
                                     "two samples or more")
    return History(path, t[keep], {k: table[k][keep] for k in weights}, weights)


def _read_csv(path: str, node: Node, channels: list[str], channels_node) -> dict:
    import csv

    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise node.error(f"{path} ({e.strerror})", "a readable CSV file") from None
    except UnicodeDecodeError:
        raise node.error(f"{path}: invalid UTF-8", "a CSV file of UTF-8 text") from None
    if not rows:
        raise node.error(f"{path}: an empty file", "a header line and rows")
    header = rows[0]
    need = ["t_s"] + channels
    for c in need:
        if c not in header:
            where = channels_node.key_node(c) if c != "t_s" else node
            raise where.error(f"no column '{c}' in {path}",
                              "a column of the record (boomsim's column names)")
    idx = {c: header.index(c) for c in need}
    out = {c: np.empty(len(rows) - 1) for c in need}
    for i, row in enumerate(rows[1:]):
        for c, j in idx.items():
            try:
                out[c][i] = float(row[j])
            except (ValueError, IndexError):
                raise SpecError(path, i + 2, j + 1, c, repr(row[j]) if j < len(row) else
                                "a short row", "a number") from None
            if not math.isfinite(out[c][i]):
                raise SpecError(path, i + 2, j + 1, c, row[j], "a finite number")
    if np.any(np.diff(out["t_s"]) <= 0):
        bad = int(np.argmax(np.diff(out["t_s"]) <= 0)) + 3
        raise SpecError(path, bad, idx["t_s"] + 1, "t_s", "a time not after the previous row's",
                        "increasing times")
    return out


# ------------------------------------------------------------------------------------------
# Evaluations (on the workers)


def evaluate(task: dict) -> dict:
    """One evaluation of the model at a parameter vector: what the residuals need."""
    import boomsim

    sets = task["set"]
    out = {"ok": True, "message": ""}
    try:
        if task["kind"] == "modes":
            rep = boomsim.modes(task["scenario"], sets)
            out["modes"] = {m["name"]: {"wn_radps": m["wn_radps"], "zeta": m["zeta"]}
                            for m in rep.get("modes", [])}
        else:
            r = boomsim.run(task["scenario"], sets)
            out["t_s"] = r.timeseries["t_s"].tolist()
            out["channels"] = {c: r.timeseries[c].tolist() for c in task["channels"]
                               if c in r.timeseries}
    except Exception as e:
        out = {"ok": False, "message": f"{type(e).__name__}: {e}"}
    return out


class Problem:
    """The residual function of a fit, evaluated through a Dask client, cached by point."""

    def __init__(self, spec: FitSpec, client):
        self.spec, self.client = spec, client
        self.scale = np.array([p.start for p in spec.parameters])
        self.cache: dict[tuple, np.ndarray] = {}
        self.evaluations = 0

    def values(self, z: np.ndarray) -> np.ndarray:
        return z * self.scale

    def task(self, x: np.ndarray) -> dict:
        sets = self.spec.base_set + [f"{p.key}={set_value(float(v))}"
                                     for p, v in zip(self.spec.parameters, x)]
        kind = "modes" if self.spec.mode_targets else "history"
        t = {"kind": kind, "scenario": self.spec.scenario, "set": sets}
        if kind == "history":
            t["channels"] = list(self.spec.history.channels)
        return t

    def residuals_of(self, result: dict) -> np.ndarray:
        if not result["ok"]:
            raise RuntimeError("an evaluation failed: " + result["message"])
        if self.spec.mode_targets:
            r = []
            for t in self.spec.mode_targets:
                mode = _find_mode(result["modes"], t.mode)
                if mode is None:
                    raise RuntimeError(f"the model has no mode '{t.mode}' (it has: "
                                       + ", ".join(result["modes"]) + ")")
                v = mode[t.field]
                d = (v - t.value) / t.value
                r.append(d if t.kind == "eq" else (min(d, 0.0) if t.kind == "min" else max(d, 0.0)))
            return np.array(r)
        h = self.spec.history
        ts = np.array(result["t_s"])
        parts = []
        for c, rec in h.channels.items():
            if c not in result["channels"]:
                raise RuntimeError(f"the run has no column '{c}'")
            sim = np.interp(h.t_s, ts, np.array(result["channels"][c]))
            parts.append(h.weights[c] * (sim - rec) / math.sqrt(len(rec)))
        return np.concatenate(parts)

    def many(self, zs: list[np.ndarray]) -> list[np.ndarray]:
        keys = [tuple(np.round(z, 15)) for z in zs]
        todo = [(k, z) for k, z in zip(keys, zs) if k not in self.cache]
        if todo:
            futures = self.client.map(evaluate, [self.task(self.values(z)) for _, z in todo],
                                      pure=False)
            for (k, _), res in zip(todo, self.client.gather(futures)):
                self.cache[k] = self.residuals_of(res)
            self.evaluations += len(todo)
        return [self.cache[k] for k in keys]

    def fun(self, z):
        return self.many([np.asarray(z, dtype=float)])[0]

    def jac(self, z, *_):
        z = np.asarray(z, dtype=float)
        h = 1e-4 * np.maximum(np.abs(z), 1e-3)
        pts = [z] + [z + h[i] * np.eye(len(z))[i] for i in range(len(z))]
        vals = self.many(pts)
        return np.column_stack([(vals[i + 1] - vals[0]) / h[i] for i in range(len(z))])


def _find_mode(modes: dict, name: str):
    slug = "_".join(name.lower().split())
    for k, v in modes.items():
        if "_".join(k.lower().split()) == slug:
            return v
    return None


def solve(spec: FitSpec, client) -> dict:
    from scipy.optimize import least_squares

    prob = Problem(spec, client)
    z0 = np.ones(len(spec.parameters))
    lo = np.array([p.lo for p in spec.parameters]) / prob.scale
    hi = np.array([p.hi for p in spec.parameters]) / prob.scale
    lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)  # a negative start flips the scaled bounds
    t0 = time.monotonic()
    res = least_squares(prob.fun, z0, jac=prob.jac, bounds=(lo, hi), method="trf",
                        x_scale=1.0, xtol=1e-10, ftol=1e-12, gtol=1e-12, max_nfev=200)
    x = prob.values(res.x)
    r0 = prob.fun(z0)
    r = prob.fun(res.x)
    J = prob.jac(res.x) / prob.scale  # d r / d x in the parameters' own units
    n, m = len(x), len(r)
    out = {"kind": "boomsim fit", "fit_file": os.path.abspath(spec.file),
           "scenario": spec.scenario, "base_set": spec.base_set,
           "status": res.message, "success": bool(res.success), "evaluations": prob.evaluations,
           "wall_time_s": time.monotonic() - t0, "cost_start": float(0.5 * r0 @ r0),
           "cost": float(0.5 * r @ r),
           "parameters": [{"key": p.key, "start": p.start, "min": p.lo, "max": p.hi,
                           "value": float(v)} for p, v in zip(spec.parameters, x)]}
    JtJ = J.T @ J
    try:
        inv = np.linalg.inv(JtJ)
        d = np.sqrt(np.abs(np.diag(inv)))
        corr = inv / np.outer(d, d)
        out["correlation"] = {"keys": [p.key for p in spec.parameters],
                              "matrix": [[float(v) for v in row] for row in corr]}
        if spec.history is not None and m > n:
            s2 = float(r @ r) / (m - n)
            for p, e in zip(out["parameters"], np.sqrt(s2) * d):
                p["standard_error"] = float(e)
        else:
            out["standard_error_note"] = ("not defined: as many targets as free parameters "
                                          "or fewer (an exact fit has no residual to scale by)")
    except np.linalg.LinAlgError:
        out["correlation_note"] = ("J^T J is singular: some parameters have no effect on the "
                                   "targets, or act only together")
    if spec.mode_targets:
        final = client.gather(client.submit(evaluate, prob.task(x), pure=False))
        out["targets"] = []
        for t, res_i in zip(spec.mode_targets, r):
            got = _find_mode(final["modes"], t.mode)[t.field]
            out["targets"].append({"target": t.name, "wanted": t.value, "fitted": got,
                                   "residual": float(res_i)})
    else:
        h = spec.history
        out["targets"] = []
        k = 0
        for c in h.channels:
            seg = r[k:k + len(h.t_s)]
            k += len(h.t_s)
            w = h.weights[c]
            out["targets"].append({"target": c, "weight": w,
                                   "rms_error": float(np.sqrt(np.sum(seg * seg))) / w,
                                   "residual_cost": float(0.5 * seg @ seg)})
    return out


def fit_plots(spec: FitSpec, result: dict, client, out_dir: str) -> list[str]:
    from .plots import _plt

    plt = _plt()
    os.makedirs(out_dir, exist_ok=True)
    x = np.array([p["value"] for p in result["parameters"]])
    start = np.array([p.start for p in spec.parameters])
    prob = Problem(spec, client)
    written = []
    if spec.mode_targets:
        fig, pa = plt.subplots(figsize=(6, 3.6))
        names = [t["target"] for t in result["targets"]]
        pa.bar(np.arange(len(names)) - 0.2, [t["wanted"] for t in result["targets"]], 0.4,
               label="target")
        pa.bar(np.arange(len(names)) + 0.2, [t["fitted"] for t in result["targets"]], 0.4,
               label="fitted")
        pa.set_xticks(range(len(names)), names, rotation=15)
        pa.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "targets.png"), dpi=90)
        plt.close(fig)
        return ["plots/targets.png"]
    h = spec.history
    fitted, first = client.gather(client.map(evaluate, [prob.task(x), prob.task(start)],
                                             pure=False))
    for c in h.channels:
        fig, pa = plt.subplots(figsize=(7, 3.4))
        pa.plot(h.t_s, h.channels[c], "k", linewidth=2, label="target (record)")
        for res, label, style in ((first, "start", ":"), (fitted, "fitted", "-")):
            if res["ok"]:
                pa.plot(res["t_s"], res["channels"][c], style, label=label)
        pa.set_xlim(h.t_s[0], h.t_s[-1])
        pa.set_xlabel("t_s")
        pa.set_ylabel(c)
        pa.grid(True, alpha=0.3)
        pa.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"{c}.png"), dpi=90)
        plt.close(fig)
        written.append(f"plots/{c}.png")
    return written


def format_result(result: dict) -> str:
    lines = [f"fit: {result['status']} ({result['evaluations']} evaluations, "
             f"cost {result['cost_start']:.4g} -> {result['cost']:.4g})", "",
             f"{'parameter':36s} {'start':>12s} {'fitted':>14s} {'std error':>12s}"]
    for p in result["parameters"]:
        se = p.get("standard_error")
        lines.append(f"{p['key']:36s} {p['start']:12.6g} {p['value']:14.8g} "
                     f"{(f'{se:12.3g}' if se is not None else '           -')}")
    lines += ["", "targets:"]
    for t in result["targets"]:
        if "wanted" in t:
            lines.append(f"  {t['target']:30s} wanted {t['wanted']:.6g}  fitted {t['fitted']:.6g}"
                         f"  residual {t['residual']:+.3g}")
        else:
            lines.append(f"  {t['target']:30s} RMS error {t['rms_error']:.4g} (weight "
                         f"{t['weight']:.3g})")
    if "correlation" in result:
        keys = [k.split(".")[-1] for k in result["correlation"]["keys"]]
        lines += ["", "correlation:", " " * 22 + "".join(f"{k[:10]:>11s}" for k in keys)]
        for k, row in zip(keys, result["correlation"]["matrix"]):
            lines.append(f"  {k[:20]:20s}" + "".join(f"{v:11.3f}" for v in row))
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = _Parser(prog="boomsim fit",
                description="Fit free scenario parameters to latched-mode targets or to a "
                            "recorded time history (scipy least_squares, evaluations on Dask).",
                epilog="Exit status: 0 success, 1 the fit failed, 2 bad input or usage, "
                       "130 interrupted.")
    p.add_argument("fit_file", help="fit file (YAML)")
    p.add_argument("--out", required=True, help="output folder (fit.json, plots/); created")
    p.add_dask_options()
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    a = p.parse_workbench_args(argv)
    try:
        spec = read_fit(a.fit_file)
        if os.path.exists(a.out) and (not os.path.isdir(a.out) or (
                os.listdir(a.out) and not os.path.isfile(os.path.join(a.out, "fit.json")))):
            raise UsageError(f"--out {a.out}: found a path with files boomsim did not write, "
                             "expected a new folder or one a fit wrote")
        client, cluster, _ = make_client(a.scheduler, a.workers)
        try:
            os.makedirs(a.out, exist_ok=True)
            result = solve(spec, client)
            result["plots"] = fit_plots(spec, result, client, os.path.join(a.out, "plots"))
        finally:
            close_client(client, cluster)
    except (SpecError, UsageError) as e:
        sys.stderr.write(f"boomsim: error: {e}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("\nboomsim: fit interrupted\n")
        return 130
    except RuntimeError as e:
        sys.stderr.write(f"boomsim: fit failed: {e}\n")
        return 1
    _atomic_write(os.path.join(a.out, "fit.json"), json.dumps(result, indent=2) + "\n")
    if not a.quiet:
        sys.stdout.write(format_result(result))
    return 0 if result["success"] else 1


if __name__ == "__main__":
    sys.exit(main())
