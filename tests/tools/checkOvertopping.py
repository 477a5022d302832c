#!/usr/bin/env python3
"""Dam-overtopping checks on a run of tutorials/damOvertopping.

    checkOvertopping.py case stopTravel [referenceDir tolEta tolV tolT]

Physics (always):
- the slide stops on the buffer: its displacement at the end equals
  stopTravel (the travel from its start to the buffer) to 1 mm, and U = 0;
- the gauges see the wave: each records eta more than 1 cm away from its
  first reading, first at G1, then G2, then G3;
- postProcessing/overtopping/0/overtopping.dat is written, water goes over
  the crest, and V never decreases;
- the volume balance of the last overtopping line of the log holds to one
  particle (reservoir + overtopped + lost elsewhere = the water at the
  start);
- the water does not expand: at the last written time the mean number
  density sum_j V W_ij of the particles in the deep water (3 d0 above the
  bed to 0.25 m, 0.5 < x < 6.5 m: complete kernel supports) is at least
  0.99 (the shift of the rows under the free surface spread the stirred
  water out: 0.91 by 4.5 s at d0 = 0.03 m before it was made tangential).
Regression (with referenceDir): the gauge records within tolEta [m] and the
overtopped volume V within tolV [m2] of the reference files of the same
names, and the first overtopping (V reaches three particles) within tolT [s]
of the reference's.
"""
import os
import re
import sys

import numpy as np

case = sys.argv[1]
stopTravel = float(sys.argv[2])
ref = sys.argv[3] if len(sys.argv) > 3 else None

ok = True
def check(cond, text):
    global ok
    print(("PASS: " if cond else "FAIL: ") + text)
    ok = ok and cond

pp = os.path.join(case, "postProcessing")
b = np.loadtxt(os.path.join(pp, "slide/0/bodyState.dat"))
check(abs(b[-1, 1] - stopTravel) < 1e-3 and b[-1, 2] == 0,
      "the slide stops on the buffer: s = %.4f m (travel to the buffer %.4f m),"
      " U = %g" % (b[-1, 1], stopTravel, b[-1, 2]))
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

# Number density of the deep water (cubic B-spline, h = 1.3 d0), from the
# lagrangian fields of the last written time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamParticles import read_particles, time_dirs
geom = open(os.path.join(case, "constant", "geometryDict")).read()
d0 = float(re.search(r"^d0\s+([0-9.eE+-]+)\s*;", geom, re.M).group(1))
tLast = time_dirs(case)[-1]
xz = read_particles(case, tLast)["position"][:, [0, 2]]
h = 1.3*d0
deep = np.where((xz[:, 1] > 3*d0) & (xz[:, 1] < 0.25)
                & (xz[:, 0] > 0.5) & (xz[:, 0] < 6.5))[0]
nd = np.zeros(len(deep))
for k, i in enumerate(deep):
    q = np.hypot(xz[:, 0] - xz[i, 0], xz[:, 1] - xz[i, 1])/h
    w = np.where(q < 1, 1 - 1.5*q**2 + 0.75*q**3,
                 np.where(q < 2, 0.25*np.clip(2 - q, 0, None)**3, 0))
    nd[k] = 10/(7*np.pi*h*h)*d0*d0*w.sum()
check(len(deep) > 0 and nd.mean() >= 0.99,
      "the water does not expand: mean number density of the %d deep"
      " particles at %s s %.4f (at least 0.99; smallest %.4f)"
      % (len(deep), tLast, nd.mean() if len(deep) else 0,
         nd.min() if len(deep) else 0))

if ref:
    tolEta, tolV, tolT = map(float, sys.argv[4:7])
    gr = np.loadtxt(os.path.join(ref, "surfaceElevation.dat"))
    for k in range(1, g.shape[1]):
        tg = gr[:, 0][gr[:, 0] <= g[-1, 0]]
        e = np.interp(tg, g[:, 0], g[:, k])
        er = np.interp(tg, gr[:, 0], gr[:, k])
        both = np.isfinite(e) & np.isfinite(er)
        d = np.abs(e[both] - er[both]).max() if both.any() else np.inf
        check(d <= tolEta, "G%d within %.4f m of the reference (%g)" % (k, d, tolEta))
    orf = np.atleast_2d(np.loadtxt(os.path.join(ref, "overtopping.dat")))
    to = orf[:, 0][orf[:, 0] <= o[-1, 0]]
    dV = np.abs(np.interp(to, o[:, 0], V) - np.interp(to, orf[:, 0], orf[:, 2])).max()
    check(dV <= tolV, "V within %.5f m2 of the reference (%g)" % (dV, tolV))
    overRef = np.where(orf[:, 2] > 2.5*dV1)[0]
    t0, t0r = o[over[0], 0] if len(over) else np.inf, orf[overRef[0], 0]
    check(abs(t0 - t0r) <= tolT, "first overtopping at %.2f s (reference %.2f s,"
          " tolerance %g s)" % (t0, t0r, tolT))

sys.exit(0 if ok else 1)
