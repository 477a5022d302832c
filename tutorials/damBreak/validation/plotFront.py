"""plotFront.py surgeFront.dat martinMoyce1952.csv out.png [vof.dat]

Surge front Z = xFront/a against T = t sqrt(2g/a), with the experiment and,
when given, the interFoam front of tutorials/damBreakVOF.
Uses Debian's /usr/bin/python3 with matplotlib."""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

dat, ref, out = sys.argv[1:4]
d = np.loadtxt(dat, comments="#", ndmin=2)
rows = [[c.strip() for c in l.split(",")] for l in open(ref)
        if l.strip() and not l.startswith("#")]
r = np.array([[float(c) for c in row] for row in rows[1:]])

fig, ax = plt.subplots(figsize=(6, 4.2))
ax.plot(d[:, 2], d[:, 3], "b-", label="isphLandslideFoam, a/d0 = 20")
if len(sys.argv) > 4:
    v = np.loadtxt(sys.argv[4], comments="#", ndmin=2)
    v = v[v[:, 2] <= d[:, 2].max()]
    ax.plot(v[:, 2], v[:, 3], "r--", label="interFoam (VOF), tutorials/damBreakVOF")
Tend = d[:, 2].max()
for a, m in ((1.125, "o"), (2.25, "s")):
    s = (r[:, 0] == a) & (r[:, 1] <= Tend)
    ax.plot(r[s, 1], r[s, 2], "k" + m, mfc="none",
            label="Martin & Moyce (1952), a = %g in" % a)
ax.set_xlabel("T = t sqrt(2g/a)")
ax.set_ylabel("Z = x_front / a")
ax.set_xlim(0, Tend)
ax.set_ylim(0, 1.1*d[:, 3].max())
ax.grid(alpha=0.3)
ax.legend(loc="upper left", fontsize=8)
ax.set_title("Dam break: surge front")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("Wrote", out)
