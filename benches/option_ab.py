#!/usr/bin/env python3
"""One solver option at two values on every .nl file of tests/external/nl
(NLPs written elsewhere: CUTE, Hock-Schittkowski, pyomo.dae, IDAES, JuMP;
tests/external/README.md): status, iterations, objective and backsolve time
side by side, and how many agree.

    python3 benches/option_ab.py --nmpcc target/release/nmpcc min_refinement_steps 1 0
"""
import argparse
import glob
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def solve(exe, path, option):
    done = subprocess.run([exe, "solve", path, "--json", "--option", option],
                          capture_output=True, text=True, timeout=600)
    try:
        d = json.loads(done.stdout)
    except json.JSONDecodeError:
        return {"status": "error", "iterations": 0, "objective": float("nan"),
                "backsolves": 0.0, "seconds": 0.0}
    return {"status": d["status"], "iterations": d["iterations"], "objective": d["objective"],
            "backsolves": d["seconds_by_part"]["backsolves"], "seconds": d["solve_seconds"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nmpcc", default=os.path.join(ROOT, "target", "release", "nmpcc"))
    ap.add_argument("name")
    ap.add_argument("a")
    ap.add_argument("b")
    args = ap.parse_args()
    rows = []
    for path in sorted(glob.glob(os.path.join(ROOT, "tests", "external", "nl", "*.nl"))):
        a = solve(args.nmpcc, path, f"{args.name}={args.a}")
        b = solve(args.nmpcc, path, f"{args.name}={args.b}")
        fa, fb = a["objective"], b["objective"]
        rel = abs(fa - fb) / max(1.0, abs(fa)) if fa == fa and fb == fb else float("nan")
        rows.append((a, b, rel))
        print(f"{os.path.basename(path):30s} {a['status']:>12s} {a['iterations']:4d} | "
              f"{b['status']:>12s} {b['iterations']:4d} | rel. diff {rel:.1e} | "
              f"backsolves {a['backsolves']:.4f} -> {b['backsolves']:.4f} s", flush=True)
    n = len(rows)
    print(f"{n} problems, {args.name} {args.a} -> {args.b}: "
          f"same status {sum(a['status'] == b['status'] for a, b, _ in rows)}, "
          f"same iterations {sum(a['iterations'] == b['iterations'] for a, b, _ in rows)}, "
          f"objectives within 1e-8 {sum(r <= 1e-8 for _, _, r in rows)}; "
          f"backsolves {sum(a['backsolves'] for a, _, _ in rows):.3f} -> "
          f"{sum(b['backsolves'] for _, b, _ in rows):.3f} s, solves "
          f"{sum(a['seconds'] for a, _, _ in rows):.3f} -> {sum(b['seconds'] for _, b, _ in rows):.3f} s")


if __name__ == "__main__":
    main()
