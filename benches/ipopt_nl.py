#!/usr/bin/env python3
"""Solve an AMPL .nl file with IPOPT (through CasADi) and print one JSON line.

The tests use it to check that nmpcc's `.nl` output is the NLP nmpcc solves:
IPOPT must find the same optimum. It lives in the repository so the tests do
not depend on anything outside the clone (`pip install casadi` is all).

    python3 benches/ipopt_nl.py FILE.nl [--tol 1e-8] [--max-iter 3000]
                                        [--bound-relax-factor 1e-8]
                                        [--log FILE] [--max-wall-time S]
                                        [--solution FILE] [--start FILE]

`--solution FILE` writes IPOPT's point and multipliers as JSON (`x`, `lambda`,
`z_lower`, `z_upper`, in nmpcc's sign convention), which
`nmpcc solve ... --start FILE` starts from. `--start FILE` is the other way
round: IPOPT starts from such a file (`nmpcc solve ... --write-point FILE`),
with IPOPT's warm-start options and mu_init 1e-6.

IPOPT relaxes every bound by bound_relax_factor (1e-8 relative); an elastic
slack with a penalty rho then gains rho * 1e-8 below zero, which nmpcc's solver
does not allow its slacks. `--bound-relax-factor 0` compares the same NLP.
"""
import argparse
import json
import sys
import time


def without_comments(path):
    """CasADi's reader refuses the `#` comments of text .nl files (Pyomo writes
    them with symbolic_solver_labels) and suffix (S) segments: a copy without
    them, if there are any."""
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(b"g") or (b"#" not in data and b"\nS" not in data):
        return path
    import os
    import tempfile

    lines = []
    skip = 0
    for line in data.split(b"\n"):
        line = line.split(b"#", 1)[0].rstrip()
        if skip:
            skip -= 1
        elif line.startswith(b"S"):
            # Suffixes (nmpcc's own nmpcc_exact, Pyomo's scaling_factor):
            # CasADi refuses them; IPOPT would not use nmpcc_exact anyway.
            skip = int(line.split()[1])
        else:
            lines.append(line)
    fd, tmp = tempfile.mkstemp(suffix=".nl")
    with os.fdopen(fd, "wb") as f:
        f.write(b"\n".join(lines))
    return tmp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("nl")
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--max-iter", type=int, default=3000)
    ap.add_argument("--bound-relax-factor", type=float, default=1e-8)
    ap.add_argument("--log", help="IPOPT's iteration log (print level 5) to this file")
    ap.add_argument("--max-wall-time", type=float, help="IPOPT's max_wall_time, seconds")
    ap.add_argument("--solution", help="write the solution and multipliers as JSON to this file")
    ap.add_argument("--start", help="start from this JSON point and multipliers (nmpcc's convention)")
    a = ap.parse_args()
    import casadi as ca

    builder = ca.NlpBuilder()
    builder.import_nl(without_comments(a.nl))
    x = ca.vertcat(*builder.x)
    problem = {"x": x, "f": builder.f, "g": ca.vertcat(*builder.g)}
    options = {
        "ipopt.tol": a.tol,
        "ipopt.max_iter": a.max_iter,
        "ipopt.bound_relax_factor": a.bound_relax_factor,
        "ipopt.print_level": 0,
        "print_time": False,
    }
    if a.log:
        options["ipopt.output_file"] = a.log
        options["ipopt.file_print_level"] = 5
    if a.max_wall_time:
        options["ipopt.max_wall_time"] = a.max_wall_time
    args = {
        "x0": builder.x_init,
        "lbx": builder.x_lb,
        "ubx": builder.x_ub,
        "lbg": builder.g_lb,
        "ubg": builder.g_ub,
    }
    if a.start:
        with open(a.start) as f:
            point = json.load(f)
        args["x0"] = point["x"]
        if "lambda" in point:
            args["lam_g0"] = point["lambda"]
        if "z_lower" in point and "z_upper" in point:
            args["lam_x0"] = [u - l for l, u in zip(point["z_lower"], point["z_upper"])]
        options["ipopt.warm_start_init_point"] = "yes"
        options["ipopt.mu_init"] = 1e-6
        options["ipopt.warm_start_bound_push"] = 1e-6
        options["ipopt.warm_start_mult_bound_push"] = 1e-6
    solver = ca.nlpsol("reference", "ipopt", problem, options)
    start = time.perf_counter()
    sol = solver(**args)
    seconds = time.perf_counter() - start
    stats = solver.stats()
    out = {
        "status": stats["return_status"],
        "objective": float(sol["f"]),
        "iterations": stats["iter_count"],
        "ipopt_seconds": seconds,
        "n_variables": int(x.numel()),
        "n_constraints": len(builder.g),
    }
    if a.solution:
        lam_x = [float(v) for v in sol["lam_x"].full().ravel()]
        with open(a.solution, "w") as f:
            json.dump(
                {
                    "x": [float(v) for v in sol["x"].full().ravel()],
                    "lambda": [float(v) for v in sol["lam_g"].full().ravel()],
                    "z_lower": [max(-v, 0.0) for v in lam_x],
                    "z_upper": [max(v, 0.0) for v in lam_x],
                },
                f,
            )
    json.dump(out, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
