#!/usr/bin/env python3
"""nmpcc against IPOPT (through CasADi) on NLPs written elsewhere: the AMPL
.nl files of tests/external/nl (Pyomo-written CUTE, Hock-Schittkowski,
pyomo.dae and process models; tests/external/README.md says what each is).

For every file: IPOPT at bound_relax_factor 1e-8 (its default) and at 0 (the
NLP nmpcc solves: nmpcc never relaxes bounds), tolerance 1e-8, at most 3000
iterations, as benches/ipopt_nl.py runs it; then `nmpcc solve FILE.nl --json`
(its JSON has at least status, objective, iterations, solve_seconds; where the
binary or the command is missing the columns say n/a). Each solve runs in its
own process with a timeout. Prints one markdown table; `--json OUT` keeps
everything.

    pip install casadi
    python3 benches/external_vs_ipopt.py [FILES or GLOBS ...] [--nmpcc target/release/nmpcc]
        [--timeout 300] [--only PATTERN] [--json OUT] [--no-ipopt] [--no-nmpcc]

Notes:
- CasADi's .nl reader (and so benches/ipopt_nl.py) fails on the comments
  that Pyomo writes with symbolic_solver_labels ("Unknown instruction: #");
  IPOPT is given a copy of the file with every comment stripped, which is the
  same NLP. nmpcc gets the file as it is.
- Objectives are reported in the model's own sense: for a maximization
  (`O0 1`) CasADi minimizes -f, and the table shows f.
- Times: IPOPT's is the wall time of the CasADi solver call (as
  benches/ipopt_nl.py), without reading the file; nmpcc's is its
  solve_seconds. The total row's time ratio is nmpcc/IPOPT(relax 0) summed
  over problems with n >= 1000 that both solved.
- rel. diff = |f_nmpcc - f_ipopt| / max(1, |f_ipopt|), IPOPT at relax 0;
  "(sign flipped?)" where nmpcc's objective matches -f instead.
"""
import argparse
import fnmatch
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_DIR = os.path.join(ROOT, "tests", "external", "nl")
DEFAULT_NMPCC = os.path.join(ROOT, "target", "release", "nmpcc")

SHORT = {
    "Solve_Succeeded": "ok",
    "Solved_To_Acceptable_Level": "acceptable",
    "Infeasible_Problem_Detected": "infeasible",
    "Maximum_Iterations_Exceeded": "max_iter",
    "Restoration_Failed": "restoration_failed",
    "Error_In_Step_Computation": "step_error",
    "Search_Direction_Becomes_Too_Small": "tiny_step",
    "Diverging_Iterates": "diverging",
    "Maximum_WallTime_Exceeded": "max_time",
    "Invalid_Number_Detected": "nan",
    "Not_Enough_Degrees_Of_Freedom": "too_few_dof",
    "User_Requested_Stop": "stopped",
    "Feasible_Point_Found": "feasible",
}
SOLVED = {"ok", "acceptable", "Optimal", "optimal", "Solved", "solved", "Acceptable", "acceptable_level"}


def is_solved(status):
    if status is None:
        return False
    s = str(status)
    return s in SOLVED or s.lower() in {"ok", "optimal", "solved", "acceptable", "solve_succeeded", "solved_to_acceptable_level"}


def nl_sizes(path):
    """n, m from a text .nl header (None, None when it is not one)."""
    try:
        with open(path) as f:
            f.readline()
            parts = f.readline().split()
        return int(parts[0]), int(parts[1])
    except (OSError, ValueError, IndexError):
        return None, None


def nl_sense(path):
    """+1 for minimize, -1 for maximize (first objective), from the O segment."""
    with open(path) as f:
        for line in f:
            if line.startswith("O"):
                fields = line.split("#", 1)[0].split()
                return -1 if len(fields) > 1 and fields[1] == "1" else 1
    return 1


def strip_comments(src, dst):
    with open(src) as f, open(dst, "w") as g:
        for line in f:
            i = line.find("#")
            if i >= 0:
                line = line[:i].rstrip() + "\n"
            g.write(line)


def ipopt_worker(path, brf, tol, max_iter, max_wall):
    """Runs in a child process: prints one JSON line."""
    import casadi as ca

    with tempfile.TemporaryDirectory() as d:
        clean = os.path.join(d, "clean.nl")
        strip_comments(path, clean)
        builder = ca.NlpBuilder()
        builder.import_nl(clean)
    x = ca.vertcat(*builder.x)
    problem = {"x": x, "f": builder.f, "g": ca.vertcat(*builder.g)}
    options = {
        "ipopt.tol": tol,
        "ipopt.max_iter": max_iter,
        "ipopt.bound_relax_factor": brf,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "print_time": False,
    }
    if max_wall:
        options["ipopt.max_wall_time"] = max_wall
    solver = ca.nlpsol("reference", "ipopt", problem, options)
    start = time.perf_counter()
    sol = solver(x0=builder.x_init, lbx=builder.x_lb, ubx=builder.x_ub, lbg=builder.g_lb, ubg=builder.g_ub)
    seconds = time.perf_counter() - start
    stats = solver.stats()
    out = {
        "status": stats["return_status"],
        "objective": float(sol["f"]) * nl_sense(path),
        "iterations": stats["iter_count"],
        "seconds": seconds,
    }
    sys.stdout.write("@@RESULT " + json.dumps(out) + "\n")


def run_ipopt(path, brf, timeout, tol, max_iter):
    cmd = [sys.executable, os.path.abspath(__file__), "--_ipopt", path, "--_brf", repr(brf),
           "--_tol", repr(tol), "--_max-iter", str(max_iter), "--_max-wall", repr(max(1.0, timeout - 5))]
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "objective": None, "iterations": None, "seconds": time.perf_counter() - t0}
    for line in p.stdout.splitlines():
        if line.startswith("@@RESULT "):
            r = json.loads(line[len("@@RESULT "):])
            r["status"] = SHORT.get(r["status"], r["status"])
            return r
    err = (p.stderr.strip().splitlines() or ["?"])[-1]
    return {"status": "error", "error": err[:200], "objective": None, "iterations": None, "seconds": None}


def run_nmpcc(binary, path, timeout):
    na = {"status": "n/a", "objective": None, "iterations": None, "seconds": None}
    if not binary or not os.path.exists(binary):
        return dict(na, error=f"no binary at {binary}")
    t0 = time.perf_counter()
    try:
        p = subprocess.run([binary, "solve", path, "--json"], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": "timeout", "objective": None, "iterations": None, "seconds": time.perf_counter() - t0}
    data = None
    text = p.stdout.strip()
    for cand in (text, text.splitlines()[-1] if text else ""):
        try:
            data = json.loads(cand)
            break
        except (ValueError, IndexError):
            continue
    if not isinstance(data, dict) or "status" not in data:
        err = (p.stderr.strip().splitlines() or ["?"])[0]
        return dict(na, error=f"exit {p.returncode}: {err[:200]}")
    return {
        "status": data.get("status"),
        "objective": data.get("objective"),
        "iterations": data.get("iterations"),
        "seconds": data.get("solve_seconds", data.get("seconds")),
        "raw": {k: v for k, v in data.items() if k not in ("variables", "multipliers", "x", "lambda")},
    }


def fmt_num(v, digits=8):
    if v is None:
        return "n/a"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def fmt_sec(v):
    return "n/a" if v is None else f"{v:.3f}"


def rel_diff(a, b):
    if a is None or b is None:
        return None
    return abs(a - b) / max(1.0, abs(b))


def collect(args):
    paths = []
    specs = args.files or [os.path.join(DEFAULT_DIR, "*.nl")]
    for s in specs:
        if os.path.isdir(s):
            s = os.path.join(s, "*.nl")
        hits = sorted(glob.glob(s))
        if not hits and os.path.exists(s):
            hits = [s]
        paths.extend(hits)
    if args.only:
        paths = [p for p in paths if fnmatch.fnmatch(os.path.splitext(os.path.basename(p))[0], args.only)
                 or fnmatch.fnmatch(os.path.basename(p), args.only)]
    return paths


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="*", help=".nl files, folders or globs (default tests/external/nl/*.nl)")
    ap.add_argument("--nmpcc", default=DEFAULT_NMPCC, help="nmpcc binary (default target/release/nmpcc)")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per solve")
    ap.add_argument("--only", help="fnmatch pattern on problem names")
    ap.add_argument("--json", help="write all results to this file")
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--max-iter", type=int, default=3000)
    ap.add_argument("--no-ipopt", action="store_true")
    ap.add_argument("--no-nmpcc", action="store_true")
    ap.add_argument("--_ipopt", help=argparse.SUPPRESS)
    ap.add_argument("--_brf", type=float, default=1e-8, help=argparse.SUPPRESS)
    ap.add_argument("--_tol", type=float, default=1e-8, help=argparse.SUPPRESS)
    ap.add_argument("--_max-iter", dest="_max_iter", type=int, default=3000, help=argparse.SUPPRESS)
    ap.add_argument("--_max-wall", dest="_max_wall", type=float, default=None, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a._ipopt:
        ipopt_worker(a._ipopt, a._brf, a._tol, a._max_iter, a._max_wall)
        return
    paths = collect(a)
    if not paths:
        sys.exit("no .nl files found")
    results = []
    for path in paths:
        name = os.path.splitext(os.path.basename(path))[0]
        n, m = nl_sizes(path)
        row = {"problem": name, "file": os.path.relpath(path, ROOT), "n": n, "m": m}
        if not a.no_ipopt:
            row["ipopt"] = run_ipopt(path, 1e-8, a.timeout, a.tol, a.max_iter)
            row["ipopt_relax0"] = run_ipopt(path, 0.0, a.timeout, a.tol, a.max_iter)
        if not a.no_nmpcc:
            row["nmpcc"] = run_nmpcc(a.nmpcc, path, a.timeout)
        ref = row.get("ipopt_relax0", {}).get("objective")
        ours = row.get("nmpcc", {}).get("objective")
        row["rel_diff"] = rel_diff(ours, ref)
        # A maximization reported as the minimized -f would show up as a sign flip.
        row["sign_flipped"] = bool(row["rel_diff"] is not None and row["rel_diff"] > 1e-6
                                   and rel_diff(-ours, ref) <= 1e-6)
        results.append(row)
        print(f"{name}: " + "; ".join(f"{k} {row[k]['status']}" for k in ("ipopt", "ipopt_relax0", "nmpcc") if k in row),
              file=sys.stderr, flush=True)

    def cell(r, key):
        s = r.get(key)
        if s is None:
            return "– | – | – | –"
        return f"{s['status']} | {fmt_num(s['objective'])} | {fmt_num(s['iterations'])} | {fmt_sec(s['seconds'])}"

    print("| problem | n | m | IPOPT status | objective | iter | s | IPOPT (relax 0) status | objective | iter | s "
          "| nmpcc status | objective | iter | s | rel. diff |")
    print("|---|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---:|")
    for r in results:
        print(f"| {r['problem']} | {r['n']} | {r['m']} | {cell(r, 'ipopt')} | {cell(r, 'ipopt_relax0')} | {cell(r, 'nmpcc')} "
              f"| {fmt_num(r['rel_diff'], 2)}{' (sign flipped?)' if r.get('sign_flipped') else ''} |")

    def tot_iter(key):
        vals = [r[key]["iterations"] for r in results if key in r and r[key]["iterations"] is not None]
        return sum(vals) if vals else None

    def solved_count(key):
        return sum(1 for r in results if key in r and is_solved(r[key]["status"]))

    big = [r for r in results if (r["n"] or 0) >= 1000 and "nmpcc" in r and "ipopt_relax0" in r
           and is_solved(r["nmpcc"]["status"]) and is_solved(r["ipopt_relax0"]["status"])
           and r["nmpcc"]["seconds"] and r["ipopt_relax0"]["seconds"]]
    ratio = None
    if big:
        ratio = sum(r["nmpcc"]["seconds"] for r in big) / sum(r["ipopt_relax0"]["seconds"] for r in big)
    total = (f"| **total** ({len(results)}) | | | {solved_count('ipopt')} solved | | {fmt_num(tot_iter('ipopt'))} | "
             f"| {solved_count('ipopt_relax0')} solved | | {fmt_num(tot_iter('ipopt_relax0'))} | "
             f"| {solved_count('nmpcc')} solved | | {fmt_num(tot_iter('nmpcc'))} | "
             f"| time nmpcc/IPOPT, n >= 1000 ({len(big)}): {fmt_num(ratio, 3)} |")
    print(total)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"results": results, "time_ratio_n_ge_1000": ratio, "nmpcc": a.nmpcc}, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
