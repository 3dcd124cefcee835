#!/usr/bin/env python3
"""Summarize closed-loop CSVs written by `nmpcc simulate ... --csv FILE`.

The numbers docs/results.md and docs/performance.md quote for the realtime
runs and the warm-start budget come from this: per file the tracking sum,
steps by mode, late steps, the delay from measurement to move of the
advanced modes (median, 95th percentile, worst), the clipped corrections and
their model checks, the background solves' clock seconds and, with
`--iterations A:B`, the iterations of steps A..B (inclusive) and their sum.
"""
import argparse
import csv
import statistics


def summary(path, iterations=None):
    rows = list(csv.DictReader(open(path)))
    out = {"file": path, "steps": len(rows)}
    out["tracking_cost_sum"] = round(sum(float(r["tracking_cost"]) for r in rows), 6)
    out["statuses"] = sorted({r["status"] for r in rows})
    if "mode" in rows[0] and rows[0]["mode"]:
        modes = {}
        for r in rows:
            modes[r["mode"]] = modes.get(r["mode"], 0) + 1
        out["modes"] = modes
        out["late"] = [int(r["step"]) for r in rows if r["late"] == "true"]
        corrected = sorted(
            float(r["delay_seconds"])
            for r in rows
            if r["mode"] in ("asnmpc", "amsnmpc") and r["late"] == "false"
        )
        if corrected:
            out["corrected_moves"] = len(corrected)
            out["delay_us"] = {
                "median": round(1e6 * statistics.median(corrected), 1),
                "p95": round(1e6 * corrected[int(0.95 * (len(corrected) - 1))], 1),
                "worst": round(1e6 * corrected[-1], 1),
            }
        out["largest_delay_s"] = max(float(r["delay_seconds"]) for r in rows)
        checks = [float(r["correction_check_seconds"]) for r in rows if r["clipped"] == "true"]
        out["clipped"] = len(checks)
        out["check_seconds"] = [round(c, 2) for c in checks]
        out["rejected"] = sum(r["rejected_correction"] == "true" for r in rows)
        clock = [float(r["clock_seconds"]) for r in rows[1:] if r["clock_seconds"] and float(r["clock_seconds"]) > 0]
        if clock:
            out["clock_s"] = {"median": round(statistics.median(clock), 2), "worst": round(max(clock), 1)}
        built = [float(r["first_move_sensitivity_seconds"]) for r in rows if r.get("first_move_sensitivity_seconds") and float(r["first_move_sensitivity_seconds"]) > 0]
        if built:
            out["first_move_sensitivity_s_median"] = round(statistics.median(built), 2)
    solves = [float(r["solve_seconds"]) for r in rows]
    out["solve_s"] = {"mean": round(statistics.mean(solves), 2), "worst": round(max(solves), 1)}
    if iterations:
        a, b = iterations
        its = [int(r["iterations"]) for r in rows[a : b + 1]]
        out["iterations"] = {"steps": f"{a}..{b}", "each": its, "sum": sum(its)}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--iterations", help="A:B, the steps whose iterations to list and sum")
    args = ap.parse_args()
    span = tuple(int(v) for v in args.iterations.split(":")) if args.iterations else None
    for path in args.csv:
        print(summary(path, span))


if __name__ == "__main__":
    main()
