"""Process models in real units: the Williams-Otto reactor, the van de Vusse
CSTR with its energy balance in kJ (do-mpc's example, steady state and the
collocated NMPC problem), and an IDAES flash.

Each model says where it was published. Our own Pyomo code of the published
equations and data; no code of the sources is copied.
"""
import pyomo.environ as pyo
from pyomo.dae import ContinuousSet, DerivativeVar

from . import Problem


# --- Williams-Otto reactor -------------------------------------------------
# T. J. Williams and R. E. Otto, "A generalized chemical processing model for
# the investigation of computer control", AIEE Trans. 79, 1960; the reactor-only
# statement of A. Marchetti, B. Chachuat, D. Bonvin, "Modifier-adaptation
# methodology for real-time optimization", Ind. Eng. Chem. Res. 48, 2009
# (A + B -> C, B + C -> P + E, C + P -> G; mass fractions; F_A = 1.8275 kg/s,
# W = 2105 kg; decisions F_B in [3, 6] kg/s and T_R in [70, 100] degC).
def williams_otto():
    FA, W = 1.8275, 2105.0
    m = pyo.ConcreteModel()
    m.FB = pyo.Var(bounds=(3.0, 6.0), initialize=4.0, doc="feed of B [kg/s]")
    m.TR = pyo.Var(bounds=(70.0, 100.0), initialize=80.0, doc="reactor temperature [degC]")
    start = {"A": 0.1, "B": 0.4, "C": 0.02, "E": 0.3, "G": 0.05, "P": 0.1}
    m.X = pyo.Var(sorted(start), bounds=(0.0, 1.0), initialize=start, doc="mass fractions")
    T = m.TR + 273.15
    k1 = 1.6599e6 * pyo.exp(-6666.7 / T)
    k2 = 7.2117e8 * pyo.exp(-8333.3 / T)
    k3 = 2.6745e12 * pyo.exp(-11111.0 / T)
    X = m.X
    F = FA + m.FB
    r1 = k1 * X["A"] * X["B"]
    r2 = k2 * X["B"] * X["C"]
    r3 = k3 * X["C"] * X["P"]
    m.bal_A = pyo.Constraint(expr=FA - F * X["A"] - W * r1 == 0)
    m.bal_B = pyo.Constraint(expr=m.FB - F * X["B"] - W * r1 - W * r2 == 0)
    m.bal_C = pyo.Constraint(expr=-F * X["C"] + 2 * W * r1 - 2 * W * r2 - W * r3 == 0)
    m.bal_E = pyo.Constraint(expr=-F * X["E"] + 2 * W * r2 == 0)
    m.bal_G = pyo.Constraint(expr=-F * X["G"] + 1.5 * W * r3 == 0)
    m.bal_P = pyo.Constraint(expr=-F * X["P"] + W * r2 - 0.5 * W * r3 == 0)
    m.profit = pyo.Objective(sense=pyo.maximize,
                             expr=1143.38 * X["P"] * F + 25.92 * X["E"] * F - 76.23 * FA - 114.34 * m.FB)
    return m


# --- van de Vusse CSTR, do-mpc's parameters ---------------------------------
# do-mpc (github do-mpc/do-mpc @ 90e0d7ada888a4cc75ea3769214de5105764c640,
# LGPL-3.0), examples/CSTR/template_model.py lines 44-62 (parameters), 84-92
# (rates and right-hand sides); template_mpc.py lines 44-51 (N = 20,
# t_step = 0.005 h, Radau with 2 points), 65-67 (objective), 73-94 (bounds, soft
# T_R <= 140 with penalty 1e2); main.py lines 59-62 (initial state). The model
# is Klatt & Engell (1998) / Chen et al. (1995). alpha = beta = 1 (nominal).
VDV = dict(K0_ab=1.287e12, K0_bc=1.287e12, K0_ad=9.043e9, E_A_ab=9758.3, E_A_bc=9758.3, E_A_ad=8560.0,
           H_R_ab=4.2, H_R_bc=-11.0, H_R_ad=-41.85, Rou=0.9342, Cp=3.01, Cp_k=2.0, A_R=0.215, V_R=10.01,
           m_k=5.0, T_in=130.0, K_w=4032.0, C_A0=(5.7 + 4.5) / 2.0)


def _vdv_rhs(Ca, Cb, TR, TK, F, Q):
    p = VDV
    K1 = p["K0_ab"] * pyo.exp(-p["E_A_ab"] / (TR + 273.15))
    K2 = p["K0_bc"] * pyo.exp(-p["E_A_bc"] / (TR + 273.15))
    K3 = p["K0_ad"] * pyo.exp(-p["E_A_ad"] / (TR + 273.15))
    dCa = F * (p["C_A0"] - Ca) - K1 * Ca - K3 * Ca ** 2
    dCb = -F * Cb + K1 * Ca - K2 * Cb
    dTR = ((K1 * Ca * p["H_R_ab"] + K2 * Cb * p["H_R_bc"] + K3 * Ca ** 2 * p["H_R_ad"]) / (-p["Rou"] * p["Cp"])
           + F * (p["T_in"] - TR) + (p["K_w"] * p["A_R"] * (TK - TR)) / (p["Rou"] * p["Cp"] * p["V_R"]))
    dTK = (Q + p["K_w"] * p["A_R"] * (TR - TK)) / (p["m_k"] * p["Cp_k"])
    return dCa, dCb, dTR, dTK


def vdv_steady():
    """Steady state of highest C_b (the van de Vusse benchmark's classic
    question) with do-mpc's bounds; Q_dot in kJ/h."""
    m = pyo.ConcreteModel()
    m.Ca = pyo.Var(bounds=(0.1, 2.0), initialize=0.8)
    m.Cb = pyo.Var(bounds=(0.1, 2.0), initialize=0.5)
    m.TR = pyo.Var(bounds=(50.0, 140.0), initialize=134.14)
    m.TK = pyo.Var(bounds=(50.0, 140.0), initialize=130.0)
    m.F = pyo.Var(bounds=(5.0, 100.0), initialize=18.83)
    m.Q = pyo.Var(bounds=(-8500.0, 0.0), initialize=-4495.7)
    r = _vdv_rhs(m.Ca, m.Cb, m.TR, m.TK, m.F, m.Q)
    m.ss = pyo.Constraint([1, 2, 3, 4], rule=lambda m, i: r[i - 1] == 0)
    m.obj = pyo.Objective(expr=-m.Cb)
    return m


def dompc_cstr_ocp(nfe=20, ncp=2, h=0.005):
    """do-mpc's CSTR NMPC problem, first open-loop NLP from main.py's x0, without
    the input-change penalty (set_rterm) and with the nominal parameters; variables
    unscaled (do-mpc divides T by 100, Q_dot by 2000, F by 100 inside its NLP)."""
    m = pyo.ConcreteModel()
    m.t = ContinuousSet(bounds=(0, nfe * h))
    m.Ca = pyo.Var(m.t, bounds=(0.1, 2.0), initialize=0.8)
    m.Cb = pyo.Var(m.t, bounds=(0.1, 2.0), initialize=0.5)
    m.TR = pyo.Var(m.t, bounds=(50.0, None), initialize=134.14)
    m.TK = pyo.Var(m.t, bounds=(50.0, 140.0), initialize=130.0)
    m.F = pyo.Var(m.t, bounds=(5.0, 100.0), initialize=18.83)
    m.Q = pyo.Var(m.t, bounds=(-8500.0, 0.0), initialize=-4495.7)
    m.dCa = DerivativeVar(m.Ca)
    m.dCb = DerivativeVar(m.Cb)
    m.dTR = DerivativeVar(m.TR)
    m.dTK = DerivativeVar(m.TK)

    def ode(m, t, i):
        if t == 0:
            return pyo.Constraint.Skip
        r = _vdv_rhs(m.Ca[t], m.Cb[t], m.TR[t], m.TK[t], m.F[t], m.Q[t])
        return [m.dCa, m.dCb, m.dTR, m.dTK][i - 1][t] == r[i - 1]

    m.ode = pyo.Constraint(m.t, [1, 2, 3, 4], rule=ode)
    x0 = {"Ca": 0.8, "Cb": 0.5, "TR": 134.14, "TK": 130.0}
    m.ic = pyo.Constraint(list(x0), rule=lambda m, n: getattr(m, n)[0] == x0[n])
    d = pyo.TransformationFactory("dae.collocation")
    d.apply_to(m, nfe=nfe, ncp=ncp, scheme="LAGRANGE-RADAU")
    d.reduce_collocation_points(m, var=m.F, ncp=1, contset=m.t)
    d.reduce_collocation_points(m, var=m.Q, ncp=1, contset=m.t)
    fe = sorted(m.t.get_finite_elements())  # element boundaries t_0 .. t_N
    m.eps = pyo.Var(fe[1:], bounds=(0, None), initialize=0.0)
    m.soft_TR = pyo.Constraint(fe[1:], rule=lambda m, t: m.TR[t] - 140.0 <= m.eps[t])
    m.obj = pyo.Objective(expr=sum((m.Cb[t] - 0.6) ** 2 for t in fe[:-1]) + (m.Cb[fe[-1]] - 0.6) ** 2
                          + 1e2 * sum(m.eps[t] for t in fe[1:]))
    return m


# --- IDAES flash ----------------------------------------------------------
# IDAES-PSE (github IDAES/idaes-pse, BSD-3-Clause; pip package idaes-pse 2.13):
# the Flash unit model with the benzene-toluene ideal property package of
# idaes/models/properties/modular_properties/examples/BT_ideal.py (SI units:
# Pa, K, mol/s, J/mol). Uninitialized: IDAES's default values are the start.
# min heat duty [kW] such that at least 70% of the benzene leaves as vapour.
def idaes_flash():
    from idaes.core import FlowsheetBlock
    from idaes.models.properties.modular_properties.base.generic_property import GenericParameterBlock
    from idaes.models.properties.modular_properties.examples.BT_ideal import configuration
    from idaes.models.unit_models import Flash

    m = pyo.ConcreteModel()
    m.fs = FlowsheetBlock(dynamic=False)
    m.fs.props = GenericParameterBlock(**configuration)
    m.fs.flash = Flash(property_package=m.fs.props)
    f = m.fs.flash
    f.inlet.flow_mol.fix(1)
    f.inlet.temperature.fix(368)
    f.inlet.pressure.fix(101325)
    f.inlet.mole_frac_comp[0, "benzene"].fix(0.5)
    f.inlet.mole_frac_comp[0, "toluene"].fix(0.5)
    f.deltaP.fix(0)
    m.recovery = pyo.Constraint(expr=f.vap_outlet.flow_mol[0] * f.vap_outlet.mole_frac_comp[0, "benzene"] >= 0.35)
    m.obj = pyo.Objective(expr=f.heat_duty[0] / 1000)
    return m


def _have_idaes():
    try:
        import idaes  # noqa: F401
        return True
    except ImportError:
        return False


DOMPC = "do-mpc/do-mpc@90e0d7ada888a4cc75ea3769214de5105764c640 examples/CSTR/template_model.py, template_mpc.py, main.py"
PROBLEMS = [
    Problem("williams_otto", williams_otto,
            "Williams & Otto, AIEE Trans. 79, 1960; reactor statement of Marchetti, Chachuat, Bonvin, Ind. Eng. Chem. Res. 48, 2009",
            "published model (equations and data from the papers)", ("equality", "bounds", "badly-scaled", "process"),
            "Arrhenius prefactors 1.7e6 to 2.7e12 inside exp(-E/T), T in degC, mass fractions ~1e-2"),
    Problem("vdv_cstr_steady", vdv_steady, DOMPC + " (parameters; steady state)",
            "LGPL-3.0 source; published model (Klatt & Engell 1998, Chen et al. 1995) transcribed",
            ("equality", "bounds", "badly-scaled", "process"), "Q_dot in kJ/h (~ -4500) next to concentrations ~1 mol/l, k0 = 1.3e12"),
    Problem("dompc_cstr_ocp", dompc_cstr_ocp, DOMPC + " (N = 20, t_step = 0.005 h, Radau 2 points)",
            "LGPL-3.0 source; published model (Klatt & Engell 1998) transcribed",
            ("ocp", "bounds", "badly-scaled", "process"), "do-mpc's NMPC problem unscaled: Q_dot in [-8500, 0] kJ/h, stiff exp(-9758/T)"),
]
if _have_idaes():
    PROBLEMS.append(Problem("idaes_flash", idaes_flash,
                            "IDAES/idaes-pse 2.13 (pip idaes-pse): Flash unit, modular_properties/examples/BT_ideal.py",
                            "BSD-3-Clause (IDAES)", ("equality", "inequality", "badly-scaled", "process"),
                            "flowsheet-style model in SI units (Pa, J/mol), smooth VLE, uninitialized; "
                            "IDAES's Expressions are 25 defined variables (V segments)"))
    PROBLEMS.append(Problem("idaes_flash_inlined", idaes_flash,
                            "the same as idaes_flash, written with export_defined_variables=False",
                            "BSD-3-Clause (IDAES)", ("equality", "inequality", "badly-scaled", "process"),
                            "idaes_flash with its defined variables inlined: the same NLP without V segments",
                            io_options={"export_defined_variables": False}))
