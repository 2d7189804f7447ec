"""What a sweep records of each run: named metrics, with their units in their names.

Each metric is a function of a finished run (its time history, events and summary, as
boomsim.run returns them). A metric the run cannot give (no boom, never latched) is NaN, never a
made-up zero. The latched modes' natural frequency and damping come from the modes report
(boomsim.modes) of the run's own resolved scenario.
"""

from __future__ import annotations

import numpy as np

# name -> (unit-bearing description, function of the run)
_NAN = float("nan")


def _col(r, name):
    return r.timeseries.get(name)


def _max_abs_col(name):
    def f(r):
        c = _col(r, name)
        return float(np.max(np.abs(c))) if c is not None and len(c) else _NAN
    return f


def _latched_mask(r):
    states = getattr(r, "states", None) or []
    if not states:
        return None
    return np.array([s == "latched" for s in states], dtype=bool)


def _rms_latched(name):
    def f(r):
        c = _col(r, name)
        mask = _latched_mask(r)
        if c is None or mask is None or not mask.any():
            return _NAN
        v = c[mask]
        return float(np.sqrt(np.mean(v * v)))
    return f


def _norm_max(prefix, unit):
    def f(r):
        cols = [_col(r, f"{prefix}_{a}_{unit}") for a in "xyz"]
        if any(c is None for c in cols) or not len(cols[0]):
            return _NAN
        return float(np.max(np.sqrt(cols[0] ** 2 + cols[1] ** 2 + cols[2] ** 2)))
    return f


def _summary(path, default=_NAN):
    def f(r):
        v = r.summary
        for k in path:
            if not isinstance(v, dict) or k not in v or v[k] is None:
                return default
            v = v[k]
        return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else default
    return f


def _time_to_latch(r):
    for e in r.events:
        if e["event"] == "latched":
            return float(e["t_s"])
    return _NAN


def _disconnects(r):
    return float(sum(1 for e in r.events if e["event"] == "disconnect"))


def _disconnect_causes(r):
    counts: dict[str, int] = {}
    for e in r.events:
        if e["event"] == "disconnect":
            counts[e["cause"]] = counts.get(e["cause"], 0) + 1
    return ";".join(f"{k}={counts[k]}" for k in sorted(counts))


METRICS = {
    "surge_excursion_m": ("largest surge excursion of the UARRSI from the contact point [m]",
                          _summary(["surge_excursion_m"])),
    "uarrsi_offset_max_x_m": ("max |UARRSI offset from the contact point|, x_TB [m]",
                              _max_abs_col("dp_TB_uarrsi_x_m")),
    "uarrsi_offset_max_y_m": ("max |UARRSI offset|, y_TB [m]", _max_abs_col("dp_TB_uarrsi_y_m")),
    "uarrsi_offset_max_z_m": ("max |UARRSI offset|, z_TB [m]", _max_abs_col("dp_TB_uarrsi_z_m")),
    "uarrsi_offset_rms_x_m": ("RMS UARRSI offset while latched, x_TB [m]",
                              _rms_latched("dp_TB_uarrsi_x_m")),
    "uarrsi_offset_rms_y_m": ("RMS UARRSI offset while latched, y_TB [m]",
                              _rms_latched("dp_TB_uarrsi_y_m")),
    "uarrsi_offset_rms_z_m": ("RMS UARRSI offset while latched, z_TB [m]",
                              _rms_latched("dp_TB_uarrsi_z_m")),
    "pilot_throttle_rate_rms_per_s": ("pilot workload: RMS throttle rate [1/s]",
                                      _summary(["pilot_workload", "throttle_rate_rms_per_s"])),
    "pilot_throttle_reversals_per_min": ("pilot workload: throttle reversals [1/min]",
                                         _summary(["pilot_workload",
                                                   "throttle_reversals_per_min"])),
    "boom_force_max_N": ("peak |boom force on the ownship| [N]", _norm_max("F_OB_boom", "N")),
    "boom_moment_max_Nm": ("peak |boom moment on the ownship| [N m]",
                           _norm_max("M_OB_boom", "Nm")),
    "boom_force_rms_x_N": ("RMS boom force while latched, x_OB [N]",
                           _rms_latched("F_OB_boom_x_N")),
    "boom_force_rms_z_N": ("RMS boom force while latched, z_OB [N]",
                           _rms_latched("F_OB_boom_z_N")),
    "time_latched_s": ("time latched [s]", _summary(["time_latched_s"])),
    "time_to_latch_s": ("time of the first latch [s] (0: starts latched)", _time_to_latch),
    "latch_count": ("number of latches", _summary(["latch_count"])),
    "disconnects": ("number of disconnects", _disconnects),
    "disconnect_causes": ("the disconnects' causes, cause=count;...", _disconnect_causes),
    "boom_strikes": ("number of boom strikes", _summary(["boom_strikes"])),
}

DEFAULT_METRICS = [m for m in METRICS]

# Mode metrics: mode_<name>_wn_radps and mode_<name>_zeta for each mode named in the sweep's
# `modes` list (names as the modes report gives them, spaces as underscores).
MODE_FIELDS = (("wn_radps", "natural frequency [rad/s]"), ("zeta", "damping ratio"))


def mode_columns(mode_names: list[str]) -> list[str]:
    return [f"mode_{_slug(n)}_{f}" for n in mode_names for f, _ in MODE_FIELDS]


def _slug(name: str) -> str:
    return "_".join(name.lower().replace("-", " ").split())


def mode_metrics(report: dict, mode_names: list[str]) -> dict:
    """The requested modes' omega_n and zeta from a modes report (NaN for a mode not found)."""
    by_name = {}
    for m in report.get("modes", []):
        by_name.setdefault(_slug(str(m.get("name", ""))), m)
    out = {}
    for n in mode_names:
        m = by_name.get(_slug(n))
        out[f"mode_{_slug(n)}_wn_radps"] = float(m["wn_radps"]) if m else _NAN
        out[f"mode_{_slug(n)}_zeta"] = float(m["zeta"]) if m else _NAN
    return out


def evaluate(run, names: list[str]) -> dict:
    """The named metrics of a finished run."""
    return {n: METRICS[n][1](run) for n in names}


def is_text(name: str) -> bool:
    return name == "disconnect_causes"
