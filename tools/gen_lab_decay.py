#!/usr/bin/env python3
"""Generate lessons/data/lab-decay.csv, the record of the lab lesson
"Measuring damping: the logarithmic decrement" (lessons/14-lab-decrement.toml).

A mass on a spring, displaced and released at t = 0, measured by a
displacement sensor whose zero is not the rest position (the rest reads
REST_MM), at 40 Hz with a little sensor noise and a 0.01 mm resolution. The lesson's exercises ask the student for what the
parameters below make, so the lesson text never states them.

Regenerate (Python 3, standard library only), from the repository root:

    python3 tools/gen_lab_decay.py

The output is deterministic: the same script gives the same bytes.
"""

import math
import random

ZETA = 0.08
REST_MM = 12.5
F_N = 1.25
AMPLITUDE_MM = 20.0
RATE_HZ = 40.0
LENGTH_S = 10.0
NOISE_MM = 0.02
STEP_MM = 0.01


def main():
    rng = random.Random(20261217)
    wn = 2 * math.pi * F_N
    sigma = ZETA * wn
    wd = wn * math.sqrt(1 - ZETA * ZETA)
    lines = ["# displacement sensor, mass on a spring released at t = 0",
             "time_s,x_mm"]
    for i in range(int(LENGTH_S * RATE_HZ) + 1):
        t = i / RATE_HZ
        x = AMPLITUDE_MM * math.exp(-sigma * t) * (math.cos(wd * t) + sigma / wd * math.sin(wd * t))
        x = round((REST_MM + x + rng.gauss(0.0, NOISE_MM)) / STEP_MM) * STEP_MM
        lines.append(f"{t:.3f},{x:.2f}")
    with open("lessons/data/lab-decay.csv", "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
