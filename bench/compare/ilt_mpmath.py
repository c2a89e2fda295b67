#!/usr/bin/python3
"""Same transforms, same time points: mpmath.invertlaplace (talbot, dehoog) vs FlexTeach's
Hosono FT (a = 12, k = 20, m = 15, one thread), time per point and error against the exact f.

Usage: ilt_mpmath.py FLEXTEACH.json   (written by `compare_export ilt FLEXTEACH.json` just
before: FlexTeach's values and its time per point, median of repeated calls, in the same run).
mpmath runs at mp.dps = 15 (its default) and at mp.dps = 10; the comparison "at equal or better
accuracy" takes, per pair, the fastest mpmath run whose max error is <= FlexTeach's max error
(if none is, the most accurate one, flagged). Prints one JSON object per line and pair.

The fair comparison (issue 22): per method, the lowest mp.dps of FAIR_DPS whose max error against
the exact f is <= FlexTeach's ("fair": {method: {dps, seconds_per_point, max_error, ratio}}),
i.e. mpmath asked for the accuracy FlexTeach delivers and no more. "sqrt_nodiv" is FlexTeach on
the same 1/sqrt(s) written without a complex division (compare_export.cpp); mpmath's side of it
is the same transform, so its two rows differ only in FlexTeach's time and error.
"""
import json
import math
import sys
import time

import mpmath as mp

PAIRS = {
    "exp": (lambda s: 1 / (s + 1), lambda t: math.exp(-t)),
    "sin": (lambda s: 1 / (s * s + 1), lambda t: math.sin(t)),
    "ramp": (lambda s: 1 / (s * s), lambda t: t),
    "sqrt": (lambda s: 1 / mp.sqrt(s), lambda t: 1 / math.sqrt(math.pi * t)),
    "sqrt_nodiv": (lambda s: 1 / mp.sqrt(s), lambda t: 1 / math.sqrt(math.pi * t)),
    "damped": (lambda s: 1 / ((s + 0.5) ** 2 + 4), lambda t: math.exp(-0.5 * t) * math.sin(2 * t) / 2),
}


def run_mpmath(F, exact, ts, method, dps):
    mp.mp.dps = dps
    times = []
    err = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        vals = [mp.invertlaplace(F, t, method=method) for t in ts]
        times.append(time.perf_counter() - t0)
        err = max(abs(float(v) - exact(t)) for v, t in zip(vals, ts))
    mp.mp.dps = 15
    times.sort()
    return times[1] / len(ts), err


FAIR_DPS = (15, 12, 10, 9, 8, 7, 6, 5, 4, 3)


def fair_runs(F, exact, ts, ft_err, ft_sec):
    """Per method, the lowest dps (of FAIR_DPS) whose error is still <= FlexTeach's."""
    out = {}
    for method in ("talbot", "dehoog"):
        best = None
        for dps in FAIR_DPS:  # every level: the error need not fall monotonically with dps
            sec, err = run_mpmath(F, exact, ts, method, dps)
            if err <= ft_err:
                best = {"dps": dps, "seconds_per_point": sec, "max_error": err,
                        "ratio": sec / ft_sec}
        out[method] = best
    return out


def main(path):
    ft = json.load(open(path))
    ts = ft["t"]
    for name, (F, exact) in PAIRS.items():
        p = ft["pairs"][name]
        ft_err = max(abs(f - exact(t)) for f, t in zip(p["f"], ts))
        ft_sec = p["seconds_per_point"]
        runs = []
        for method in ("talbot", "dehoog"):
            for dps in (15, 10):
                sec, err = run_mpmath(F, exact, ts, method, dps)
                runs.append({"method": method, "dps": dps, "seconds_per_point": sec,
                             "max_error": err, "ratio": sec / ft_sec})
        ok = [r for r in runs if r["max_error"] <= ft_err]
        best = min(ok, key=lambda r: r["seconds_per_point"]) if ok else \
            min(runs, key=lambda r: r["max_error"])
        print(json.dumps({
            "comparison": "ilt", "pair": name, "t": ts,
            "flexteach_seconds_per_point": ft_sec, "flexteach_max_error": ft_err,
            "flexteach_error_estimate": max(p["error_estimate"]),
            "mpmath": runs, "equal_accuracy": best, "equal_accuracy_found": bool(ok),
            "fair": fair_runs(F, exact, ts, ft_err, ft_sec)}),
            flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
