#!/usr/bin/env python3
"""Generate tests/fixtures/decay.csv, the example record of `zeta identify`
(README, docs/user-guide.md, tests/cli_identify.rs).

A mass on a spring measured by a laser displacement sensor: held 4 mm above
its rest position for 1.2 s, then released; logged at about 200 Hz on a
jittered clock, with sensor noise and a 0.005 mm resolution.

    zeta = 0.02, f_n = 3.2 Hz (omega_n = 20.106 rad/s), rest at 12.5 mm

Regenerate (Python 3, standard library only), from the repository root:

    python3 tools/gen_decay.py

The output is deterministic: the same script gives the same bytes.
"""

import math
import random

ZETA = 0.02
F_N = 3.2
REST_MM = 12.5
HELD_MM = 4.0
RELEASE_S = 1.2
RATE_HZ = 200.0
LENGTH_S = 12.0
NOISE_MM = 0.01
STEP_MM = 0.005


def main():
    rng = random.Random(20261217)
    wn = 2 * math.pi * F_N
    sigma = ZETA * wn
    wd = wn * math.sqrt(1 - ZETA * ZETA)
    lines = ["# laser displacement sensor, mass on a spring released by hand",
             '"Time (s)","Displacement (mm)"']
    for i in range(int(LENGTH_S * RATE_HZ)):
        t = (i + 0.3 * (rng.random() - 0.5)) / RATE_HZ
        tau = t - RELEASE_S
        if tau < 0:
            x = HELD_MM
        else:
            x = HELD_MM * math.exp(-sigma * tau) * (math.cos(wd * tau) + sigma / wd * math.sin(wd * tau))
        x = REST_MM + x + rng.gauss(0.0, NOISE_MM)
        x = round(x / STEP_MM) * STEP_MM
        lines.append(f"{t:.5f},{x:.3f}")
    with open("tests/fixtures/decay.csv", "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
