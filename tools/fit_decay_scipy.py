#!/usr/bin/env python3
"""The usual lab script, for comparison with `zeta identify` (timings in
docs/performance.md): numpy.loadtxt, then scipy.optimize.curve_fit of
x(t) = e^(−στ)(a cos ωd τ + b sin ωd τ) + x̄ over the samples after a release
time given by hand, from a start near the answer.

    python3 tools/fit_decay_scipy.py /tmp/decay_1e6.csv 1.0
"""

import sys

import numpy as np
from scipy.optimize import curve_fit


def model(t, sigma, omega_d, a, b, offset):
    return np.exp(-sigma * t) * (a * np.cos(omega_d * t) + b * np.sin(omega_d * t)) + offset


def main(path, release):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    t, x = data[:, 0], data[:, 1]
    after = t >= release
    tau, x = t[after] - release, x[after]
    start = (0.3, 31.0, x[0] - np.median(x), 0.0, np.median(x))
    p, cov = curve_fit(model, tau, x, p0=start)
    sigma, omega_d = p[0], p[1]
    omega_n = np.hypot(sigma, omega_d)
    print(f"zeta = {sigma / omega_n:.6f}, omega_n = {omega_n:.5f} rad/s")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
