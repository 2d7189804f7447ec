"""Shared fixtures of the boomsim module's tests: the source tree, the `boomsim` executable built
beside the module (ctest passes both), and the command line run as a user runs it (an argument
list, never a shell)."""

from __future__ import annotations

import csv
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("BOOMSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"

# The figures of summary.json that are wall-clock measurements, different in every run
# (docs/outputs.md).
WALL_CLOCK_KEYS = {
    "wall_time_s",
    "real_time_factor",
    "startup_s",
    "output_write_s",
    "output_sample_s",
    "output_fraction",
    "peak_rss_mb",
    "substep_us_median",
    "substep_us_p99",
}


def scenario(name: str) -> str:
    return str(SCENARIOS / f"{name}.yaml")


@pytest.fixture(scope="session")
def boomsim_exe() -> str:
    exe = os.environ.get("BOOMSIM_EXE")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail("BOOMSIM_EXE must name the built boomsim executable (ctest sets it)")
    return exe


@pytest.fixture()
def cli(boomsim_exe):
    """Runs `boomsim ARGS...`; returns the CompletedProcess (text, output captured)."""

    def run(*args: str, cwd: str | os.PathLike | None = None) -> subprocess.CompletedProcess:
        return subprocess.run(
            [boomsim_exe, *args], cwd=cwd, capture_output=True, text=True, check=False
        )

    return run


def read_csv(path) -> tuple[list[str], list[list[str]]]:
    """A CSV file as its header and rows of cell texts."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def read_json(path):
    with open(path) as f:
        return json.load(f)


def without_wall_clock(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}
