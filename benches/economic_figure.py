#!/usr/bin/env python3
"""Figure of an economic comparison table's runs: the running sum of
L_ec - L_ss per step for every case, nominal and with uncertainty side by
side, with the thesis's ten-step sums marked at the last step.

    python3 benches/economic_figure.py docs/train/table_5_3_ampl.json \
        -o docs/figures/table_5_3_ampl.svg

The JSON is the one docs/results.md's Table 5.3 keeps (runs named by their
scenario, `+NOISE` for the uncertain column, each with `per_step` running
sums). Needs matplotlib.
"""
import argparse
import json

# Thesis Table 5.3 (nominal, with uncertainty), by the case's scenario stem.
THESIS_5_3 = {
    "eco_tracking": (-20.903, -20.736),
    "eco_reg_100": (-22.665, -21.662),
    "eco_reg_075": (-22.675, -21.599),
    "eco_reg_050": (-22.676, -21.511),
    "eco_reg_025": (-22.658, -21.361),
    "eco_esc": (-25.876, -24.283),
    "eco_economic": (-27.081, -24.479),
}


def stem(name):
    """`eco_reg_100_ampl+eco_noise (note)` -> `eco_reg_100`."""
    base = name.split(" ")[0].split("+")[0]
    return base[: -len("_ampl")] if base.endswith("_ampl") else base


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("json")
    ap.add_argument("-o", "--output", required=True, help="FILE.svg or FILE.png")
    a = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table = json.load(open(a.json))
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    colours = {}
    starred = set()
    for name, run in sorted(table["runs"].items()):
        uncertain = "+" in name.split(" ")[0]
        ax = axes[1 if uncertain else 0]
        case = stem(name)
        colour = colours.setdefault(case, f"C{len(colours) % 10}")
        steps = [s["k"] for s in run["per_step"]]
        running = [s["running"] for s in run["per_step"]]
        earlier = "(" in name
        label = case + (" (" + name.split("(", 1)[1] if earlier else "")
        ax.plot(steps, running, color=colour, ls="--" if earlier else "-", marker=".", label=label)
        if case in THESIS_5_3 and (case, uncertain) not in starred:
            starred.add((case, uncertain))
            ax.plot([steps[-1]], [THESIS_5_3[case][1 if uncertain else 0]], color=colour, marker="*", ms=12, ls="none")
    for ax, title in zip(axes, ["nominal", "with uncertainty"]):
        ax.set_title(f"{title} (stars: the thesis's ten-step sums)")
        ax.set_xlabel("step k")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("running sum of L_ec - L_ss")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{table['what'].split(':')[0]} (commit {table['commit']} and as noted, {table['date']})")
    fig.tight_layout()
    fig.savefig(a.output)


if __name__ == "__main__":
    main()
