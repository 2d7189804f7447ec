"""The GIL is released while a run steps, and runs in several threads of one process give the
results they give alone."""

from __future__ import annotations

import os
import threading

import numpy as np

import boomsim
from conftest import scenario


def staging_folders(parent) -> list[str]:
    # OutputDir stages a run in `.<name>.boomsim-staging-<host>-<pid>` beside its target, from the
    # simulation's start to the end of the run.
    return [p for p in os.listdir(parent) if ".boomsim-staging-" in p]


def test_python_runs_while_a_run_steps(tmp_path):
    # A Python thread watches the run's staging folder, which exists only inside the call to
    # boomsim.run (created after the simulation is built, renamed into place at the end). If the
    # call held the GIL, the thread could not run at any moment the folder exists.
    stop = threading.Event()
    seen = {"polls": 0, "polls_while_staging": 0}

    def watch():
        while not stop.is_set():
            seen["polls"] += 1
            if staging_folders(tmp_path):
                seen["polls_while_staging"] += 1

    watcher = threading.Thread(target=watch)
    watcher.start()
    try:
        boomsim.run(scenario("latched_hold"), ["simulation.duration_s=30"], out=str(tmp_path / "r"))
    finally:
        stop.set()
        watcher.join()
    assert seen["polls"] > 0
    assert seen["polls_while_staging"] > 0
    assert staging_folders(tmp_path) == []


def test_runs_in_threads_match_runs_alone():
    cases = [
        (scenario("latched_hold"), ["simulation.duration_s=3"], "analytical"),
        (scenario("latched_hold"), ["simulation.duration_s=3"], "constraint"),
        (scenario("approach_and_contact"), ["simulation.duration_s=3"], None),
    ]
    alone = [boomsim.run(path, sets, boom=boom) for path, sets, boom in cases]
    together: list = [None] * len(cases)
    errors: list = []

    def work(i):
        try:
            path, sets, boom = cases[i]
            together[i] = boomsim.run(path, sets, boom=boom)
        except BaseException as e:  # reported below, in the test's thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    for a, b in zip(alone, together):
        assert a.columns == b.columns
        assert a.summary["timeseries_digest"] == b.summary["timeseries_digest"]
        for name in a.timeseries:
            np.testing.assert_array_equal(
                a.timeseries[name].view(np.uint64), b.timeseries[name].view(np.uint64), name
            )
        assert a.texts == b.texts
        assert a.events == b.events


def test_an_error_in_a_thread_is_an_input_error():
    caught = []

    def work():
        try:
            boomsim.run(scenario("latched_hold"), ["simulation.duration_s=-1"])
        except boomsim.InputError as e:
            caught.append(e)

    t = threading.Thread(target=work)
    t.start()
    t.join()
    assert len(caught) == 1 and caught[0].key == "simulation.duration_s"
