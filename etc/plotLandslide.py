#!/usr/bin/env python3
"""Plots of a landslide tutorial (Heinrich 1992, Sichuan flume):

    plotLandslide.py case title

writes <case>/slideMotion.png (displacement and velocity of each body along
its incline, from postProcessing/<name>/0/bodyState.dat) and
<case>/waveGauges.png (one panel per gauge, from
postProcessing/<name>/0/surfaceElevation.dat).  Reference records given as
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

gauges = latest("surfaceElevation.dat")
if gauges:
    with open(gauges) as f:
        xs = next(l for l in f if l.startswith("# x =")).split()[3:]
    d = np.loadtxt(gauges)
    n = len(xs)
    fig, ax = plt.subplots(n, 1, figsize=(7, 2.2*n + 0.6), sharex=True)
    ax = np.atleast_1d(ax)
    for k in range(n):
        ax[k].plot(d[:, 0], d[:, k + 1], "b-", label="ISPH")
        ref = reference("G%d" % (k + 1))
        if ref is not None:
            ax[k].plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="experiment")
        ax[k].set_ylabel("eta [m]")
        ax[k].set_title("G%d, x = %s m" % (k + 1, xs[k]), fontsize=10)
        ax[k].grid(True)
    ax[0].legend(loc="best")
    ax[-1].set_xlabel("time [s]")
    fig.suptitle(title + ": free-surface elevation at the wave gauges")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "waveGauges.png"), dpi=100)
    print("wrote", os.path.join(case, "waveGauges.png"))
