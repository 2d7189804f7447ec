"""boomsim in the Python process: runs, the resolved scenario, compare, and the run's outputs as
Python and NumPy objects. docs/python.md has the API, the errors, the GIL and the asset cache.

    import boomsim
    r = boomsim.run("scenarios/latched_hold.yaml", ["simulation.duration_s=10"])
    r.timeseries["dp_TB_uarrsi_x_m"]       # numpy float64 array, as timeseries.csv holds it
    r.summary["surge_excursion_m"]         # summary.json, parsed
    r.dataframe()                          # the time history as a pandas DataFrame

The calls are those of the `boomsim` command line, through the same library functions: a run
from Python gives the same values and, with out=DIR, writes the same files as `boomsim run`.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field
from typing import Any, Sequence

from . import _core
from ._core import (
    InputError,
    asset_cache_clear,
    asset_cache_enable,
    asset_cache_stats,
    build_revision,
    build_version,
)

__version__ = f"{build_version()} (revision {build_revision()})"

__all__ = [
    "InputError",
    "RunResult",
    "asset_cache_clear",
    "asset_cache_enable",
    "asset_cache_stats",
    "build_revision",
    "build_version",
    "compare",
    "modes",
    "resolve",
    "run",
    "trim",
]


def _overrides(set: Sequence[str] | None) -> list[str]:
    """The --set overrides as a list of "key.path=value" strings."""
    if set is None:
        return []
    if isinstance(set, str):
        raise TypeError("set: expected a list of 'key.path=value' strings, not one string")
    out = [str(s) for s in set]
    for s in out:
        if "=" not in s:
            raise ValueError(f"set: '{s}' is not key.path=value")
    return out


@dataclass
class RunResult:
    """What one run gives, as its run folder holds it.

    timeseries: every numeric column of timeseries.csv by name (t_s, p_W_x_m, ...), a float64
        array each, the values the file holds bit for bit.
    texts: every text column by name (the latch state `state`), a list of str each.
    columns: every column's name in the file's order.
    events: events.csv, a dict per event with t_s, event, cause, details.
    summary: summary.json, parsed.
    """

    timeseries: dict[str, Any]
    texts: dict[str, list[str]] = field(default_factory=dict)
    columns: list[str] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    summary: dict[str, Any] = field(default_factory=dict)

    @property
    def states(self) -> list[str]:
        """The `state` column (the latch phase of each row); empty without one."""
        return self.texts.get("state", [])

    def dataframe(self):
        """The time history as a pandas DataFrame: a column per column of the file, in its order
        (text columns as str), a row per output row."""
        import pandas  # imported when asked for: boomsim itself does not need pandas

        data = {**self.timeseries, **self.texts}
        return pandas.DataFrame({name: data[name] for name in self.columns})


def resolve(scenario_path: str, set: Sequence[str] = (), check: bool = True) -> str:
    """The resolved scenario as YAML: exactly the text `boomsim run` writes as
    scenario.resolved.yaml (includes merged, the --set overrides applied). InputError for anything
    `boomsim run` refuses before it starts: the simulation is built (not stepped), so the boom
    plugin's section is checked too. check=False skips that build (a few milliseconds) and
    applies only the scenario loader's checks: the text is the same."""
    return _core.resolve(os.fspath(scenario_path), _overrides(set), check)


def run(
    scenario_path: str,
    set: Sequence[str] = (),
    boom: str | None = None,
    out: str | None = None,
    quiet: bool = True,
) -> RunResult:
    """Runs a scenario in this process as `boomsim run` does (same loader, same checks; boom as
    --boom MODEL). With out=DIR the run folder is also written there exactly as `boomsim run --out
    DIR` writes it, and a DIR that boomsim did not write is refused (InputError) as the command
    line refuses it; without out nothing is written. quiet=False prints the warnings and progress
    lines `boomsim run` prints on stderr. The GIL is released while the run steps; Ctrl-C stops it
    (KeyboardInterrupt, nothing written)."""
    raw = _core.run(
        os.fspath(scenario_path),
        _overrides(set),
        boom=boom,
        out=None if out is None else os.fspath(out),
        quiet=quiet,
    )
    return RunResult(
        timeseries=raw["timeseries"],
        texts=raw["texts"],
        columns=raw["columns"],
        events=raw["events"],
        summary=raw["summary"],
    )


def trim(scenario_path: str, set: Sequence[str] = ()) -> dict[str, Any]:
    """What `boomsim trim --json` prints: the ownship's trim at the scenario's flight condition
    (and at its contact point in the wake), SI units and radians."""
    return _core.trim(os.fspath(scenario_path), _overrides(set))


def modes(scenario_path: str, set: Sequence[str] = (), sensitivity: bool = False) -> dict[str, Any]:
    """What `boomsim modes --json [--sensitivity]` prints: the ownship's linear modes, latched to
    the boom when the scenario starts latched, else at its free-air trim; with sensitivity, each
    latched mode's sensitivities to the boom's nine tuning parameters."""
    return _core.modes(os.fspath(scenario_path), _overrides(set), bool(sensitivity))


def compare(
    scenario_path: str,
    set: Sequence[str] = (),
    models: Sequence[str] = ("analytical", "constraint"),
    out: str | None = None,
    quiet: bool = True,
) -> dict[str, Any]:
    """Runs the scenario with two boom models as `boomsim compare --models A,B` does and returns
    what compare.json holds. With out=DIR the compare folder is written there (as `boomsim compare
    --out DIR`); without it the runs go to a temporary folder that is removed afterwards."""
    sets = _overrides(set)
    pair = [str(m) for m in models]
    if out is not None:
        return _core.compare(os.fspath(scenario_path), sets, pair, os.fspath(out), quiet)
    with tempfile.TemporaryDirectory(prefix="boomsim-compare-") as tmp:
        return _core.compare(
            os.fspath(scenario_path), sets, pair, os.path.join(tmp, "compare"), quiet
        )
