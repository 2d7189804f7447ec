"""boomsim.run against `boomsim run`: the same time history bit for bit, the same events and
summary, and with out=DIR the same files, refusing what boomsim did not write."""

from __future__ import annotations

import filecmp
import json
import os

import numpy as np
import pytest

import boomsim
from conftest import read_csv, read_json, scenario, without_wall_clock

# (scenario, overrides, boom): the default 10 digits, the shortest text, the constraint boom, a
# boom that goes from free to latched, the skeleton without an ownship.
CASES = [
    ("latched_hold", ["simulation.duration_s=2"], None),
    ("latched_hold", ["simulation.duration_s=2", "simulation.output_digits=shortest"], None),
    ("latched_hold", ["simulation.duration_s=1", "simulation.output_digits=3"], "constraint"),
    ("approach_and_contact", ["simulation.duration_s=3"], "none"),
    ("skeleton_rigid_body", [], None),
]


def cli_run(cli, tmp_path, name, overrides, boom, out_name="cli"):
    out = tmp_path / out_name
    args = ["run", scenario(name), "--out", str(out), "--quiet"]
    for s in overrides:
        args += ["--set", s]
    if boom:
        args += ["--boom", boom]
    done = cli(*args)
    assert done.returncode == 0, done.stderr
    return out


def bits(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float64).view(np.uint64)


def assert_same_history(r: boomsim.RunResult, csv_path):
    header, rows = read_csv(csv_path)
    assert r.columns == header
    assert set(r.timeseries) | set(r.texts) == set(header)
    assert rows, "the CSV has rows"
    for c, name in enumerate(header):
        cells = [row[c] for row in rows]
        if name in r.texts:
            assert r.texts[name] == cells, name
        else:
            got = r.timeseries[name]
            assert got.dtype == np.float64 and got.shape == (len(rows),), name
            # float(text) of every cell, bit for bit (a NaN cell reads as the one quiet NaN).
            np.testing.assert_array_equal(bits(got), bits([float(t) for t in cells]), err_msg=name)


def events_of_csv(path) -> list[dict]:
    header, rows = read_csv(path)
    assert header == ["t_s", "event", "cause", "details"]
    return [{"t_s": float(t), "event": e, "cause": c, "details": d} for t, e, c, d in rows]


@pytest.mark.parametrize("name,overrides,boom", CASES)
def test_run_in_memory_matches_the_cli_files(cli, tmp_path, name, overrides, boom):
    out = cli_run(cli, tmp_path, name, overrides, boom)
    r = boomsim.run(scenario(name), overrides, boom=boom)
    assert_same_history(r, out / "timeseries.csv")
    assert r.events == events_of_csv(out / "events.csv")
    expected = read_json(out / "summary.json")
    assert without_wall_clock(r.summary) == without_wall_clock(expected)
    assert list(r.summary) == list(expected)  # the same keys in the same order
    if "state" in r.texts:
        assert r.states == r.texts["state"]


def test_states_follow_the_latch(cli, tmp_path):
    # latched_hold starts latched: every row's state is "latched", as the CSV has it.
    r = boomsim.run(scenario("latched_hold"), ["simulation.duration_s=1"])
    assert r.states and set(r.states) == {"latched"}
    assert len(r.states) == len(r.timeseries["t_s"])


@pytest.mark.parametrize("name,overrides,boom", CASES[:1] + CASES[2:3])
def test_run_with_out_writes_the_cli_files(cli, tmp_path, name, overrides, boom):
    cli_out = cli_run(cli, tmp_path, name, overrides, boom)
    py_out = tmp_path / "py"
    r = boomsim.run(scenario(name), overrides, boom=boom, out=str(py_out))
    assert sorted(os.listdir(py_out)) == sorted(os.listdir(cli_out))
    for f in ["timeseries.csv", "events.csv", "scenario.resolved.yaml", ".boomsim-output"]:
        assert filecmp.cmp(cli_out / f, py_out / f, shallow=False), f
    written = read_json(py_out / "summary.json")
    assert without_wall_clock(written) == without_wall_clock(read_json(cli_out / "summary.json"))
    assert r.summary == written
    assert_same_history(r, py_out / "timeseries.csv")


def test_binary_history_in_memory_and_on_disk(cli, tmp_path):
    overrides = ["simulation.duration_s=1", "simulation.output_format=binary"]
    cli_out = cli_run(cli, tmp_path, "latched_hold", overrides, None)
    described = read_json(cli_out / "timeseries.json")
    names = [c if isinstance(c, str) else c["name"] for c in described["columns"]]
    data = np.fromfile(cli_out / "timeseries.bin", dtype="<f8").reshape(-1, len(names))
    for r in (
        boomsim.run(scenario("latched_hold"), overrides),
        boomsim.run(scenario("latched_hold"), overrides, out=str(tmp_path / "py")),
    ):
        assert r.columns == names
        for c, name in enumerate(names):
            if name not in r.texts:
                np.testing.assert_array_equal(bits(r.timeseries[name]), bits(data[:, c]), name)
    for f in ["timeseries.bin", "timeseries.json", "events.csv", "scenario.resolved.yaml"]:
        assert filecmp.cmp(cli_out / f, tmp_path / "py" / f, shallow=False), f


def test_without_out_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    boomsim.run(scenario("latched_hold"), ["simulation.duration_s=0.5"])
    assert os.listdir(tmp_path) == []


def test_out_replaces_an_earlier_run_and_refuses_a_foreign_folder(cli, tmp_path):
    overrides = ["simulation.duration_s=0.5"]
    out = tmp_path / "again"
    boomsim.run(scenario("latched_hold"), overrides, out=str(out))
    boomsim.run(scenario("latched_hold"), overrides, out=str(out))  # boomsim's own: replaced
    assert (out / "summary.json").is_file()

    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("the user's\n")
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.run(scenario("latched_hold"), overrides, out=str(foreign))
    assert os.listdir(foreign) == ["notes.txt"]
    assert (foreign / "notes.txt").read_text() == "the user's\n"
    assert [p for p in os.listdir(tmp_path) if "staging" in p] == []
    done = cli("run", scenario("latched_hold"), "--out", str(foreign), "--quiet",
               "--set", overrides[0])
    assert done.returncode == 2
    assert done.stderr == f"boomsim: error: {caught.value}\n"

    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    with pytest.raises(boomsim.InputError):
        boomsim.run(scenario("latched_hold"), overrides, out=str(a_file))
    assert a_file.read_text() == "x"


def test_dataframe(tmp_path):
    pandas = pytest.importorskip("pandas")
    r = boomsim.run(scenario("latched_hold"), ["simulation.duration_s=0.5"])
    df = r.dataframe()
    assert isinstance(df, pandas.DataFrame)
    assert list(df.columns) == r.columns
    assert len(df) == len(r.timeseries["t_s"])
    np.testing.assert_array_equal(df["p_W_x_m"].to_numpy(), r.timeseries["p_W_x_m"])
    assert list(df["state"]) == r.states


def test_summary_is_json_data():
    r = boomsim.run(scenario("latched_hold"), ["simulation.duration_s=0.5"])
    assert json.loads(json.dumps(r.summary)) == r.summary
