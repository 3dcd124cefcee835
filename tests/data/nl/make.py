#!/usr/bin/env python3
"""Write the small .nl files of tests/nl.rs with Pyomo (pip install pyomo).

    python3 tests/data/nl/make.py        # from the repository's root

hs071: Hock-Schittkowski 71 (objective 17.0140173) with a named Expression
(a defined variable, V segment) and a range constraint, written with
symbolic_solver_labels (comments, .row and .col files). funcs: a maximization
over every smooth function the reader knows, without labels (names x[j],
c[i]). suffixes: scaling factors, an integer variable, initial duals.
Output is deterministic for one Pyomo version (6.11 here).
"""
import os

import pyomo.environ as pyo

HERE = os.path.dirname(os.path.abspath(__file__))


def hs071():
    """HS071 with an Expression and a range constraint (tests/pyomo.rs solves
    it through nmpcc too)."""
    m = pyo.ConcreteModel()
    m.x = pyo.Var(range(1, 5), bounds=(1, 5), initialize={1: 1, 2: 5, 3: 5, 4: 1})
    m.obj = pyo.Objective(expr=m.x[1] * m.x[4] * (m.x[1] + m.x[2] + m.x[3]) + m.x[3])
    m.c1 = pyo.Constraint(expr=m.x[1] * m.x[2] * m.x[3] * m.x[4] >= 25)
    m.c2 = pyo.Constraint(expr=sum(m.x[i] ** 2 for i in range(1, 5)) == 40)
    m.e = pyo.Expression(expr=pyo.exp(m.x[1]) + m.x[2])
    m.c3 = pyo.Constraint(expr=m.e + 2 * m.x[3] <= 1000)
    m.c4 = pyo.Constraint(expr=pyo.inequality(-10, m.x[1] - m.x[2], 10))
    return m


def funcs():
    m = pyo.ConcreteModel()
    m.x = pyo.Var(range(6), bounds=(0.1, 0.9), initialize=0.5)
    m.y = pyo.Var(bounds=(1.5, 4), initialize=2)
    m.z = pyo.Var(initialize=0.3)
    x = m.x
    m.obj = pyo.Objective(
        expr=-(x[0] - 0.3) ** 2
        - (pyo.sin(x[1]) - 0.5) ** 2
        - pyo.cos(x[2]) ** 2 * 0.1
        - (pyo.tan(x[3]) - 0.2) ** 2
        - (pyo.asin(x[4]) - 0.4) ** 2
        - (pyo.acos(x[5]) - 1.0) ** 2
        - (pyo.acosh(m.y) - 1.2) ** 2
        - (pyo.asinh(m.z) - 0.1) ** 2
        - abs(m.z - 0.2) * 0.01
        + pyo.log(m.y) * 0.1,
        sense=pyo.maximize,
    )
    m.c1 = pyo.Constraint(expr=pyo.exp(x[0]) + pyo.log10(m.y) + pyo.sqrt(x[1]) <= 3)
    m.c2 = pyo.Constraint(expr=pyo.tanh(x[2]) + pyo.sinh(x[3]) + pyo.cosh(x[4]) >= 1.2)
    m.c3 = pyo.Constraint(expr=pyo.atan(x[5]) + pyo.atanh(x[0] - 0.2) / x[1] == 0.6)
    m.c4 = pyo.Constraint(expr=pyo.inequality(0.1, x[0] * x[1] - x[2] ** 1.5, 2))
    return m


def suffixes():
    """Scaling factors (an S segment), an integer variable and initial duals
    (a d segment), which the reader keeps or warns about."""
    m = pyo.ConcreteModel()
    m.x = pyo.Var(initialize=1.5, bounds=(0, 10))
    m.n = pyo.Var(within=pyo.Integers, initialize=2, bounds=(0, 5))
    m.obj = pyo.Objective(expr=(m.x - 2) ** 2 + (m.n - 3.2) ** 2)
    m.c = pyo.Constraint(expr=m.x * m.n >= 4)
    m.scaling_factor = pyo.Suffix(direction=pyo.Suffix.EXPORT)
    m.scaling_factor[m.x] = 2.0
    m.scaling_factor[m.c] = 0.5
    m.scaling_factor[m.obj] = 10.0
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT_EXPORT)
    m.dual[m.c] = 0.25
    return m


if __name__ == "__main__":
    hs071().write(os.path.join(HERE, "hs071.nl"), io_options={"symbolic_solver_labels": True})
    funcs().write(os.path.join(HERE, "funcs.nl"))
    suffixes().write(os.path.join(HERE, "suffixes.nl"))
