"""boomsim fit recovers known parameters: a record simulated with chosen K_x, B_x and B_rtheta,
fitted from a perturbed start, gives them back within 1 %."""

import json
import os
import subprocess
import textwrap

import pytest

import boomsim

# build/python/boomsim/__init__.py -> build/boomsim (ctest names it in BOOMSIM_EXE).
PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(boomsim.__file__)))
BOOMSIM = os.environ.get("BOOMSIM_EXE", os.path.join(os.path.dirname(PACKAGE_PARENT), "boomsim"))
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIO = os.path.join(SOURCE, "scenarios", "latched_thrust_step.yaml")
TRUTH = {"boom.K_x_N_per_m": 2600.0, "boom.B_x_Ns_per_m": 17000.0,
         "boom.B_rtheta_Nms_per_rad": 2.6e6}
FIXED = ["simulation.duration_s=30"]


def test_a_time_history_fit_recovers_the_parameters_that_made_it(tmp_path):
    record = tmp_path / "record"
    boomsim.run(SCENARIO, FIXED + [f"{k}={v!r}" for k, v in TRUTH.items()], out=str(record))
    fit = tmp_path / "fit.yaml"
    fit.write_text(textwrap.dedent(f"""\
        fit:
          scenario: {SCENARIO}
          set: {{simulation.duration_s: 30}}
          parameters:
            boom.K_x_N_per_m: {{start: 2000, min: 500, max: 20000}}
            boom.B_x_Ns_per_m: {{start: 12000, min: 1000, max: 100000}}
            boom.B_rtheta_Nms_per_rad: {{start: 2.0e6, min: 1.0e5, max: 1.0e7}}
          target:
            history:
              file: {record / 'timeseries.csv'}
              channels: {{dp_TB_uarrsi_x_m: 1.0, dp_TB_uarrsi_z_m: 1.0, boom_theta_rad: 100.0,
                          F_OB_boom_x_N: 1.0e-3}}
              from_s: 4
        """))
    out = tmp_path / "out"
    r = subprocess.run([BOOMSIM, "fit", str(fit), "--out", str(out), "--workers", "2"],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout + r.stderr
    j = json.loads((out / "fit.json").read_text())
    got = {p["key"]: p["value"] for p in j["parameters"]}
    for k, v in TRUTH.items():
        assert got[k] == pytest.approx(v, rel=0.01), (k, got[k], v)
    assert j["cost"] < 1e-6 * j["cost_start"]
    keys = j["correlation"]["keys"]
    assert len(keys) == 3 and all(abs(j["correlation"]["matrix"][i][i] - 1) < 1e-9
                                  for i in range(3))
    assert all((out / p).is_file() for p in j["plots"])
    assert "boom.K_x_N_per_m" in r.stdout


def test_a_fit_file_with_a_start_outside_its_bounds_is_refused_where_it_is(tmp_path):
    fit = tmp_path / "fit.yaml"
    fit.write_text(textwrap.dedent(f"""\
        fit:
          scenario: {SCENARIO}
          parameters:
            boom.K_x_N_per_m: {{start: 50, min: 500, max: 20000}}
          target:
            modes: {{surge: {{wn_radps: 0.3}}}}
        """))
    r = subprocess.run([BOOMSIM, "fit", str(fit), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert f"{fit}:4:" in r.stderr and "fit.parameters.boom.K_x_N_per_m.start" in r.stderr, \
        r.stderr
    assert not (tmp_path / "o").exists()


def test_a_mode_fit_reaches_its_targets_as_the_modes_report_sees_them(tmp_path):
    out = tmp_path / "out"
    fit = os.path.join(SOURCE, "scenarios", "tuning", "thrust_step_surge.fit.yaml")
    r = subprocess.run([BOOMSIM, "fit", fit, "--out", str(out), "--workers", "2"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    j = json.loads((out / "fit.json").read_text())
    got = {p["key"]: p["value"] for p in j["parameters"]}
    # Checked independently: the modes report of the fitted values, through the module.
    rep = boomsim.modes(SCENARIO, [f"{k}={v!r}" for k, v in got.items()])
    surge = next(m for m in rep["modes"] if m["name"] == "surge")
    assert surge["wn_radps"] == pytest.approx(0.22, rel=1e-6)
    assert surge["zeta"] == pytest.approx(0.7, rel=1e-6)
    # And the knob that moves omega_n moved the right way: a firmer surge needs a stiffer spring.
    assert got["boom.K_x_N_per_m"] > 2000.0
    assert "standard_error_note" in j  # two targets, two parameters: nothing to scale by


def test_a_target_mode_the_model_does_not_have_fails_with_its_names(tmp_path):
    fit = tmp_path / "fit.yaml"
    fit.write_text(textwrap.dedent(f"""\
        fit:
          scenario: {SCENARIO}
          parameters:
            boom.K_x_N_per_m: {{start: 2000, min: 500, max: 20000}}
          target:
            modes: {{pogo: {{wn_radps: 0.3}}}}
        """))
    r = subprocess.run([BOOMSIM, "fit", str(fit), "--out", str(tmp_path / "o"), "--workers", "1"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 1
    assert "no mode 'pogo'" in r.stderr and "surge" in r.stderr, r.stderr
