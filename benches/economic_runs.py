#!/usr/bin/env python3
"""Summarize economic closed-loop CSVs (`nmpcc simulate ... --csv FILE`, or
the files `nmpcc compare ... --csv-dir DIR` writes) as docs/results.md quotes
them for Tables 5.3 and 5.4.

Per file: the steps, the sum of L_ec - L_ss over them (the last row's
`economic_cost_running`, the thesis's sum over k = 0..K), the NLPs'
iterations and solve seconds (mean / max; for eNMPC-sc both starts summed, as
the loop records them), their statuses, which start won how often, and at how
many steps the stabilizing row was active (multiplier above 1e-6). With
--markdown, one table row per file; with --columns REGEX, per step the sum
and the smallest value of the columns whose names match (the train's
inventory: `--columns '^col[12]\.M\['`, its setpoint's `'^ss\(col[12]\.M\['`).
"""
import argparse
import csv
import os
import re


def summary(path):
    rows = list(csv.DictReader(open(path)))
    if not rows:
        return {"file": path, "steps": 0}
    iterations = [int(r["iterations"]) for r in rows]
    seconds = [float(r["solve_seconds"]) for r in rows]
    out = {
        "file": path,
        "steps": len(rows),
        "economic_sum": float(rows[-1]["economic_cost_running"]),
        "iterations_mean": sum(iterations) / len(rows),
        "iterations_max": max(iterations),
        "seconds_mean": sum(seconds) / len(rows),
        "seconds_max": max(seconds),
        "statuses": sorted({r["status"] for r in rows}),
        "fallbacks": sum(1 for r in rows if r.get("fallback") == "true"),
    }
    starts = {}
    for r in rows:
        if r.get("start"):
            starts[r["start"]] = starts.get(r["start"], 0) + 1
    out["starts"] = starts
    multipliers = [r.get("sc_multiplier", "") for r in rows]
    if any(m for m in multipliers):
        out["row_active"] = sum(1 for m in multipliers if m and float(m) > 1e-6)
    return out


def column_steps(path, pattern):
    """Per step (k, sum, min) of the columns whose names match `pattern`."""
    rows = list(csv.DictReader(open(path)))
    rx = re.compile(pattern)
    names = [n for n in (rows[0].keys() if rows else []) if rx.search(n)]
    return [
        (int(r["step"]), sum(float(r[n]) for n in names), min(float(r[n]) for n in names))
        for r in rows
    ] if names else []


def markdown(s):
    name = os.path.splitext(os.path.basename(s["file"]))[0]
    if not s["steps"]:
        return f"| {name} | no steps |"
    row = (
        f"| {name} | {s['steps']} | {s['economic_sum']:.4f} | "
        f"{s['iterations_mean']:.1f} / {s['iterations_max']} | "
        f"{s['seconds_mean']:.0f} / {s['seconds_max']:.0f} | "
        f"{', '.join(s['statuses'])} |"
    )
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--markdown", action="store_true", help="one table row per file")
    ap.add_argument("--columns", metavar="REGEX", help="per step, the sum and min of the matching columns")
    args = ap.parse_args()
    if args.markdown:
        print("| run | steps | sum (L_ec - L_ss) | iterations (mean / max) | s per NLP (mean / max) | statuses |")
        print("| --- | --- | --- | --- | --- | --- |")
    for path in args.csv:
        s = summary(path)
        print(markdown(s) if args.markdown else s)
        if args.columns:
            for k, total, low in column_steps(path, args.columns):
                print(f"  k = {k}: sum {total:.2f}, min {low:.4f}")


if __name__ == "__main__":
    main()
