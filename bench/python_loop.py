#!/usr/bin/env python3
"""The cost of driving mmcsim from Python: flight_steps (68 s, 6800 ticks of 10 ms, 68 000 physics
steps) flown by `mmcsim run` and from Python in four ways; best of N wall times each.

    PYTHONPATH=python MMCSIM_LIB=build/libmmcsim.so.0 /usr/bin/python3 bench/python_loop.py build/mmcsim [N]

  cli          mmcsim run SCENARIO --out TMP (the whole process: load, run, log, summary)
  cli_loop     the tick loop of that run alone (summary.json performance.wall_s)
  py_step      Sim(...); while sim.step(1) == 0: sim.row()      (a tick and the whole state per call)
  py_get       the same reading 4 columns with sim.get(name)
  py_run       Sim(...).run()                                   (the whole log as numpy, 1000 ticks a call)
  py_ctl       Sim(..., controller=CascadePD()).run()            (a Python controller called every tick)
Each Python figure includes opening the scenario (loading the model), as `cli` does.  Wall and CPU
time (user + system, children included), best of N each: on a busy machine the CPU time is the
figure to compare."""
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "../python/examples"))
import mmcsim  # noqa: E402
import closed_loop  # noqa: E402

SCEN = os.path.join(here, "../scenarios/flight_steps.yaml")


def cpu_s():
    """CPU time (user + system) of this process and its finished children, s: what a run costs,
    whatever else the machine's cores are doing."""
    a = resource.getrusage(resource.RUSAGE_SELF)
    b = resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def best(f, n):
    """The best wall time and the best CPU time of n calls."""
    wall, cpu = [], []
    for _ in range(n):
        t0, c0 = time.perf_counter(), cpu_s()
        f()
        wall.append(time.perf_counter() - t0)
        cpu.append(cpu_s() - c0)
    return min(wall), min(cpu)


def main(exe, n):
    res = {}
    loop = []
    with tempfile.TemporaryDirectory() as tmp:
        def cli():
            subprocess.run([exe, "run", SCEN, "--out", os.path.join(tmp, "o")], check=True, capture_output=True)
            with open(os.path.join(tmp, "o", "summary.json")) as f:
                loop.append(json.load(f)["performance"]["wall_s"])
        res["cli"] = best(cli, n)
    res["cli_loop"] = (min(loop), float("nan"))

    def py_step():
        with mmcsim.Sim(SCEN) as s:
            while s.step(1) == 0:
                s.row()

    def py_get():
        with mmcsim.Sim(SCEN) as s:
            while s.step(1) == 0:
                s.get("pitch_deg"), s.get("q_deg_s"), s.get("mass1_m"), s.get("pos_z_m")

    def py_run():
        with mmcsim.Sim(SCEN) as s:
            s.run()

    def py_ctl():
        with mmcsim.Sim(SCEN, controller=closed_loop.CascadePD()) as s:
            s.run()

    for name, f in [("py_step", py_step), ("py_get", py_get), ("py_run", py_run), ("py_ctl", py_ctl)]:
        res[name] = best(f, n)
    print(f"{'what':10s} {'wall_s':>8s} {'/ cli':>7s} {'cpu_s':>8s} {'/ cli':>7s} {'cpu us/tick':>11s}")
    for k, (w, c) in res.items():
        print(f"{k:10s} {w:8.3f} {w / res['cli'][0]:7.3f} {c:8.3f} {c / res['cli'][1]:7.3f} {c / 6800 * 1e6:11.1f}")
    with open("/proc/loadavg") as f:
        print("load average:", f.read().split()[0])
    print(json.dumps(res))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "../build/mmcsim"),
         int(sys.argv[2]) if len(sys.argv) > 2 else 5)
