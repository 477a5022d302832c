"""checkFront.py surgeFront.dat reference.csv Tmax tolerance

Largest relative error of Z = xFront/a against the Martin & Moyce (1952)
data (both column sizes) at every data point with T <= Tmax."""
import sys
import numpy as np
from foamParticles import read_dat

dat, refFile, Tmax, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
d = read_dat(dat)
T, Z = d[:, 2], d[:, 3]
rows = [[c.strip() for c in l.split(",")] for l in open(refFile) if l.strip() and not l.startswith("#")]
ref = {k: np.array([float(r[i]) for r in rows[1:]]) for i, k in enumerate(rows[0])}
worst = 0.0
ok = True
if T.max() < Tmax:
    print("FAIL: the run reached T = %.3f only, not %.3f" % (T.max(), Tmax))
    sys.exit(1)
for a, Tr, Zr in zip(ref["case_a_inch"], ref["T"], ref["Z"]):
    if Tr > Tmax:
        continue
    Zs = np.interp(Tr, T, Z)
    e = (Zs - Zr) / Zr
    worst = max(worst, abs(e))
    print("a = %5.3f in  T = %5.3f  Z(M&M) = %5.3f  Z(ISPH) = %5.3f  error %+6.1f %%"
          % (a, Tr, Zr, Zs, 100 * e))
cond = worst <= tol
print(("PASS: " if cond else "FAIL: ") + "largest |error| %.1f %% <= %.1f %% for T <= %.1f"
      % (100 * worst, 100 * tol, Tmax))
sys.exit(0 if cond else 1)
