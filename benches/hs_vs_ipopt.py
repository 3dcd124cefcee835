#!/usr/bin/env python3
"""Iterations and time of nmpcc vs IPOPT (through CasADi) on the static NLPs of
models/nlp/.

Each problem is rebuilt in CasADi from nmpcc's own flat form
(`nmpcc compile FILE --emit dae`), so both solvers see the identical NLP, and
solved from the same starting point with tolerance 1e-8. Times are the solves
alone (nmpcc: `solve_seconds`; IPOPT: the wall time of the CasADi solver call, as
benches/ipopt_nl.py measures it), without compiling either problem.

    pip install casadi
    cargo build --release
    python3 benches/hs_vs_ipopt.py [--nmpcc target/release/nmpcc] [--markdown]
"""
import argparse
import glob
import json
import re
import subprocess
import sys
import time

import casadi as ca

FUNCS = {f: getattr(ca, f) for f in ["exp", "log", "log10", "sqrt", "sin", "cos", "tan", "tanh", "sinh", "cosh", "atan"]}


class Indexed(dict):
    """x[1] and x[1,2] lookups for names with indices."""


def parse_value(s):
    s = s.strip()
    return {"inf": ca.inf, "-inf": -ca.inf}.get(s, None) if s in ("inf", "-inf") else float(s)


def split_name(name):
    m = re.match(r"^([A-Za-z_][A-Za-z0-9_.]*)(\[(.*)\])?$", name)
    base, idx = m.group(1), m.group(3)
    if idx is None:
        return base, None
    parts = tuple(int(p) if p.lstrip("-").isdigit() else p for p in idx.split(","))
    return base, parts[0] if len(parts) == 1 else parts


def build(dae):
    # `compile --emit dae` prints the flat model in the language: one
    # declaration a line (`param`, `var`, `constraint NAME:`, `minimize`),
    # flat names quoted ('x[1]'); without the quotes they are Python indexing.
    sections = {"parameters": [], "variables": [], "constraints": []}
    objective = None
    for line in dae.splitlines():
        line = line.replace("'", "")
        if not line.strip() or line.startswith("#") or line.startswith("model "):
            continue
        if line.startswith("minimize ") or line.startswith("maximize "):
            sense, rest = line.split(" ", 1)
            objective = (sense, rest.split("=", 1)[1].strip())
        elif line.startswith("param "):
            sections["parameters"].append(line[len("param "):])
        elif line.startswith("var "):
            sections["variables"].append(line[len("var "):])
        elif line.startswith("constraint "):
            sections["constraints"].append(line[len("constraint "):])
    env = dict(FUNCS)
    for line in sections.get("parameters", []):
        name, value = line.split(" = ")
        base, idx = split_name(name)
        v = parse_value(value)
        if idx is None:
            env[base] = v
        else:
            env.setdefault(base, Indexed())[idx] = v
    xs, lbx, ubx, x0 = [], [], [], []
    for line in sections.get("variables", []):
        m = re.match(r"^(\S+)(?: in \[(\S+), (\S+)\])?(?: soft(?: \S+)?)?(?: init (\S+))?", line)
        name = m.group(1)
        sym = ca.SX.sym(name)
        base, idx = split_name(name)
        if idx is None:
            env[base] = sym
        else:
            env.setdefault(base, Indexed())[idx] = sym
        xs.append(sym)
        lbx.append(parse_value(m.group(2)) if m.group(2) else -ca.inf)
        ubx.append(parse_value(m.group(3)) if m.group(3) else ca.inf)
        x0.append(float(m.group(4)) if m.group(4) else 0.0)

    def ev(expr):
        return eval(expr.replace("^", "**"), {"__builtins__": {}}, env)

    g, lbg, ubg = [], [], []
    for line in sections.get("constraints", []):
        body = line.split(": ", 1)[1]
        body = re.sub(r" soft( \S+)?$", "", body)
        m = re.match(r"^(\S+) <= (.*) <= (\S+)$", body)
        if m:
            g.append(ev(m.group(2)))
            lbg.append(parse_value(m.group(1)))
            ubg.append(parse_value(m.group(3)))
            continue
        for op in [" >= ", " <= ", " = "]:
            if op in body:
                e, v = body.rsplit(op, 1)
                g.append(ev(e))
                v = parse_value(v)
                lbg.append(v if op != " <= " else -ca.inf)
                ubg.append(v if op != " >= " else ca.inf)
                break
    sense, fexpr = objective
    f = ev(fexpr)
    if sense == "maximize":
        f = -f
    return ca.vertcat(*xs), f, (ca.vertcat(*g) if g else ca.SX(0, 1)), x0, lbx, ubx, lbg, ubg


def ipopt(path, nmpcc):
    dae = subprocess.run([nmpcc, "compile", path, "--emit", "dae"], capture_output=True, text=True, check=True).stdout
    x, f, g, x0, lbx, ubx, lbg, ubg = build(dae)
    solver = ca.nlpsol("s", "ipopt", {"x": x, "f": f, "g": g}, {"ipopt.print_level": 0, "print_time": 0, "ipopt.tol": 1e-8})
    t0 = time.perf_counter()
    r = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    seconds = time.perf_counter() - t0
    st = solver.stats()
    return st["return_status"], st["iter_count"], float(r["f"]), seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nmpcc", default="target/release/nmpcc")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    rows = []
    for path in sorted(glob.glob("models/nlp/*.nmpc")):
        out = subprocess.run([a.nmpcc, "solve", path, "--json"], capture_output=True, text=True)
        try:
            n = json.loads(out.stdout)
        except json.JSONDecodeError:
            print(f"{path}: nmpcc gave no JSON: {out.stderr.strip()}", file=sys.stderr)
            continue
        ist, iit, iobj, itime = ipopt(path, a.nmpcc)
        rows.append((path.split("/")[-1][:-5], n["status"], n["iterations"], n["objective"], n["solve_seconds"], ist, iit, iobj, itime))
    if a.markdown:
        print("| problem | nmpcc status | nmpcc iter | IPOPT status | IPOPT iter | nmpcc objective | IPOPT objective | nmpcc ms | IPOPT ms |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        if a.markdown:
            print(f"| {r[0]} | {r[1]} | {r[2]} | {r[5]} | {r[6]} | {r[3]:.10g} | {r[7]:.10g} | {1e3 * r[4]:.3f} | {1e3 * r[8]:.3f} |")
        else:
            print(f"{r[0]:<20} {r[1]:<18} {r[2]:>4}  {r[5]:<22} {r[6]:>4}  {r[3]:>16.10g} {r[7]:>16.10g}  {1e3 * r[4]:8.3f} {1e3 * r[8]:8.3f}")
    same = sum(1 for r in rows if abs(r[3] - r[7]) <= 1e-6 * max(1, abs(r[7])))
    it_n = sum(r[2] for r in rows)
    it_i = sum(r[6] for r in rows)
    t_n = sum(r[4] for r in rows)
    t_i = sum(r[8] for r in rows)
    fewer = sum(1 for r in rows if r[2] < r[6])
    more = sum(1 for r in rows if r[2] > r[6])
    print(f"\n{len(rows)} problems; same objective (1e-6): {same}; iterations nmpcc {it_n} vs IPOPT {it_i} "
          f"(fewer on {fewer}, more on {more}); total solve time nmpcc {1e3 * t_n:.1f} ms vs IPOPT {1e3 * t_i:.1f} ms "
          f"(ratio {t_i / max(t_n, 1e-12):.1f}x)")


if __name__ == "__main__":
    main()
