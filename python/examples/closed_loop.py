#!/usr/bin/env python3
"""A controller of one's own, in Python, driving the moving masses of a simulation through libmmcsim.

CascadePD is the paper's attitude cascade (angle P -> rate P -> mass position reference, saturated at
+-dl; the mixer's x1 = x3 = u_theta, y2 = y4 = -u_phi) written out in Python, in the very operations
of controllers/ctl_attitude.c, so that it flies flight_steps to the same log as the built-in
`controller: mmc` (python/tests/test_mmcsim.py checks every number).  The rotors (height, yaw) stay
with the built-in controller (outputs = MASSES).

    PYTHONPATH=python python3 python/examples/closed_loop.py scenarios/flight_steps.yaml
"""
import sys

import mmcsim


class CascadePD(mmcsim.Controller):
    name = "cascade_py"
    outputs = mmcsim.MASSES

    def init(self, T_s, vehicle, params):
        self.kp_out = params.get("Kp_out", vehicle["Kp_out"])
        self.kp_in = params.get("Kp_in", vehicle["Kp_in"])
        self.u_max = vehicle["dl"]
        self.rate_f = [0.0, 0.0]

    def reset(self):
        self.rate_f = [0.0, 0.0]

    def update(self, inp, out):
        u = [0.0, 0.0]
        for ax in (0, 1):  # roll, pitch
            rate_ref = self.kp_out * (inp.ref_euler_rad[ax] - inp.euler_rad[ax]) + 0.0 + 0.0  # P + I (0) + D (0)
            # the rate low-pass of ctl_attitude with T_f = 0 (alpha = 1), kept as it computes
            self.rate_f[ax] += 1.0 * (inp.rate_b_rad_s[ax] - self.rate_f[ax])
            v = self.kp_in * (rate_ref - self.rate_f[ax]) + 0.0
            u[ax] = min(max(v, -self.u_max), self.u_max)
            out.rate_ref_rad_s[ax] = rate_ref
        out.mass_ref_m[0] = out.mass_ref_m[2] = u[1]
        out.mass_ref_m[1] = out.mass_ref_m[3] = -u[0]


def main(scenario):
    with mmcsim.Sim(scenario, controller=CascadePD()) as sim:
        log = sim.run()
        print(f"{sim.status} at t = {sim.time:.2f} s")
        for st in sim.summary["steps"]:
            print(f"  {st['axis']:5s} {st['from']:+.0f} -> {st['to']:+.0f} deg: rise {st['rise_time_s']:.3f} s, "
                  f"overshoot {st['overshoot_pct']:.2f} %")
    return log


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/flight_steps.yaml")
