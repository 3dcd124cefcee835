#!/usr/bin/env python3
"""do-mpc's CSTR closed loop next to nmpcc's `dompc` scenario.

Builds do-mpc's CSTR example (examples/CSTR of github.com/do-mpc/do-mpc,
LGPL-3.0; equations and settings as models/external/dompc_cstr.nmpc
transcribes them, line by line) with do-mpc itself, nominal (alpha = beta =
1, no robust scenarios), runs its 50 steps and writes do-mpc's states and
inputs per step; with --nmpcc CSV (from `nmpcc simulate
models/external/dompc_cstr.nmpc --scenario dompc --csv CSV`) it prints the
largest differences of the two runs, step by step and overall, as JSON.

Needs `pip install do-mpc` (not part of the test suite).

    python3 benches/dompc_cstr.py --out dompc.csv --nmpcc nmpcc.csv --plot both.svg
"""

import argparse
import csv
import json
import sys

import numpy as np

STATES = ["C_a", "C_b", "T_R", "T_K"]
INPUTS = ["F", "Q_dot"]


def model():
    import do_mpc
    from casadi import exp

    m = do_mpc.model.Model("continuous")
    k0_ab, k0_bc, k0_ad = 1.287e12, 1.287e12, 9.043e9
    ea_ab, ea_bc, ea_ad = 9758.3, 9758.3, 8560.0
    h_ab, h_bc, h_ad = 4.2, -11.0, -41.85
    rho, cp, cp_k, area, vol, m_k = 0.9342, 3.01, 2.0, 0.215, 10.01, 5.0
    t_in, k_w, c_a0 = 130.0, 4032.0, (5.7 + 4.5) / 2.0
    c_a = m.set_variable("_x", "C_a")
    c_b = m.set_variable("_x", "C_b")
    t_r = m.set_variable("_x", "T_R")
    t_k = m.set_variable("_x", "T_K")
    f = m.set_variable("_u", "F")
    q = m.set_variable("_u", "Q_dot")
    alpha = m.set_variable("_p", "alpha")
    beta = m.set_variable("_p", "beta")
    k1 = beta * k0_ab * exp(-ea_ab / (t_r + 273.15))
    k2 = k0_bc * exp(-ea_bc / (t_r + 273.15))
    k3 = k0_ad * exp(-alpha * ea_ad / (t_r + 273.15))
    m.set_rhs("C_a", f * (c_a0 - c_a) - k1 * c_a - k3 * c_a**2)
    m.set_rhs("C_b", -f * c_b + k1 * c_a - k2 * c_b)
    heat = (k1 * c_a * h_ab + k2 * c_b * h_bc + k3 * c_a**2 * h_ad) / (-rho * cp)
    m.set_rhs("T_R", heat + f * (t_in - t_r) + k_w * area * (t_k - t_r) / (rho * cp * vol))
    m.set_rhs("T_K", (q + k_w * area * (t_r - t_k)) / (m_k * cp_k))
    m.setup()
    return m


def controller(m):
    import do_mpc

    mpc = do_mpc.controller.MPC(m)
    mpc.settings.n_horizon = 20
    mpc.settings.n_robust = 0
    mpc.settings.t_step = 0.005
    mpc.settings.state_discretization = "collocation"
    mpc.settings.collocation_type = "radau"
    mpc.settings.collocation_deg = 2
    mpc.settings.collocation_ni = 1
    mpc.settings.supress_ipopt_output()
    mpc.scaling["_x", "T_R"] = 100
    mpc.scaling["_x", "T_K"] = 100
    mpc.scaling["_u", "Q_dot"] = 2000
    mpc.scaling["_u", "F"] = 100
    cost = (m.x["C_b"] - 0.6) ** 2
    mpc.set_objective(mterm=cost, lterm=cost)
    mpc.set_rterm(F=0.1, Q_dot=1e-3)
    for name, lo, hi in [("C_a", 0.1, 2), ("C_b", 0.1, 2), ("T_R", 50, None), ("T_K", 50, 140)]:
        mpc.bounds["lower", "_x", name] = lo
        if hi is not None:
            mpc.bounds["upper", "_x", name] = hi
    mpc.bounds["lower", "_u", "F"] = 5
    mpc.bounds["upper", "_u", "F"] = 100
    mpc.bounds["lower", "_u", "Q_dot"] = -8500
    mpc.bounds["upper", "_u", "Q_dot"] = 0.0
    mpc.set_nl_cons("T_R", m.x["T_R"], ub=140, soft_constraint=True, penalty_term_cons=1e2)
    mpc.set_uncertainty_values(alpha=np.array([1.0]), beta=np.array([1.0]))
    mpc.setup()
    return mpc


def simulator(m):
    import do_mpc

    sim = do_mpc.simulator.Simulator(m)
    sim.set_param(integration_tool="cvodes", abstol=1e-10, reltol=1e-10, t_step=0.005)
    p = sim.get_p_template()
    p["alpha"] = 1
    p["beta"] = 1
    sim.set_p_fun(lambda t: p)
    sim.setup()
    return sim


def run(steps):
    m = model()
    mpc, sim = controller(m), simulator(m)
    x0 = np.array([0.8, 0.5, 134.14, 130.0]).reshape(-1, 1)
    mpc.x0 = x0
    sim.x0 = x0
    mpc.set_initial_guess()
    rows = []
    x = x0
    for k in range(steps):
        u = mpc.make_step(x)
        rows.append([k] + [float(v) for v in x.ravel()] + [float(v) for v in u.ravel()])
        x = sim.make_step(u)
    return rows


def compare(ours, theirs):
    """Per variable: the largest absolute difference, its step, and the
    range do-mpc's run covers (for scale)."""
    with open(ours) as f:
        mine = list(csv.DictReader(f))
    out = {}
    for i, name in enumerate(STATES + INPUTS):
        values = [r[1 + i] for r in theirs]
        diffs = [abs(float(row[name]) - r[1 + i]) for row, r in zip(mine, theirs)]
        worst = max(range(len(diffs)), key=diffs.__getitem__)
        out[name] = {
            "largest_difference": diffs[worst],
            "step": theirs[worst][0],
            "range": max(values) - min(values),
        }
    return out


def plot(ours, theirs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(ours) as f:
        mine = list(csv.DictReader(f))
    units = {"C_a": "mol/l", "C_b": "mol/l", "T_R": "degC", "T_K": "degC", "F": "1/h", "Q_dot": "kJ/h"}
    fig, axes = plt.subplots(len(units), 1, sharex=True, figsize=(7, 11))
    t = [0.005 * r[0] for r in theirs]
    for i, (ax, name) in enumerate(zip(axes, STATES + INPUTS)):
        held = name in INPUTS
        draw = ax.step if held else ax.plot
        kw = {"where": "post"} if held else {}
        draw(t, [r[1 + i] for r in theirs], label="do-mpc", lw=2.5, alpha=0.5, **kw)
        draw(t, [float(r[name]) for r in mine[: len(t)]], "k--", label="nmpcc", lw=1, **kw)
        ax.set_ylabel(f"{name} [{units[name]}]")
    axes[0].legend()
    axes[-1].set_xlabel("time [h]")
    fig.suptitle("do-mpc's CSTR with set_rterm: do-mpc and nmpcc")
    fig.tight_layout()
    fig.savefig(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=50)
    ap.add_argument("--out", help="do-mpc's run as CSV")
    ap.add_argument("--nmpcc", help="nmpcc's CSV of the same run, to compare")
    ap.add_argument("--plot", help="both runs drawn (SVG or PNG; needs --nmpcc)")
    a = ap.parse_args()
    theirs = run(a.steps)
    if a.out:
        with open(a.out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["step"] + STATES + INPUTS)
            w.writerows(theirs)
    if a.nmpcc:
        json.dump(compare(a.nmpcc, theirs), sys.stdout, indent=1)
        print()
        if a.plot:
            plot(a.nmpcc, theirs, a.plot)


if __name__ == "__main__":
    main()
