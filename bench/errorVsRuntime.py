#!/usr/bin/env python3
"""Error against run time of the runs of bench/errorVsRuntime:

    errorVsRuntime.py RUN_ROOT RESULTS_DIR MARTIN_MOYCE_CSV

RUN_ROOT/<case>/<solver>-<level> are the runs (solver isph or vof; level
a/d0 or a/dx for the dam break, d0 or the cell size in metres otherwise).
Writes RESULTS_DIR/errorVsRuntime.dat, one line per run and measure,

    solver case resolution size cores steps wallSeconds measure value

(size: particles or cells; resolution: the spacing in metres), prints it,
keeps the rows of a solver's sweep of a case none of whose runs is in
RUN_ROOT (so that runs made on another machine or in an earlier checkout
stay in the table),
and plots RESULTS_DIR/errorVsRuntime.png: each solver and case's headline
measure against wall time, log-log.  The measures:

  damBreak        frontMax, frontRMS: the relative difference of the front
                  Z(T) from that of the finest interFoam run, max and RMS
                  on 0 <= T <= 3 (etc/frontError.py); MMRMS: the RMS of the
                  relative error against Martin & Moyce's data (T <= 3);
                  headline frontRMS
  heinrichAerial  gaugeRMS: the RMS difference of each gauge record from
                  the finest level of the same solver over the run, over
                  that level's largest crest, averaged over the gauges;
                  crestG1: the error of the first crest at G1 relative to the
                  finest level's; slide: the largest difference of the ISPH
                  slide's travel from the finest level's, over its final
                  travel; headline gaugeRMS
  damOvertopping  gaugeRMS and crestG1 as above (G1, G2, G3 and the dam
                  face); firstOver: the difference of the first overtopping
                  time [s]; volume: the overtopped volume's difference from
                  the finest level's, relative; volumeVsMeasured: against the
                  13.789 L measured; headline volume

The finest level is the reference and has no error of its own against
itself; the order of convergence printed for each measure is
log(e1/e2)/log(h1/h2) between consecutive levels, and, where three levels
of a quantity (the dam-break Z at T = 2, the G1 crest, the volume) change
monotonically, the p of q = q0 + C h^p through the three (Richardson's
log((q1 - q2)/(q2 - q3))/log(r) where the ratio r of the levels is one).
"""
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "etc"))

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from frontError import front_error, experiment_error, read_front
from isphCompare import joined, first_crest, overtopping_figures, rms_difference

A_DAMBREAK = 0.05715
MEASURED_L = 13.789
HEADLINE = {"damBreak": "frontRMS", "heinrichAerial": "gaugeRMS", "damOvertopping": "volume"}


def restart_parts(d, log):
    """Steps and wall seconds of the earlier parts of a restarted run: the
    logs <log>.<k> (k = 0, 1, ...), each counted up to the time the next
    part starts from (a restart repeats what it overrides)."""
    parts = sorted(glob.glob(log + ".[0-9]*"), key=lambda p: int(p.rsplit(".", 1)[1]))
    starts = []
    for p in parts[1:] + [log]:
        m = re.search(r"^Time = ([0-9.e+-]+)", open(p, errors="replace").read(), re.M)
        starts.append(float(m.group(1)) if m else float("inf"))
    steps, wall = 0, 0.0
    for p, tNext in zip(parts, starts):
        t, n, clock = None, 0, 0.0
        for line in open(p, errors="replace"):
            m = re.match(r"Time = ([0-9.e+-]+)", line)
            if m:
                t = float(m.group(1))
                if t < tNext - 1e-9:
                    n += 1
                continue
            m = re.search(r"ClockTime = ([0-9.e+]+) s", line)
            if m and t is not None and t < tNext - 1e-9:
                clock = float(m.group(1))
        steps, wall = steps + n, wall + clock
    return steps, wall


def run_figures(d, solver):
    """(size, cores, steps, wall seconds) of a run, from its logs; a run
    restarted keeps the logs of its earlier parts as <log>.0, <log>.1 ..."""
    size, cores, steps, wall = 0, 1, 0, float("nan")
    log = os.path.join(d, "log.isphLandslideFoam" if solver == "isph" else "log.interFoam")
    if not os.path.exists(log):
        return None
    text = open(log, errors="replace").read()
    if not re.search(r"^End\s*$", text, re.M):
        return None
    steps = len(re.findall(r"^Time = ", text, re.M))
    clock = re.findall(r"ClockTime = ([0-9.e+]+) s", text)
    wall = float(clock[-1]) if clock else float("nan")
    earlierSteps, earlierWall = restart_parts(d, log)
    steps, wall = steps + earlierSteps, wall + earlierWall
    timed = os.path.join(d, "benchWallSeconds")   # the whole run, to 0.01 s
    if os.path.exists(timed) and open(timed).read().strip():
        wall = float(open(timed).read())
    if solver == "isph":
        first = log + ".0" if os.path.exists(log + ".0") else log
        m = re.search(r"^Created (\d+) fluid particles",
                      open(first, errors="replace").read(), re.M)
        size = int(m.group(1)) if m else 0
        threads = os.path.join(d, "benchThreads")   # written by errorVsRuntime
        cores = int(open(threads).read()) if os.path.exists(threads) else 1
    else:
        bm = os.path.join(d, "log.blockMesh")
        if os.path.exists(bm):
            m = re.search(r"nCells:\s*(\d+)", open(bm).read())
            size = int(m.group(1)) if m else 0
        m = re.search(r"^nProcs\s*:\s*(\d+)", text, re.M)
        cores = int(m.group(1)) if m else 1
    return size, cores, steps, wall


def spacing(case, level):
    return A_DAMBREAK/float(level) if case == "damBreak" else float(level)


def runs_of(root, case):
    out = []
    for d in glob.glob(os.path.join(root, case, "*-*")):
        solver, level = os.path.basename(d).split("-", 1)
        fig = run_figures(d, solver)
        if fig:
            out.append(dict(dir=d, solver=solver, level=level, h=spacing(case, level),
                            size=fig[0], cores=fig[1], steps=fig[2], wall=fig[3]))
    return sorted(out, key=lambda r: (r["solver"], -r["h"]))


def gauge_records(d):
    recs = []
    for name in ("gauges", "damFace"):
        g = joined(d, name, "surfaceElevation.dat")
        if g is not None:
            recs += [g[:, [0, k]] for k in range(1, g.shape[1])]
    return recs


def gauge_measures(run, ref):
    g, gr = gauge_records(run["dir"]), gauge_records(ref["dir"])
    out = {}
    if g and gr and len(g) == len(gr):
        out["gaugeRMS"] = float(np.mean([rms_difference(a, b)/np.nanmax(b[:, 1]) for a, b in zip(g, gr)]))
        c, cr = first_crest(g[0][:, 0], g[0][:, 1])[0], first_crest(gr[0][:, 0], gr[0][:, 1])[0]
        out["crestG1"] = abs(c - cr)/cr
    return out


def slide_travel(d):
    b = joined(d, "slide", "bodyState.dat")
    return None if b is None else b[:, :2]


def measures(case, run, ref, vofRef, csv):
    """The error measures of run against ref (the finest of its solver)."""
    m = {}
    if case == "damBreak":
        f = os.path.join(run["dir"], "postProcessing/surgeFront")
        if vofRef is not None and run is not vofRef:
            emax, erms, _ = front_error(f, os.path.join(vofRef["dir"], "postProcessing/surgeFront"))
            m["frontMax"], m["frontRMS"] = emax, erms
        e = [x[4] for x in experiment_error(f, csv)]
        m["MMRMS"] = float(np.sqrt(np.mean(np.square(e))))
        return m
    if run is not ref:
        m.update(gauge_measures(run, ref))
        if run["solver"] == "isph":
            s, sr = slide_travel(run["dir"]), slide_travel(ref["dir"])
            if s is not None and sr is not None:
                tt = np.linspace(0, min(s[-1, 0], sr[-1, 0]), 2000)
                m["slide"] = float(np.abs(np.interp(tt, s[:, 0], s[:, 1])
                                          - np.interp(tt, sr[:, 0], sr[:, 1])).max()/sr[-1, 1])
    if case == "damOvertopping":
        first, _, V = overtopping_figures(joined(run["dir"], "overtopping", "overtopping.dat"))
        m["volumeVsMeasured"] = (V - MEASURED_L)/MEASURED_L
        if run is not ref:
            fr, _, Vr = overtopping_figures(joined(ref["dir"], "overtopping", "overtopping.dat"))
            m["firstOver"] = abs(first - fr)
            m["volume"] = abs(V - Vr)/Vr
    return m


def quantity(case, run):
    """The quantity of the Richardson estimate."""
    if case == "damBreak":
        T, Z = read_front(os.path.join(run["dir"], "postProcessing/surgeFront"))
        return float(np.interp(2.0, T, Z))
    if case == "damOvertopping":
        return overtopping_figures(joined(run["dir"], "overtopping", "overtopping.dat"))[2]
    g = gauge_records(run["dir"])
    return first_crest(g[0][:, 0], g[0][:, 1])[0] if g else float("nan")


QUANTITY = {"damBreak": "Z(T = 2)", "heinrichAerial": "the G1 crest", "damOvertopping": "V"}


def richardson(q, h):
    """The order p of q = q0 + C h^p through three levels (h falling), or
    None where q does not change monotonically: (q1 - q2)/(q2 - q3) =
    (h1^p - h2^p)/(h2^p - h3^p), solved by bisection on 0.05 < p < 20."""
    d1, d2 = q[0] - q[1], q[1] - q[2]
    if not d1*d2 > 0:
        return None
    ratio = d1/d2
    f = lambda p: (h[0]**p - h[1]**p)/(h[1]**p - h[2]**p) - ratio
    lo, hi = 0.05, 20.0
    if f(lo)*f(hi) > 0:
        return None
    for _ in range(100):
        mid = 0.5*(lo + hi)
        if f(lo)*f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5*(lo + hi)


def plot_label(case, solver):
    return "%s %s (%s)" % (case, "ISPH" if solver == "isph" else "VOF", HEADLINE[case])


def table_rows(path):
    """The rows of an existing errorVsRuntime.dat, as written by main."""
    rows = []
    if os.path.exists(path):
        for line in open(path):
            w = line.split()
            if len(w) == 9 and not line.startswith("#"):
                rows.append((w[0], w[1], float(w[2]), int(w[3]), int(w[4]), int(w[5]),
                             float(w[6]), w[7], float(w[8])))
    return rows


def main(root, resultsDir, csv):
    rows = []
    plot = {}
    path = os.path.join(resultsDir, "errorVsRuntime.dat")
    # a solver's sweep of a case that has no run here keeps its rows
    earlier = table_rows(path)
    for case in ("damBreak", "heinrichAerial", "damOvertopping"):
        runs = runs_of(root, case)
        for solver in ("isph", "vof"):
            if any(r["solver"] == solver for r in runs):
                continue
            kept = [r for r in earlier if r[0] == solver and r[1] == case]
            if kept:
                rows.extend(kept)
                print("%s %s: no run in %s; %d rows kept from %s"
                      % (case, solver, root, len(kept), path))
                head = [(r[6], r[8]) for r in kept if r[7] == HEADLINE[case] and r[8] > 0]
                if head:
                    plot[plot_label(case, solver)] = head
        if not runs:
            continue
        vofs = [r for r in runs if r["solver"] == "vof"]
        vofRef = min(vofs, key=lambda r: r["h"]) if vofs else None
        for solver in ("isph", "vof"):
            rs = [r for r in runs if r["solver"] == solver]
            if not rs:
                continue
            ref = min(rs, key=lambda r: r["h"])
            errs = {}
            for r in rs:
                for k, v in measures(case, r, ref, vofRef, csv).items():
                    rows.append((solver, case, r["h"], r["size"], r["cores"], r["steps"], r["wall"], k, v))
                    errs.setdefault(k, []).append((r["h"], v, r["wall"]))
            print("%s %s: %s; reference %s" % (case, solver,
                  ", ".join("%s (%d, %.0f s)" % (r["level"], r["size"], r["wall"]) for r in rs), ref["level"]))
            for k, e in errs.items():
                orders = ["%.2f" % (math.log(a[1]/b[1])/math.log(a[0]/b[0]))
                          for a, b in zip(e, e[1:]) if a[1] > 0 and b[1] > 0 and a[0] != b[0]]
                print("    %-17s %s%s" % (k, "  ".join("%.4g" % v for _, v, _ in e),
                                          ("   order " + ", ".join(orders)) if orders else ""))
            q = [quantity(case, r) for r in rs]
            h = [r["h"] for r in rs]
            for i in range(len(q) - 2):
                names = "levels %s, %s, %s" % (rs[i]["level"], rs[i + 1]["level"], rs[i + 2]["level"])
                p = richardson(q[i:i + 3], h[i:i + 3])
                if p is None:
                    print("    %s not monotone over %s: no Richardson estimate" % (QUANTITY[case], names))
                else:
                    print("    Richardson on %s: p = %.2f (%s)" % (QUANTITY[case], p, names))
            head = [(w, v) for hh, v, w in errs.get(HEADLINE[case], []) if v > 0]
            if head:
                plot[plot_label(case, solver)] = head

    order = {c: k for k, c in enumerate(("damBreak", "heinrichAerial", "damOvertopping"))}
    rows.sort(key=lambda r: (order[r[1]], r[0], -r[2]))
    with open(path, "w") as f:
        f.write("# solver case resolution size cores steps wallSeconds measure value\n")
        for r in rows:
            f.write("%s %s %.6g %d %d %d %.1f %s %.6g\n" % r)
    print("Wrote " + path)

    fig, ax = plt.subplots(figsize=(7, 5))
    for label, pts in sorted(plot.items()):
        w, v = zip(*sorted(pts))
        ax.loglog(w, v, "o-" if "ISPH" in label else "s--", label=label)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("relative error: against the finest interFoam front (dam break),\n"
                  "the finest level of the same solver (the others)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(resultsDir, "errorVsRuntime.png")
    fig.savefig(png, dpi=110)
    print("Wrote " + png)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
