#!/usr/bin/env python3
"""The thesis's four panels (Figures 6.12-6.15) from closed-loop CSVs that
`nmpcc simulate --csv` wrote, runs overlaid: |x - x_ss| with the terminal
region's radius, |u - u_ss|, the horizon N_k and the solve time.

`nmpcc compare --plot` draws the same figure from runs it makes itself; this
draws it from runs already made (the train's take hours, one at a time).

    python3 benches/horizon_figure.py -o fig.svg NAME=run.csv [NAME=run.csv ...]

Needs matplotlib.
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402


def setpoint_column(name):
    """`x1 [cm]` -> `ss(x1) [cm]`; `x1` -> `ss(x1)`."""
    plain, _, unit = name.partition(" [")
    return f"ss({plain})" + (f" [{unit}" if unit else "")


def norms(rows, names):
    return [math.sqrt(sum((float(r[n]) - float(r[setpoint_column(n)])) ** 2 for n in names)) for r in rows]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--states", type=int, required=True, help="how many of the leading columns are states")
    ap.add_argument("--title", default="")
    ap.add_argument("runs", nargs="+", help="NAME=FILE.csv")
    a = ap.parse_args()
    fig, axes = plt.subplots(4, 1, figsize=(9, 12), sharex=True)
    radius_drawn = False
    for spec in a.runs:
        name, path = spec.split("=", 1)
        rows = list(csv.DictReader(open(path)))
        header = list(rows[0].keys())
        # Columns may carry units ("x1 [cm]", "ss(x1) [cm]"); the states
        # and controls are the columns with a setpoint column (disturbances
        # have none).
        plain = [h.split(" [")[0] for h in header]
        variables = [h for h, p in zip(header, plain) if f"ss({p})" in plain]
        states, controls = variables[: a.states], variables[a.states:]
        time = next(h for h in header if h.split(" [")[0] == "time")
        t = [float(r[time]) for r in rows]
        axes[0].semilogy(t, norms(rows, states), label=name)
        axes[1].plot(t, norms(rows, controls), label=name)
        axes[2].plot(t, [int(r["horizon"]) for r in rows], label=name)
        axes[3].semilogy(t, [float(r["solve_seconds"]) for r in rows], label=name)
        if not radius_drawn and rows[0].get("region_radius"):
            axes[0].plot(t, [float(r["region_radius"]) for r in rows], "k--", label="X_f radius")
            radius_drawn = True
    for ax, title in zip(axes, ["|x - x_ss|", "|u - u_ss|", "horizon N_k", "solve time [s]"]):
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend()
    axes[3].set_xlabel("time")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.output)


if __name__ == "__main__":
    main()
