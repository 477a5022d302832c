#!/usr/bin/env python3
"""Landslide regression check: a run against reference records.

    checkLandslide.py case referenceDir tolS tolU tolStop tolEta

case/postProcessing/slide/0/bodyState.dat and
case/postProcessing/gauges/0/surfaceElevation.dat against the files of the
same names in referenceDir:
- the slide accelerates (U at 0.3 s above U at 0.1 s), stops (U = 0 at the
  end), at its stop time within tolStop of the reference's;
- displacement and speed within tolS and tolU of the reference, at the
  reference's times (linear interpolation), the speed away from the stop
  (not within tolStop of either stop time);
- the wave reaches the gauges in order (first |eta| > 5 mm);
- every gauge record within tolEta of the reference where both have water.
"""
import os
import sys

import numpy as np

case, ref = sys.argv[1], sys.argv[2]
tolS, tolU, tolStop, tolEta = map(float, sys.argv[3:7])

ok = True
def check(cond, text):
    global ok
    print(("PASS: " if cond else "FAIL: ") + text)
    ok = ok and cond

b = np.loadtxt(os.path.join(case, "postProcessing/slide/0/bodyState.dat"))
br = np.loadtxt(os.path.join(ref, "bodyState.dat"))
t, s, U = b[:, 0], b[:, 1], b[:, 2]

check(np.interp(0.3, t, U) > np.interp(0.1, t, U) > 0,
      "the slide accelerates: U(0.1 s) = %.3f, U(0.3 s) = %.3f m/s"
      % (np.interp(0.1, t, U), np.interp(0.3, t, U)))

def stopTime(d):
    moving = np.where(d[:, 2] > 0)[0]
    return d[moving[-1] + 1, 0] if len(moving) and moving[-1] + 1 < len(d) else None

ts, tsr = stopTime(b), stopTime(br)
check(ts is not None and U[-1] == 0 and abs(ts - tsr) <= tolStop,
      "the slide stops at %s s (reference %.3f s, tolerance %g s)"
      % ("%.3f" % ts if ts is not None else "never", tsr, tolStop))

check(t[-1] >= br[-1, 0] - 1e-9,
      "the slide record reaches the end of the reference's (%.3f s)" % br[-1, 0])
tt = br[:, 0][br[:, 0] <= t[-1]]
dS = np.abs(np.interp(tt, t, s) - np.interp(tt, br[:, 0], br[:, 1])).max()
# The speed drops to zero at the stop: within tolStop of either stop time
# (checked above) the two records may differ by the whole speed
nearStop = np.zeros(len(tt), dtype=bool)
for tStop in (ts, tsr):
    if tStop is not None:
        nearStop |= np.abs(tt - tStop) <= tolStop
tu = tt[~nearStop]
dU = np.abs(np.interp(tu, t, U) - np.interp(tu, br[:, 0], br[:, 2])).max()
check(dS <= tolS, "displacement within %.2e m of the reference (%g)" % (dS, tolS))
check(dU <= tolU, "speed within %.2e m/s of the reference (%g)" % (dU, tolU))

g = np.loadtxt(os.path.join(case, "postProcessing/gauges/0/surfaceElevation.dat"))
gr = np.loadtxt(os.path.join(ref, "surfaceElevation.dat"))
n = g.shape[1] - 1
arrival = []
for k in range(1, n + 1):
    wet = np.where(np.abs(np.nan_to_num(g[:, k])) > 0.005)[0]
    arrival.append(g[wet[0], 0] if len(wet) else np.inf)
check(all(arrival[k] < arrival[k + 1] for k in range(n - 1)),
      "the wave reaches the gauges in order: first |eta| > 5 mm at "
      + ", ".join("G%d %.2f s" % (k + 1, a) for k, a in enumerate(arrival)))

check(g[-1, 0] >= gr[-1, 0] - 1e-9,
      "the gauge record reaches the end of the reference's (%.3f s)" % gr[-1, 0])
for k in range(1, n + 1):
    tg = gr[:, 0][gr[:, 0] <= g[-1, 0]]
    e = np.interp(tg, g[:, 0], g[:, k])
    er = np.interp(tg, gr[:, 0], gr[:, k])
    both = np.isfinite(e) & np.isfinite(er)
    d = np.abs(e[both] - er[both]).max() if both.any() else np.inf
    check(d <= tolEta, "G%d within %.2e m of the reference (%g)" % (k, d, tolEta))

sys.exit(0 if ok else 1)
