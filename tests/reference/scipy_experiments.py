"""Independent reference for the report's four experiments: the equations of motion written
again from docs/physics.md (M, C, G), integrated with scipy's solve_ivp (DOP853, rtol = atol
= 1e-12), and reduced to what the tests check.

Writes, beside this file:
  scipy_experiments.csv  experiment,t,x,theta,xdot,thetadot  at t = 0, 0.5, ..., 20
  scipy_reversals.csv    experiment,reversals,slowest_t,slowest_xdot  on the 1 ms grid
    (reversals: sign changes of xdot between grid samples, zeros skipped; slowest: the grid
    sample after t = 1 s with the smallest |xdot|)

Run once with `python3 scipy_experiments.py` (needs numpy and scipy); the Rust tests read
only the CSV files.
"""
import csv
import math
import pathlib

import numpy as np
from scipy.integrate import solve_ivp

HERE = pathlib.Path(__file__).parent
L, G, M1 = 0.5, 9.81, 1.0

EXPERIMENTS = {
    1: dict(force=lambda t: 0.0, theta0=-math.pi / 3, m2=0.3),
    2: dict(force=lambda t: 2 * math.sin(math.pi * t), theta0=0.0, m2=0.3),
    3: dict(force=lambda t: 2 * math.cos(math.pi * t), theta0=0.0, m2=0.3),
    4: dict(force=lambda t: 2 * math.sin(math.pi * t), theta0=-math.pi / 3, m2=1.0),
}


def rhs(t, s, force, m2):
    x, th, xd, thd = s
    mass = np.array([[M1 + m2, m2 * L * math.cos(th)], [m2 * L * math.cos(th), m2 * L * L]])
    centrifugal = np.array([-m2 * L * math.sin(th) * thd * thd, 0.0])
    gravity = np.array([0.0, m2 * G * L * math.sin(th)])
    qdd = np.linalg.solve(mass, np.array([force(t), 0.0]) - centrifugal - gravity)
    return [xd, thd, qdd[0], qdd[1]]


def reversals(xdot):
    count, last = 0, None
    for v in xdot:
        if v == 0.0:
            continue
        positive = v > 0.0
        if last is not None and positive != last:
            count += 1
        last = positive
    return count


def main():
    grid = np.arange(20001) * 1e-3
    with open(HERE / "scipy_experiments.csv", "w", newline="") as f_traj, open(
        HERE / "scipy_reversals.csv", "w", newline=""
    ) as f_rev:
        traj, rev = csv.writer(f_traj), csv.writer(f_rev)
        traj.writerow(["experiment", "t", "x", "theta", "xdot", "thetadot"])
        rev.writerow(["experiment", "reversals", "slowest_t", "slowest_xdot"])
        for n, e in EXPERIMENTS.items():
            sol = solve_ivp(
                rhs, (0.0, 20.0), [0.0, e["theta0"], 0.0, 0.0], method="DOP853",
                rtol=1e-12, atol=1e-12, dense_output=True, args=(e["force"], e["m2"]),
            )
            states = sol.sol(grid)
            for i in range(0, 20001, 500):
                traj.writerow([n, repr(float(grid[i]))] + [repr(float(v)) for v in states[:, i]])
            xdot = states[2]
            after = np.where(grid > 1.0)[0]
            k = after[np.argmin(np.abs(xdot[after]))]
            rev.writerow([n, reversals(xdot), repr(float(grid[k])), repr(float(xdot[k]))])


if __name__ == "__main__":
    main()
