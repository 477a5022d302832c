#!/usr/bin/env python3
"""Plots of a landslide tutorial (Heinrich 1992, Sichuan flume):

    plotLandslide.py case title

writes <case>/slideMotion.png (displacement and velocity of each body along
its incline, from postProcessing/<name>/0/bodyState.dat) and
<case>/waveGauges.png (one panel per gauge of every waveGauges object,
from postProcessing/<name>/0/surfaceElevation.dat).  Reference records given as
<case>/validation/*.csv (columns time, value; named slide_s, slide_U or
G<n>) are drawn as circles.
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

case, title = sys.argv[1], sys.argv[2]


def latest(pattern):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "*", "*", pattern)))
    return files[-1] if files else None


def reference(name):
    path = os.path.join(case, "validation", name + ".csv")
    if os.path.exists(path):
        return np.loadtxt(path, delimiter=",", comments="#")
    return None


body = latest("bodyState.dat")
if body:
    d = np.loadtxt(body)
    fig, ax = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    ax[0].plot(d[:, 0], d[:, 1], "b-", label="ISPH")
    ax[1].plot(d[:, 0], d[:, 2], "b-", label="ISPH")
    for k, name in enumerate(["slide_s", "slide_U"]):
        ref = reference(name)
        if ref is not None:
            ax[k].plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="experiment")
    ax[0].set_ylabel("displacement s [m]")
    ax[1].set_ylabel("velocity U [m/s]")
    ax[1].set_xlabel("time [s]")
    ax[0].set_title(title + ": slide motion along the incline")
    for a in ax:
        a.grid(True)
        a.legend(loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "slideMotion.png"), dpi=100)
    print("wrote", os.path.join(case, "slideMotion.png"))

# Every waveGauges object (the paper's gauges first, then e.g. the run-up
# gauge at the dam face); reference records G<n>.csv go with the gauges of
# the object named "gauges"
files = sorted(
    glob.glob(os.path.join(case, "postProcessing", "*", "*", "surfaceElevation.dat")),
    key=lambda f: (f.split(os.sep)[-3] != "gauges", f))
panels = []
for f in files:
    name = f.split(os.sep)[-3]
    with open(f) as fh:
        xs = next(l for l in fh if l.startswith("# x =")).split()[3:]
    d = np.atleast_2d(np.loadtxt(f))
    for k, x in enumerate(xs):
        label = ("G%d" % (k + 1)) if name == "gauges" else ("%s %d" % (name, k + 1))
        panels.append((label, x, d[:, 0], d[:, k + 1]))
if panels:
    n = len(panels)
    fig, ax = plt.subplots(n, 1, figsize=(7, 2.2*n + 0.6), sharex=True)
    ax = np.atleast_1d(ax)
    for k, (label, x, t, eta) in enumerate(panels):
        ax[k].plot(t, eta, "b-", label="ISPH")
        ref = reference(label)
        if ref is not None:
            ax[k].plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="experiment")
        ax[k].set_ylabel("eta [m]")
        ax[k].set_title("%s, x = %s m" % (label, x), fontsize=10)
        ax[k].grid(True)
    ax[0].legend(loc="best")
    ax[-1].set_xlabel("time [s]")
    fig.suptitle(title + ": free-surface elevation at the wave gauges")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "waveGauges.png"), dpi=100)
    print("wrote", os.path.join(case, "waveGauges.png"))
