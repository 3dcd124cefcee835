#!/usr/bin/env python3
"""Can held controls meet an endpoint constraint? The question, asked of the
plant's one-step map linearized at the setpoint.

With x+ = A x + B v in deviations from the setpoint, N held moves reach
x_N = A^N e0 + C v, C = [A^(N-1) B, ..., A B, B]. The endpoint x_N = 0 needs
C v = -A^N e0. Counting says C (n x N m) cannot span R^n when N m < n, but the
target need not be generic: the script reports how much of it lies beyond the
leading k left singular directions of C, and whether the moves that meet those
k directions fit the control bounds (an LP, with scipy's HiGHS).

    nmpcc terminal models/distillation_train.nmpc --scenario terminal_n15 \\
        --bound 0.0688,1.992 --linearization lin.json
    nmpcc solve models/distillation_train.nmpc --scenario bench_n25 --csv traj.csv
    python3 benches/endpoint_reach.py lin.json traj.csv --horizon 25

`traj.csv`'s first row is the initial state (any CSV with the states as
columns and the state at time 0 first will do). Prints JSON. Needs numpy and
scipy (`python3 -m pip install scipy`).
"""
import argparse
import csv
import json

import numpy as np
from scipy.optimize import linprog


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("linearization", help="`nmpcc terminal --linearization` output")
    ap.add_argument("initial", help="CSV whose first row holds the initial state")
    ap.add_argument("--horizon", type=int, required=True, help="N, in steps")
    ap.add_argument("--u-min", type=float, default=0.0)
    ap.add_argument("--u-max", type=float, default=10.0)
    ap.add_argument("--k", type=int, nargs="*", default=[10, 20, 30, 45, 60, 80])
    args = ap.parse_args()

    lin = json.load(open(args.linearization))
    a, b = np.array(lin["A"]), np.array(lin["B"])
    first = next(csv.DictReader(open(args.initial)))
    e0 = np.array([float(first[s]) for s in lin["states"]]) - np.array(lin["x_ss"])
    u_ss = np.array(lin["u_ss"])
    n, m, big_n = b.shape[0], b.shape[1], args.horizon

    responses, p = [], b.copy()
    for _ in range(big_n):
        responses.append(p)
        p = a @ p
    c = np.hstack(responses[::-1])
    target = -np.linalg.matrix_power(a, big_n) @ e0
    u, s, vt = np.linalg.svd(c, full_matrices=False)
    t_u = u.T @ target
    v_ls = np.linalg.lstsq(c, target, rcond=None)[0]
    u_ls = u_ss + v_ls.reshape(big_n, m)

    bounds = list(zip(np.tile(args.u_min - u_ss, big_n), np.tile(args.u_max - u_ss, big_n)))
    within = {}
    for k in (k for k in args.k if k <= len(s)):
        # In the right singular basis (unit rows): the move's component along
        # direction i must be t_i / s_i, large where the target leans on a
        # weakly reachable direction.
        lp = linprog(np.zeros(c.shape[1]), A_eq=vt[:k], b_eq=t_u[:k] / s[:k],
                     bounds=bounds, method="highs")
        within[k] = {
            "target_beyond_k": float(np.linalg.norm(t_u[k:])),
            "singular_value_k": float(s[k - 1] / s[0]),
            "needed_move_along_k": float(abs(t_u[k - 1]) / s[k - 1]),
            "feasible_in_bounds": bool(lp.status == 0),
            "endpoint_residual": float(np.linalg.norm(c @ lp.x - target)) if lp.status == 0 else None,
        }
    print(json.dumps({
        "states": n,
        "moves": big_n * m,
        "step": lin["step"],
        "norm_e0": float(np.linalg.norm(e0)),
        "norm_target": float(np.linalg.norm(target)),
        "least_squares": {
            "residual": float(np.linalg.norm(c @ v_ls - target)),
            "max_abs_move": float(np.abs(v_ls).max()),
            "within_bounds": bool(np.all((u_ls >= args.u_min) & (u_ls <= args.u_max))),
        },
        "leading_directions": within,
    }, indent=2))


if __name__ == "__main__":
    main()
