"""CUTE and Hock-Schittkowski problems, transcribed into Pyomo from the
published statements.

Where they come from: the AMPL versions of the CUTE set by R. Vanderbei and
H. Y. Benson (Princeton; the Hock-Schittkowski ones coded by E. Bobrovnikova),
as carried in the repository Pyomo/pyomo-model-libraries, folder cute/, at
commit 04a2b9991ccb4c23cff5673179551021f4d26dae (each problem names its file).
The originals are the papers each problem cites. Licences: the AMPL files carry
Princeton's notice ("Permission to use, copy, modify, and distribute this
software and its documentation for any purpose and without fee is hereby
granted", with the notice kept; the Hock-Schittkowski files carry no licence
text); pyomo-model-libraries is BSD-3-Clause. What is
here is our own Pyomo code of the published mathematics (equations, data and
starting points), not their files.

Single-variable constraints of the AMPL files (`s.t. c: lo <= x[i] <= hi`),
which AMPL's presolve turns into bounds, are written as bounds here.
"""
import math

import pyomo.environ as pyo

from . import Problem

REPO = "Pyomo/pyomo-model-libraries@04a2b9991ccb4c23cff5673179551021f4d26dae"
LIC = "AMPL model: Princeton permission notice (free use with notice); pyomo-model-libraries: BSD-3-Clause"
LIC_HS = "AMPL model: Vanderbei collection, no licence text in the file (coded by E. Bobrovnikova); pyomo-model-libraries: BSD-3-Clause"


def src(name, ref):
    return f"{REPO} cute/{name}.mod; {ref}"


def _cm():
    return pyo.ConcreteModel()


def brownbs():
    m = _cm()
    m.x = pyo.Var([1, 2], initialize=1.0)
    m.f = pyo.Objective(expr=(m.x[1] - 1e6) ** 2 + (m.x[2] - 2e-6) ** 2 + (m.x[1] * m.x[2] - 2.0) ** 2)
    return m


PALMER1_X = [-1.788963, -1.745329, -1.658063, -1.570796, -1.483530, -1.396263, -1.308997, -1.218612,
             -1.134464, -1.047198, -0.872665, -0.698132, -0.523599, -0.349066, -0.174533, 0.0,
             1.788963, 1.745329, 1.658063, 1.570796, 1.483530, 1.396263, 1.308997, 1.218612,
             1.134464, 1.047198, 0.872665, 0.698132, 0.523599, 0.349066, 0.174533]
PALMER1_Y = [78.596218, 65.77963, 43.96947, 27.038816, 14.6126, 6.2614, 1.538330, 0.0,
             1.188045, 4.6841, 16.9321, 33.6988, 52.3664, 70.1630, 83.4221, 88.3995,
             78.596218, 65.77963, 43.96947, 27.038816, 14.6126, 6.2614, 1.538330, 0.0,
             1.188045, 4.6841, 16.9321, 33.6988, 52.3664, 70.1630, 83.4221]


def palmer1():
    m = _cm()
    m.A = pyo.Var(initialize=1.0)
    m.B = pyo.Var(bounds=(1e-5, None), initialize=1.0)
    m.C = pyo.Var(bounds=(1e-5, None), initialize=1.0)
    m.D = pyo.Var(bounds=(1e-5, None), initialize=1.0)
    m.f = pyo.Objective(expr=sum(
        (y - (m.A * x ** 2 + m.B / (m.C + x ** 2 / m.D))) ** 2 for x, y in zip(PALMER1_X, PALMER1_Y)))
    return m


GROWTH = [(8, 8.0), (9, 8.4305), (10, 9.5294), (11, 10.4627), (12, 12.0), (13, 13.0205), (14, 14.5949),
          (15, 16.1078), (16, 18.0596), (18, 20.4569), (20, 24.25), (25, 32.9863)]


def growthls():
    m = _cm()
    m.u1 = pyo.Var(initialize=100.0)
    m.u2 = pyo.Var()
    m.u3 = pyo.Var()
    m.f = pyo.Objective(expr=sum(
        (m.u1 * float(n) ** (m.u2 + math.log(n) * m.u3) - g) ** 2 for n, g in GROWTH))
    return m


def genrose(n=500):
    m = _cm()
    m.I = pyo.RangeSet(1, n)
    m.x = pyo.Var(m.I, initialize=1.0 / (n + 1))
    m.f = pyo.Objective(expr=1.0 + sum(100 * (m.x[i] - m.x[i - 1] ** 2) ** 2 for i in range(2, n + 1))
                        + sum((m.x[i] - 1.0) ** 2 for i in range(2, n + 1)))
    return m


def chainwoo(ns=499):
    n = 2 * ns + 2
    m = _cm()
    m.I = pyo.RangeSet(1, n)
    start = {1: -3.0, 2: -1.0, 3: -3.0, 4: -1.0}
    m.x = pyo.Var(m.I, initialize=lambda m, i: start.get(i, -2.0))
    x = m.x
    m.f = pyo.Objective(expr=1.0 + sum(
        100 * (x[2 * i] - x[2 * i - 1] ** 2) ** 2 + (1.0 - x[2 * i - 1]) ** 2
        + 90 * (x[2 * i + 2] - x[2 * i + 1] ** 2) ** 2 + (1.0 - x[2 * i + 1]) ** 2
        + 10 * (x[2 * i] + x[2 * i + 2] - 2.0) ** 2 + (x[2 * i] - x[2 * i + 2]) ** 2 / 10
        for i in range(1, ns + 1)))
    return m


def biggsb1(n=1000):
    m = _cm()
    m.I = pyo.RangeSet(1, n)
    m.x = pyo.Var(m.I, bounds=lambda m, i: (0.0, 0.9) if i < n else (None, None))
    m.f = pyo.Objective(expr=(m.x[1] - 1) ** 2 + sum((m.x[i + 1] - m.x[i]) ** 2 for i in range(1, n))
                        + (1 - m.x[n]) ** 2)
    return m


HART6_C = [1.0, 1.2, 3.0, 3.2]
HART6_A = [[10.0, 0.05, 17.0, 3.5, 1.7, 8.0],
           [0.05, 10.0, 17.0, 0.1, 8.0, 14.0],
           [3.0, 3.5, 1.7, 10.0, 17.0, 8.0],
           [17.0, 8.0, 0.05, 10.0, 0.1, 14.0]]
HART6_P = [[0.1312, 0.1696, 0.5569, 0.0124, 0.8283, 0.5886],
           [0.2329, 0.4135, 0.8307, 0.3736, 0.1004, 0.9991],
           [0.2348, 0.1451, 0.3522, 0.2883, 0.3047, 0.6650],
           [0.4047, 0.8828, 0.8732, 0.5743, 0.1091, 0.0381]]


def hart6():
    m = _cm()
    m.J = pyo.RangeSet(1, 6)
    m.x = pyo.Var(m.J, bounds=(0.0, 1.0), initialize=0.2)
    m.f = pyo.Objective(expr=-sum(
        HART6_C[i] * pyo.exp(-sum(HART6_A[i][j - 1] * (m.x[j] - HART6_P[i][j - 1]) ** 2 for j in range(1, 7)))
        for i in range(4)))
    return m


def hs106():
    a, b, c, d, e, f, g, h = 0.0025, 0.01, 833.3325, 100, 83333.33, 1250, 1250000, 2500
    m = _cm()
    bounds = {1: (100, 10000), 2: (1000, 10000), 3: (1000, 10000)}
    start = [5000, 5000, 5000, 200, 350, 150, 225, 425]
    m.x = pyo.Var(range(1, 9), bounds=lambda m, i: bounds.get(i, (10, 1000)), initialize=lambda m, i: start[i - 1])
    x = m.x
    m.obj = pyo.Objective(expr=x[1] + x[2] + x[3])
    m.c1 = pyo.Constraint(expr=1 - a * (x[4] + x[6]) >= 0)
    m.c2 = pyo.Constraint(expr=1 - a * (x[5] + x[7] - x[4]) >= 0)
    m.c3 = pyo.Constraint(expr=1 - b * (x[8] - x[5]) >= 0)
    m.c4 = pyo.Constraint(expr=x[1] * x[6] - c * x[4] - d * x[1] + e >= 0)
    m.c5 = pyo.Constraint(expr=x[2] * x[7] - f * x[5] - x[2] * x[4] + f * x[4] >= 0)
    m.c6 = pyo.Constraint(expr=x[3] * x[8] - g - x[3] * x[5] + h * x[5] >= 0)
    return m


def hs116():
    a, b, c, d, e, f = 0.002, 1.262626, 1.231059, 0.03475, 0.975, 0.00975
    lo = [0.1, 0.1, 0.1, 1e-4, 0.1, 0.1, 0.1, 0.1, 500, 0.1, 1, 1e-4, 1e-4]
    hi = [1, 1, 1, 0.1, 0.9, 0.9, 1000, 1000, 1000, 500, 150, 150, 150]
    x0 = [0.5, 0.8, 0.9, 0.1, 0.14, 0.5, 489, 80, 650, 450, 150, 150, 150]
    m = _cm()
    m.x = pyo.Var(range(1, 14), bounds=lambda m, i: (lo[i - 1], hi[i - 1]), initialize=lambda m, i: x0[i - 1])
    x = m.x
    m.obj = pyo.Objective(expr=x[11] + x[12] + x[13])
    m.c1 = pyo.Constraint(expr=x[3] - x[2] >= 0)
    m.c2 = pyo.Constraint(expr=x[2] - x[1] >= 0)
    m.c3 = pyo.Constraint(expr=1 - a * x[7] + a * x[8] >= 0)
    m.c4 = pyo.Constraint(expr=x[11] + x[12] + x[13] >= 50)
    m.c5 = pyo.Constraint(expr=x[13] - b * x[10] + c * x[3] * x[10] >= 0)
    m.c6 = pyo.Constraint(expr=x[5] - d * x[2] - e * x[2] * x[5] + f * x[2] ** 2 >= 0)
    m.c7 = pyo.Constraint(expr=x[6] - d * x[3] - e * x[3] * x[6] + f * x[3] ** 2 >= 0)
    m.c8 = pyo.Constraint(expr=x[4] - d * x[1] - e * x[1] * x[4] + f * x[1] ** 2 >= 0)
    m.c9 = pyo.Constraint(expr=x[12] - b * x[9] + c * x[2] * x[9] >= 0)
    m.c10 = pyo.Constraint(expr=x[11] - b * x[8] + c * x[1] * x[8] >= 0)
    m.c11 = pyo.Constraint(expr=x[5] * x[7] - x[1] * x[8] - x[4] * x[7] + x[4] * x[8] >= 0)
    m.c12 = pyo.Constraint(expr=1 - a * (x[2] * x[9] + x[5] * x[8] - x[1] * x[8] - x[6] * x[9]) - x[5] - x[6] >= 0)
    m.c13 = pyo.Constraint(expr=x[2] * x[9] - x[3] * x[10] - x[6] * x[9] - 500 * x[2] + 500 * x[6] + x[2] * x[10] >= 0)
    m.c14 = pyo.Constraint(expr=x[2] - 0.9 - a * (x[2] * x[10] - x[3] * x[10]) >= 0)
    m.c15 = pyo.Constraint(expr=x[11] + x[12] + x[13] <= 250)
    return m


def hs109():
    a, b1 = 50.176, 0.25
    b, c = math.sin(b1), math.cos(b1)
    lo = [0, 0, -0.55, -0.55, 196, 196, 196, -400, -400]
    hi = [None, None, 0.55, 0.55, 252, 252, 252, 800, 800]
    m = _cm()
    m.x = pyo.Var(range(1, 10), bounds=lambda m, j: (lo[j - 1], hi[j - 1]), initialize=0.0)
    x = m.x
    sin, cos = pyo.sin, pyo.cos
    m.obj = pyo.Objective(expr=3 * x[1] + 1e-6 * x[1] ** 3 + 2 * x[2] + 0.522074e-6 * x[2] ** 3)
    m.C1 = pyo.Constraint(expr=x[4] - x[3] + 0.55 >= 0)
    m.C2 = pyo.Constraint(expr=x[3] - x[4] + 0.55 >= 0)
    m.C3 = pyo.Constraint(expr=2250000 - x[1] ** 2 - x[8] ** 2 >= 0)
    m.C4 = pyo.Constraint(expr=2250000 - x[2] ** 2 - x[9] ** 2 >= 0)
    m.C5 = pyo.Constraint(expr=x[5] * x[6] * sin(-x[3] - 0.25) + x[5] * x[7] * sin(-x[4] - 0.25)
                          + 2 * b * x[5] ** 2 - a * x[1] + 400 * a == 0)
    m.C6 = pyo.Constraint(expr=x[5] * x[6] * sin(x[3] - 0.25) + x[6] * x[7] * sin(x[3] - x[4] - 0.25)
                          + 2 * b * x[6] ** 2 - a * x[2] + 400 * a == 0)
    m.C7 = pyo.Constraint(expr=x[5] * x[7] * sin(x[4] - 0.25) + x[6] * x[7] * sin(x[4] - x[3] - 0.25)
                          + 2 * b * x[7] ** 2 + 881.779 * a == 0)
    m.C8 = pyo.Constraint(expr=a * x[8] + x[5] * x[6] * cos(-x[3] - 0.25) + x[5] * x[7] * cos(-x[4] - 0.25)
                          - 200 * a - 2 * c * x[5] ** 2 + 0.7533e-3 * a * x[5] ** 2 == 0)
    m.C9 = pyo.Constraint(expr=a * x[9] + x[5] * x[6] * cos(x[3] - 0.25) + x[6] * x[7] * cos(x[3] - x[4] - 0.25)
                          - 2 * c * x[6] ** 2 + 0.7533e-3 * a * x[6] ** 2 - 200 * a == 0)
    m.C10 = pyo.Constraint(expr=x[5] * x[7] * cos(x[4] - 0.25) + x[6] * x[7] * cos(x[4] - x[3] - 0.25)
                           - 2 * c * x[7] ** 2 + 22.938 * a + 0.7533e-3 * a * x[7] ** 2 == 0)
    return m


AVION2_VARS = [  # name, lower, upper, start
    ("SR", 10, 150, 27.452), ("LR", 0, 10, 1.5), ("PK", 0, 10, 10.0), ("EF", 0, 5, 0.0),
    ("SX", 7, 120, 19.217), ("LX", 1.5, 8, 1.5), ("SD", 2, 20, 3.5688), ("SK", 2, 30, 4.0696),
    ("ST", 30, 500, 34.315), ("SF", 20, 200, 88.025), ("LF", 0.01, 20, 5.1306), ("AM", 0, 10, 0.0),
    ("CA", -0.2, -0.001, -0.14809), ("CB", 0.1, 2, 0.7598), ("SO", 0, 1, 0.0), ("SS", 0, 2, 0.0),
    ("IMPDER", 100, 1000, 114.70), ("IMPK", 500, 5000, 500.0), ("IMPFUS", 500, 5000, 1760.5),
    ("QI", 1000, 20000, 2325.6), ("PT", 2, 30, 5.6788), ("MV", 2000, 20000, 14197.0),
    ("MC", 3000, 30000, 12589.0), ("MD", 5000, 50000, 28394.0), ("PD", 0.2, 0.8, 0.2), ("NS", 1, 5, 1.0),
    ("VS", 0, 20, 0.0), ("CR", 100, 400, 100.0), ("PM", 4, 15, 15.0), ("DV", 0, 10, 0.0),
    ("MZ", 500, 10000, 500.0), ("VN", 10, 50, 10.0), ("QV", 250, 5000, 814.90), ("QF", 750, 15000, 3140.5),
    ("IMPTRAIN", 250, 3000, 1945.0), ("IMPMOT", 10, 5000, 190.85), ("IMPNMOT", 35, 70, 35.0),
    ("IMPPET", 100, 3000, 100.0), ("IMPPIL", 200, 400, 200.0), ("IMPCAN", 120, 240, 120.0),
    ("IMPSNA", 700, 1900, 700.0), ("MS", 100, 1000, 1000.0), ("EL", 2, 20, 4.9367), ("DE", 0, 1, 0.0),
    ("DS", 0, 2, 0.0), ("IMPVOIL", 500, 5000, 5000.0), ("NM", 1, 2, 1.0), ("NP", 1, 2, 1.0), ("NG", 1, 2, 1.0),
]


def avion2():
    m = _cm()
    v = {}
    for name, lo, hi, x0 in AVION2_VARS:
        var = pyo.Var(bounds=(lo, hi), initialize=x0)
        m.add_component(name, var)
        v[name] = var
    V = type("V", (), v)
    sqrt = pyo.sqrt
    m.f = pyo.Objective(expr=
        (V.SK - 0.01 * V.PK * V.SR) ** 2
        + (V.CA - (V.SS - V.SO - V.CB * V.LF) / (V.LF ** 2)) ** 2
        + (-2 * V.AM + V.SO + V.SS + 0.01 * V.EF / V.LF) ** 2
        + (V.AM - 0.025 * V.SO * V.CB ** 2 / V.CA) ** 2
        + (V.IMPDER - 27.5 * V.SD - 1.3 * V.SD ** 2) ** 2
        + (V.IMPK - 70 * V.SK + 8.6 * V.SK ** 2) ** 2
        + (V.QI - 1000 + V.MV ** 2 / 24000) ** 2
        + (1000 * V.PT - V.MD * V.PD) ** 2
        + (V.VN + V.VS + V.QF / 790 + 2 - V.MZ / V.CR + V.DV * V.PT) ** 2
        + (V.IMPMOT - 1000 * V.PT / (V.PM + 20) - 12 * sqrt(V.PT)) ** 2
        + (V.ST - 1.25 * V.SR * V.NM) ** 2
        + (V.SR - V.MD / V.MS) ** 2
        + (V.QV - 2.4 * V.SX * sqrt(V.SX) * V.EL / sqrt(V.LX)) ** 2
        + (V.SO - 0.785 * V.DE ** 2 * V.PT) ** 2
        + (V.SS - 0.785 * V.DS ** 2 * V.PT) ** 2
        + (V.CB - 2 * (V.VN - V.CA * V.LF ** 3) / (V.LF ** 2 * (3 - V.SO * V.LF))) ** 2
        + (V.IMPVOIL - 1.15 * V.SX * (15 + 0.15 * V.SX) * (8 + (V.MC * V.LX / (50 * V.SR * V.EL)) ** 1.5)) ** 2)
    m.cons1 = pyo.Constraint(expr=V.SD - 0.13 * V.SR == 0)
    m.cons2 = pyo.Constraint(expr=V.SX - 0.7 * V.SR == 0)
    m.cons3 = pyo.Constraint(expr=V.LX - V.LR == 0)
    m.cons5 = pyo.Constraint(expr=V.SF - V.ST - 2 * V.SD - 2 * V.SX - 2 * V.SK == 0)
    m.cons11 = pyo.Constraint(expr=V.IMPFUS - 20 * V.SF == 0)
    m.cons12 = pyo.Constraint(expr=V.MD - 2 * V.MV == 0)
    m.cons15 = pyo.Constraint(expr=V.QF - V.QI - V.QV == 0)
    m.cons17 = pyo.Constraint(expr=V.IMPTRAIN - 0.137 * V.MV == 0)
    m.cons19 = pyo.Constraint(expr=V.IMPNMOT - 35 * V.NM == 0)
    m.cons20 = pyo.Constraint(expr=V.IMPPET - 0.043 * V.QI == 0)
    m.cons21 = pyo.Constraint(expr=V.IMPPIL - 200 * V.NP == 0)
    m.cons22 = pyo.Constraint(expr=V.IMPCAN - 120 * V.NG == 0)
    m.cons23 = pyo.Constraint(expr=V.IMPSNA - 300 * V.NS - 400 == 0)
    m.cons24 = pyo.Constraint(expr=V.MC - V.MV + 95 * V.NP + 70 * V.NG + 660 * V.NM + 0.5 * V.QI - 380 == 0)
    m.cons25 = pyo.Constraint(expr=V.MZ - V.IMPTRAIN + V.IMPNMOT + V.IMPPET + V.IMPPIL + V.IMPCAN + V.IMPSNA + 290 == 0)
    return m


HS117_A = [[-16, 2, 0, 1, 0], [0, -2, 0, 4, 2], [-3.5, 0, 2, 0, 0], [0, -2, 0, -4, -1], [0, -9, -2, 1, -2.8],
           [2, 0, -4, 0, 0], [-1, -1, -1, -1, -1], [-1, -2, -3, -2, -1], [1, 2, 3, 4, 5], [1, 1, 1, 1, 1]]
HS117_B = [-40, -2, -0.25, -4, -4, -1, -40, -60, 5, 1]
HS117_C = [[30, -20, -10, 32, -10], [-20, 39, -6, -31, 32], [-10, -6, 10, -6, -10],
           [32, -31, -6, 39, -20], [-10, 32, -10, -20, 30]]
HS117_D = [4, 8, 10, 6, 2]
HS117_E = [-15, -27, -36, -18, -12]


def hs117():
    m = _cm()
    m.x = pyo.Var(range(1, 16), bounds=(0, None), initialize=lambda m, i: 60.0 if i == 7 else 0.001)
    x = m.x
    m.obj = pyo.Objective(expr=sum(-HS117_B[j] * x[j + 1] for j in range(10))
                          + sum(HS117_C[k][j] * x[11 + k] * x[11 + j] for j in range(5) for k in range(5))
                          + sum(2 * HS117_D[j] * x[11 + j] ** 3 for j in range(5)))

    def con(m, j):
        j -= 1
        return (sum(2 * HS117_C[k][j] * x[11 + k] for k in range(5)) + 3 * HS117_D[j] * x[11 + j] ** 2
                + HS117_E[j] - sum(HS117_A[k][j] * x[k + 1] for k in range(10)) >= 0)

    m.constr1 = pyo.Constraint(range(1, 6), rule=con)
    return m


def hs108():
    m = _cm()
    m.x = pyo.Var(range(1, 10), initialize=1.0, bounds=lambda m, i: (0, None) if i == 9 else (None, None))
    x = m.x
    m.obj = pyo.Objective(expr=-0.5 * (x[1] * x[4] - x[2] * x[3] + x[3] * x[9] - x[5] * x[9] + x[5] * x[8] - x[6] * x[7]))
    cons = [
        1 - x[3] ** 2 - x[4] ** 2, 1 - x[5] ** 2 - x[6] ** 2, 1 - x[9] ** 2, 1 - x[1] ** 2 - (x[2] - x[9]) ** 2,
        1 - (x[1] - x[5]) ** 2 - (x[2] - x[6]) ** 2, 1 - (x[1] - x[7]) ** 2 - (x[2] - x[8]) ** 2,
        1 - (x[3] - x[7]) ** 2 - (x[4] - x[8]) ** 2, 1 - (x[3] - x[5]) ** 2 - (x[4] - x[6]) ** 2,
        1 - x[7] ** 2 - (x[8] - x[9]) ** 2, x[1] * x[4] - x[2] * x[3], x[3] * x[9], -x[5] * x[9],
        x[5] * x[8] - x[6] * x[7],
    ]
    m.c = pyo.ConstraintList()
    for e in cons:
        m.c.add(e >= 0)
    return m


HS111_C = [-6.089, -17.164, -34.054, -5.914, -24.721, -14.986, -24.100, -10.708, -26.662, -22.179]


def hs111():
    m = _cm()
    m.x = pyo.Var(range(1, 11), bounds=(-100, 100), initialize=-2.3)
    x, e = m.x, pyo.exp
    m.obj = pyo.Objective(expr=sum(e(x[j]) * (HS111_C[j - 1] + x[j] - pyo.log(sum(e(x[k]) for k in range(1, 11))))
                                   for j in range(1, 11)))
    m.cons1 = pyo.Constraint(expr=e(x[1]) + 2 * e(x[2]) + 2 * e(x[3]) + e(x[6]) + e(x[10]) == 2)
    m.cons2 = pyo.Constraint(expr=e(x[4]) + 2 * e(x[5]) + e(x[6]) + e(x[7]) == 1)
    m.cons3 = pyo.Constraint(expr=e(x[3]) + e(x[7]) + e(x[8]) + 2 * e(x[9]) + e(x[10]) == 1)
    return m


def hs099():
    a = [0, 50, 50, 75, 75, 75, 100, 100]
    t = [0, 25, 50, 100, 150, 200, 290, 380]
    b = 32
    m = _cm()
    m.x = pyo.Var(range(1, 8), bounds=(0, 1.58), initialize=0.5)
    m.q = pyo.Var(range(1, 9))
    m.s = pyo.Var(range(1, 9))
    x, q, s = m.x, m.q, m.s
    m.obj = pyo.Objective(expr=-sum(a[j] * (t[j] - t[j - 1]) * pyo.cos(x[j]) for j in range(1, 8)) ** 2)
    m.constr1 = pyo.Constraint(expr=q[8] == 1.0e5)
    m.constr2 = pyo.Constraint(expr=s[8] == 1.0e3)
    m.constr3 = pyo.Constraint(expr=q[1] == 0)
    m.constr4 = pyo.Constraint(expr=s[1] == 0)
    m.constr5 = pyo.Constraint(range(2, 9), rule=lambda m, i: q[i] == 0.5 * (t[i - 1] - t[i - 2]) ** 2 * (
        a[i - 1] * pyo.sin(x[i - 1]) - b) + (t[i - 1] - t[i - 2]) * s[i - 1] + q[i - 1])
    m.constr6 = pyo.Constraint(range(2, 9), rule=lambda m, i: s[i] == (t[i - 1] - t[i - 2]) * (
        a[i - 1] * pyo.sin(x[i - 1]) - b) + s[i - 1])
    return m


def degenlpa():
    m = _cm()
    m.x = pyo.Var(range(1, 21), bounds=(0.0, 1.0), initialize=1.0)
    x = m.x
    m.f = pyo.Objective(expr=0.01 * x[2] + 33.333 * x[3] + 100.0 * x[4] + 0.01 * x[5] + 33.343 * x[6]
                        + 100.01 * x[7] + 33.333 * x[8] + 133.33 * x[9] + 100.0 * x[10])
    rows = [
        -0.70785 + x[1] + 2 * x[2] + 2 * x[3] + 2 * x[4] + x[5] + 2 * x[6] + 2 * x[7] + x[8] + 2 * x[9] + x[10],
        0.326 * x[1] - 101 * x[2] + 200 * x[5] + 0.06 * x[6] + 0.02 * x[7],
        0.0066667 * x[1] - 1.03 * x[3] + 200 * x[6] + 0.06 * x[8] + 0.02 * x[9],
        0.00066667 * x[1] - 1.01 * x[4] + 200 * x[7] + 0.06 * x[9] + 0.02 * x[10],
        0.978 * x[2] - 201 * x[5] + 100 * x[11] + 0.03 * x[12] + 0.01 * x[13],
        0.01 * x[2] + 0.489 * x[3] - 101.03 * x[6] + 100 * x[12] + 0.03 * x[14] + 0.01 * x[15],
        0.001 * x[2] + 0.489 * x[4] - 101.03 * x[7] + 100 * x[13] + 0.03 * x[15] + 0.01 * x[16],
        0.001 * x[3] + 0.01 * x[4] - 1.04 * x[9] + 100 * x[15] + 0.03 * x[18] + 0.01 * x[19],
        0.02 * x[3] - 1.06 * x[8] + 100 * x[14] + 0.03 * x[17] + 0.01 * x[19],
        0.002 * x[4] - 1.02 * x[10] + 100 * x[16] + 0.03 * x[19] + 0.01 * x[20],
        -2.5742e-6 * x[11] + 0.00252 * x[13] - 0.61975 * x[16] + 1.03 * x[20],
        -0.00257 * x[11] + 0.25221 * x[12] - 6.2 * x[14] + 1.09 * x[17],
        0.00629 * x[11] - 0.20555 * x[12] - 4.1106 * x[13] + 101.04 * x[15] + 505.1 * x[16] - 256.72 * x[19],
        0.00841 * x[12] - 0.08406 * x[13] - 0.20667 * x[14] + 20.658 * x[16] + 1.07 * x[18] - 10.5 * x[19],
    ]
    m.cons = pyo.ConstraintList()
    for r in rows:
        m.cons.add(r == 0)
    return m


def haldmads():
    ys = [-1.0 + 0.1 * (i - 1) for i in range(1, 22)]
    m = _cm()
    m.x = pyo.Var(range(1, 6), initialize=lambda m, i: 0.5 if i == 1 else 0.0)
    m.u = pyo.Var(initialize=0.0)
    x = m.x

    def ratio(y):
        return (x[1] + y * x[2]) / (1.0 + x[3] * y + x[4] * y ** 2 + x[5] * y ** 3)

    m.f = pyo.Objective(expr=m.u)
    m.cons1 = pyo.Constraint(range(1, 22), rule=lambda m, i: ratio(ys[i - 1]) - m.u <= math.exp(ys[i - 1]))
    m.cons2 = pyo.Constraint(range(1, 22), rule=lambda m, i: -ratio(ys[i - 1]) - m.u <= -math.exp(ys[i - 1]))
    return m


CRESC50_XY = [
    (0.514, 0.176), (0.948, 0.172), (0.702, 0.226), (0.495, 0.125), (0.823, 0.152), (0.625, 0.315),
    (0.347, 0.917), (0.520, 0.401), (0.607, 0.785), (0.758, 0.582), (0.200, 0.827), (0.416, 0.464),
    (0.979, 0.126), (0.213, 0.958), (0.737, 0.409), (0.957, 0.028), (0.319, 0.757), (0.572, 0.119),
    (0.570, 0.252), (0.496, 0.237), (0.477, 0.406), (0.873, 0.427), (0.522, 0.697), (0.773, 0.245),
    (0.887, 0.037), (0.651, 0.399), (0.676, 0.733), (0.938, 0.233), (0.779, 0.431), (0.750, 0.208),
    (0.803, 0.219), (0.563, 0.716), (0.653, 0.604), (0.790, 0.079), (0.246, 0.945), (0.477, 0.800),
    (0.744, 0.381), (0.480, 0.527), (0.446, 0.705), (0.095, 0.963), (0.551, 0.740), (0.579, 0.638),
    (0.782, 0.188), (0.684, 0.293), (0.565, 0.418), (0.566, 0.488), (0.607, 0.416), (0.036, 0.977),
    (0.647, 0.350), (0.553, 0.358),
]


def cresc50():
    m = _cm()
    m.v1 = pyo.Var(initialize=-40.0)
    m.w1 = pyo.Var(initialize=5.0)
    m.d = pyo.Var(bounds=(1e-8, None), initialize=1.0)
    m.a = pyo.Var(bounds=(1.0, None), initialize=2.0)
    m.t = pyo.Var(bounds=(0.0, 6.2831852), initialize=1.5)
    m.r = pyo.Var(bounds=(0.39, None), initialize=0.75)
    v1, w1, d, a, t, r = m.v1, m.w1, m.d, m.a, m.t, m.r
    ang1 = pyo.acos(-((a * d) ** 2 - (a * d + r) ** 2 + (d + r) ** 2) / (2 * (d + r) * a * d))
    ang2 = pyo.acos(((a * d) ** 2 + (a * d + r) ** 2 - (d + r) ** 2) / (2 * (a * d + r) * a * d))
    m.f = pyo.Objective(expr=(d + r) ** 2 * ang1 - (a * d + r) ** 2 * ang2 + (d + r) * a * d * pyo.sin(ang1))
    m.cons1 = pyo.Constraint(range(1, 51), rule=lambda m, i: (v1 + a * d * pyo.cos(t) - CRESC50_XY[i - 1][0]) ** 2
                             + (w1 + a * d * pyo.sin(t) - CRESC50_XY[i - 1][1]) ** 2 - (d + r) ** 2 <= 0.0)
    m.cons2 = pyo.Constraint(range(1, 51), rule=lambda m, i: (v1 - CRESC50_XY[i - 1][0]) ** 2
                             + (w1 - CRESC50_XY[i - 1][1]) ** 2 - (a * d + r) ** 2 >= 0.0)
    return m


def catena(n=10):
    gamma, tmass, bl, fract = 9.81, 500.0, 1.0, 0.6
    length = bl * (n + 1) * fract
    mg = tmass / (n + 1) * gamma
    m = _cm()
    idx = range(0, n + 2)
    m.x = pyo.Var(idx, initialize=lambda m, i: i * length / (n + 1))
    m.y = pyo.Var(idx, initialize=lambda m, i: -i * length / (n + 1))
    m.z = pyo.Var(idx, initialize=0.0)
    m.x[0].fix(0.0)
    m.y[0].fix(0.0)
    m.z[0].fix(0.0)
    m.x[n + 1].fix(length)
    m.f = pyo.Objective(expr=mg * m.y[0] / 2 + sum(mg * m.y[i] for i in range(1, n + 1)) + mg * m.y[n + 1] / 2)
    m.cons1 = pyo.Constraint(range(1, n + 2), rule=lambda m, i: (m.x[i] - m.x[i - 1]) ** 2
                             + (m.y[i] - m.y[i - 1]) ** 2 + (m.z[i] - m.z[i - 1]) ** 2 == bl ** 2)
    return m


def hager2(n=2500):
    h = 1.0 / n
    m = _cm()
    m.x = pyo.Var(range(0, n + 1), initialize=0.0)
    m.u = pyo.Var(range(1, n + 1), initialize=0.0)
    m.x[0].fix(1.0)
    x, u = m.x, m.u
    m.f = pyo.Objective(expr=sum(h * (x[i - 1] ** 2 + x[i - 1] * x[i] + x[i] ** 2) / 6 for i in range(1, n + 1))
                        + sum(h * u[i] ** 2 / 4 for i in range(1, n + 1)))
    m.cons1 = pyo.Constraint(range(1, n + 1), rule=lambda m, i: (n - 0.25) * x[i] - (n + 0.25) * x[i - 1] - u[i] == 0)
    return m


def dtoc1l(n=500, nx=5, ny=10):
    b = {(i, j): (i - j) / (nx + ny) for i in range(1, ny + 1) for j in range(1, nx + 1)}
    m = _cm()
    m.x = pyo.Var(range(1, n), range(1, nx + 1))
    m.y = pyo.Var(range(1, n + 1), range(1, ny + 1))
    for i in range(1, ny + 1):
        m.y[1, i].fix(0.0)
    x, y = m.x, m.y
    m.f = pyo.Objective(expr=sum((x[t, i] + 0.5) ** 4 for t in range(1, n) for i in range(1, nx + 1))
                        + sum((y[t, i] + 0.25) ** 4 for t in range(1, n + 1) for i in range(1, ny + 1)))

    def bx(t, j):
        return sum(b[j, i] * x[t, i] for i in range(1, nx + 1))

    m.cons1 = pyo.Constraint(range(1, n), rule=lambda m, t: 0.5 * y[t, 1] + 0.25 * y[t, 2] - y[t + 1, 1] + bx(t, 1) == 0)
    m.cons2 = pyo.Constraint(range(1, n), range(2, ny), rule=lambda m, t, j: -y[t + 1, j] + 0.5 * y[t, j]
                             - 0.25 * y[t, j - 1] + 0.25 * y[t, j + 1] + bx(t, j) == 0)
    m.cons3 = pyo.Constraint(range(1, n), rule=lambda m, t: 0.5 * y[t, ny] - 0.25 * y[t, ny - 1] - y[t + 1, ny]
                             + bx(t, ny) == 0)
    return m


def clnlbeam(ni=500):
    alpha, h = 350.0, 1.0 / ni
    m = _cm()
    idx = range(0, ni + 1)
    m.t = pyo.Var(idx, bounds=(-1.0, 1.0), initialize=lambda m, i: 0.05 * math.cos(i * h))
    m.x = pyo.Var(idx, bounds=(-0.05, 0.05), initialize=lambda m, i: 0.05 * math.cos(i * h))
    m.u = pyo.Var(idx)
    for v in (m.x[0], m.x[ni], m.t[0], m.t[ni]):
        v.fix(0.0)
    t, x, u = m.t, m.x, m.u
    m.f = pyo.Objective(expr=sum(0.5 * h * (u[i + 1] ** 2 + u[i] ** 2) + 0.5 * alpha * h * (pyo.cos(t[i + 1]) + pyo.cos(t[i]))
                                 for i in range(ni)))
    m.cons1 = pyo.Constraint(range(ni), rule=lambda m, i: x[i + 1] - x[i] - 0.5 * h * (pyo.sin(t[i + 1]) + pyo.sin(t[i])) == 0)
    m.cons2 = pyo.Constraint(range(ni), rule=lambda m, i: t[i + 1] - t[i] - 0.5 * h * u[i + 1] - 0.5 * h * u[i] == 0)
    return m


def chemrcta(n=1000):
    pem, peh, d, b, beta, gamma = 1.0, 5.0, 0.135, 0.5, 2.0, 25.0
    h = 1.0 / (n - 1)
    cu1, cui1, cui = -h * pem, 1 / (h ** 2 * pem) + 1 / h, -1 / h - 2 / (h ** 2 * pem)
    ct1, cti1, cti = -h * peh, 1 / (h ** 2 * peh) + 1 / h, -beta - 1 / h - 2 / (h ** 2 * peh)
    m = _cm()
    m.t = pyo.Var(range(1, n + 1), bounds=(1e-7, None), initialize=1.0)
    m.u = pyo.Var(range(1, n + 1), bounds=(0.0, None), initialize=1.0)
    t, u = m.t, m.u
    m.f = pyo.Objective(expr=0.0 * u[1])
    m.cons1 = pyo.Constraint(expr=cu1 * u[2] - u[1] + h * pem == 0)
    m.cons2 = pyo.Constraint(expr=ct1 * t[2] - t[1] + h * peh == 0)
    m.cons3 = pyo.Constraint(range(2, n), rule=lambda m, i: -d * u[i] * pyo.exp(gamma - gamma / t[i]) + cui1 * u[i - 1]
                             + cui * u[i] + u[i + 1] / (h ** 2 * pem) == 0)
    m.cons4 = pyo.Constraint(range(2, n), rule=lambda m, i: b * d * u[i] * pyo.exp(gamma - gamma / t[i]) + cti1 * t[i - 1]
                             + cti * t[i] + t[i + 1] / (h ** 2 * peh) == 0)
    m.cons5 = pyo.Constraint(expr=u[n] - u[n - 1] == 0)
    m.cons6 = pyo.Constraint(expr=t[n] - t[n - 1] == 0)
    return m


FCCU_NAMES = ["Feed", "Effluent", "MF_ohd", "HCN", "LCO", "HCO", "MF_btms", "Decant", "Dec_recy", "Off_gas",
              "DC4_feed", "DC3_feed", "DC4_btms", "Lean_oil", "Propane", "Butane", "C8spl_fd", "LCN", "MCN"]
FCCU_W = [0.2, 1, 1, 0.33333333, 0.33333333, 0.33333333, 1, 1, 1, 1, 1, 1, 1, 1, 0.33333333, 0.33333333, 1,
          0.33333333, 0.33333333]
FCCU_M = [31, 36, 20, 3, 5, 3.5, 4.2, 0.9, 3.9, 2.2, 22.8, 6.8, 19, 8.5, 2.2, 2.5, 10.8, 6.5, 6.5]


def fccu():
    m = _cm()
    m.s = pyo.Var(FCCU_NAMES, initialize=1.0)
    s = m.s
    m.f = pyo.Objective(expr=sum((s[n] - FCCU_M[k]) ** 2 / FCCU_W[k] for k, n in enumerate(FCCU_NAMES)))
    bal = [
        s["Feed"] + s["Dec_recy"] - s["Effluent"],
        s["Effluent"] - s["MF_ohd"] - s["HCN"] - s["LCO"] - s["HCO"] - s["MF_btms"],
        s["MF_btms"] - s["Decant"] - s["Dec_recy"],
        s["MF_ohd"] + s["Lean_oil"] - s["Off_gas"] - s["DC4_feed"],
        s["DC4_feed"] - s["DC3_feed"] - s["DC4_btms"],
        s["DC4_btms"] - s["Lean_oil"] - s["C8spl_fd"],
        s["DC3_feed"] - s["Propane"] - s["Butane"],
        s["C8spl_fd"] - s["LCN"] - s["MCN"],
    ]
    m.balance = pyo.ConstraintList()
    for e in bal:
        m.balance.add(e == 0)
    return m


def byrdsphr():
    m = _cm()
    x0 = [5.0, 0.0001, -0.0001]
    m.x = pyo.Var([1, 2, 3], initialize=lambda m, i: x0[i - 1])
    x = m.x
    m.f = pyo.Objective(expr=-x[1] - x[2] - x[3])
    m.cons1 = pyo.Constraint(expr=-9.0 + x[1] ** 2 + x[2] ** 2 + x[3] ** 2 == 0)
    m.cons2 = pyo.Constraint(expr=-9.0 + (x[1] - 1.0) ** 2 + x[2] ** 2 + x[3] ** 2 == 0)
    return m


def synthes1():
    m = _cm()
    m.x1 = pyo.Var(bounds=(0.0, 2.0))
    m.x2 = pyo.Var(bounds=(0.0, 2.0))
    m.x3 = pyo.Var(bounds=(0.0, 1.0))
    m.y1 = pyo.Var(bounds=(0.0, 1.0))
    m.y2 = pyo.Var(bounds=(0.0, 1.0))
    m.y3 = pyo.Var(bounds=(0.0, 1.0))
    log = pyo.log
    m.obj = pyo.Objective(expr=-18.0 * log(m.x2 + 1.0) - 19.2 * log(m.x1 - m.x2 + 1.0) + 5.0 * m.y1 + 6.0 * m.y2
                          + 8.0 * m.y3 + 10.0 * m.x1 - 7.0 * m.x3 + 10.0)
    m.n1 = pyo.Constraint(expr=0.8 * log(m.x2 + 1.0) + 0.96 * log(m.x1 - m.x2 + 1.0) - 0.8 * m.x3 >= 0)
    m.n2 = pyo.Constraint(expr=log(m.x2 + 1.0) + 1.2 * log(m.x1 - m.x2 + 1.0) - m.x3 - 2.0 * m.y3 + 2.0 >= 0)
    m.l3 = pyo.Constraint(expr=m.x2 - m.x1 <= 0)
    m.l4 = pyo.Constraint(expr=m.x2 - 2.0 * m.y1 <= 0)
    m.l5 = pyo.Constraint(expr=-m.x2 + m.x1 - 2.0 * m.y2 <= 0)
    m.l6 = pyo.Constraint(expr=m.y1 + m.y2 - 1.0 <= 0)
    return m


MGH = "More, Garbow, Hillstrom, ACM TOMS 7(1) 1981"
HS = "Hock & Schittkowski, LNEMS 187, 1981"
PROBLEMS = [
    Problem("cute_brownbs", brownbs, src("brownbs", MGH + ", problem 4 (Brown badly scaled)"), LIC,
            ("unconstrained", "badly-scaled"), "x* = (1e6, 2e-6): variables 12 orders apart", 0.0),
    Problem("cute_palmer1", palmer1, src("palmer1", "M. Palmer (Edinburgh), SIF by N. Gould 1990"), LIC,
            ("bounds", "estimation", "badly-scaled"), "least-squares fit whose parameters differ by orders of magnitude"),
    Problem("cute_growthls", growthls, src("growthls", "CUTE GROWTHLS, SIF by N. Gould 1991"), LIC,
            ("unconstrained", "estimation"), "exponential fit, curved valley from a poor start"),
    Problem("cute_genrose", genrose, src("genrose", "S. Nash, SIAM J. Numer. Anal. 21, 1984, problem 5"), LIC,
            ("unconstrained",), "generalized Rosenbrock, n = 500", 1.0),
    Problem("cute_chainwoo", chainwoo, src("chainwoo", "Conn, Gould, Toint, Math. Comp. 50, 1988, problem 8"), LIC,
            ("unconstrained",), "chained Wood, n = 1000, nonconvex", 1.0),
    Problem("cute_biggsb1", biggsb1, src("biggsb1", "Bartholomew-Biggs & Hernandez 1992"), LIC,
            ("bounds",), "bound-constrained QP, n = 1000, many active bounds", 0.015),
    Problem("cute_hart6", hart6, src("hart6", "Dixon & Szego (eds.), Towards Global Optimization, 1975"), LIC,
            ("bounds",), "nonconvex, exponentials, bounds", -3.32288689),
    Problem("hs106", hs106, src("hs106", HS + ", problem 106 (heat exchanger design)"), LIC_HS,
            ("inequality", "badly-scaled", "process"), "heat exchanger design: x from 10 to 10^4, coefficients from 2.5e-3 to 1.25e6",
            7049.330923),
    Problem("hs116", hs116, src("hs116", HS + ", problem 116 (3-stage membrane separation)"), LIC_HS,
            ("inequality", "badly-scaled", "process"), "membrane separation: bounds from 1e-4 to 1000, 15 nonlinear inequalities",
            97.588409),
    Problem("hs109", hs109, src("hs109", HS + ", problem 109 (electrical network)"), LIC_HS,
            ("equality", "inequality", "badly-scaled"), "trigonometric equalities, x up to 1e3 with 1e-6 cubic terms",
            5362.06928),
    Problem("cute_avion2", avion2, src("avion2", "CUTE AVION2 (aircraft design, Dassault), SIF"), LIC,
            ("equality", "bounds", "badly-scaled"), "49 variables between 1e-3 and 5e4, objective ~1e8", 94680129.6),
    Problem("hs117", hs117, src("hs117", HS + ", problem 117 (dual of Colville 2)"), LIC_HS,
            ("inequality",), "cubic objective, nonnegativity, 5 nonlinear inequalities", 32.34867897),
    Problem("hs108", hs108, src("hs108", HS + ", problem 108 (largest hexagon)"), LIC_HS,
            ("inequality", "degenerate"), "nonconvex quadratic inequalities; x9 = 0 at the solution with several active products",
            -0.8660254038),
    Problem("hs111", hs111, src("hs111", HS + ", problem 111 (chemical equilibrium)"), LIC_HS,
            ("equality", "bounds"), "exp/log objective, wide bounds", -47.76109026),
    Problem("hs099", hs099, src("hs099", HS + ", problem 99"), LIC_HS,
            ("equality", "badly-scaled"), "rocket-like recursion; q reaches 1e5, objective -8.3e8", -831079892.0),
    Problem("cute_degenlpa", degenlpa, src("degenlpa", "Kotiah & Steinberg, CACM 20, 1977"), LIC,
            ("equality", "bounds", "degenerate"), "degenerate LP (cycling example): coefficients from 2.6e-6 to 505"),
    Problem("cute_haldmads", haldmads, src("haldmads", "Hald & Madsen, Math. Prog. 20, 1981"), LIC,
            ("inequality",), "minimax rational fit written with 42 inequalities"),
    Problem("cute_cresc50", cresc50, src("cresc50", "CUTE CRESC50 (crescent covering 50 points)"), LIC,
            ("inequality", "hard"), "acos in the objective, 100 nonconvex inequalities, start far away"),
    Problem("cute_catena", catena, src("catena", "K. Veselic 1987, SIF by Ph. Toint 1993"), LIC,
            ("equality",), "hanging chain: linear objective, quadratic equalities"),
    Problem("cute_hager2", hager2, src("hager2", "W. W. Hager, SIAM J. Numer. Anal. 27(4), 1990, problem P2"), LIC,
            ("equality", "ocp", "large"), "discretized optimal control (n = 2500 steps, CUTE default 5000), 5000 variables"),
    Problem("cute_dtoc1l", dtoc1l, src("dtoc1l", "CUTE DTOC1L, discrete-time optimal control"), LIC,
            ("equality", "ocp", "large"), "discrete-time optimal control, 500 steps (CUTE default 1000), 7500 variables"),
    Problem("cute_clnlbeam", clnlbeam, src("clnlbeam", "Maurer & Mittelmann, OCAM 12, 1991"), LIC,
            ("equality", "bounds", "ocp"), "nonlinear beam, state bounds active on an arc"),
    Problem("cute_chemrcta", chemrcta, src("chemrcta", "J. J. More, 'A collection of nonlinear model problems', 1989, eqs 8.6-8.9"),
            LIC, ("equality", "square", "large", "process"), "tubular reactor (square system, exp(25 - 25/t)), 1000 grid points (CUTE default 2500)", 0.0),
    Problem("cute_fccu", fccu, src("fccu", "W. J. Korchinski (Profimatics), FCC unit data reconciliation, 1993"), LIC,
            ("equality", "estimation", "process"), "data reconciliation on a fluid catalytic cracker's mass balances", 11.149),
    Problem("cute_byrdsphr", byrdsphr, src("byrdsphr", "R. Byrd, private communication 1992"), LIC,
            ("equality",), "two spheres: nonconvex equalities from a near-singular start", -4.6833),
    Problem("cute_synthes1", synthes1, src("synthes1", "Duran & Grossmann, Math. Prog. 36, 1986, test 1 (relaxed)"), LIC,
            ("inequality", "process"), "process synthesis, continuous relaxation, log terms"),
]
