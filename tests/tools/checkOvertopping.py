#!/usr/bin/env python3
"""Dam-overtopping checks on a run of tutorials/damOvertopping.

    checkOvertopping.py case stopTravel tolStop ndMin \
        referenceDir tolEta tolV tolT

Physics:
- the slide stops on the buffer: its displacement at the end equals
  stopTravel (the travel from its start to the buffer) within tolStop [m],
  and U = 0;
- the gauges see the wave: each records eta more than 1 cm away from its
  first reading, first at G1, then G2, then G3;
- postProcessing/overtopping/0/overtopping.dat is written, water goes over
  the crest, and V never decreases;
- no water is lost except over the crest (the log's "lost elsewhere" is 0:
  the sink takes only water that went over);
- the volume balance of the last overtopping line of the log holds to one
  particle (reservoir + overtopped + lost elsewhere = the water at the
  start);
- the water does not expand: at the last written time the mean number
  density of the deep water, written by the library's numberDensity
  function object "deepWater" (postProcessing/deepWater/0/numberDensity.dat),
  is at least ndMin.
Regression: the gauge records within tolEta [m] and the overtopped volume
V within tolV [m2] of the reference files of the same names in
referenceDir, and the first overtopping (V reaches three particles) within
tolT [s] of the reference's.
"""
import os
import re
import sys

import numpy as np

if len(sys.argv) != 9:
    sys.exit(__doc__)
case = sys.argv[1]
stopTravel, tolStop, ndMin = map(float, sys.argv[2:5])
ref = sys.argv[5]
tolEta, tolV, tolT = map(float, sys.argv[6:9])

ok = True
def check(cond, text):
    global ok
    print(("PASS: " if cond else "FAIL: ") + text)
    ok = ok and cond

pp = os.path.join(case, "postProcessing")
b = np.loadtxt(os.path.join(pp, "slide/0/bodyState.dat"))
check(abs(b[-1, 1] - stopTravel) <= tolStop and b[-1, 2] == 0,
      "the slide stops on the buffer: s = %.6f m (travel to the buffer %.6f m,"
      " difference %.2e, tolerance %g), U = %g"
      % (b[-1, 1], stopTravel, abs(b[-1, 1] - stopTravel), tolStop, b[-1, 2]))
moving = np.where(b[:, 2] > 0)[0]
print("slide: largest speed %.3f m/s, stopped at %.3f s"
      % (b[:, 2].max(), b[moving[-1] + 1, 0]))

g = np.loadtxt(os.path.join(pp, "gauges/0/surfaceElevation.dat"))
arrival = []
for k in range(1, g.shape[1]):
    # against the gauge's first reading (at a coarse d0 the still surface
    # reads up to 1 cm off)
    wet = np.where(np.abs(np.nan_to_num(g[:, k] - g[0, k])) > 0.01)[0]
    arrival.append(g[wet[0], 0] if len(wet) else np.inf)
check(all(np.isfinite(arrival))
      and all(arrival[k] < arrival[k + 1] for k in range(len(arrival) - 1)),
      "the gauges see the wave in order: first |eta - eta(0)| > 1 cm at "
      + ", ".join("G%d %.2f s" % (k + 1, a) for k, a in enumerate(arrival)))

o = np.atleast_2d(np.loadtxt(os.path.join(pp, "overtopping/0/overtopping.dat")))
V = o[:, 2]
# The first overtopping: V reaches three particles (a stray particle that
# crept up the dam's face is not a wave going over)
dV1 = [float(l.split(":")[1]) for l in open(os.path.join(pp, "overtopping/0/overtopping.dat"))
       if l.startswith("# particle volume per metre")][0]
over = np.where(V > 2.5*dV1)[0]
check(len(over) > 0, "water goes over the crest: V = %.5f m2 (%.2f L) at %.2f s,"
      " first at %s s" % (V[-1], o[-1, 3], o[-1, 0],
                           "%.2f" % o[over[0], 0] if len(over) else "never"))
check(np.all(np.diff(V) >= 0), "V never decreases (largest drop %.2e m2)"
      % max(0.0, -np.diff(V).min()))

log = open(os.path.join(case, "log.isphLandslideFoam")).read()
bal = re.findall(r"difference (-?\d+) particles", log)
check(len(bal) > 0 and abs(int(bal[-1])) <= 1,
      "volume balance at the end: difference %s particle(s)"
      % (bal[-1] if bal else "not in the log"))
lost = re.findall(r"lost elsewhere (\S+) ", log)
check(len(lost) > 0 and float(lost[-1]) == 0,
      "no water left the domain except over the crest: lost elsewhere %s m2"
      % (lost[-1] if lost else "not in the log"))

# Number density of the deep water, computed by the library
# (numberDensity function object, the solver's kernel) at the write times
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamParticles import time_dirs
tLast = time_dirs(case)[-1]
ndFile = os.path.join(pp, "deepWater/0/numberDensity.dat")
nd = np.atleast_2d(np.loadtxt(ndFile)) if os.path.isfile(ndFile) else np.zeros((0, 5))
last = nd[np.abs(nd[:, 0] - float(tLast)) < 1e-9] if len(nd) else nd
check(len(last) == 1 and last[0, 1] > 0 and last[0, 2] >= ndMin,
      "the water does not expand: mean number density of the %d deep"
      " particles at %s s %.4f (at least %g; smallest %.4f)"
      % (last[0, 1] if len(last) else 0, tLast, last[0, 2] if len(last) else 0,
         ndMin, last[0, 3] if len(last) else 0))

gr = np.loadtxt(os.path.join(ref, "surfaceElevation.dat"))
orf = np.atleast_2d(np.loadtxt(os.path.join(ref, "overtopping.dat")))
check(g[-1, 0] >= gr[-1, 0] - 1e-9 and o[-1, 0] >= orf[-1, 0] - 1e-9,
      "the records reach the end of the reference's (%.2f s, %.2f s)"
      % (gr[-1, 0], orf[-1, 0]))
for k in range(1, g.shape[1]):
    tg = gr[:, 0][gr[:, 0] <= g[-1, 0]]
    e = np.interp(tg, g[:, 0], g[:, k])
    er = np.interp(tg, gr[:, 0], gr[:, k])
    both = np.isfinite(e) & np.isfinite(er)
    d = np.abs(e[both] - er[both]).max() if both.any() else np.inf
    check(d <= tolEta, "G%d within %.2e m of the reference (%g)" % (k, d, tolEta))
to = orf[:, 0][orf[:, 0] <= o[-1, 0]]
dV = np.abs(np.interp(to, o[:, 0], V) - np.interp(to, orf[:, 0], orf[:, 2])).max()
check(dV <= tolV, "V within %.2e m2 of the reference (%g)" % (dV, tolV))
overRef = np.where(orf[:, 2] > 2.5*dV1)[0]
t0, t0r = o[over[0], 0] if len(over) else np.inf, orf[overRef[0], 0]
check(abs(t0 - t0r) <= tolT, "first overtopping at %.3f s (reference %.3f s,"
      " difference %.3f s, tolerance %g s)" % (t0, t0r, abs(t0 - t0r), tolT))

sys.exit(0 if ok else 1)
