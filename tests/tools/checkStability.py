"""checkStability.py CASE NAME [options]

The outcome of a stability case (tests/stability) that has run with the
particleInfo function object (and bodyState, where it has a body), its log
in CASE/log.isphLandslideFoam.  Expected outcome 'run' (the default):

  - the log ends with "End" at endTime (controlDict), and no step's
    particleInfo record holds a non-finite value;
  - no particle behind a wall or inside a body: the case runs with
    checkParticles yes (isphSolution), which stops the run otherwise;
  - particle count: the particles of the first step = those of the last +
    those the sinks removed (the log's "so far" counts); without
    -allowLeaving no particle may leave the domain at all;
  - energy bounded: the mechanical energy of the water and the bodies
    (particleInfo's kinetic + potential, each body's m g z + m U^2/2 from
    bodyState.dat) never exceeds that of the first step by more than
    -energyTol (default 0.05) times the largest kinetic energy of the run
    (a rise is energy the method made; dissipation and the sinks lower it);
  - with -umax U, no particle faster than U [m/s] at any step.

Expected outcome 'stop' (-expectStop WORDS): the run stops before endTime
with FatalError, the message holds WORDS, and the last good state is
written (a time directory at the stop's time, as the stabilityMonitor
does) and holds finite positions; the energy is printed, not asserted
(the run may stop on it: timeStep/maxEnergyRise).

Prints one summary line for doc/stability.md,
  ROW | NAME | outcome | steps | wall s | time step set by |
and exits 0 when the outcome is the expected one.
"""
import glob
import os
import re
import sys

import numpy as np

from foamParticles import read_dat, read_particles, time_dirs


def opt(args, name, default=None, flag=False):
    if name not in args:
        return default
    i = args.index(name)
    if flag:
        del args[i]
        return True
    value = args[i + 1]
    del args[i:i + 2]
    return value


def header_value(path, key):
    """The value of a '# key : value' header line of a .dat file."""
    for line in open(path):
        m = re.match(r"#\s*%s\s*:\s*(.+?)\s*$" % key, line)
        if m:
            return m.group(1)
    return None


def main(argv):
    args = list(argv)
    expect_stop = opt(args, "-expectStop")
    allow_leaving = opt(args, "-allowLeaving", flag=True)
    energy_tol = float(opt(args, "-energyTol", 0.05))
    umax = opt(args, "-umax")
    if len(args) != 2:
        sys.exit(__doc__)
    case, name = args
    log = open(os.path.join(case, "log.isphLandslideFoam")).read()
    failures = []

    steps = len(re.findall(r"^Time = ", log, re.M))
    clock = re.findall(r"ClockTime = (\S+) s", log)
    wall = float(clock[-1]) if clock else float("nan")
    limits = re.search(r"^Time step set by: (.*)$", log, re.M)
    limits = limits.group(1) if limits else "(not printed)"

    ended = re.search(r"^End\s*$", log, re.M) is not None
    fatal = "FOAM FATAL" in log
    if expect_stop:
        outcome = "stopped: " + expect_stop
        if ended or not fatal:
            failures.append("expected a stop naming '%s', the run %s"
                            % (expect_stop, "ended" if ended else "did not stop with FatalError"))
        elif expect_stop not in log:
            failures.append("the stop does not name '%s'" % expect_stop)
        else:
            last = time_dirs(case)[-1]
            r = read_particles(case, last)["position"] if last else None
            if r is None or not np.isfinite(r).all():
                failures.append("no finite last good state written")
            else:
                print("last good state: time %s, %d particles" % (last, len(r)))
    else:
        outcome = "runs to its end"
        if not ended or fatal:
            m = re.search(r"FOAM FATAL.*?\n(.*?)\n\n", log, re.S)
            failures.append("the run did not reach its end time: %s"
                            % (m.group(1).strip()[:300] if m else "no End"))

    infoFiles = sorted(glob.glob("%s/postProcessing/*/*/particleInfo.dat" % case))
    info = read_dat(infoFiles[0]) if infoFiles else None
    if info is None or len(info) == 0:
        failures.append("no particleInfo records")
    else:
        if not np.isfinite(info).all():
            failures.append("non-finite values in particleInfo.dat")
        n0, n1 = int(info[0, 1]), int(info[-1, 1])
        left = [int(x) for x in re.findall(r"left the domain and were removed \((\d+) so far", log)]
        sinks = {}
        for s, k in re.findall(r"^Sink (\S+): \d+ particle\(s\) removed \((\d+) so far", log, re.M):
            sinks[s] = int(k)
        removed = (left[-1] if left else 0) + sum(sinks.values())
        print("particles: %d at the first step, %d at the last, %d removed by sinks,"
              " %d left the domain" % (n0, n1, sum(sinks.values()), left[-1] if left else 0))
        if n0 != n1 + removed:
            failures.append("particle count: %d != %d + %d" % (n0, n1, removed))
        if left and not allow_leaving:
            failures.append("%d particle(s) left the domain" % left[-1])

        # Mechanical energy of the water and the bodies
        t = info[:, 0]
        E = info[:, 4] + info[:, 5]
        Ek = info[:, 4].copy()
        # a body's m (-g & r) + m U^2/2, as particleInfo's energies
        gx, _, gz = map(float, header_value(infoFiles[0], "g").strip("()").split())
        for f in sorted(glob.glob("%s/postProcessing/*/*/bodyState.dat" % case)):
            b = read_dat(f)
            mb = header_value(f, "mass")
            if mb is None:
                failures.append("no body mass in %s" % f)
                continue
            mb = float(mb)
            Eb = mb*(-(gx*b[:, 6] + gz*b[:, 7]) + 0.5*b[:, 2]**2)
            E = E + np.interp(t, b[:, 0], Eb)
            Ek = Ek + np.interp(t, b[:, 0], 0.5*mb*b[:, 2]**2)
        scale = max(Ek.max(), 1e-300)
        rise = (E - E[0]).max()
        print("energy: largest rise %.3e J/m = %.4f of the largest kinetic energy %.3e J/m"
              " (bound %.3f); dissipated by the end %.4f"
              % (rise, rise/scale, scale, energy_tol, (E[0] - E[-1])/scale))
        # a run expected to stop may have stopped on its energy
        if rise > energy_tol*scale and not expect_stop:
            failures.append("the energy rose by %.4f of the largest kinetic energy"
                            % (rise/scale))
        if umax is not None:
            print("largest speed %.4g m/s (bound %s)" % (info[:, 8].max(), umax))
            if info[:, 8].max() > float(umax):
                failures.append("a particle reached %.4g m/s" % info[:, 8].max())

    print("time step set by: " + limits)
    print("ROW | %s | %s | %d | %.0f | %s |" % (name, outcome, steps, wall, limits))
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print("PASS: %s %s" % (name, outcome))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
