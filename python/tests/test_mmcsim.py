"""The Python package over libmmcsim: the same simulation as `mmcsim run`, stepping, references,
reset, the context manager, the bulk log, the summary, the analysis, and a controller written in
Python flying the same log as the built-in one.  MMCSIM (the command) and the source tree come from
the environment (ctest sets them)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import mmcsim

SRC = os.environ.get("MMC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "../.."))
EXE = os.environ.get("MMCSIM", os.path.join(SRC, "build/mmcsim"))
SCEN = os.path.join(SRC, "scenarios/flight_steps.yaml")
sys.path.insert(0, os.path.join(SRC, "python/examples"))
import closed_loop  # noqa: E402


def cli_run(tmp_path, *args):
    out = tmp_path / "out"
    subprocess.run([EXE, "run", SCEN, "--out", str(out), *args], check=True, capture_output=True)
    data = np.genfromtxt(out / "log.csv", delimiter=",", names=True, comments="#")
    with open(out / "summary.json") as f:
        return data, json.load(f)


def test_run_is_the_cli_log(tmp_path):
    cli, cli_sum = cli_run(tmp_path, "--set", "Kp_out=1.4")
    with mmcsim.Sim(SCEN, Kp_out=1.4) as sim:
        log = sim.run()
        assert sim.status == "ok"
        summ = sim.summary
    assert len(log["t_s"]) == len(cli) == 6801  # 68 s / 0.01 s and the row at t = 0
    for c in cli.dtype.names:
        # log.csv prints 9 significant digits (%.9g): 5e-9 relative, and 1e-12 for values printed as 0
        np.testing.assert_allclose(np.asarray(log[c]), cli[c], rtol=5e-9, atol=1e-12, err_msg=c)
    assert summ["steps"] == cli_sum["steps"] and summ["hold"] == cli_sum["hold"]


def test_step_get_set_ref_time_reset():
    sim = mmcsim.Sim(SCEN)
    assert sim.time == 0.0 and sim.get("pos_z_m") == 5.0
    with pytest.raises(KeyError):
        sim.get("no_such_column")
    with pytest.raises(mmcsim.MmcsimError, match="out of range"):
        sim.set_ref("pitch_deg", 85)
    sim.set_ref("pitch_deg", 5)
    assert sim.step(1000) == 0
    assert sim.time == pytest.approx(10.0, abs=1e-9)
    # the cascade settles a step in 3.1 s (README) within 2 %: after 10 s held, within 2 % of 5 deg
    assert sim.get("pitch_deg") == pytest.approx(5.0, abs=0.02 * 5)
    row = sim.row()
    assert row[sim.columns.index("pitch_deg")] == sim.get("pitch_deg")
    sim.reset()
    assert sim.time == 0.0 and sim.get("pitch_deg") == 0.0
    sim.step(300)
    assert sim.get("pitch_ref_deg") == 0.0 and sim.get("roll_ref_deg") == 5.0  # the schedule again
    sim.close()
    sim.close()  # twice is harmless


def test_errors():
    with pytest.raises(mmcsim.MmcsimError, match="I_yy"):
        mmcsim.Sim(SCEN, I_yy=0.01)
    with pytest.raises(mmcsim.MmcsimError, match="did you mean 'z_m'"):
        mmcsim.Sim(SCEN, z_mm=1)
    with pytest.raises(mmcsim.MmcsimError, match="no/such.yaml"):
        mmcsim.Sim("/no/such.yaml")


def test_params_and_analyze():
    with mmcsim.Sim(SCEN, z_m=-0.1) as sim:
        assert sim.param("z_m") == -0.1 and sim.param("Kp_out") == 1.4  # flight_steps' params:
        a = sim.analyze()
        b = sim.analyze(Kp_out=2.0)
        with pytest.raises(mmcsim.MmcsimError, match="I_yy"):
            sim.analyze(I_yy=0.01)
    assert a["params"]["z_m"] == -0.1 and b["params"]["Kp_out"] == 2.0
    out = subprocess.run([EXE, "analyze", "--json", "--set", "Kp_in=0.7", "--set", "Kp_out=1.4", "--set", "z_m=-0.1"],
                         check=True, capture_output=True, text=True).stdout
    assert a == json.loads(out)  # the same analysis as the command's, every number


def test_python_controller_is_the_builtin():
    with mmcsim.Sim(SCEN) as ref:
        want = ref.run()
    with mmcsim.Sim(SCEN, controller=closed_loop.CascadePD()) as sim:
        got = sim.run()
        assert sim.status == "ok"
    for c in want:
        # the same law in the same floating-point operations: the same numbers, bit for bit
        assert np.array_equal(np.asarray(got[c]), np.asarray(want[c])), c


def test_python_controller_error_stops_the_run():
    class Broken(mmcsim.Controller):
        name = "broken"

        def update(self, inp, out):
            if inp.t_s >= 0.5:
                raise ValueError("sensor lost")

    with mmcsim.Sim(SCEN, controller=Broken()) as sim:
        with pytest.raises(mmcsim.MmcsimError, match="sensor lost"):
            sim.run()
        assert "controller broken" in sim.status and sim.time == pytest.approx(0.49)


def test_force():
    a, b = mmcsim.Sim(SCEN, M=34), mmcsim.Sim(SCEN, M=34)
    b.set_force((0, 50, 0))
    a.step(100)
    b.step(100)
    # (F / M) t^2 / 2 over the 0.99 s after the first tick; the roll the force's moment causes takes
    # about 2 % (tests/lib/lib_api_test.c): 3 %
    assert b.get("pos_y_m") - a.get("pos_y_m") == pytest.approx(0.5 * 50 / 34 * 0.99**2, rel=0.03)
