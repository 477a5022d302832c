#!/usr/bin/env python3
"""Surge-front error of a dam break (Martin & Moyce 1952 tank):

    frontError.py RUN.dat REFERENCE.dat [-tmax 3] [-experiment CSV]

RUN and REFERENCE are surgeFront.dat files (columns Time xFront T Z: the
ISPH surgeFront function object, or tutorials/damBreakVOF/surgeFront.py),
or postProcessing/surgeFront folders, whose records of a restarted run
are joined in time.
On 200 points 0 <= T <= tmax, e(T) = (Z(T) - Zref(T))/Zref(T) with both
records interpolated linearly; prints and returns

    maxError  max |e|
    rmsError  sqrt(mean e^2)

and, with -experiment (tutorials/damBreak/validation/martinMoyce1952.csv),
the error of Z at each data point with T <= tmax.  Used by
tests/verification/damBreak and bench/errorVsRuntime.
"""
import os
import sys

import numpy as np

from isphCompare import joined


def read_front(path):
    """The (T, Z) columns of a surgeFront.dat, or of the records of a
    postProcessing/surgeFront folder joined in time (isphCompare.joined)."""
    if os.path.isdir(path):
        d = joined(os.path.dirname(os.path.dirname(path)),
                   os.path.basename(path), "surgeFront.dat")
    else:
        d = np.loadtxt(path, comments="#", ndmin=2)
    return d[:, 2], d[:, 3]


def front_error(run, reference, tmax=3.0):
    """(maxError, rmsError, reached) of the run against the reference for
    0 <= T <= tmax; reached: both records go to tmax."""
    T, Z = read_front(run)
    Tr, Zr = read_front(reference)
    reached = T.max() >= tmax and Tr.max() >= tmax
    Tg = np.linspace(0.0, tmax, 200)
    e = (np.interp(Tg, T, Z) - np.interp(Tg, Tr, Zr))/np.interp(Tg, Tr, Zr)
    return float(np.abs(e).max()), float(np.sqrt(np.mean(e**2))), reached


def experiment_error(run, csv, tmax=3.0):
    """[(a [in], T, Z_exp, Z_run, error)] at the data points with T <= tmax."""
    T, Z = read_front(run)
    rows = [[c.strip() for c in l.split(",")]
            for l in open(csv) if l.strip() and not l.startswith("#")]
    col = {k: i for i, k in enumerate(rows[0])}
    out = []
    for r in rows[1:]:
        a, Te, Ze = (float(r[col[k]]) for k in ("case_a_inch", "T", "Z"))
        if Te <= tmax:
            Zs = float(np.interp(Te, T, Z))
            out.append((a, Te, Ze, Zs, (Zs - Ze)/Ze))
    return out


def main(argv):
    args = list(argv)
    tmax, csv = 3.0, None
    if "-tmax" in args:
        i = args.index("-tmax"); tmax = float(args[i + 1]); del args[i:i + 2]
    if "-experiment" in args:
        i = args.index("-experiment"); csv = args[i + 1]; del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    emax, erms, reached = front_error(args[0], args[1], tmax)
    print("maxError %.4f rmsError %.4f (T <= %g%s)"
          % (emax, erms, tmax, "" if reached else ", NOT REACHED"))
    if csv:
        for a, Te, Ze, Zs, e in experiment_error(args[0], csv, tmax):
            print("a = %5.3f in  T = %5.3f  Z(exp.) = %5.3f  Z = %5.3f  %+6.1f %%"
                  % (a, Te, Ze, Zs, 100*e))
    return 0 if reached else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
