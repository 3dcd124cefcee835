#!/usr/bin/env python3
"""One table of solve times, in one run: every listed scenario's cold solve
(nmpcc beside IPOPT on the identical .nl, runs interleaved so both see the
same machine load), nmpcc's time per iteration by part, its first warm step
and its closed-loop steps.

    python3 benches/solve_table.py [--nmpcc target/release/nmpcc]
        [--reps 3] [--rows small|train|all] [--json out.json] [--only NAME]

Build nmpcc with `cargo build --release` first. IPOPT (3.14 with MUMPS,
through CasADi: `pip install casadi`) runs `benches/ipopt_nl.py` with
`--bound-relax-factor 0`, so that both solve the same NLP. Times are medians
over `--reps` interleaved runs; the closed-loop columns are one run of
`nmpcc simulate` (step 0 is the cold solve, steps 1.. the warm ones).
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (model, scenario, closed-loop steps; 0: no closed loop)
SMALL = [
    ("models/scalar_lqr.nmpc", "iss_uniform", 20),
    ("models/quad_tank.nmpc", "nmpc", 150),
    ("models/quad_tank.nmpc", "nmpc_noise", 150),
    ("models/cstr_abcd.nmpc", "iss_noise", 50),
    ("models/cstr_periodic.nmpc", "tracking", 50),
    ("models/cstr_periodic.nmpc", "esc", 50),
    ("models/hicks_reactor.nmpc", "qih", 50),
    ("models/chen_allgower.nmpc", "qih", 50),
    ("models/external/dompc_cstr.nmpc", "dompc", 50),
    ("models/external/vdv_cstr_kj.nmpc", "tracking", 50),
]
TRAIN = [
    ("models/distillation_train.nmpc", "bench_n5", 5),
    ("models/distillation_train.nmpc", "bench_n10", 5),
    ("models/distillation_train.nmpc", "bench_n25", 3),
    ("models/distillation_train.nmpc", "terminal_n15", 10),
]
# The train's QIH scenarios take the nonlinearity bound fitted once
# (docs/results.md) instead of sampling it on every command.
EXTRA = {"models/distillation_train.nmpc": ["--bound", "0.0688,1.992"]}
# `--option NAME=VALUE` for nmpcc's solves and closed loops (the grid of
# docs/performance.md's warm-start subsections); IPOPT's side is unchanged.
OPTIONS = []
PARTS = ["evaluations", "kkt_assembly", "factorization", "backsolves", "line_search", "other"]


def run(cmd):
    t = time.perf_counter()
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{done.stderr[-2000:]}")
    return done.stdout, wall


def nmpcc_cold(exe, model, scenario):
    out, _ = run([exe, "solve", model, "--scenario", scenario, "--json"] + EXTRA.get(model, [])
                 + OPTIONS)
    return json.loads(out)


def ipopt_cold(nl):
    out, _ = run([sys.executable, os.path.join(ROOT, "benches", "ipopt_nl.py"), nl,
                  "--bound-relax-factor", "0"])
    # IPOPT's banner comes first on stdout; the JSON is the last line.
    return json.loads(out.strip().splitlines()[-1])


def closed_loop(exe, model, scenario, steps, tmp):
    path = os.path.join(tmp, f"{scenario}.csv")
    cmd = [exe, "simulate", model, "--scenario", scenario, "--steps", str(steps),
           "--csv", path, "-q"] + EXTRA.get(model, []) + OPTIONS
    run(cmd)
    with open(path) as f:
        rows = list(csv.DictReader(f))

    def col(row, name):
        for k, v in row.items():
            if k == name or k.startswith(name + " ["):
                return float(v) if v not in ("", None) else None
        return None

    warm = rows[1:]
    its = [col(r, "iterations") for r in warm]
    secs = [col(r, "solve_seconds") for r in warm]
    its = [v for v in its if v is not None]
    secs = [v for v in secs if v is not None]
    if not its:
        return None
    return {
        "steps": len(rows),
        "first_warm_iterations": its[0],
        "first_warm_seconds": secs[0],
        "mean_iterations": statistics.mean(its),
        "max_iterations": max(its),
        "mean_seconds": statistics.mean(secs),
        "max_seconds": max(secs),
        "steps_over_8_iterations": sum(1 for v in its if v > 8),
    }


def row(exe, model, scenario, steps, reps, tmp):
    nl = os.path.join(tmp, f"{os.path.basename(model)}.{scenario}.nl")
    run([exe, "compile", model, "--scenario", scenario, "--emit", "nl", "-o", nl]
        + EXTRA.get(model, []))
    ours, theirs = [], []
    for _ in range(reps):
        ours.append(nmpcc_cold(exe, model, scenario))
        theirs.append(ipopt_cold(nl))
    mine = min(ours, key=lambda s: s["solve_seconds"])
    t_ours = statistics.median(s["solve_seconds"] for s in ours)
    t_theirs = statistics.median(s["ipopt_seconds"] for s in theirs)
    parts = mine.get("seconds_by_part", {})
    iters = max(mine["iterations"], 1)
    out = {
        "model": model,
        "scenario": scenario,
        "variables": mine["nlp"]["variables"],
        "constraints": mine["nlp"]["equality_constraints"] + mine["nlp"]["inequality_constraints"],
        "nmpcc": {"status": mine["status"], "iterations": mine["iterations"],
                  "objective": mine["objective"], "seconds": t_ours,
                  "per_iteration": {p: parts.get(p, 0.0) / iters for p in PARTS},
                  "factorizations": parts.get("factorizations"),
                  "symbolic_analysis": parts.get("symbolic_analysis")},
        "ipopt": {"status": theirs[0]["status"], "iterations": theirs[0]["iterations"],
                  "objective": theirs[0]["objective"], "seconds": t_theirs},
        "ratio": t_ours / t_theirs if t_theirs > 0 else None,
    }
    if steps:
        out["closed_loop"] = closed_loop(exe, model, scenario, steps, tmp)
    return out


def ms(v):
    return "—" if v is None else (f"{1e3 * v:.3g}" if v < 10 else f"{v:.1f} s")


def markdown(rows):
    lines = [
        "| model, scenario | variables / constraints | nmpcc cold: iterations, ms | IPOPT cold: iterations, ms | time ratio | nmpcc per iteration, ms: eval + assembly + factor + backsolve + line search + other | first warm step: iterations, ms | closed loop (warm steps): iterations mean / max, ms mean / max |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        n, i = r["nmpcc"], r["ipopt"]
        per = " + ".join(f"{1e3 * n['per_iteration'][p]:.3g}" for p in PARTS)
        cl = r.get("closed_loop")
        first = "—" if not cl else f"{cl['first_warm_iterations']:.0f}, {ms(cl['first_warm_seconds'])}"
        loop = "—" if not cl else (
            f"{cl['mean_iterations']:.2f} / {cl['max_iterations']:.0f}, "
            f"{ms(cl['mean_seconds'])} / {ms(cl['max_seconds'])}")
        lines.append(
            f"| `{os.path.basename(r['model'])}` `{r['scenario']}` | {r['variables']:,} / {r['constraints']:,} "
            f"| {n['iterations']}, {ms(n['seconds'])} ({n['status']}) | {i['iterations']}, {ms(i['seconds'])} ({i['status']}) "
            f"| {r['ratio']:.3f} | {per} | {first} | {loop} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nmpcc", default=os.path.join(ROOT, "target", "release", "nmpcc"))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--rows", choices=["small", "train", "all"], default="small")
    ap.add_argument("--only", help="scenarios whose 'model:scenario' contains this")
    ap.add_argument("--json")
    ap.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                    help="a solver option for nmpcc's solves and closed loops (repeatable)")
    a = ap.parse_args()
    for o in a.option:
        OPTIONS.extend(["--option", o])
    table = {"small": SMALL, "train": TRAIN, "all": SMALL + TRAIN}[a.rows]
    if a.only:
        table = [t for t in table if a.only in f"{t[0]}:{t[1]}"]
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (model, scenario, steps) in enumerate(table):
            print(f"[{k + 1}/{len(table)}] {model} {scenario}", file=sys.stderr, flush=True)
            results.append(row(a.nmpcc, model, scenario, steps, a.reps, tmp))
            if a.json:
                with open(a.json, "w") as f:
                    json.dump(results, f, indent=1)
    print(markdown(results))


if __name__ == "__main__":
    main()
