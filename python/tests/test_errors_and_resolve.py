"""boomsim.InputError carries the command line's message and its place; boomsim.resolve is the text
`boomsim run` writes as scenario.resolved.yaml."""

from __future__ import annotations

import pickle

import pytest

import boomsim
from conftest import SCENARIOS, scenario


def cli_error(cli, *args) -> str:
    """The message `boomsim ARGS` prints for a bad input (exit status 2)."""
    done = cli(*args)
    assert done.returncode == 2, (done.returncode, done.stderr)
    prefix = "boomsim: error: "
    assert done.stderr.startswith(prefix) and done.stderr.endswith("\n"), done.stderr
    return done.stderr[len(prefix) : -1]


def test_input_error_is_a_value_error():
    assert issubclass(boomsim.InputError, ValueError)
    assert boomsim.InputError.__module__ == "boomsim"


def test_bad_file_value_has_the_cli_message_and_its_place(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        f"include: {SCENARIOS / 'refuelling_base.yaml'}\n"
        "name: bad\n"
        "simulation:\n"
        "  duration_s: -3\n"
    )
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.run(str(bad))
    e = caught.value
    assert str(e) == cli_error(cli, "run", str(bad), "--out", str(tmp_path / "out"))
    assert e.file == str(bad)
    assert e.line == 4
    assert e.column is not None and e.column > 0
    assert e.key == "simulation.duration_s"
    assert str(e).startswith(f"{bad}:4:{e.column}: simulation.duration_s: found ")
    assert not (tmp_path / "out").exists()


def test_unknown_key_from_set_has_the_cli_message(cli, tmp_path):
    args = [scenario("latched_hold"), "--set", "simulation.no_such_key_s=1"]
    message = cli_error(cli, "run", *args, "--out", str(tmp_path / "out"))
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.run(scenario("latched_hold"), ["simulation.no_such_key_s=1"])
    assert str(caught.value) == message
    assert "no_such_key_s" in str(caught.value)
    with pytest.raises(boomsim.InputError) as again:
        boomsim.resolve(scenario("latched_hold"), ["simulation.no_such_key_s=1"])
    assert str(again.value) == message


def test_boom_override_error_matches_cli(cli, tmp_path):
    # The boom plugin's own check of its section, reached through boom=... as through --boom.
    args = ["--set", "boom.K_x_N_per_m=-1"]
    message = cli_error(cli, "run", scenario("latched_hold"), *args, "--boom", "analytical")
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.run(scenario("latched_hold"), ["boom.K_x_N_per_m=-1"], boom="analytical")
    assert str(caught.value) == message
    assert caught.value.key == "boom.K_x_N_per_m"


def test_input_error_survives_pickling():
    # Dask sends a worker's exception back to the client pickled.
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.resolve(scenario("latched_hold"), ["simulation.duration_s=-1"])
    back = pickle.loads(pickle.dumps(caught.value))
    assert type(back) is boomsim.InputError
    assert str(back) == str(caught.value)
    assert (back.file, back.line, back.key) == (
        caught.value.file,
        caught.value.line,
        caught.value.key,
    )


def test_arguments_are_checked():
    with pytest.raises(ValueError, match="expected one of none, analytical, constraint"):
        boomsim.run(scenario("latched_hold"), boom="rigid")
    with pytest.raises(ValueError, match="is not key.path=value"):
        boomsim.run(scenario("latched_hold"), ["simulation.duration_s"])
    with pytest.raises(TypeError):
        boomsim.run(scenario("latched_hold"), "simulation.duration_s=1")


def test_missing_scenario_is_an_input_error(cli, tmp_path):
    missing = str(tmp_path / "nope.yaml")
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.resolve(missing)
    assert str(caught.value) == cli_error(cli, "validate", missing)


@pytest.mark.parametrize(
    "name,overrides",
    [("latched_hold", []), ("approach_and_contact", ["boom.model=none"])],
)
def test_resolve_is_the_resolved_scenario_the_cli_writes(cli, tmp_path, name, overrides):
    out = tmp_path / "out"
    args = ["run", scenario(name), "--out", str(out), "--quiet", "--set", "simulation.duration_s=0.5"]
    for s in overrides:
        args += ["--set", s]
    done = cli(*args)
    assert done.returncode == 0, done.stderr
    text = boomsim.resolve(scenario(name), ["simulation.duration_s=0.5", *overrides])
    assert text == (out / "scenario.resolved.yaml").read_text()
    assert "duration_s: 0.5" in text


def test_resolve_refuses_what_only_the_boom_plugin_checks(cli, tmp_path):
    # The boom: section is read by the plugin when the simulation is built, after load_scenario.
    bad = ["boom.K_q_N_per_m=1"]
    message = cli_error(cli, "run", scenario("latched_hold"), "--set", bad[0],
                        "--out", str(tmp_path / "out"))
    with pytest.raises(boomsim.InputError) as caught:
        boomsim.resolve(scenario("latched_hold"), bad)
    assert str(caught.value) == message
    assert caught.value.key == "boom.K_q_N_per_m"
