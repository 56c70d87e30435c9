#!/usr/bin/env python3
"""Write a long free-decay record for timing `zeta identify` against
pandas + scipy (docs/performance.md, tools/identify_anchor.py):

    python3 tools/gen_long_decay.py /tmp/decay_1e6.csv                      # 10⁶ samples over 19 s
    python3 tools/gen_long_decay.py /tmp/decay_1e7.csv 10000000 200         # 10⁷ samples over 200 s

ζ = 0.01 at 5 Hz (ωn = 31.416 rad/s), held 1 s at 0.02 above its rest value
0.3, then released; SAMPLES samples (default 10⁶) over SECONDS s (default
19), 40 dB SNR. Deterministic: the same arguments give the same bytes.
"""

import math
import random
import sys

ZETA, F_N = 0.01, 5.0
HELD_S = 1.0
AMPLITUDE, REST = 0.02, 0.3


def main(path, samples=1_000_000, length_s=19.0):
    rng = random.Random(1)
    wn = 2 * math.pi * F_N
    sigma = ZETA * wn
    wd = wn * math.sqrt(1 - ZETA * ZETA)
    noise = AMPLITUDE / math.sqrt(2) / 100
    dt = length_s / samples
    with open(path, "w", encoding="utf-8") as out:
        out.write("time_s,x\n")
        rows = []
        for i in range(samples):
            t = i * dt
            tau = t - HELD_S
            if tau < 0:
                x = AMPLITUDE
            else:
                x = AMPLITUDE * math.exp(-sigma * tau) * (math.cos(wd * tau) + sigma / wd * math.sin(wd * tau))
            rows.append(f"{t!r},{REST + x + rng.gauss(0, noise)!r}\n")
            if len(rows) == 100_000:
                out.write("".join(rows))
                rows.clear()
        out.write("".join(rows))


if __name__ == "__main__":
    args = sys.argv[1:]
    main(args[0], *([int(args[1])] if len(args) > 1 else []), *([float(args[2])] if len(args) > 2 else []))
