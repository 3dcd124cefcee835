#!/usr/bin/env python3
"""Rerun the commands behind docs/results.md's tables and rewrite them.

A generated table sits between two markers in the Markdown:

    <!-- generated: NAME -->
    ...table, rewritten...
    <!-- end generated -->

and NAME is one of TABLES below: the thesis's row (typed once, from the
thesis) and ours (from the nmpcc command, rerun here), followed by the commit
and date of the run. Typed numbers drift with every change; these do not.

    cargo build --release
    python3 benches/docs_tables.py [--nmpcc target/release/nmpcc] [--check] [--only NAME]

--check rewrites nothing and exits 1 when a table would change (the numbers
are deterministic: seeds are fixed and the solver does not depend on timing).
Timings are not in these tables.
"""
import argparse
import datetime
import json
import re
import os
import subprocess
import tempfile
import sys

NMPCC = "target/release/nmpcc"
# --check: figures go to a temporary folder, not into docs/.
CHECK = False


def run_json(*args):
    out = subprocess.run([NMPCC, *args], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"nmpcc {' '.join(args)} failed:\n{out.stderr}")
    return json.loads(out.stdout)


def table(header, rows):
    def line(cells):
        return "|" + "|".join(f" {c} " if c else " " for c in map(str, cells)) + "|"

    return "\n".join([line(header), "|" + " --- |" * len(header)] + [line(r) for r in rows])


def sci(x, digits):
    """x in scientific notation as the docs write it: 1.60e-2, 1.9530e4."""
    return re.sub(r"e\+?(-?)0*(\d+)", r"e\1\2", f"{x:.{digits}e}")


def steady_abcd():
    v = run_json("steady", "models/cstr_abcd.nmpc", "--objective", "economic", "--json")
    x = v["values"]
    ours = [f"{x[k]:.5f}" for k in ["CA", "CB", "CC", "CD", "FA", "FB"]]
    ours += [f"{x['FW']:.0f}", f"{v['objective']:.5f}"]
    return table(
        ["", "C_A", "C_B", "C_C", "C_D", "F_A", "F_B", "F_W", "l_ss"],
        [
            ["thesis", "1.665", "0.200", "1.044", "0.349", "14.650", "9.305", "0", "-1.044"],
            ["nmpcc", *ours],
        ],
    )


def region(file, scenario, *extra):
    return run_json("terminal", file, "--scenario", scenario, "--json", "-q", *extra)


def chen_allgower():
    import math

    r = region("models/chen_allgower.nmpc", "qih")
    return table(
        ["", "ln M", "q", "c_f"],
        [
            ["thesis", "-0.5", "2", "1.18e-3"],
            ["nmpcc", f"{math.log(r['M']):.3f}", f"{r['q']:.3f}", sci(r["c_f"], 2)],
        ],
    )


def quad_tank_region():
    r = region("models/quad_tank.nmpc", "nmpc")
    return table(
        ["", "M", "q", "c_f"],
        [
            ["thesis", "0.005", "2.1", "28.3 (28.1 in the text)"],
            ["nmpcc", f"{r['M']:.3g}", f"{r['q']:.3f}", f"{r['c_f']:.2f}"],
        ],
    )


def closed_loop(file, scenario):
    out = subprocess.run(
        [NMPCC, "simulate", file, "--scenario", scenario, "--quiet"],
        capture_output=True,
        text=True,
    )
    if out.returncode != 0:
        sys.exit(f"nmpcc simulate {file} --scenario {scenario} failed:\n{out.stderr}")
    return json.loads(out.stdout)


def quad_tank_loops():
    # The same noise realization for both controllers (`compare`): Table 6.3.
    figure = "docs/figures/quad_tank_ahnmpc.svg"
    if CHECK:
        figure = os.path.join(tempfile.gettempdir(), "quad_tank_ahnmpc.svg")
    c = compare("models/quad_tank.nmpc", "nmpc, ahnmpc", "nmpc_noise", figure)
    by_name = {r["scenario"]: r for g in c["groups"] for r in g}
    ours = lambda s: [f"{by_name[s][col]['tracking_cost_sum']:.4f}" for col in ("nominal", "uncertain")]
    return table(
        ["Σ_{k=0}^{149} x'Qx + u'Ru", "nominal", "with noise"],
        [
            ["thesis, NMPC", "5.468e4", "5.9644e4"],
            ["thesis, AH-NMPC", "5.468e4", "5.9645e4"],
            ["nmpcc, NMPC (`nmpc`)", *ours("nmpc")],
            ["nmpcc, AH-NMPC (`ahnmpc`)", *ours("ahnmpc")],
        ],
    )


TABLE_5_1 = [(0.99, -28.0709), (0.9, -28.4348), (0.7, -28.461), (0.5, -28.4872),
             (0.3, -28.5134), (0.1, -28.5396), (0.01, -28.5514)]


def table_5_1():
    deltas = ",".join(str(d) for d, _ in TABLE_5_1)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "run.json")
        out = subprocess.run(
            [NMPCC, "simulate", "models/cstr_periodic.nmpc", "--scenario", "esc", "--steps", "6",
             "--sweep-delta", f"5:{deltas}", "--json", path, "--quiet"],
            capture_output=True,
            text=True,
        )
        if out.returncode != 0:
            sys.exit(f"nmpcc simulate --sweep-delta failed:\n{out.stderr}")
        sweep = json.load(open(path))["sweep"]
    rows = []
    for (delta, thesis), r in zip(TABLE_5_1, sweep):
        rows.append([f"{delta}", f"{thesis}", f"{r['predicted_economic']:.4f}",
                     f"{r['status']}, {r['iterations']} iterations"])
    return table(["δ", "thesis, Σ_i (L_ec − L_ss) predicted", "nmpcc", "nmpcc's NLP"], rows)


# (case, scenario, thesis nominal, thesis with uncertainty); None: the
# average of the group above.
TABLE_5_2 = [
    ("Tracking (3.1)", "tracking_colloc", -14.0177, -12.689),
    ("eNMPC-reg 100 %", "reg_100", -14.3527, -13.0301),
    ("75 %", "reg_075", -14.4694, -13.1488),
    ("50 %", "reg_050", -14.7109, -13.3944),
    ("25 %", "reg_025", -15.5087, -14.2052),
    ("Average", None, -14.7604, -13.4446),
    ("eNMPC-sc δ = 0.99", "esc", -20.8853, -19.3943),
    ("0.9", "esc_090", -20.8774, -19.3459),
    ("0.7", "esc_070", -20.9073, -19.3292),
    ("0.5", "esc_050", -20.9122, -19.3692),
    ("0.3", "esc_030", -20.9106, -19.3529),
    ("0.1", "esc_010", -20.9116, -19.389),
    ("0.01", "esc_001", -20.9168, -19.4038),
    ("Average", None, -20.9030, -19.3692),
    ("Purely economic (5.2)", "economic", -21.7259, -20.2366),
]


# `compare --cases`: the groups of Table 5.2 (each average row closes one).
TABLE_5_2_CASES = (
    "tracking_colloc; reg_100, reg_075, reg_050, reg_025; "
    "esc, esc_090, esc_070, esc_050, esc_030, esc_010, esc_001; economic"
)


def compare(file, cases, uncertainty, figure):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "table.json")
        out = subprocess.run(
            [NMPCC, "compare", file, "--cases", cases, "--uncertainty", uncertainty,
             "--json", path, "--plot", figure, "--jobs", "1", "--quiet"],
            capture_output=True,
            text=True,
        )
        if out.returncode != 0:
            sys.exit(f"nmpcc compare {file} failed:\n{out.stderr}")
        return json.load(open(path))


def table_5_2():
    c = compare("models/cstr_periodic.nmpc", TABLE_5_2_CASES, "noise", "docs/figures/table_5_2.svg")
    by_name = {r["scenario"]: r for g in c["groups"] for r in g}
    rows, group = [], []
    for case, scenario, thesis, thesis_noisy in TABLE_5_2:
        if scenario is None:
            mean = [sum(v[i] for v in group) / len(group) for i in (0, 1)]
            rows.append([case, f"{thesis}", f"{mean[0]:.4f}", f"{thesis_noisy}", f"{mean[1]:.4f}", ""])
            group = []
            continue
        r = by_name[scenario]
        v = (r["nominal"]["economic_cost_sum"], r["uncertain"]["economic_cost_sum"])
        if case != "Tracking (3.1)":
            group.append(v)
        its = f"{r['nominal']['iterations']['mean']:.1f} / {r['uncertain']['iterations']['mean']:.1f}"
        rows.append([case, f"{thesis}", f"{v[0]:.4f}", f"{thesis_noisy}", f"{v[1]:.4f}", its])
    return table(
        ["Σ_{k=0}^{9} (L_ec(x_k, u_k) − L_ss)", "thesis, nominal", "nmpcc, nominal",
         "thesis, with uncertainty", "nmpcc, with uncertainty", "iterations per step (nominal / uncertain)"],
        rows,
    )


def periodic_tracking():
    s = closed_loop("models/cstr_periodic.nmpc", "tracking")
    return table(
        ["Σ_k L_ec(x_k, u_k) - L_ss", "thesis", "nmpcc"],
        [["tracking NMPC (3.1), N = 100", "-14.0177", f"{s['economic_cost_sum']:.3f}"]],
    )


# Solve times modelled by a deterministic clock, as fractions of each
# model's sampling period (its step read as seconds): the same run on any
# machine. (file, scenario, period, label)
REALTIME_MODELS = [
    ("models/quad_tank.nmpc", "nmpc_noise", 10.0, "quad tank, state noise"),
    ("models/cstr_abcd.nmpc", "iss_noise", 0.1, "ABCD CSTR, relative state noise"),
    ("models/cstr_periodic.nmpc", "noise", 1.0, "periodic CSTR, state noise"),
]
REALTIME_MODES = [
    ("ideal (no delay)", ["--realtime", "ideal"], None),
    ("delayed, solve = 0.5 period", ["--realtime", "delayed"], 0.5),
    ("asNMPC, solve = 0.5 period", ["--realtime", "asnmpc"], 0.5),
    ("amsNMPC serial, solve = 2.5 periods", ["--realtime", "amsnmpc"], 2.5),
    ("amsNMPC parallel, solve = 2.5 periods", ["--realtime", "amsnmpc", "--variant", "parallel", "--max-background", "3"], 2.5),
    ("delayed, solve = 2.5 periods (held)", ["--realtime", "delayed"], 2.5),
]


def realtime_small():
    header = ["Σ_k x'Qx + u'Ru (tracking cost)"] + [label for *_, label in REALTIME_MODELS]
    rows = []
    for name, flags, fraction in REALTIME_MODES:
        row = [name]
        for file, scenario, period, _ in REALTIME_MODELS:
            clock = ["--clock", f"fixed:{fraction * period}"] if fraction else []
            extra = ["--bound", "0.00351,1.98"] if "quad_tank" in file else []
            s = run_json("simulate", file, "--scenario", scenario, "--quiet", *flags, *clock, *extra)
            # The periodic CSTR's control barely moves (q = 12.0009 to
            # 12.00001): its differences are in the fifth digit.
            digits = 6 if "periodic" in file else 4
            row.append(f"{s['tracking_cost_sum']:.{digits}f}")
        rows.append(row)
    return table(header, rows)


TABLES = {
    "table-3.2": steady_abcd,
    "table-4.1-entry": chen_allgower,
    "table-6.1-quad-tank": quad_tank_region,
    "table-6.3-quad-tank": quad_tank_loops,
    "table-5.2-tracking": periodic_tracking,
    "table-5.1": table_5_1,
    "table-5.2": table_5_2,
    "realtime-small": realtime_small,
}

# Tables whose runs take a minute or depend on which local optimum a
# nonconvex NLP ends at: not part of the test's --check --fast.
SLOW = {"table-5.1", "table-5.2"}

BLOCK = re.compile(r"<!-- generated: ([\w.-]+) -->\n(.*?)<!-- end generated -->", re.S)


def stamp():
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "src"], capture_output=True, text=True).stdout.strip()
    return f"{commit}{'+changes' if dirty else ''}, {datetime.date.today().isoformat()}"


def main():
    global NMPCC, CHECK
    ap = argparse.ArgumentParser()
    ap.add_argument("--nmpcc", default=NMPCC)
    ap.add_argument("--doc", default="docs/results.md")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--only")
    ap.add_argument("--fast", action="store_true", help="leave out the tables in SLOW")
    a = ap.parse_args()
    NMPCC = a.nmpcc
    CHECK = a.check
    text = open(a.doc).read()
    when = stamp()
    changed = []

    def rewrite(m):
        name, old = m.group(1), m.group(2)
        if name not in TABLES:
            sys.exit(f"{a.doc}: unknown generated table `{name}` (known: {', '.join(TABLES)})")
        if (a.only and name != a.only) or (a.fast and name in SLOW):
            return m.group(0)
        new_table = TABLES[name]()
        old_table = old.split("\n_Rerun")[0].strip()
        if old_table != new_table:
            changed.append(name)
        body = f"{new_table}\n\n_Rerun by `benches/docs_tables.py` at {when}._\n"
        if old_table == new_table and "(pending)" not in old:
            body = old  # keep the date of the run that last changed it
        return f"<!-- generated: {name} -->\n{body}<!-- end generated -->"

    new_text = BLOCK.sub(rewrite, text)
    missing = set(TABLES) - {name for name, _ in BLOCK.findall(text)}
    if missing and not a.only:
        print(f"note: not in {a.doc}: {', '.join(sorted(missing))}", file=sys.stderr)
    if a.check:
        print("changed: " + (", ".join(changed) or "none"))
        sys.exit(1 if changed else 0)
    open(a.doc, "w").write(new_text)
    print("rewrote: " + (", ".join(changed) or "nothing changed"))


if __name__ == "__main__":
    main()
