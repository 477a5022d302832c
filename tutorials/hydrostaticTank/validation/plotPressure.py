"""plotPressure.py case H out.png: particle pressure against rho g (H - z)
at the last time.  Uses Debian's /usr/bin/python3 with matplotlib."""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from foamParticles import read_particles, time_dirs

case, H, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
t = time_dirs(case)[-1]
f = read_particles(case, t)
z, p = f["position"][:, 2], f["p"]
pe = 1000 * 9.81 * (H - z)
err = np.linalg.norm(p - pe) / np.linalg.norm(pe)
fig, ax = plt.subplots(figsize=(5, 4.2))
ax.plot(p, z, "b.", ms=2, label="particles, t = %s s" % t)
zz = np.linspace(0, H, 10)
ax.plot(1000 * 9.81 * (H - zz), zz, "k-", label="rho g (H - z)")
ax.set_xlabel("p [Pa]")
ax.set_ylabel("z [m]")
ax.set_title("Hydrostatic tank: L2 error %.3f %%" % (100 * err))
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
print("Wrote", out, "L2 error", err)
