#!/usr/bin/python3
"""The same Welch FRF with scipy.signal as FlexTeach's excitation::estimateFrfWelch, on the same
log, time and agreement.

Usage: frf_scipy.py PREFIX
PREFIX was written by `bench_frf --export PREFIX` just before (FlexTeach's time is measured in
that run, the median of repeated calls): PREFIX.json (n, T, segment, overlap, columns, seconds),
PREFIX.log.bin (n × 3 float64: u, motor, load), PREFIX.frf.bin (FlexTeach's lines × columns).

scipy, as a user would call it: scipy.signal.welch and scipy.signal.csd with window "hann"
(periodic, scipy's default fftbins=True), nperseg = segment, noverlap = round(overlap·segment),
detrend "constant" (the segment mean), scaling "density", one-sided. H1 = P_uy/P_uu,
H2 = P_yy/P_yu, γ² = |P_uy|²/(P_uu P_yy) (scipy.signal.coherence's formula, from the same
spectra); the ratio load/motor with the motor as the reference. Lines k = 1 … L/2 (no DC).
Agreement: max over lines of |a − b|/|b| per quantity (complex for H). Prints one JSON line.
"""
import json
import sys
import time

import numpy as np
from scipy import signal


def median_seconds(fn, min_reps=5, min_total=0.5, max_reps=20):
    times, out = [], None
    while len(times) < min_reps or (sum(times) < min_total and len(times) < max_reps):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def scipy_frf(u, m, l, fs, nperseg, noverlap):
    kw = dict(fs=fs, window="hann", nperseg=nperseg, noverlap=noverlap, detrend="constant",
              scaling="density", return_onesided=True)
    f, puu = signal.welch(u, **kw)
    _, pmm = signal.welch(m, **kw)
    _, pll = signal.welch(l, **kw)
    _, pum = signal.csd(u, m, **kw)
    _, pul = signal.csd(u, l, **kw)
    _, pml = signal.csd(m, l, **kw)
    out = {"f_hz": f, "suu": puu}
    for tag, pxx, pyy, pxy in (("m", puu, pmm, pum), ("l", puu, pll, pul), ("r", pmm, pll, pml)):
        out[tag + "_h1"] = pxy / pxx
        out[tag + "_h2"] = pyy / np.conj(pxy)
        out[tag + "_coh"] = np.abs(pxy) ** 2 / (pxx * pyy)
    return {k: v[1:] for k, v in out.items()}  # no DC


def main(prefix):
    meta = json.load(open(prefix + ".json"))
    n, T = int(meta["n"]), float(meta["T"])
    log = np.fromfile(prefix + ".log.bin", dtype="<f8").reshape(n, 3)
    u, m, l = (np.ascontiguousarray(log[:, i]) for i in range(3))
    cols = meta["columns"]
    ft = np.fromfile(prefix + ".frf.bin", dtype="<f8").reshape(-1, len(cols))
    ft = {c: ft[:, i] for i, c in enumerate(cols)}
    nperseg = int(meta["segment"])
    noverlap = int(round(meta["overlap"] * nperseg))
    sec, sp = median_seconds(lambda: scipy_frf(u, m, l, 1.0 / T, nperseg, noverlap))

    def rel(a, b):
        return float(np.max(np.abs(a - b) / np.abs(b)))

    err = {"f_hz": rel(ft["f_hz"], sp["f_hz"]), "suu": rel(ft["suu"], sp["suu"])}
    for tag in ("m", "l", "r"):
        for h in ("h1", "h2"):
            err[f"{tag}_{h}"] = rel(ft[f"{tag}_{h}_re"] + 1j * ft[f"{tag}_{h}_im"], sp[f"{tag}_{h}"])
        err[f"{tag}_coh"] = rel(ft[f"{tag}_coh"], sp[f"{tag}_coh"])
    worst = max(err, key=err.get)
    print(json.dumps({
        "comparison": "frf_welch", "method": "scipy.signal.welch+csd", "n": n, "T": T,
        "segment": nperseg, "noverlap": noverlap, "lines": int(len(sp["f_hz"])),
        "seconds": sec, "flexteach_seconds": meta["seconds"], "ratio": sec / meta["seconds"],
        "max_rel_diff": err[worst], "worst": worst, "rel_diff": err}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
