#!/usr/bin/python3
"""Prints the table of bench/run: benchmark, figure, target, pass/fail, from the results in
DIR (bench_belt.json, bench_laplace.json: Google Benchmark JSON; compare.jsonl: the comparison
scripts; bench_gui.jsonl: bench_gui's lines, when the GUI was built). Every figure is measured in this run; ratios compare figures of the same run.

The targets are judged on the heap as flexteach and flexteach-cli set it (tuneHeapForLargeSeries:
the bench_belt_warm.json rows, "tuned heap"); the rows measured with glibc's default heap (a
process that embeds the core without that call) are shown as figures, since on this VM they
measure the cost of faulting in fresh pages (bench/README.md), not FlexTeach's arithmetic."""
import json
import os
import sys


def load_bench(path):
    out = {}
    if not os.path.exists(path):
        return out
    for b in json.load(open(path))["benchmarks"]:
        name = b["name"].replace("/real_time", "").replace("/iterations:3", "")
        out[name] = b
    return out


def seconds(b):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    return b["real_time"] * scale


def main(d):
    belt = load_bench(os.path.join(d, "bench_belt.json"))
    lap = load_bench(os.path.join(d, "bench_laplace.json"))
    comp = [json.loads(l) for l in open(os.path.join(d, "compare.jsonl")) if l.strip()]
    rows = []

    def row(bench, figure, target, ok):
        rows.append((bench, figure, target, "n/a" if ok is None else ("pass" if ok else "FAIL")))

    sizes = [1000, 10000, 100000, 1000000, 10000000]
    stages = ["BM_Planner", "BM_ExactCompensation", "BM_SimulateNumeric", "BM_SimulateAnalytic",
              "BM_SpikeVibrationAnalysis", "BM_RunBelt", "BM_LimitKernel", "BM_LimitKernelNoStore"]
    for st in stages:
        for n in sizes:
            b = belt.get(f"{st}/{n}")
            if b:
                row(f"{st}/N={n:g}", f"{b['ns_per_sample']:.2f} ns/sample, "
                    f"{b['peak_B_per_sample']:.0f} B/sample peak", "(figure)", None)
        lo, hi = belt.get(f"{st}/10000"), belt.get(f"{st}/10000000") or belt.get(f"{st}/1000000")
        if lo and hi:
            r = hi["ns_per_sample"] / lo["ns_per_sample"]
            row(f"{st} linear (default heap)",
                f"ns/sample at N={hi['N']:.0f} / at N=1e4 = {r:.2f}", "(figure)", None)
    for n in sizes:
        lim, num, rb = (belt.get(f"{x}/{n}") for x in
                        ("BM_LimitKernel", "BM_SimulateNumeric", "BM_RunBelt"))
        if lim and num:
            r = num["ns_per_sample"] / lim["ns_per_sample"]
            row(f"simulateNumeric/limit N={n:g} (default heap)", f"{r:.2f}x", "(figure)", None)
        if lim and rb:
            r = rb["ns_per_sample"] / lim["ns_per_sample"]
            row(f"runBelt/limit N={n:g} (default heap)", f"{r:.2f}x", "(figure)", None)
    p = belt.get("BM_RunBelt/paper/0")
    if p:
        row("runBelt paper case (N=2270, default heap)", f"{seconds(p) * 1e3:.3f} ms", "<= 1 ms",
            seconds(p) <= 1e-3)
    b = belt.get("BM_RunBelt/10000000")
    if b:
        row("runBelt N=1e7 peak memory", f"{b['peak_B_per_sample']:.0f} B/sample",
            "<= 200 B/sample", b["peak_B_per_sample"] <= 200)
    warm = load_bench(os.path.join(d, "bench_belt_warm.json"))
    for n in sizes:
        lim, num, rb = (warm.get(f"{x}/{n}") for x in
                        ("BM_LimitKernel", "BM_SimulateNumeric", "BM_RunBelt"))
        if lim and num:
            r = num["ns_per_sample"] / lim["ns_per_sample"]
            row(f"simulateNumeric/limit N={n:g} (tuned heap)", f"{r:.2f}x", "<= 2x", r <= 2.0)
        if lim and rb:
            r = rb["ns_per_sample"] / lim["ns_per_sample"]
            row(f"runBelt/limit N={n:g} (tuned heap)", f"{r:.2f}x", "<= 10x", r <= 10.0)
    for st in ("BM_ExactCompensation", "BM_SimulateNumeric", "BM_RunBelt", "BM_LimitKernel"):
        lo, hi = warm.get(f"{st}/10000"), warm.get(f"{st}/1000000")
        if lo and hi:
            r = hi["ns_per_sample"] / lo["ns_per_sample"]
            row(f"{st} linear (tuned heap)", f"ns/sample at N=1e6 / at N=1e4 = {r:.2f}",
                "<= 2 (O(N))", r <= 2.0)
    p = warm.get("BM_RunBelt/paper/0")
    if p:
        row("runBelt paper case (N=2270, tuned heap)", f"{seconds(p) * 1e3:.3f} ms", "<= 1 ms",
            seconds(p) <= 1e-3)
    thp = load_bench(os.path.join(d, "bench_belt_thp.json"))
    for n in sizes:
        lim, rb = thp.get(f"BM_LimitKernel/{n}"), thp.get(f"BM_RunBelt/{n}")
        if lim and rb:
            r = rb["ns_per_sample"] / lim["ns_per_sample"]
            row(f"runBelt/limit N={n:g} (default heap, huge pages)", f"{r:.2f}x", "(figure)", None)
    for name, b in sorted(lap.items()):
        if name.startswith("BM_HosonoSmooth") or name.startswith("BM_HosonoArm"):
            extra = f", k reached {b['k_reached']:.0f}" if "k_reached" in b else ""
            row(name, f"{b['us_per_point']:.2f} us/point{extra}", "(figure)", None)
        if name.startswith("BM_RunArm"):
            row(name, f"{seconds(b):.3f} s", "<= 0.5 s" if "threads:2" in name else "(figure)",
                seconds(b) <= 0.5 if "threads:2" in name else None)
    for c in comp:
        if c["comparison"] == "belt_simulation":
            tag = f"{c['method']} vs simulateNumeric N={c['n']}"
            if c["method"] == "scipy.signal.lsim":
                row(tag + " speed (default heap)", f"{c['ratio']:.0f}x faster "
                    f"({c['seconds'] * 1e3:.1f} ms vs {c['flexteach_seconds'] * 1e3:.3f} ms)",
                    "(figure)", None)
                row(tag + " speed (tuned heap)", f"{c['ratio_warm_heap']:.0f}x faster "
                    f"({c['seconds'] * 1e3:.1f} ms vs {c['flexteach_seconds_warm_heap'] * 1e3:.3f}"
                    " ms)", ">= 100x", c["ratio_warm_heap"] >= 100)
                row(tag + " max diff", f"{c['max_diff_position_rad']:.2e} rad, "
                    f"{c['max_diff_velocity_rad_s']:.2e} rad/s", "<= 1e-9 rad",
                    c["max_diff_position_rad"] <= 1e-9)
            else:
                row(tag, f"{c['ratio']:.0f}x faster, max diff {c['max_diff_position_rad']:.2e} "
                    f"rad", "(figure)", None)
        if c["comparison"] == "ilt":
            # The judged row is talbot at the lowest dps as accurate as Hosono (README, ninth
            # round: the fair comparison); sqrt_nodiv (FlexTeach's transform rewritten) is a figure.
            judged = c["pair"] != "sqrt_nodiv"
            for method, f in (c.get("fair") or {}).items():
                fig = (f"{f['ratio']:.0f}x faster ({c['flexteach_seconds_per_point'] * 1e6:.1f} us"
                       f" vs {f['seconds_per_point'] * 1e3:.2f} ms/point, dps={f['dps']}); error "
                       f"{c['flexteach_max_error']:.1e} vs {f['max_error']:.1e}") if f else \
                    "no dps of 3..15 as accurate"
                ok = (f["ratio"] >= 1000 if f else None) if judged and method == "talbot" else None
                row(f"Hosono vs mpmath {method} at matched accuracy pair={c['pair']}", fig,
                    ">= 1000x" if ok is not None else "(figure)", ok)
            e = c["equal_accuracy"]
            row(f"Hosono vs mpmath {e['method']} dps={e['dps']} pair={c['pair']}",
                f"{e['ratio']:.0f}x faster ({c['flexteach_seconds_per_point'] * 1e6:.1f} us vs "
                f"{e['seconds_per_point'] * 1e3:.2f} ms/point); error {c['flexteach_max_error']:.1e}"
                f" vs {e['max_error']:.1e}" + ("" if c["equal_accuracy_found"] else
                                              " (no mpmath run as accurate)"),
                "(figure)", None)
            for r in c["mpmath"]:
                row(f"  mpmath {r['method']} dps={r['dps']} pair={c['pair']}",
                    f"{r['ratio']:.0f}x, error {r['max_error']:.1e}", "(figure)", None)
    frf = load_bench(os.path.join(d, "bench_frf.json"))
    for name in ("BM_WelchFrf", "BM_PeriodicFrf"):
        b = frf.get(name)
        if b:
            row(f"{name} (N={b['N']:.0f}, 2 channels + ratio, {b['lines']:.0f} lines)",
                f"{seconds(b):.4f} s", "<= 0.2 s", seconds(b) <= 0.2)
    for name, b in sorted(frf.items()):
        if name.startswith("BM_FitFrf/"):
            row(f"BM_FitFrf ({b['lines']:.0f} lines, motor + load)",
                f"{seconds(b):.3f} s, {b['evaluations']:.0f} evaluations", "<= 1 s",
                seconds(b) <= 1.0)
    for c in comp:
        if c["comparison"] == "frf_welch":
            row(f"scipy welch+csd vs estimateFrfWelch N={c['n']} speed",
                f"{c['ratio']:.1f}x faster ({c['seconds'] * 1e3:.1f} ms vs "
                f"{c['flexteach_seconds'] * 1e3:.1f} ms)", ">= 5x", c["ratio"] >= 5)
            row(f"scipy welch+csd vs estimateFrfWelch N={c['n']} agreement",
                f"max rel diff {c['max_rel_diff']:.1e} ({c['worst']})", "<= 1e-9 rel",
                c["max_rel_diff"] <= 1e-9)
    gui_path = os.path.join(d, "bench_gui.jsonl")
    gui = ([json.loads(l) for l in open(gui_path) if l.strip()]
           if os.path.exists(gui_path) else [])
    if not gui:
        row("GUI edit-to-frame (paper case)", "not measured (bench_gui did not run)",
            "<= 16 ms median", None)
    for g in gui:
        fig = (f"median {g['median_ms']:.1f} ms, p95 {g['p95_ms']:.1f} ms over {g['edits']} edits"
               f" (run itself {g['mean_run_ms']:.2f} ms; process CPU {g.get('median_cpu_ms', float('nan')):.1f} ms"
               f" per edit; heap {g.get('heap', 'tuned')})")
        if g.get("shipped", g["debounce_ms"] > 0):
            # As shipped: the presenter's debounce is part of what the user waits for.
            row(f"GUI edit-to-frame (paper case, interval {g['debounce_ms']} ms as shipped)", fig,
                "<= 16 ms median", g["median_ms"] <= 16.0)
        else:
            row("GUI edit-to-frame (paper case, debounce 0)", fig, "<= 16 ms median",
                g["median_ms"] <= 16.0)

    w = [max(len(r[i]) for r in rows) for i in range(4)]
    head = ("benchmark", "figure", "target", "result")
    w = [max(w[i], len(head[i])) for i in range(4)]
    fmt = "  ".join("{:<%d}" % x for x in w)
    print(fmt.format(*head))
    print(fmt.format(*("-" * x for x in w)))
    for r in rows:
        print(fmt.format(*r))
    fails = sum(1 for r in rows if r[3] == "FAIL")
    print(f"\n{sum(1 for r in rows if r[3] == 'pass')} pass, {fails} fail")


if __name__ == "__main__":
    main(sys.argv[1])
