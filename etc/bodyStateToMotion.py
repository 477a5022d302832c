#!/usr/bin/env python3
"""The slide motion of an ISPH run as the table of OpenFOAM's
tabulated6DoFMotion, so that a VOF run (overInterDyMFoam,
multiSolidBodyMotionSolver) moves its slide as the ISPH slide moved.

    bodyStateToMotion.py bodyState.dat motion.dat [-endTime T] [-dt DT]

bodyState.dat is the output of the bodyState function object
(postProcessing/<name>/<startTime>/bodyState.dat: time s U a Fx Fz x z, the
direction of motion in its header).  The table holds the displacement of
the body from its position at t = 0,

    d(t) = s(t) * direction,    no rotation,

one entry every DT seconds (default 0.002) while the body moves, every
row of bodyState.dat in the 0.02 s around its stop (tabulated6DoFMotion
interpolates with splines: a kink needs dense points), then the rest
position at the stop and at T (default: the last time of the file; the
table must cover the VOF run's endTime).  Format, one entry a line:

    (t ((dx dy dz) (rx ry rz)))
"""
import sys

import numpy as np


def read_body_state(path):
    direction = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                if "direction" in line:
                    inner = line.split("(")[1].split(")")[0]
                    direction = np.array([float(v) for v in inner.split()])
                continue
            if line.strip():
                rows.append([float(v) for v in line.split()])
    if direction is None:
        sys.exit("%s: no direction in the header (not a bodyState file)" % path)
    data = np.array(rows)
    if data.ndim != 2 or data.shape[1] < 3 or data.shape[0] < 2:
        sys.exit("%s: expected columns time s U ... and two rows or more" % path)
    return direction, data[:, 0], data[:, 1], data[:, 2]


def main(argv):
    args = list(argv[1:])
    opts = {"-endTime": None, "-dt": 0.002}
    for key in list(opts):
        if key in args:
            i = args.index(key)
            opts[key] = float(args[i + 1])
            del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    src, dest = args
    direction, t, s, U = read_body_state(src)
    endTime = opts["-endTime"] if opts["-endTime"] is not None else t[-1]
    dt = opts["-dt"]

    # The stop: the first time after which the body does not move again
    moving = np.nonzero(np.abs(U) > 0)[0]
    iStop = moving[-1] + 1 if moving.size else 0
    tStop = t[min(iStop, len(t) - 1)]
    sRest = s[min(iStop, len(s) - 1)]

    times = list(np.arange(0.0, tStop, dt))
    near = (t > tStop - 0.02) & (t < tStop)
    times = sorted(set(times) | set(t[near].tolist()) | {tStop})
    disp = np.interp(times, np.concatenate(([0.0], t)), np.concatenate(([0.0], s)))
    if endTime > tStop:
        times.append(endTime)
        disp = np.append(disp, sRest)

    with open(dest, "w") as f:
        f.write("// slide motion from %s: d = s (%g %g %g)\n" % (src, *direction))
        f.write("%d\n(\n" % len(times))
        for ti, si in zip(times, disp):
            d = si * direction + 0.0   # no -0
            f.write("(%.9g ((%.9g %.9g %.9g) (0 0 0)))\n" % (ti, d[0], d[1], d[2]))
        f.write(")\n")
    print("%s: %d entries, the body stops at %.4g s after %.4g m, table to %.4g s"
          % (dest, len(times), tStop, sRest, times[-1]))


if __name__ == "__main__":
    main(sys.argv)
