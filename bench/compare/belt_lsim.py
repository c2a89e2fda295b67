#!/usr/bin/python3
"""Same belt model, same input: scipy.signal.lsim (ZOH) and cont2discrete + dlsim vs FlexTeach's
numeric simulation (simulateNumeric), time and max difference.

Usage: belt_lsim.py PREFIX [PREFIX ...]
Each PREFIX was written by `compare_export belt PREFIX N` just before (FlexTeach's time is
measured in that run, as the median of repeated calls): PREFIX.json holds T, n, the physical A, B
(x = [θ_M, θ̇_M, θ_L, θ̇_L], SI units) and FlexTeach's time; PREFIX.u.bin the taught data u;
PREFIX.x.bin FlexTeach's states (n × 4). Prints one JSON object per line and method.
"""
import json
import sys
import time

import numpy as np
from scipy import signal


def median_seconds(fn, min_reps=3, min_total=0.5, max_reps=20):
    times, out = [], None
    while len(times) < min_reps or (sum(times) < min_total and len(times) < max_reps):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def compare(prefix):
    meta = json.load(open(prefix + ".json"))
    n, T = int(meta["n"]), float(meta["T"])
    A = np.array(meta["A"], dtype=float)
    B = np.array(meta["B"], dtype=float).reshape(4, 1)
    C = np.eye(4)
    D = np.zeros((4, 1))
    u = np.fromfile(prefix + ".u.bin", dtype="<f8")
    x_ft = np.fromfile(prefix + ".x.bin", dtype="<f8").reshape(n, 4)
    t = np.arange(n) * T
    reps = 1 if n > 200000 else 3

    def run_lsim():
        # interp=False: the input is held constant over each period (ZOH), as the servo does.
        return signal.lsim((A, B, C, D), U=u, T=t, interp=False)[1]

    def run_dlsim():
        sysd = signal.cont2discrete((A, B, C, D), T, method="zoh")
        return signal.dlsim(sysd, u)[1]

    for name, fn in (("scipy.signal.lsim", run_lsim), ("cont2discrete+dlsim", run_dlsim)):
        sec, y = median_seconds(fn, min_reps=reps)
        pos = max(np.max(np.abs(y[:, 0] - x_ft[:, 0])), np.max(np.abs(y[:, 2] - x_ft[:, 2])))
        vel = max(np.max(np.abs(y[:, 1] - x_ft[:, 1])), np.max(np.abs(y[:, 3] - x_ft[:, 3])))
        print(json.dumps({
            "comparison": "belt_simulation", "method": name, "n": n, "T": T,
            "seconds": sec, "flexteach_seconds": meta["seconds"],
            "ratio": sec / meta["seconds"],
            "flexteach_seconds_warm_heap": meta["seconds_warm_heap"],
            "ratio_warm_heap": sec / meta["seconds_warm_heap"], "max_diff_position_rad": float(pos),
            "max_diff_velocity_rad_s": float(vel)}), flush=True)


if __name__ == "__main__":
    for p in sys.argv[1:]:
        compare(p)
