"""checkFront.py surgeFront.dat reference.csv Tmax errMin errMax

Relative error e = (Z - Z_exp)/Z_exp of Z = xFront/a against the Martin &
Moyce (1952) data (both column sizes) at every data point with T <= Tmax:
the run must reach Tmax and every e must lie in [errMin, errMax]."""
import sys
import numpy as np
from foamParticles import read_dat

dat, refFile = sys.argv[1], sys.argv[2]
Tmax, errMin, errMax = map(float, sys.argv[3:6])
d = read_dat(dat)
T, Z = d[:, 2], d[:, 3]
rows = [[c.strip() for c in l.split(",")] for l in open(refFile) if l.strip() and not l.startswith("#")]
ref = {k: np.array([float(r[i]) for r in rows[1:]]) for i, k in enumerate(rows[0])}
if T.max() < Tmax:
    print("FAIL: the run reached T = %.3f only, not %.3f" % (T.max(), Tmax))
    sys.exit(1)
errors = []
for a, Tr, Zr in zip(ref["case_a_inch"], ref["T"], ref["Z"]):
    if Tr > Tmax:
        continue
    Zs = np.interp(Tr, T, Z)
    e = (Zs - Zr) / Zr
    errors.append(e)
    print("a = %5.3f in  T = %5.3f  Z(M&M) = %5.3f  Z(ISPH) = %5.3f  error %+6.1f %%"
          % (a, Tr, Zr, Zs, 100 * e))
cond = len(errors) > 0 and errMin <= min(errors) and max(errors) <= errMax
print(("PASS: " if cond else "FAIL: ") + "%d points, error from %+.1f %% to %+.1f %%"
      " (within [%+.1f %%, %+.1f %%]) for T <= %.1f"
      % (len(errors), 100 * min(errors), 100 * max(errors), 100 * errMin, 100 * errMax, Tmax))
sys.exit(0 if cond else 1)
