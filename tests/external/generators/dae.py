"""Optimal control and dynamic estimation problems of Pyomo's own examples
(pyomo.dae), discretized by Radau collocation.

Source: the repository Pyomo/pyomo, folder examples/dae/, at commit
2744a2446cc58598fb9bb53d41ad1b4bc5e86183 (each problem names its file).
Pyomo is BSD-3-Clause (Copyright 2008-2026 National Technology and Engineering
Solutions of Sandia, LLC). What is here is our own Pyomo code of the published
models (equations, data, discretizations), not their files. Where an example
used finite differences we use Radau collocation instead, as said per problem.
"""
import pyomo.environ as pyo
from pyomo.dae import ContinuousSet, DerivativeVar

from . import Problem

REPO = "Pyomo/pyomo@2744a2446cc58598fb9bb53d41ad1b4bc5e86183"
LIC = "BSD-3-Clause (Pyomo)"


def radau(m, nfe, ncp, wrt=None, reduce=None):
    d = pyo.TransformationFactory("dae.collocation")
    kw = {"nfe": nfe, "ncp": ncp, "scheme": "LAGRANGE-RADAU"}
    if wrt is not None:
        kw["wrt"] = wrt
    d.apply_to(m, **kw)
    for var, cs in reduce or []:
        d.reduce_collocation_points(m, var=var, ncp=1, contset=cs)
    return m


def optimal_control(nfe=20, ncp=3):
    """examples/dae/Optimal_Control.py with run_Optimal_Control.py's discretization."""
    m = pyo.ConcreteModel()
    m.t = ContinuousSet(bounds=(0, 1))
    m.x1 = pyo.Var(m.t, bounds=(0, 1))
    m.x2 = pyo.Var(m.t, bounds=(0, 1))
    m.u = pyo.Var(m.t, initialize=0)
    m.x1dot = DerivativeVar(m.x1)
    m.x2dot = DerivativeVar(m.x2)
    m.obj = pyo.Objective(expr=m.x2[1])
    m.x1dotcon = pyo.Constraint(m.t, rule=lambda M, t: pyo.Constraint.Skip if t == 0 else M.x1dot[t] == M.u[t])
    m.x2dotcon = pyo.Constraint(m.t, rule=lambda M, t: pyo.Constraint.Skip if t == 0
                                else M.x2dot[t] == M.x1[t] ** 2 + M.u[t] ** 2)
    m.ic1 = pyo.Constraint(expr=m.x1[0] == 1)
    m.ic2 = pyo.Constraint(expr=m.x2[0] == 0)
    return radau(m, nfe, ncp, reduce=[(m.u, m.t)])


def path_constraint(nfe=7, ncp=6):
    """examples/dae/Path_Constraint.py; run_Path_Constraint.py uses nfe=7, ncp=6."""
    m = pyo.ConcreteModel()
    m.tf = pyo.Param(initialize=1)
    m.t = ContinuousSet(bounds=(0, 1))
    m.u = pyo.Var(m.t, initialize=0)
    m.x1 = pyo.Var(m.t)
    m.x2 = pyo.Var(m.t)
    m.x3 = pyo.Var(m.t)
    m.dx1 = DerivativeVar(m.x1, wrt=m.t)
    m.dx2 = DerivativeVar(m.x2, wrt=m.t)
    m.dx3 = DerivativeVar(m.x3, wrt=m.t)
    m.obj = pyo.Objective(expr=m.x3[1])
    skip = pyo.Constraint.Skip
    m.x1dotcon = pyo.Constraint(m.t, rule=lambda m, t: skip if t == 0 else m.dx1[t] == m.x2[t])
    m.x2dotcon = pyo.Constraint(m.t, rule=lambda m, t: skip if t == 0 else m.dx2[t] == -m.x2[t] + m.u[t])
    m.x3dotcon = pyo.Constraint(m.t, rule=lambda m, t: skip if t == 0
                                else m.dx3[t] == m.x1[t] ** 2 + m.x2[t] ** 2 + 0.005 * m.u[t] ** 2)
    m.con = pyo.Constraint(m.t, rule=lambda m, t: m.x2[t] - 8 * (t - 0.5) ** 2 + 0.5 <= 0)
    m.ic1 = pyo.Constraint(expr=m.x1[0] == 0)
    m.ic2 = pyo.Constraint(expr=m.x2[0] == -1)
    m.ic3 = pyo.Constraint(expr=m.x3[0] == 0)
    return radau(m, nfe, ncp, reduce=[(m.u, m.t)])


def path_constraint_fine():
    return path_constraint(nfe=100, ncp=3)


def parameter_estimation():
    """examples/dae/Parameter_Estimation.py with data_set2.dat, nfe=8, ncp=5 as
    run_Parameter_Estimation.py."""
    meas = {1: 0.264, 2: 0.594, 3: 0.801, 5: 0.959}
    m = pyo.ConcreteModel()
    m.t = ContinuousSet(initialize=[0, 1, 2, 3, 5, 6])
    m.x1 = pyo.Var(m.t)
    m.x2 = pyo.Var(m.t)
    m.p1 = pyo.Var(bounds=(-1.5, 1.5))
    m.p2 = pyo.Var(bounds=(-1.5, 1.5))
    m.x1dot = DerivativeVar(m.x1, wrt=m.t)
    m.x2dot = DerivativeVar(m.x2)
    m.ic1 = pyo.Constraint(expr=m.x1[0] == m.p1)
    m.ic2 = pyo.Constraint(expr=m.x2[0] == m.p2)
    m.x1dotcon = pyo.Constraint(m.t, rule=lambda m, t: m.x1dot[t] == m.x2[t])
    m.x2dotcon = pyo.Constraint(m.t, rule=lambda m, t: m.x2dot[t] == 1 - 2 * m.x2[t] - m.x1[t])
    m.obj = pyo.Objective(expr=sum((m.x1[t] - v) ** 2 for t, v in meas.items()))
    return radau(m, 8, 5)


def car_mintime(nfe=15, ncp=3):
    """examples/dae/car_example.py (minimum time, free final time). The example
    uses backward differences with nfe=15; we collocate (Radau, 3 points)."""
    m = pyo.ConcreteModel()
    R, L = 0.001, 100.0
    m.tau = ContinuousSet(bounds=(0, 1))
    m.time = pyo.Var(m.tau)
    m.tf = pyo.Var()
    m.x = pyo.Var(m.tau, bounds=(0, L + 50))
    m.v = pyo.Var(m.tau, bounds=(0, None))
    m.a = pyo.Var(m.tau, bounds=(-3.0, 1.0), initialize=0)
    m.dtime = DerivativeVar(m.time)
    m.dx = DerivativeVar(m.x)
    m.dv = DerivativeVar(m.v)
    m.obj = pyo.Objective(expr=m.tf)
    skip = pyo.Constraint.Skip
    m.ode1 = pyo.Constraint(m.tau, rule=lambda m, i: skip if i == 0 else m.dx[i] == m.tf * m.v[i])
    m.ode2 = pyo.Constraint(m.tau, rule=lambda m, i: skip if i == 0 else m.dv[i] == m.tf * (m.a[i] - R * m.v[i] ** 2))
    m.ode3 = pyo.Constraint(m.tau, rule=lambda m, i: skip if i == 0 else m.dtime[i] == m.tf)
    m.initcon = pyo.ConstraintList()
    radau(m, nfe, ncp, reduce=[(m.a, m.tau)])
    m.initcon.add(m.x[0] == 0)
    m.initcon.add(m.x[1] == L)
    m.initcon.add(m.v[0] == 0)
    m.initcon.add(m.v[1] == 0)
    m.initcon.add(m.time[0] == 0)
    return m


def _kinetic_model(reactions, times):
    """The kinetic model of examples/dae/ReactionKinetics.py (create_kinetic_model):
    concentrations c[t, s] >= 0, rate constants k[r] >= 0, mass-action rates."""
    species = sorted({s for r in reactions.values() for side in r for s in side})
    m = pyo.ConcreteModel()
    m.SPECIES = pyo.Set(initialize=species)
    m.REACTIONS = pyo.Set(initialize=list(reactions))
    m.TIME = ContinuousSet(bounds=(0, max(times)), initialize=sorted(times))
    m.c = pyo.Var(m.TIME, m.SPECIES, bounds=(0, None))
    m.dcdt = DerivativeVar(m.c, wrt=m.TIME)
    m.k = pyo.Var(m.REACTIONS, bounds=(0, None))
    m.rate = pyo.Var(m.TIME, m.REACTIONS)

    def rate(m, t, r):
        rhs = m.k[r]
        for s, coef in reactions[r][0].items():
            rhs *= m.c[t, s] ** coef
        return m.rate[t, r] == rhs

    m.reaction_rate = pyo.Constraint(m.TIME, m.REACTIONS, rule=rate)

    def stoich(m, t, s):
        rhs = 0
        for r, (reac, prod) in reactions.items():
            if s in reac:
                rhs -= m.rate[t, r] * reac[s]
            if s in prod:
                rhs += m.rate[t, r] * prod[s]
        return m.dcdt[t, s] == rhs

    m.stoichiometry = pyo.Constraint(m.TIME, m.SPECIES, rule=stoich)
    return m


def reaction_temperature():
    """ReactionKinetics.py simple_optimization_model: 2A -> B -> C, choose the
    temperature T [K] to maximize c_B at t = 3600 s. Arrhenius prefactors 1.32e19
    and 1.09e13 with E/R ~ 1.7e4 K. The example uses backward differences with
    nfe=100; we collocate (Radau, nfe=50, 3 points)."""
    rx = {"AtoB": ({"A": 2.0}, {"B": 1.0}), "BtoC": ({"B": 1.0}, {"C": 1.0})}
    m = _kinetic_model(rx, [3600])
    A1, A2, Ea1, Ea2, R = 1.32e19, 1.09e13, 140000, 100000, 8.314
    m.T = pyo.Var(bounds=(0, None), initialize=330)
    m.compute_k = pyo.ConstraintList()
    m.compute_k.add(m.k["AtoB"] == A1 * pyo.exp(-Ea1 / (R * m.T)))
    m.compute_k.add(m.k["BtoC"] == A2 * pyo.exp(-Ea2 / (R * m.T)))
    m.c[0, "A"].fix(1)
    m.c[0, "B"].fix(0)
    m.c[0, "C"].fix(0)
    radau(m, 50, 3)
    m.obj = pyo.Objective(sense=pyo.maximize, expr=m.c[3600, "B"])
    return m


TRANSESTER_KEY = ("MeOH", "TG", "DG", "MG", "FAME", "Glycerol")
TRANSESTER_DATA = {  # Almagrbi et al., Hem. Ind. 68(2) 149-159 (2014), as in ReactionKinetics.py
    150: {0: (2.833, 6.84e-02, 0.00, 0.00, 0.00, 0.00),
          256: (2.807, 4.75e-02, 1.51e-02, 3.71e-03, 2.60e-02, 8.18e-04),
          613: (2.795, 3.92e-02, 1.98e-02, 5.83e-03, 3.83e-02, 1.60e-03),
          1228: (2.772, 2.95e-02, 2.83e-02, 9.78e-03, 6.07e-02, 2.30e-03),
          1433: (2.762, 2.40e-02, 3.13e-02, 1.49e-02, 7.08e-02, 4.48e-03),
          1633: (2.747, 1.74e-02, 2.02e-02, 2.16e-02, 8.57e-02, 6.23e-03),
          1933: (2.715, 1.03e-02, 9.10e-03, 2.83e-02, 1.18e-01, 6.97e-03),
          2623: (2.699, 7.49e-03, 7.87e-03, 2.34e-02, 1.34e-01, 9.83e-03),
          3028: (2.676, 3.04e-03, 6.56e-03, 1.58e-02, 1.57e-01, 1.68e-02),
          9000: (2.639, 0.00, 0.00, 0.00, 1.94e-01, 6.06e-02)},
    210: {0: (2.835, 6.78e-02, 0.00, 0.00, 0.00, 0.00),
          130: (2.806, 3.56e-02, 1.96e-02, 1.92e-02, 3.35e-02, 0.00),
          160: (2.755, 3.42e-02, 1.49e-02, 2.54e-02, 4.17e-02, 0.00),
          190: (2.735, 2.92e-02, 1.38e-02, 2.83e-02, 5.67e-02, 0.00),
          220: (2.715, 2.20e-02, 1.40e-02, 2.80e-02, 7.97e-02, 4.37e-03),
          250: (2.698, 1.70e-02, 7.89e-03, 3.12e-02, 1.05e-01, 1.24e-02),
          280: (2.675, 1.29e-02, 5.45e-03, 2.78e-02, 1.28e-01, 2.23e-02),
          340: (2.659, 7.02e-03, 5.90e-03, 1.56e-02, 1.58e-01, 3.99e-02),
          400: (2.648, 3.65e-03, 5.13e-03, 7.92e-03, 1.75e-01, 5.17e-02),
          460: (2.641, 2.66e-03, 5.04e-03, 4.64e-03, 1.79e-01, 5.61e-02),
          520: (2.637, 1.49e-03, 3.57e-03, 2.48e-03, 1.86e-01, 6.09e-02),
          580: (2.633, 3.35e-04, 4.96e-04, 1.84e-03, 1.95e-01, 6.58e-02),
          640: (2.632, 2.49e-04, 2.40e-04, 1.44e-03, 1.98e-01, 6.65e-02),
          700: (2.630, 2.31e-04, 2.90e-05, 1.28e-03, 2.00e-01, 6.69e-02),
          760: (2.630, 0.00, 0.00, 7.61e-04, 2.02e-01, 6.77e-02)},
}


def transesterification(nfe=50, ncp=3):
    """ReactionKinetics.py regression_model, first stage: rate constants of three
    reversible transesterification steps fitted to two isothermal experiments
    (the example collocates with nfe=100, ncp=3; nfe=50 here to keep the file
    small; k ~ 1e-7, t up to 9000 s)."""
    rx = {}
    for name, (a, b, c, d) in {"k_1": ("TG", "MeOH", "DG", "FAME"), "k_2": ("DG", "MeOH", "MG", "FAME"),
                               "k_3": ("MG", "MeOH", "Glycerol", "FAME")}.items():
        rx[name] = ({a: 1.0, b: 1.0}, {c: 1.0, d: 1.0})
        rx[name + "_r"] = ({c: 1.0, d: 1.0}, {a: 1.0, b: 1.0})
    top = pyo.ConcreteModel()

    def block(b, T):
        data = TRANSESTER_DATA[T]
        km = _kinetic_model(rx, list(data.keys()))
        km.error = pyo.Var(bounds=(0, None))
        km.compute_error = pyo.Constraint(expr=km.error == sum(
            ((km.c[t, TRANSESTER_KEY[i]] - x) / max(data[_t][i] for _t in data)) ** 2
            for t in data for i, x in enumerate(data[t])))
        init = {"k_1": 7.58e-7, "k_1_r": 0, "k_2": 2.20e-7, "k_2_r": 0, "k_3": 2.15e-7, "k_3_r": 0}
        for r, v in init.items():
            km.k[r] = v
        return km

    top.experiment = pyo.Block(sorted(TRANSESTER_DATA), rule=block)
    top.obj = pyo.Objective(expr=sum(b.error for b in top.experiment.values()))
    pyo.TransformationFactory("dae.collocation").apply_to(top, nfe=nfe, ncp=ncp, scheme="LAGRANGE-RADAU")
    return top


DISTILL_X0 = [0.935419416, 0.900525537, 0.862296451, 0.821699403, 0.779990796, 0.738571686, 0.698804909,
              0.661842534, 0.628507776, 0.5992527, 0.57418568, 0.553144227, 0.535784544, 0.52166551,
              0.510314951, 0.501275092, 0.494128917, 0.48544992, 0.474202481, 0.459803499, 0.441642973,
              0.419191098, 0.392055492, 0.360245926, 0.32407993, 0.284676816, 0.243209213, 0.201815683,
              0.16177269, 0.12514971, 0.092458326, 0.064583177]


def distillation(nfe=70, ncp=3):
    """examples/dae/distill_DAE.py with distill.dat and run_distill.py's objective
    (Hahn & Edgar's 32-tray binary column, reflux-ratio control tracking y1).
    The example uses backward differences with nfe=50 on t in [1, 51]; we
    collocate with Radau (nfe=70, 3 points), the control held per element."""
    Feed, x_Feed = 24.0 / 60.0, 0.5
    D = x_Feed * Feed
    vol, atray, acond, areb = 1.6, 0.25, 0.5, 1.0
    alpha, rho, u1_ref, y1_ref = 1000, 1, 2.0, 0.895814
    trays = list(range(1, 33))
    rect = set(range(2, 17))
    strip = set(range(18, 32))
    m = pyo.ConcreteModel()
    m.S_TRAYS = pyo.Set(initialize=trays)
    m.t = ContinuousSet(initialize=range(1, 52))
    m.y = pyo.Var(m.S_TRAYS, m.t)
    m.x = pyo.Var(m.S_TRAYS, m.t, initialize=lambda m, n, t: DISTILL_X0[n - 1])
    m.dx = DerivativeVar(m.x)
    m.rr = pyo.Var(m.t, initialize=3.0)
    m.L = pyo.Var(m.t, initialize=0.6)
    m.V = pyo.Var(m.t, initialize=0.8)
    m.FL = pyo.Var(m.t, initialize=1)
    m.u1 = pyo.Var(m.t, initialize=3.0, bounds=(1, 5))
    m.reflux_ratio = pyo.Constraint(m.t, rule=lambda m, t: m.rr[t] == m.u1[t])
    m.flowrate_rectification = pyo.Constraint(m.t, rule=lambda m, t: m.L[t] == m.rr[t] * D)
    m.vapor_column = pyo.Constraint(m.t, rule=lambda m, t: m.V[t] == m.L[t] + D)
    m.flowrate_stripping = pyo.Constraint(m.t, rule=lambda m, t: m.FL[t] == Feed + m.L[t])
    m.mole_frac_balance = pyo.Constraint(m.S_TRAYS, m.t, rule=lambda m, n, t:
                                         m.y[n, t] == m.x[n, t] * vol / (1 + ((vol - 1) * m.x[n, t])))

    def diffeq(m, n, t):
        if t == 1:
            return pyo.Constraint.Skip
        if n == 1:
            return m.dx[n, t] == 1 / acond * m.V[t] * (m.y[n + 1, t] - m.x[n, t])
        if n in rect:
            return m.dx[n, t] == 1 / atray * (m.L[t] * (m.x[n - 1, t] - m.x[n, t]) - m.V[t] * (m.y[n, t] - m.y[n + 1, t]))
        if n == 17:
            return m.dx[n, t] == 1 / atray * (Feed * x_Feed + m.L[t] * m.x[n - 1, t] - m.FL[t] * m.x[n, t]
                                              - m.V[t] * (m.y[n, t] - m.y[n + 1, t]))
        if n in strip:
            return m.dx[n, t] == 1 / atray * (m.FL[t] * (m.x[n - 1, t] - m.x[n, t]) - m.V[t] * (m.y[n, t] - m.y[n + 1, t]))
        return m.dx[n, t] == 1 / areb * (m.FL[t] * m.x[n - 1, t] - (Feed - D) * m.x[n, t] - m.V[t] * m.y[n, t])

    m.diffeq = pyo.Constraint(m.S_TRAYS, m.t, rule=diffeq)
    m.init_rule = pyo.Constraint(m.S_TRAYS, rule=lambda m, n: m.x[n, 1] == DISTILL_X0[n - 1])
    radau(m, nfe, ncp, reduce=[(m.u1, m.t)])
    m.OBJ = pyo.Objective(expr=alpha * sum((m.y[1, t] - y1_ref) ** 2 for t in m.t if t != 1)
                          + rho * sum((m.u1[t] - u1_ref) ** 2 for t in m.t if t != 1))
    return m


def src(path, extra=""):
    return f"{REPO} {path}" + (f"; {extra}" if extra else "")


PROBLEMS = [
    Problem("dae_optimal_control", optimal_control, src("examples/dae/Optimal_Control.py", "run_Optimal_Control.py: Radau nfe=20 ncp=3, u per element"),
            LIC, ("ocp", "bounds", "equality"), "small collocated optimal control, state bounds"),
    Problem("dae_path_constraint", path_constraint, src("examples/dae/Path_Constraint.py", "run_Path_Constraint.py: Radau nfe=7 ncp=6"),
            LIC, ("ocp", "inequality"), "path inequality x2 <= 8(t-0.5)^2 - 0.5 at every point, high-order collocation"),
    Problem("dae_path_constraint_fine", path_constraint_fine, src("examples/dae/Path_Constraint.py", "Radau nfe=100 ncp=3"),
            LIC, ("ocp", "inequality", "large"), "same on a fine mesh: long stretches of active path constraint"),
    Problem("dae_parameter_estimation", parameter_estimation, src("examples/dae/Parameter_Estimation.py", "data_set2.dat, Radau nfe=8 ncp=5"),
            LIC, ("estimation", "ocp", "equality"), "initial-condition estimation with 4 measurements"),
    Problem("dae_car_mintime", car_mintime, src("examples/dae/car_example.py", "Radau nfe=15 ncp=3 instead of backward differences"),
            LIC, ("ocp", "bounds", "free-time"), "minimum-time car: free final time multiplies the dynamics, bang-bang control"),
    Problem("dae_reaction_temperature", reaction_temperature, src("examples/dae/ReactionKinetics.py", "simple_optimization_model, Radau nfe=50 ncp=3"),
            LIC, ("ocp", "badly-scaled"), "Arrhenius prefactors 1.3e19 and 1.1e13, rates ~1e-3 /s over 3600 s"),
    Problem("dae_transesterification", transesterification, src("examples/dae/ReactionKinetics.py", "regression_model (first stage), Radau nfe=50 ncp=3 (example: 100); data of Almagrbi et al., Hem. Ind. 68(2) 2014"),
            LIC, ("estimation", "badly-scaled", "large"), "rate constants ~1e-7 fitted over 9000 s; two experiments"),
    Problem("dae_distillation", distillation, src("examples/dae/distill_DAE.py", "distill.dat and run_distill.py's objective, Radau nfe=70 ncp=3"),
            LIC, ("ocp", "equality", "large", "process"), ">= 20,000 variables: 32-tray column, tracking objective weighted 1000"),
]
