"""checkHydrostatic.py case H xmin xmax zmin zmax tolP tolU [angle]

Assert the still-water state at the last written time: the pressure's
relative L2 error against rho g (H - z) at most tolP, the largest speed
below tolU sqrt(g H), every particle inside [xmin, xmax] x [zmin, zmax].
With angle (degrees) the tank and its gravity are rotated by it about the
origin (tests/tools/rotateTank.py): x and z are the tank's own coordinates,
the positions rotated back."""
import sys
import numpy as np
from foamParticles import read_particles, time_dirs

case, H = sys.argv[1], float(sys.argv[2])
xmin, xmax, zmin, zmax, tolP, tolU = map(float, sys.argv[3:9])
angle = np.radians(float(sys.argv[9])) if len(sys.argv) > 9 else 0.0
rho, g = 1000.0, 9.81

t = time_dirs(case)[-1]
f = read_particles(case, t)
r, p, U = f["position"], f["p"], f["U"]
c, s = np.cos(angle), np.sin(angle)
r = np.column_stack((c*r[:, 0] + s*r[:, 2], r[:, 1], -s*r[:, 0] + c*r[:, 2]))
z = r[:, 2]
pe = rho * g * (H - z)
err = np.linalg.norm(p - pe) / np.linalg.norm(pe)
umax = np.linalg.norm(U, axis=1).max()
ulim = tolU * np.sqrt(g * H)
outside = np.sum((r[:, 0] < xmin) | (r[:, 0] > xmax) | (z < zmin) | (z > zmax))

ok = True
def check(cond, msg):
    global ok
    print(("PASS: " if cond else "FAIL: ") + msg)
    ok = ok and cond

check(err <= tolP, "time %s: pressure relative L2 error %.3e <= %g" % (t, err, tolP))
check(umax < ulim, "largest speed %.3e < %g sqrt(gH) = %.3e m/s" % (umax, tolU, ulim))
check(outside == 0, "%d of %d particles outside the tank" % (outside, len(z)))
sys.exit(0 if ok else 1)
