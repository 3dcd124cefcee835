"""Pyomo's performance examples and MPEC examples.

Source: the repository Pyomo/pyomo at commit
2744a2446cc58598fb9bb53d41ad1b4bc5e86183 (BSD-3-Clause): examples/performance/jump/
(the JuMP paper's benchmarks, Lubin & Dunning 2015) and examples/mpec/. Our own
Pyomo code of the published models; no file is copied.
"""
import pyomo.environ as pyo

from . import Problem

REPO = "Pyomo/pyomo@2744a2446cc58598fb9bb53d41ad1b4bc5e86183"
LIC = "BSD-3-Clause (Pyomo)"


def lqcp(n=70):
    """examples/performance/jump/lqcp.py (n = m = 1000 there; 70 here): boundary
    control of the heat equation, Crank-Nicolson, a convex QP with bounds."""
    dx = 1.0 / n
    T = 1.58
    dt = T / n
    h2 = dx ** 2
    a = 0.001
    m = pyo.ConcreteModel()
    m.ns = pyo.RangeSet(0, n)
    m.y = pyo.Var(m.ns, m.ns, bounds=(0.0, 1.0))
    m.u = pyo.Var(m.ns, bounds=(-1.0, 1.0))

    def yt(j):
        return 0.5 * (1 - (j * dx) * (j * dx))

    y, u = m.y, m.u
    m.obj = pyo.Objective(expr=0.25 * dx * ((y[n, 0] - yt(0)) ** 2 + 2 * sum((y[n, j] - yt(j)) ** 2 for j in range(1, n))
                                            + (y[n, n] - yt(n)) ** 2)
                          + 0.25 * a * dt * (2 * sum(u[i] ** 2 for i in range(1, n)) + u[n] ** 2))
    m.pde = pyo.Constraint(pyo.RangeSet(0, n - 1), pyo.RangeSet(1, n - 1), rule=lambda m, i, j:
                           (y[i + 1, j] - y[i, j]) / dt == 0.5 * (y[i, j - 1] - 2 * y[i, j] + y[i, j + 1] + y[i + 1, j - 1]
                                                                 - 2 * y[i + 1, j] + y[i + 1, j + 1]) / h2)
    m.ic = pyo.Constraint(m.ns, rule=lambda m, j: y[0, j] == 0)
    m.bc1 = pyo.Constraint(pyo.RangeSet(1, n), rule=lambda m, i: y[i, 2] - 4 * y[i, 1] + 3 * y[i, 0] == 0)
    m.bc2 = pyo.Constraint(pyo.RangeSet(1, n), rule=lambda m, i: y[i, n - 2] - 4 * y[i, n - 1] + 3 * y[i, n]
                           == (2 * dx) * (u[i] - y[i, n]))
    return m


def _mpec_to_nlp(m):
    pyo.TransformationFactory("mpec.simple_nonlinear").apply_to(m)
    return m


def bard1():
    """examples/mpec/bard1.py (Bard's bilevel problem as an MPEC), complementarity
    written as Pyomo's mpec.simple_nonlinear does (products <= 0): no constraint
    qualification holds at the solution."""
    from pyomo.mpec import Complementarity, complements
    m = pyo.ConcreteModel()
    m.x = pyo.Var(within=pyo.NonNegativeReals)
    m.y = pyo.Var(within=pyo.NonNegativeReals)
    m.l = pyo.Var([1, 2, 3])
    m.f = pyo.Objective(expr=(m.x - 5) ** 2 + (2 * m.y + 1) ** 2)
    m.KKT = pyo.Constraint(expr=2 * (m.y - 1) - 1.5 * m.x + m.l[1] - m.l[2] * 0.5 + m.l[3] == 0)
    m.lin_1 = Complementarity(expr=complements(0 <= 3 * m.x - m.y - 3, m.l[1] >= 0))
    m.lin_2 = Complementarity(expr=complements(0 <= -m.x + 0.5 * m.y + 4, m.l[2] >= 0))
    m.lin_3 = Complementarity(expr=complements(0 <= -m.x - m.y + 7, m.l[3] >= 0))
    return _mpec_to_nlp(m)


def mpec_df():
    """examples/mpec/df.py, through mpec.simple_nonlinear."""
    from pyomo.mpec import Complementarity, complements
    m = pyo.ConcreteModel()
    m.x = pyo.Var(bounds=(-1, 2))
    m.y = pyo.Var()
    m.o = pyo.Objective(expr=(m.x - 1 - m.y) ** 2)
    m.c1 = pyo.Constraint(expr=m.x ** 2 <= 2)
    m.c2 = pyo.Constraint(expr=(m.x - 1) ** 2 + (m.y - 1) ** 2 <= 3)
    m.c3 = Complementarity(expr=complements(m.y - m.x ** 2 + 1 >= 0, m.y >= 0))
    return _mpec_to_nlp(m)


PROBLEMS = [
    Problem("jump_lqcp", lqcp, f"{REPO} examples/performance/jump/lqcp.py (n = m = 70 instead of 1000)", LIC,
            ("equality", "bounds", "large", "ocp"), "PDE boundary control, convex QP, ~5,000 variables"),
    Problem("mpec_bard1", bard1, f"{REPO} examples/mpec/bard1.py, mpec.simple_nonlinear", LIC,
            ("inequality", "degenerate"), "complementarity as products: MFCQ fails at every feasible point", 17.0),
    Problem("mpec_df", mpec_df, f"{REPO} examples/mpec/df.py, mpec.simple_nonlinear", LIC,
            ("inequality", "degenerate"), "complementarity as products, nonconvex"),
]
