#!/usr/bin/env python3
"""Rebuild every NLP of the external corpus as an AMPL .nl file (with .row/.col).

The models are our own Pyomo transcriptions of problems published elsewhere
(CUTE/Hock-Schittkowski in Vanderbei's AMPL collection, Pyomo's own examples,
process models from the literature); each generator in generators/ names its
source and licence next to the model. Nothing here is copied code.

    pip install pyomo                 # tested with Pyomo 6.11
    python3 tests/external/generate.py [--only PATTERN] [--list] [--out DIR]

Each problem is written by Pyomo's NL writer with
io_options={'symbolic_solver_labels': True} and otherwise Pyomo's defaults (so
named Expressions, as IDAES uses, become defined variables: V segments), as a
Pyomo user's file would be. Output is deterministic: same Pyomo version (and,
for idaes_*, IDAES version), same bytes. The idaes_* problems need
`pip install idaes-pse` (2.13); without it they are skipped and the files
already in nl/ stay.
Also writes nl/manifest.json: for each problem its size (from the .nl header),
source, licence and tags.
"""
import argparse
import fnmatch
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from generators import cute, dae, process, perf  # noqa: E402

MODULES = [cute, dae, process, perf]


def all_problems():
    out = []
    for mod in MODULES:
        out.extend(mod.PROBLEMS)
    names = [p.name for p in out]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit(f"duplicate problem names: {sorted(dup)}")
    return out


def nl_header(path):
    """n, m, nonzeros of the Jacobian, objective gradient nonzeros, from the .nl header."""
    with open(path) as f:
        lines = [f.readline() for _ in range(10)]
    n, m = (int(v) for v in lines[1].split()[:2])
    eq = int(lines[1].split()[4]) if len(lines[1].split()) > 4 else None
    nzj, nzg = (int(v) for v in lines[7].split()[:2])
    nlc = int(lines[2].split()[0])
    return {"n": n, "m": m, "equalities": eq, "nonlinear_constraints": nlc, "jac_nnz": nzj, "grad_nnz": nzg}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", help="fnmatch pattern of problem names (e.g. 'dae_*')")
    ap.add_argument("--list", action="store_true", help="list the problems and exit")
    ap.add_argument("--out", default=os.path.join(HERE, "nl"))
    a = ap.parse_args()
    problems = all_problems()
    if a.list:
        for p in problems:
            print(f"{p.name:28s} {','.join(p.tags):40s} {p.source}")
        return
    os.makedirs(a.out, exist_ok=True)
    manifest_path = os.path.join(a.out, "manifest.json")
    manifest = {}
    if os.path.exists(manifest_path):
        with open(manifest_path) as f:
            manifest = json.load(f)
    import pyomo
    import pyomo.environ as pyo  # noqa: F401

    for p in problems:
        if a.only and not fnmatch.fnmatch(p.name, a.only):
            continue
        t0 = time.perf_counter()
        model = p.build()
        path = os.path.join(a.out, p.name + ".nl")
        model.write(
            path,
            format="nl",
            io_options={"symbolic_solver_labels": True, **p.io_options},
        )
        info = nl_header(path)
        info.update(
            {
                "source": p.source,
                "licence": p.licence,
                "tags": list(p.tags),
                "why": p.why,
                "known_optimum": p.optimum,
                "pyomo": pyomo.version.version,
            }
        )
        manifest[p.name] = info
        print(f"{p.name:28s} n={info['n']:6d} m={info['m']:6d} nnz={info['jac_nnz']:7d}  {time.perf_counter() - t0:5.1f}s")
    manifest = {k: manifest[k] for k in sorted(manifest)}
    with open(manifest_path, "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
