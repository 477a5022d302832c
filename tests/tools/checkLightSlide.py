#!/usr/bin/env python3
"""Coupled light slide: check the record of the bodyState function object.

    checkLightSlide.py bodyState.dat sStop aMax tolStop a0Min a0Max \
        growthMax peakMax

- the slide reaches its stop: final displacement sStop within tolStop
  (relative), at rest;
- its mean acceleration over the first 0.2 s lies between a0Min and a0Max
  times aMax, aMax = g sin(alpha) (rho_s - rho_w)/rho_s being the
  acceleration without added mass or drag;
- no growing oscillation: with a(t) smoothed over 0.2 s, the rms of the
  rest (the oscillation) over the second half of the descent is at most
  growthMax times that over the first half, and the acceleration over any
  five consecutive steps (their change of U over their time) stays below
  peakMax aMax (an unstable coupling grows to many times aMax within a few
  steps; the acceleration of one step alone alternates from step to step
  with the pressure noise, and its largest value ranges from 0.96 to
  1.54 aMax between runs that differ only in the threads' schedule).
"""
import sys
import numpy as np

path = sys.argv[1]
sStop, aMax, tolStop, a0Min, a0Max, growthMax, peakMax = map(float, sys.argv[2:9])
d = np.loadtxt(path)
t, s, U, a = d[:, 0], d[:, 1], d[:, 2], d[:, 3]

ok = True
def check(cond, text):
    global ok
    print(("PASS: " if cond else "FAIL: ") + text)
    ok = ok and cond

check(abs(s[-1] - sStop) <= tolStop*sStop and U[-1] == 0,
      "slide stopped at s = %.6f m (stop at %.6f m: %.2e relative, %g), U = %g"
      % (s[-1], sStop, abs(s[-1] - sStop)/sStop, tolStop, U[-1]))

a0 = a[t <= 0.2].mean()
check(a0Min*aMax <= a0 <= a0Max*aMax,
      "initial acceleration %.4f m/s2 = %.4f aMax, within [%g, %g] aMax (added mass)"
      % (a0, a0/aMax, a0Min, a0Max))

moving = U > 0
tm, am = t[moving], a[moving]
tEnd = tm[-1]
# smooth over 0.2 s (time-weighted running mean on the variable steps)
smooth = np.array([am[abs(tm - ti) <= 0.1].mean() for ti in tm])
osc = am - smooth
half = tm <= 0.5*tEnd
core = tm <= tEnd - 0.1     # leave out the last 0.1 s before the stop
rms1 = np.sqrt(np.mean(osc[half & core]**2))
rms2 = np.sqrt(np.mean(osc[~half & core]**2))
check(rms2 <= growthMax*max(rms1, 1e-12),
      "oscillation of a: rms %.4f m/s2 in the first half of the descent,"
      " %.4f in the second: %.3f times (at most %g)"
      % (rms1, rms2, rms2/max(rms1, 1e-12), growthMax))
tc, Uc = tm[core], U[moving][core]
a5 = np.abs(Uc[5:] - Uc[:-5])/(tc[5:] - tc[:-5])
check(a5.max() <= peakMax*aMax,
      "largest |a| over five steps during the descent %.4f m/s2 = %.3f aMax"
      " (at most %g; of one step %.3f aMax)"
      % (a5.max(), a5.max()/aMax, peakMax, np.abs(am[core]).max()/aMax))
print("descent: %.3f s, largest speed %.4f m/s" % (tEnd, U.max()))
sys.exit(0 if ok else 1)
