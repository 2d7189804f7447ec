"""The sweep's and the fit's plots (matplotlib, Agg: PNG files, no display needed).

For a sweep: each metric against each axis (one PNG per metric, a panel per axis; log scale for
a log axis); with two axes on a grid, a heat map of each metric; with three axes or more, a
parallel-coordinates plot of the runs coloured by each metric. Only metrics that vary and have
finite values are drawn. Each plot is a job of plain data that any process can draw (the sweep
draws them on its Dask workers) and that comes back as PNG bytes, which the sweep writes.
"""

from __future__ import annotations

import io
import math
import os

_LOG_KINDS = ("logspace", "loguniform", "lognormal")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _numeric_axis(values) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def sweep_plot_jobs(spec, rows) -> list[dict]:
    """The sweep's plots as jobs for draw()."""
    import numpy as np

    from . import metrics as metric_defs
    from .sweep import metric_columns

    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return []
    axes = spec.design.axes
    X = [[r["inputs"][j] for r in ok] for j in range(len(axes))]
    numeric = [_numeric_axis(x) for x in X]
    axis_info = [{"key": a.key, "log": a.kind in _LOG_KINDS} for a in axes]
    jobs = []
    for c in metric_columns(spec):
        if metric_defs.is_text(c):
            continue
        y = [float(r["metrics"].get(c, math.nan)) for r in ok]
        ya = np.array(y)
        finite = np.isfinite(ya)
        if finite.sum() < 2 or np.nanmax(ya) == np.nanmin(ya):
            continue
        jobs.append({"kind": "metric", "name": spec.name, "metric": c, "axes": axis_info,
                     "x": X, "y": y, "path": f"plots/{c}.png"})
        if spec.design.kind == "grid" and len(axes) == 2 and all(numeric):
            jobs.append({"kind": "heatmap", "metric": c, "axes": axis_info,
                         "values": [axes[0].values, axes[1].values],
                         "points": [[r["inputs"][0], r["inputs"][1]] for r in ok], "y": y,
                         "path": f"plots/heatmap_{c}.png"})
        elif len(axes) >= 3 and all(numeric):
            jobs.append({"kind": "parallel", "name": spec.name, "metric": c, "axes": axis_info,
                         "x": X, "y": y, "path": f"plots/parallel_{c}.png"})
    return jobs


def draw(job: dict) -> tuple[str, bytes]:
    """One plot: its path relative to the sweep folder and its PNG bytes."""
    plt = _plt()
    fig = {"metric": _metric, "heatmap": _heat_map, "parallel": _parallel}[job["kind"]](plt, job)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return job["path"], buf.getvalue()


def sweep_plots(spec, rows, out_dir: str, mapper=map) -> list[str]:
    """Draws the sweep's plots (mapper(draw, jobs): the builtin map, or one that runs them
    elsewhere) and writes them into out_dir; returns their paths relative to the sweep folder."""
    jobs = sweep_plot_jobs(spec, rows)
    if not jobs:
        return []
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for rel, png in mapper(draw, jobs):
        path = os.path.join(out_dir, os.path.basename(rel))
        with open(path + ".partial", "wb") as f:
            f.write(png)
        os.replace(path + ".partial", path)
        written.append(rel)
    return written


def _metric(plt, job):
    import numpy as np

    axes = job["axes"]
    y = np.array(job["y"], dtype=float)
    finite = np.isfinite(y)
    fig, panels = plt.subplots(1, len(axes), figsize=(4.2 * len(axes), 3.4), squeeze=False)
    for j, ax in enumerate(axes):
        pa = panels[0][j]
        xs = job["x"][j]
        if _numeric_axis(xs):
            pa.plot(np.array(xs, dtype=float)[finite], y[finite], ".", ms=4)
            if ax["log"]:
                pa.set_xscale("log")
        else:
            labels = sorted(set(map(str, xs)))
            pos = np.array([labels.index(str(v)) for v in xs])
            pa.plot(pos[finite], y[finite], ".", ms=4)
            pa.set_xticks(range(len(labels)), labels)
        pa.set_xlabel(ax["key"])
        pa.set_ylabel(job["metric"])
        pa.grid(True, alpha=0.3)
    fig.suptitle(f"{job['name']}: {job['metric']}")
    # Fixed margins: tight_layout measures every label and costs more than the drawing.
    fig.subplots_adjust(left=0.9 / (4.2 * len(axes)), right=0.98, wspace=0.35, bottom=0.16,
                        top=0.86)
    return fig


def _heat_map(plt, job):
    import numpy as np

    v0, v1 = job["values"]
    grid = np.full((len(v1), len(v0)), np.nan)
    for (a, b), y in zip(job["points"], job["y"]):
        grid[v1.index(b), v0.index(a)] = y
    fig, pa = plt.subplots(figsize=(5.5, 4.2))
    im = pa.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
    pa.set_xticks(range(len(v0)), [f"{v:.4g}" for v in v0], rotation=45)
    pa.set_yticks(range(len(v1)), [f"{v:.4g}" for v in v1])
    pa.set_xlabel(job["axes"][0]["key"])
    pa.set_ylabel(job["axes"][1]["key"])
    fig.colorbar(im, ax=pa, label=job["metric"])
    fig.subplots_adjust(left=0.2, bottom=0.22, right=0.95)
    return fig


def _parallel(plt, job):
    import numpy as np
    from matplotlib.collections import LineCollection

    axes = job["axes"]
    cols = [np.array(x, dtype=float) for x in job["x"]] + [np.array(job["y"], dtype=float)]
    names = [a["key"] for a in axes] + [job["metric"]]
    norm = []
    for j, v in enumerate(cols):
        if j < len(axes) and axes[j]["log"]:
            v = np.log(v)
        lo, hi = np.nanmin(v), np.nanmax(v)
        norm.append((v - lo) / (hi - lo) if hi > lo else np.zeros_like(v))
    data = np.vstack(norm).T
    rows = data[np.all(np.isfinite(data), axis=1)]
    fig, pa = plt.subplots(figsize=(1.8 * len(names) + 2, 4.2))
    xs = np.arange(len(names), dtype=float)
    lines = LineCollection([np.column_stack([xs, r]) for r in rows], cmap="viridis",
                           linewidths=0.8, alpha=0.35)
    lines.set_array(rows[:, -1])
    pa.add_collection(lines)
    pa.set_xlim(-0.1, len(names) - 0.9)
    pa.set_ylim(-0.05, 1.05)
    pa.set_xticks(range(len(names)), [n.split(".")[-1] for n in names], rotation=20)
    pa.set_yticks([0, 1], ["min", "max"])
    pa.set_title(f"{job['name']}: runs coloured by {job['metric']}")
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.18)
    return fig
