"""The sweep's and the fit's plots (matplotlib, Agg: PNG files, no display needed).

For a sweep: each metric against each axis (one PNG per metric, a panel per axis; log scale for
a log axis); with two axes on a grid, a heat map of each metric; with three axes or more, a
parallel-coordinates plot of the runs coloured by each metric. Only metrics that vary and have
finite values are drawn.
"""

from __future__ import annotations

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


def sweep_plots(spec, rows, out_dir: str) -> list[str]:
    """Writes the sweep's plots into out_dir; returns their paths relative to the sweep folder."""
    import numpy as np

    from . import metrics as metric_defs
    from .sweep import metric_columns

    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return []
    plt = _plt()
    os.makedirs(out_dir, exist_ok=True)
    axes = spec.design.axes
    X = [[r["inputs"][j] for r in ok] for j in range(len(axes))]
    written = []
    for c in metric_columns(spec):
        if metric_defs.is_text(c):
            continue
        y = np.array([r["metrics"].get(c, math.nan) for r in ok], dtype=float)
        finite = np.isfinite(y)
        if finite.sum() < 2 or np.nanmax(y) == np.nanmin(y):
            continue
        fig, panels = plt.subplots(1, len(axes), figsize=(4.2 * len(axes), 3.4), squeeze=False)
        for j, ax in enumerate(axes):
            pa = panels[0][j]
            if _numeric_axis(X[j]):
                pa.plot(np.array(X[j], dtype=float)[finite], y[finite], ".", ms=4)
                if ax.kind in _LOG_KINDS:
                    pa.set_xscale("log")
            else:
                labels = sorted(set(map(str, X[j])))
                pos = [labels.index(str(v)) for v in X[j]]
                pa.plot(np.array(pos)[finite], y[finite], ".", ms=4)
                pa.set_xticks(range(len(labels)), labels)
            pa.set_xlabel(ax.key)
            pa.set_ylabel(c)
            pa.grid(True, alpha=0.3)
        fig.suptitle(f"{spec.name}: {c}")
        # Fixed margins: tight_layout measures every label and costs more than the drawing.
        fig.subplots_adjust(left=0.9 / (4.2 * len(axes)), right=0.98, wspace=0.35,
                            bottom=0.16, top=0.86)
        path = os.path.join(out_dir, f"{c}.png")
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(os.path.join("plots", f"{c}.png"))
        if spec.design.kind == "grid" and len(axes) == 2 and all(_numeric_axis(x) for x in X):
            written.append(_heat_map(plt, spec, ok, c, out_dir))
        elif len(axes) >= 3 and all(_numeric_axis(x) for x in X):
            written.append(_parallel(plt, spec, X, y, c, out_dir))
    return written


def _heat_map(plt, spec, ok, c, out_dir):
    import numpy as np

    a0, a1 = spec.design.axes
    v0, v1 = a0.values, a1.values
    grid = np.full((len(v1), len(v0)), np.nan)
    for r in ok:
        grid[v1.index(r["inputs"][1]), v0.index(r["inputs"][0])] = r["metrics"].get(c, np.nan)
    fig, pa = plt.subplots(figsize=(5.5, 4.2))
    im = pa.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
    pa.set_xticks(range(len(v0)), [f"{v:.4g}" for v in v0], rotation=45)
    pa.set_yticks(range(len(v1)), [f"{v:.4g}" for v in v1])
    pa.set_xlabel(a0.key)
    pa.set_ylabel(a1.key)
    fig.colorbar(im, ax=pa, label=c)
    fig.subplots_adjust(left=0.2, bottom=0.22, right=0.95)
    path = os.path.join(out_dir, f"heatmap_{c}.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.join("plots", f"heatmap_{c}.png")


def _parallel(plt, spec, X, y, c, out_dir):
    import numpy as np

    cols = [np.array(x, dtype=float) for x in X] + [y]
    names = [a.key for a in spec.design.axes] + [c]
    norm = []
    for j, v in enumerate(cols):
        if j < len(spec.design.axes) and spec.design.axes[j].kind in _LOG_KINDS:
            v = np.log(v)
        lo, hi = np.nanmin(v), np.nanmax(v)
        norm.append((v - lo) / (hi - lo) if hi > lo else np.zeros_like(v))
    data = np.vstack(norm).T
    finite = np.all(np.isfinite(data), axis=1)
    from matplotlib.collections import LineCollection

    fig, pa = plt.subplots(figsize=(1.8 * len(names) + 2, 4.2))
    rows = data[finite]
    xs = np.arange(len(names), dtype=float)
    lines = LineCollection([np.column_stack([xs, r]) for r in rows], cmap="viridis",
                           linewidths=0.8, alpha=0.35)
    lines.set_array(rows[:, -1])
    pa.add_collection(lines)
    pa.set_xlim(-0.1, len(names) - 0.9)
    pa.set_ylim(-0.05, 1.05)
    pa.set_xticks(range(len(names)), [n.split(".")[-1] for n in names], rotation=20)
    pa.set_yticks([0, 1], ["min", "max"])
    pa.set_title(f"{spec.name}: runs coloured by {c}")
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.18)
    path = os.path.join(out_dir, f"parallel_{c}.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return os.path.join("plots", f"parallel_{c}.png")
