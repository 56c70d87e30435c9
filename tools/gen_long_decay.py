#!/usr/bin/env python3
"""Write a 10⁶-sample free-decay record for timing `zeta identify` against
numpy + scipy (docs/performance.md):

    python3 tools/gen_long_decay.py /tmp/decay_1e6.csv

ζ = 0.01 at 5 Hz (ωn = 31.416 rad/s), held 1 s at 0.02 above its rest value
0.3, then released; 19 s in all at 52.6 kHz, 40 dB SNR. Deterministic.
"""

import math
import random
import sys

SAMPLES = 1_000_000
ZETA, F_N = 0.01, 5.0
LENGTH_S, HELD_S = 19.0, 1.0
AMPLITUDE, REST = 0.02, 0.3


def main(path):
    rng = random.Random(1)
    wn = 2 * math.pi * F_N
    sigma = ZETA * wn
    wd = wn * math.sqrt(1 - ZETA * ZETA)
    noise = AMPLITUDE / math.sqrt(2) / 100
    dt = LENGTH_S / SAMPLES
    with open(path, "w", encoding="utf-8") as out:
        out.write("time_s,x\n")
        for i in range(SAMPLES):
            t = i * dt
            tau = t - HELD_S
            if tau < 0:
                x = AMPLITUDE
            else:
                x = AMPLITUDE * math.exp(-sigma * tau) * (math.cos(wd * tau) + sigma / wd * math.sin(wd * tau))
            out.write(f"{t!r},{REST + x + rng.gauss(0, noise)!r}\n")


if __name__ == "__main__":
    main(sys.argv[1])
