#!/usr/bin/python3
"""A free body's drop against a measured velocity record: the body's record
postProcessing/bodies/*/<body>.dat (sphSolve, free bodies) read over all restarts; the
downward velocity of its centre of mass interpolated at the measured times, the difference
in per cent, the largest fluid force and its time, and the impulse. The default
measurement is Yettou, Desrochers & Champoux (2006, Fluid Dyn. Res. 38, 47), the 25 degree
wedge of 94 kg/m at 5.05 m/s (the wedgeDrop tutorial); t = 0 at first contact.
Writes wedgeDrop.csv and wedgeDrop.png (velocity and force against time). With --compare
CASE, the force sphSlamLoads reported for the same body in CASE (the body at a prescribed
velocity: CASE/postProcessing/sphSlamLoads/<body>/force.csv) is printed and drawn beside it.

It also prints the added mass each record implies by the momentum balance of the
fall, (M + m_a) V = M (V0 + g t), as K = m_a / zeta^2 (zeta the depth below the calm surface:
the simulation's from its centre of mass, the measurement's from its velocity, trapezoidal).
Before the flow reaches the chine, 2D momentum theory makes K a constant of the wedge
(Wagner: rho pi / 2 (pi / (2 tan beta))^2); the constant K that fits the measurement best,
and how far that best curve stays from it, tell whether a 2D calculation can meet a
tolerance at every measured time.

Usage: wedgeDrop.py [case] [--body wedge] [--mass 94] [--deadrise 25] [--compare CASE] [--tolerance PERCENT] [--no-plot]
Exit status 1 when a measured point is further than --tolerance (if given).
"""
import argparse
import glob
import os
import sys

import numpy as np

# Yettou et al. (2006), the measured velocity of the free-falling 25 degree wedge
# (t in ms after first contact, V downward in m/s)
YETTOU_T_MS = [0.0, 9.8, 14.0, 20.9, 30.5, 39.9]
YETTOU_V = [5.05, 4.14, 3.35, 2.50, 2.07, 1.78]


def read_record(case, body):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "bodies", "*", body + ".dat")),
                   key=lambda f: float(os.path.basename(os.path.dirname(f))))
    if not files:
        sys.exit(f"{case}: no postProcessing/bodies/*/{body}.dat: run sphSolve on a case with a free body '{body}'")
    header, rows = None, []
    for f in files:
        for line in open(f):
            if line.startswith("# Time"):
                header = line[2:].split()
            elif not line.startswith("#") and line.strip():
                rows.append([float(v) for v in line.split()])
    data = np.array(rows)
    data = data[np.argsort(data[:, 0], kind="stable")]
    # a restart repeats its start time's row: keep the last of equal times
    keep = np.append(np.diff(data[:, 0]) > 0, True)
    return header, data[keep]


def momentum_curve(K, mass, v0, g, times, dt=1e-6):
    """V at the given times [s] of bodies whose added mass is K zeta^2 (K an array: one body
    each, integrated together): (M + K zeta^2) V = M (V0 + g t)"""
    K = np.asarray(K, dtype=float)
    out, zeta, t = [], np.zeros_like(K), 0.0
    for target in times:
        while t < target - 1e-12:
            step = min(dt, target - t)
            zeta += mass * (v0 + g * t) / (mass + K * zeta * zeta) * step
            t += step
        out.append(mass * (v0 + g * t) / (mass + K * zeta * zeta))
    return np.array(out)  # [time, K]


def added_mass(mass, v0, g, t, v, zeta):
    """K = m_a / zeta^2 from (M + m_a) V = M (V0 + g t)"""
    return (mass * (v0 + g * t) / v - mass) / zeta**2


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=".")
    parser.add_argument("--body", default="wedge")
    parser.add_argument("--mass", type=float, default=94.0, help="the body's mass [kg, per metre in 2D]")
    parser.add_argument("--gravity", type=float, default=9.81)
    parser.add_argument("--deadrise", type=float, default=25.0, help="the wedge's deadrise angle [deg]")
    parser.add_argument("--density", type=float, default=1000.0, help="the water's density [kg/m^3]")
    parser.add_argument("--tolerance", type=float, default=None, help="largest allowed velocity difference [%]")
    parser.add_argument("--compare", default=None, help="a case with the body at a prescribed velocity")
    parser.add_argument("--no-plot", action="store_true")
    args = parser.parse_args()
    header, data = read_record(args.case, args.body)
    col = {name: k for k, name in enumerate(header)}
    axis = "v_y" if "v_y" in col else "v_x"
    t, v = data[:, 0], -data[:, col[axis]]
    force = data[:, col["F_" + axis[-1]]]
    rows, worst = [], 0.0
    print(f"{args.body}: downward velocity against Yettou et al. (2006)")
    print(f"{'t [ms]':>8} {'measured':>9} {'computed':>9} {'difference':>10}")
    for tm, vm in zip(YETTOU_T_MS, YETTOU_V):
        if tm * 1e-3 > t[-1] + 1e-9:
            continue
        vc = float(np.interp(tm * 1e-3, t, v))
        diff = 100 * (vc - vm) / vm
        worst = max(worst, abs(diff))
        rows.append((tm, vm, vc, diff))
        print(f"{tm:8.1f} {vm:9.3f} {vc:9.3f} {diff:+9.1f}%")
    # the added mass each record implies
    pos = data[:, col["c_" + axis[-1]]] if "c_" + axis[-1] in col else None
    v0, g, M = YETTOU_V[0], args.gravity, args.mass
    tm = np.array([r[0] for r in rows]) * 1e-3
    vm = np.array([r[1] for r in rows])
    if pos is not None and len(rows) > 2:
        depth = pos[0] - pos  # the c.o.m. has fallen this far since first contact (t = 0)
        zeta_m = np.concatenate([[0.0], np.cumsum(0.5 * (vm[1:] + vm[:-1]) * np.diff(tm))])
        print(f"added mass implied by (M + m_a) V = M (V0 + g t), M = {M:g}: K = m_a / zeta^2 [kg/m^3]")
        print(f"{'t [ms]':>8} {'measured':>9} {'computed':>9}")
        for k in range(1, len(rows)):
            vc, zc = rows[k][2], float(np.interp(tm[k], t, depth))
            print(f"{1e3 * tm[k]:8.1f} {added_mass(M, v0, g, tm[k], vm[k], zeta_m[k]):9.0f} "
                  f"{added_mass(M, v0, g, tm[k], vc, zc):9.0f}")
        Ks = np.arange(5000.0, 30000.0, 100.0)
        miss = (100 * np.abs(momentum_curve(Ks, M, v0, g, tm[1:]) / vm[1:, None] - 1)).max(axis=0)
        best = (Ks[np.argmin(miss)], miss.min())
        tb = np.tan(np.radians(args.deadrise))
        print(f"momentum theories for {args.deadrise:g} deg: von Karman K = {args.density * np.pi / (2 * tb**2):.0f}, "
              f"Wagner {args.density * np.pi / 2 * (np.pi / (2 * tb))**2:.0f}")
        print(f"the constant K closest to the measurement: {best[0]:.0f} kg/m^3, within {best[1]:.1f}% of it "
              f"at every measured time")
    k = int(np.argmax(force))
    impulse = float(np.trapz(force, t))
    print(f"largest difference {worst:.1f}% over 0-{1e3 * t[-1]:.1f} ms")
    print(f"largest fluid force {force[k]:.4g} N/m at {1e3 * t[k]:.2f} ms; impulse {impulse:.4g} N s/m")
    other = None
    if args.compare:
        path = os.path.join(args.compare, "postProcessing", "sphSlamLoads", args.body, "force.csv")
        if not os.path.exists(path):
            sys.exit(f"{path}: not found: run sphSlamLoads on the case given to --compare")
        lines = [line for line in open(path) if not line.startswith("#")]
        names = lines[0].strip().split(",")
        values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
        other = {n: values[:, k] for k, n in enumerate(names)}
        j = int(np.argmax(other["F"]))
        end = other["time"] <= t[-1] + 1e-12
        print(f"at prescribed velocity ({args.compare}): largest force {other['F'][j]:.4g} N/m at "
              f"{1e3 * other['time'][j]:.2f} ms; impulse to {1e3 * t[-1]:.1f} ms "
              f"{float(np.trapz(other['F'][end], other['time'][end])):.4g} N s/m")
    with open(os.path.join(args.case, "wedgeDrop.csv"), "w") as out:
        out.write("t_ms,V_measured,V_computed,difference_percent\n")
        for r in rows:
            out.write("%.1f,%.4f,%.4f,%.2f\n" % r)
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a, b) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True)
        a.plot(1e3 * t, v, label="sphSolve")
        a.plot(YETTOU_T_MS, YETTOU_V, "o", label="Yettou et al. 2006")
        a.set_ylabel("downward velocity [m/s]")
        a.set_title(f"Wedge drop ({os.path.basename(os.path.abspath(args.case))}): velocity and force")
        a.legend()
        b.plot(1e3 * t, force / 1e3, lw=0.6, label="free drop")
        if other is not None:
            b.plot(1e3 * other["time"], other["F"] / 1e3, lw=0.6, ls="--", label="at constant velocity")
            b.legend()
        b.set_xlabel("t after first contact [ms]")
        b.set_ylabel("fluid force [kN/m] (whole wedge)")
        fig.tight_layout()
        fig.savefig(os.path.join(args.case, "wedgeDrop.png"), dpi=120)
    if args.tolerance is not None and worst > args.tolerance:
        sys.exit(f"largest velocity difference {worst:.1f}% exceeds {args.tolerance}%")


if __name__ == "__main__":
    main()
