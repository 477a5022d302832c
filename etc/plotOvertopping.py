#!/usr/bin/env python3
"""Overtopped volume of the dam-overtopping tutorial (like Figure 11 of the
seed paper):

    plotOvertopping.py output.png label=case [label=case ...]

draws, for each case, the cumulative volume over the dam VL [litres over
the flume width] against time, from postProcessing/<name>/<t>/overtopping.dat
(the records of a restarted run joined in time), with the 13.789 L
measured for C-1 in the experiment.  Prints a line per case: the time of the first overtopping, the volume at 6.5 s and at the end,
the fraction over by 6.5 s, and the number of overtopping waves (bursts of
water over the crest, apart by at least 0.5 s with none).
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from isphCompare import joined

measuredC1 = 13.789     # litres, seed paper, caption of Figure 11

out = sys.argv[1]
fig, ax = plt.subplots(figsize=(7, 4.5))
for arg in sys.argv[2:]:
    label, case = arg.split("=", 1)
    files = glob.glob(os.path.join(case, "postProcessing", "*", "*", "overtopping.dat"))
    if not files:
        print("%s: no overtopping.dat in %s" % (label, case))
        continue
    name = os.path.basename(os.path.dirname(os.path.dirname(files[0])))
    d = joined(case, name, "overtopping.dat")
    t, VL = d[:, 0], d[:, 3]
    ax.plot(t, VL, label=label)
    over = np.nonzero(VL > 0)[0]
    t0 = t[over[0]] if len(over) else float("nan")
    V65 = VL[np.argmin(abs(t - 6.5))] if t[-1] >= 6.5 else float("nan")
    frac = V65/VL[-1] if VL[-1] > 0 else float("nan")
    # Waves: times at which V grows, grouped where the gaps are < 0.5 s
    grow = t[1:][np.diff(VL) > 0]
    waves = [] if len(grow) == 0 else [[grow[0], grow[0]]]
    for tg in grow[1:]:
        if tg - waves[-1][1] < 0.5:
            waves[-1][1] = tg
        else:
            waves.append([tg, tg])
    print("%s: first overtopping at %.2f s, %.2f L by 6.5 s, %.2f L at %.1f s"
          " (%.0f %% by 6.5 s), %d overtopping waves (%s)"
          % (label, t0, V65, VL[-1], t[-1], 100*frac, len(waves),
             ", ".join("%.1f-%.1f s" % (a, b) for a, b in waves)))

ax.axhline(measuredC1, color="k", ls="--", lw=1, label="C-1 measured (13.789 L)")
ax.set_xlabel("t [s]")
ax.set_ylabel("overtopped volume [L over 1.195 m]")
ax.set_title("Water over the dam")
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=120)
print("Wrote " + out)
