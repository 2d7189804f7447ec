"""The process's asset cache: a wake table and the meshes are read once for many runs, and read
again when their file changes."""

from __future__ import annotations

import os
import shutil
import time

import boomsim
from conftest import SOURCE_DIR, scenario

WAKE = SOURCE_DIR / "assets" / "wake" / "kc30a_fl250_280kcas_190t.wake"
SHORT = "simulation.duration_s=0.2"


def stats(kind: str) -> dict:
    return boomsim.asset_cache_stats().get(kind, {"loads": 0, "hits": 0, "entries": 0})


def settle(path, age_s: float):
    """Sets the file's modification time age_s in the past (a file modified within the last
    couple of seconds is read at every use and not kept)."""
    t = time.time() - age_s
    os.utime(path, (t, t))


def run_with(table) -> boomsim.RunResult:
    return boomsim.run(scenario("latched_hold"), [SHORT, f"tanker.wake.table={table}"])


def test_second_run_reads_no_file_again():
    boomsim.asset_cache_clear()
    boomsim.run(scenario("latched_hold"), [SHORT])
    wake, mesh = stats("wake_table"), stats("mesh")
    boomsim.run(scenario("latched_hold"), [SHORT])
    boomsim.run(scenario("latched_hold"), [SHORT, "boom.model=constraint"])
    assert stats("wake_table")["loads"] == wake["loads"]
    assert stats("wake_table")["hits"] == wake["hits"] + 2
    assert stats("mesh")["loads"] == mesh["loads"]
    assert stats("mesh")["hits"] >= mesh["hits"] + 2 * 3  # tanker, ownship and boom meshes
    assert stats("wake_table")["entries"] == 1


def test_a_changed_file_is_read_again(tmp_path):
    table = tmp_path / "wake.wake"
    shutil.copyfile(WAKE, table)
    settle(table, 100)
    boomsim.asset_cache_clear()
    before = stats("wake_table")["loads"]
    first = run_with(table)
    run_with(table)
    assert stats("wake_table")["loads"] == before + 1

    # Touched: read again. Modified just now, it is read at every use until it has settled.
    os.utime(table)
    run_with(table)
    run_with(table)
    assert stats("wake_table")["loads"] == before + 3
    settle(table, 50)
    run_with(table)
    run_with(table)
    assert stats("wake_table")["loads"] == before + 4

    # Changed: the new contents are used (the recorded tanker mass no longer matches the
    # scenario's, which the run reports as a warning event).
    text = table.read_text().replace("param mass_kg 190000\n", "param mass_kg 150000\n", 1)
    assert "param mass_kg 150000" in text
    table.write_text(text)
    settle(table, 40)
    changed = run_with(table)
    assert stats("wake_table")["loads"] == before + 5
    warnings = lambda r: [e for e in r.events if e["event"] == "warning"]
    assert warnings(first) == []
    assert [e["cause"] for e in warnings(changed)] == ["wake_table"]
    assert "mass" in warnings(changed)[0]["details"]


def test_a_bad_file_is_not_kept(tmp_path):
    table = tmp_path / "bad.wake"
    table.write_text("boomsim-wake-table 1\naxis x_m 1 0\n")
    settle(table, 100)
    before = stats("wake_table")
    for _ in range(2):
        try:
            run_with(table)
        except boomsim.InputError as e:
            assert str(table) in str(e)
        else:
            raise AssertionError("a bad wake table ran")
    after = stats("wake_table")
    assert after["loads"] == before["loads"] + 2
    assert after["entries"] == before["entries"]


def test_a_disabled_cache_reads_every_time():
    boomsim.asset_cache_enable(False)
    try:
        before = stats("wake_table")["loads"]
        boomsim.run(scenario("latched_hold"), [SHORT])
        boomsim.run(scenario("latched_hold"), [SHORT])
        assert stats("wake_table")["loads"] == before + 2
        assert stats("wake_table")["entries"] == 0
    finally:
        boomsim.asset_cache_enable(True)
    boomsim.run(scenario("latched_hold"), [SHORT])
    hits = stats("wake_table")["hits"]
    boomsim.run(scenario("latched_hold"), [SHORT])
    assert stats("wake_table")["hits"] == hits + 1
