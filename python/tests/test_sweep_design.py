"""The sweep file's reader and designs (boomsim.design, boomsim.strict_yaml): located errors,
and designs checked against their definitions (strata, products, distributions)."""

import math
import os
import textwrap

import numpy as np
import pytest

from boomsim.design import Axis, Design
from boomsim.strict_yaml import SpecError
from boomsim import sweep as sweep_mod

SCENARIO = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "latched_hold.yaml")


def write(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text).replace("SCENARIO", os.path.abspath(SCENARIO)))
    return str(p)


def read(tmp_path, text):
    return sweep_mod.read_sweep(write(tmp_path, text))


def test_lhs_puts_one_sample_in_each_stratum_of_every_axis(tmp_path):
    n = 50
    d = Design("lhs", [Axis("a", "uniform", a=2.0, b=4.0), Axis("b", "loguniform", a=1e2, b=1e4)],
               samples=n, seed=3)
    pts = np.array(d.points())
    assert pts.shape == (n, 2)
    strata_a = np.floor((pts[:, 0] - 2.0) / 2.0 * n).astype(int)
    strata_b = np.floor((np.log(pts[:, 1]) - math.log(1e2)) / (math.log(1e4) - math.log(1e2)) * n)
    assert sorted(strata_a) == list(range(n))
    assert sorted(strata_b.astype(int)) == list(range(n))
    # The same seed gives the same points; another seed others.
    assert d.points() == Design("lhs", d.axes, samples=n, seed=3).points()
    assert d.points() != Design("lhs", d.axes, samples=n, seed=4).points()


def test_monte_carlo_normal_has_the_mean_and_spread_asked_for():
    n = 20000
    d = Design("monte_carlo", [Axis("k", "normal", a=5.0, b=2.0)], samples=n, seed=11)
    v = np.array(d.points())[:, 0]
    # Sample mean within 4 standard errors, sample sd within 4 of its standard errors.
    assert abs(v.mean() - 5.0) < 4 * 2.0 / math.sqrt(n)
    assert abs(v.std(ddof=1) - 2.0) < 4 * 2.0 / math.sqrt(2 * n)
    ln = Design("monte_carlo", [Axis("k", "lognormal", a=math.log(3.0), b=0.5)], samples=n,
                seed=11)
    w = np.log(np.array(ln.points())[:, 0])
    assert abs(np.median(w) - math.log(3.0)) < 0.05


def test_grid_is_the_full_product_with_the_last_axis_fastest(tmp_path):
    s = read(tmp_path, """\
        sweep:
          scenario: SCENARIO
          axes:
            boom.K_x_N_per_m: {linspace: [1000, 3000, 3]}
            boom.B_x_Ns_per_m: {logspace: [100, 10000, 3]}
        """)
    pts = s.design.points()
    assert pts == [[1000.0, 100.0], [1000.0, 1000.0], [1000.0, 10000.0],
                   [2000.0, 100.0], [2000.0, 1000.0], [2000.0, 10000.0],
                   [3000.0, 100.0], [3000.0, 1000.0], [3000.0, 10000.0]]
    assert s.metrics == sweep_mod.metric_defs.DEFAULT_METRICS


@pytest.mark.parametrize("body,line,key,expected", [
    ("  axes: {boom.K_x_N_per_m: [1, 2]}\n  bogus: 1\n", 4, "sweep.bogus", "one of the known keys"),
    ("  axes: {boom.K_x_N_per_m: {uniform: [1, 2]}}\n", 3, "sweep.axes.boom.K_x_N_per_m",
     "values, linspace or logspace"),
    ("  design: lhs\n  seed: 1\n  axes: {boom.K_x_N_per_m: {uniform: [1, 2]}}\n", 2, "sweep.samples",
     "a required key 'samples'"),
    ("  design: lhs\n  samples: 10\n  seed: 1\n  axes: {boom.K_x_N_per_m: {uniform: [3, 2]}}\n",
     6, "sweep.axes.boom.K_x_N_per_m.uniform[1]", "a maximum above the minimum"),
    ("  axes: {boom.K_x_N_per_m: {logspace: [0, 10, 3]}}\n", 3,
     "sweep.axes.boom.K_x_N_per_m.logspace[0]",
     "a number > 0"),
    ("  design: lhs\n  samples: \"5\"\n  seed: 1\n  axes: {boom.K_x_N_per_m: {uniform: [1, 2]}}\n",
     4, "sweep.samples", "a whole number"),
    ("  axes: {boom.K_x_N_per_m: [1, 2]}\n  metrics: [surge_excursion_m, nope]\n", 4,
     "sweep.metrics[1]", "one of the metrics"),
    ("  axes: {boom.K_x_N_per_m: [1, 2]}\n  axes: {boom.B_x_Ns_per_m: [1]}\n", 4, "sweep.axes",
     "each key once"),
])
def test_a_bad_sweep_file_is_refused_at_its_line_and_key(tmp_path, body, line, key, expected):
    text = "sweep:\n  scenario: SCENARIO\n" + body
    with pytest.raises(SpecError) as e:
        read(tmp_path, text)
    assert e.value.line == line, str(e.value)
    assert e.value.key == key, str(e.value)
    assert expected in e.value.expected, str(e.value)
    assert str(e.value).startswith(f"{e.value.file}:{line}:"), str(e.value)


def test_a_missing_scenario_and_a_second_document_are_refused(tmp_path):
    with pytest.raises(SpecError, match="no such file"):
        read(tmp_path, "sweep:\n  scenario: nowhere.yaml\n  axes: {a: [1]}\n")
    with pytest.raises(SpecError, match="2 YAML documents"):
        read(tmp_path, "sweep:\n  scenario: SCENARIO\n  axes: {a: [1]}\n---\nx: 1\n")


def test_set_values_are_shortest_round_trip_texts():
    assert sweep_mod.set_value(0.1) == "0.1"
    assert float(sweep_mod.set_value(1 / 3)) == 1 / 3
    assert sweep_mod.set_value(3) == "3"
    assert sweep_mod.set_value("constraint") == "constraint"
    assert sweep_mod.set_value("5") == '"5"'  # a text that looks like a number stays a text


def test_the_shipped_sweep_and_fit_files_read():
    import glob

    from boomsim import fit as fit_mod

    folder = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios", "tuning")
    sweeps = sorted(glob.glob(os.path.join(folder, "*.sweep.yaml")))
    fits = sorted(glob.glob(os.path.join(folder, "*.fit.yaml")))
    assert sweeps and fits
    for f in sweeps:
        s = sweep_mod.read_sweep(f)
        assert s.design.points() and os.path.isfile(s.scenario)
    for f in fits:
        assert fit_mod.read_fit(f).parameters
