"""boomsim.trim, boomsim.modes and boomsim.compare give what `boomsim trim --json`, `boomsim modes
--json [--sensitivity]` and `boomsim compare`'s compare.json hold."""

from __future__ import annotations

import json
import os

import pytest

import boomsim
from conftest import read_json, scenario


def cli_json(cli, *args):
    done = cli(*args)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.mark.parametrize(
    "name,overrides",
    [("free_air_trim", []), ("latched_hold", []), ("approach_and_contact", ["ownship.mass_kg=70000"])],
)
def test_trim_is_the_cli_json(cli, name, overrides):
    sets = [a for s in overrides for a in ("--set", s)]
    assert boomsim.trim(scenario(name), overrides) == cli_json(cli, "trim", scenario(name), *sets, "--json")


@pytest.mark.parametrize(
    "name,overrides,sensitivity",
    [
        ("free_air_trim", [], False),
        ("latched_hold", [], False),
        ("latched_hold", ["boom.K_x_N_per_m=3000"], True),
    ],
)
def test_modes_is_the_cli_json(cli, name, overrides, sensitivity):
    sets = [a for s in overrides for a in ("--set", s)]
    flags = ["--sensitivity"] if sensitivity else []
    expected = cli_json(cli, "modes", scenario(name), *sets, "--json", *flags)
    assert boomsim.modes(scenario(name), overrides, sensitivity=sensitivity) == expected


def test_trim_error_is_an_input_error(cli):
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.trim(scenario("free_air_trim"), ["ownship.mass_kg=-1"])
    done = cli("trim", scenario("free_air_trim"), "--set", "ownship.mass_kg=-1")
    assert done.returncode == 2
    assert done.stderr == f"boomsim: error: {caught.value}\n"


@pytest.mark.parametrize("models", [("analytical", "constraint"), ("none", "analytical")])
def test_compare_is_the_cli_compare_json(cli, tmp_path, models):
    overrides = ["simulation.duration_s=1"]
    out = tmp_path / "cli"
    done = cli("compare", scenario("latched_hold"), "--out", str(out), "--quiet",
               "--models", ",".join(models), "--set", overrides[0])
    assert done.returncode == 0, done.stderr
    expected = read_json(out / "compare.json")
    assert boomsim.compare(scenario("latched_hold"), overrides, models=models) == expected
    # With out=DIR the folder is written as the command line writes it.
    py_out = tmp_path / "py"
    assert boomsim.compare(scenario("latched_hold"), overrides, models, out=str(py_out)) == expected
    assert sorted(os.listdir(py_out)) == sorted(os.listdir(out))
    assert read_json(py_out / "compare.json") == expected


def test_compare_checks_its_models():
    with pytest.raises(ValueError, match="two different"):
        boomsim.compare(scenario("latched_hold"), models=("analytical", "analytical"))
    with pytest.raises(ValueError, match="expected one of"):
        boomsim.compare(scenario("latched_hold"), models=("analytical", "spring"))
