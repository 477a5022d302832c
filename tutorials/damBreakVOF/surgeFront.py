"""surgeFront.py [caseDir] [martinMoyce1952.csv]

Surge front of the interFoam dam break from the bedAlpha sets function
object (alpha.water at the cell centres of the first cell row above the bed,
postProcessing/bedAlpha/<time>/bedRow_alpha.water.xy):

    xFront = the largest x where alpha.water > 0.5, refined to the 0.5
             crossing by linear interpolation between that cell centre and
             the next one (so xFront = a at t = 0)

Writes postProcessing/surgeFront/0/surgeFront.dat with the columns of the
ISPH surgeFront function object (Time xFront T Z; T = t sqrt(2 |g|/a),
Z = xFront/a), prints Z at the Martin & Moyce (1952) points with T <= the
end of the run and the relative error there, and plots surgeFront.png.
Uses Debian's /usr/bin/python3 with numpy and matplotlib."""
import os
import sys
import numpy as np

A = 0.05715         # column width (m), system/meshParameters
G = 9.81            # |g| (m/s^2), constant/g
SET = "bedRow_alpha.water.xy"

case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(
    os.path.abspath(__file__))
ref = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    case, "..", "damBreak", "validation", "martinMoyce1952.csv")


def front(x, alpha):
    wet = np.nonzero(alpha > 0.5)[0]
    if wet.size == 0:
        return np.nan
    i = wet[-1]
    if i + 1 >= len(x):
        return x[i]
    a0, a1 = alpha[i], alpha[i + 1]
    return x[i] + (a0 - 0.5)/(a0 - a1)*(x[i + 1] - x[i])


src = os.path.join(case, "postProcessing", "bedAlpha")
rows = []
for d in os.listdir(src):
    f = os.path.join(src, d, SET)
    try:
        t = float(d)
    except ValueError:
        continue
    if not os.path.isfile(f):
        continue
    s = np.loadtxt(f, comments="#", ndmin=2)
    s = s[np.argsort(s[:, 0])]
    rows.append((t, front(s[:, 0], s[:, 1])))
if not rows:
    sys.exit("No %s under %s" % (SET, src))
rows.sort()
d = np.array([(t, xf, t*np.sqrt(2*G/A), xf/A) for t, xf in rows])

out = os.path.join(case, "postProcessing", "surgeFront", "0")
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "surgeFront.dat"), "w") as fh:
    fh.write("# Surge front (Martin & Moyce 1952), interFoam VOF: largest x\n"
             "# with alpha.water > 0.5 in the first cell row above the bed\n"
             "# a             : %.8e\n"
             "# T = t sqrt(2 |g|/a), Z = xFront/a\n"
             "# Time\txFront\tT\tZ\n" % A)
    for r in d:
        fh.write("%-16.9g\t%.8e\t%.8e\t%.8e\n" % tuple(r))
print("Wrote", os.path.join(out, "surgeFront.dat"), "(%d times)" % len(d))

# Martin & Moyce (1952): columns case_a_inch,T,Z
if os.path.isfile(ref):
    lines = [l for l in open(ref) if l.strip() and not l.startswith("#")]
    r = np.array([[float(c) for c in l.split(",")] for l in lines[1:]])
    Tend = d[-1, 2]
    print("\nZ at the Martin & Moyce (1952) points with T <= %.3f" % Tend)
    print("%8s %7s %8s %8s %9s" % ("a (in)", "T", "Z_exp", "Z_VOF",
                                   "rel.err"))
    for case_a, T, Z in r[r[:, 1] <= Tend]:
        Zs = np.interp(T, d[:, 2], d[:, 3])
        print("%8.3f %7.3f %8.3f %8.3f %+8.1f%%"
              % (case_a, T, Z, Zs, 100*(Zs - Z)/Z))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(0)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(d[:, 2], d[:, 3], "b-", label="interFoam (VOF)")
    for case_a, m in ((1.125, "o"), (2.25, "s")):
        s = (r[:, 0] == case_a) & (r[:, 1] <= Tend)
        ax.plot(r[s, 1], r[s, 2], "k" + m, mfc="none",
                label="Martin & Moyce (1952), a = %g in" % case_a)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x_front / a")
    ax.set_xlim(0, Tend)
    ax.set_ylim(0, 1.1*np.nanmax(d[:, 3]))
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Dam break (VOF): surge front")
    fig.tight_layout()
    fig.savefig(os.path.join(case, "surgeFront.png"), dpi=110)
    print("Wrote", os.path.join(case, "surgeFront.png"))
