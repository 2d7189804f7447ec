"""Ctrl-C stops a run started from Python: KeyboardInterrupt, and nothing left in its folder."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

from conftest import scenario

CHILD = textwrap.dedent(
    """
    import sys
    import boomsim
    out = sys.argv[2]
    print("started", flush=True)
    try:
        boomsim.run(sys.argv[1], ["simulation.duration_s=100000"], out=out)
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
    # The process goes on after the interrupt: a second, short run.
    r = boomsim.run(sys.argv[1], ["simulation.duration_s=0.5"])
    print("after", len(r.timeseries["t_s"]), flush=True)
    """
)


def test_ctrl_c_stops_a_run(tmp_path):
    out = tmp_path / "run"
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, scenario("latched_hold"), str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=os.environ.copy(),
    )
    try:
        assert child.stdout.readline() == "started\n"
        # The run is under way once its staging folder exists (a 100 000 s run takes far longer
        # than the start): then Ctrl-C.
        while not [p for p in os.listdir(tmp_path) if ".boomsim-staging-" in p]:
            assert child.poll() is None, child.stderr.read()
            time.sleep(0.01)
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=300)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 0, stderr
    assert stdout.splitlines() == ["interrupted", "after 25"], stderr
    assert not out.exists()
    assert os.listdir(tmp_path) == []
