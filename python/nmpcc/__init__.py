"""nmpcc from Python: load a ``.nmpc`` model, solve its scenarios' NLPs, run
their closed loops, or drive its controller from a loop of your own.

>>> import nmpcc
>>> model = nmpcc.load("models/cstr_periodic.nmpc")
>>> run = model.simulate("tracking")
>>> run.records[["time", "cA", "cB", "q"]]

Every call goes through the same library as the ``nmpcc`` command line, so
``run.summary`` is the dict ``nmpcc simulate`` prints and ``run.records`` the
table its ``--csv`` writes, number for number.

The GIL is released while nmpcc compiles, solves and simulates. A ``Model``
may be shared between threads; a ``Controller``, ``Plant`` or ``Nlp`` holds
the state of one loop and is used by one thread at a time (a second thread
gets a ``RuntimeError`` while the first is inside a call).
"""

from __future__ import annotations

import io
import json
import math
import re
from typing import Any, Callable, Mapping, Optional, Sequence

import numpy as np
import pandas as pd

from . import _native
from .errors import ModelError, NmpccError

__all__ = [
    "load",
    "Model",
    "Solution",
    "SteadyState",
    "Simulation",
    "Controller",
    "Plant",
    "Nlp",
    "ModelError",
    "NmpccError",
]

__version__ = _native.__version__

# pandas reads the shortest round-trip decimals nmpcc writes back to the same
# doubles by default from pandas 3 on; before, only when asked.
_EXACT_FLOATS = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}


def load(path: str, params: Optional[Mapping[str, float]] = None) -> "Model":
    """Compile the model file at ``path``, with parameter values ``params``
    (``{"NT": 20, "alpha[A]": 2.1}``, as ``--param``). A model with errors
    raises :class:`ModelError`, which carries every diagnostic with its
    file, line and column."""
    pairs = [(str(k), float(v)) for k, v in (params or {}).items()]
    return Model(_native.Model(str(path), pairs))


def _nmpc_text(value: Any) -> str:
    """A Python value as ``.nmpc`` text for a scenario setting: numbers as
    numbers, strings as written (``"qih(rho_x = 1)"``, ``"steady(economic)"``),
    dicts as ``{key = value, ...}``, lists as ``[a, b, ...]``."""
    if isinstance(value, bool):
        raise TypeError("a scenario setting is a number, a word, a {...} or a [...], not a bool")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(float(value)):
            raise ValueError(f"a scenario setting must be finite, not {value}")
        return repr(float(value))
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k} = {_nmpc_text(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_nmpc_text(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} as a scenario setting")


def _pairs(settings: Optional[Mapping[str, Any]]) -> list:
    return [(str(k), _nmpc_text(v)) for k, v in (settings or {}).items()]


def _options(options: Optional[Mapping[str, Any]]) -> list:
    """Solver options by IPOPT's names, as ``--option NAME=VALUE``."""
    out = []
    for k, v in (options or {}).items():
        out.append((str(k), v if isinstance(v, str) else _nmpc_text(v)))
    return out


def _bound(bound: Optional[Sequence[float]]):
    if bound is None:
        return None
    m, q = bound
    return (float(m), float(q))


def _vector(values: Any, names: Sequence[str], what: str) -> list:
    """A vector in model order from an array or a dict by name."""
    if isinstance(values, Mapping):
        missing = [n for n in names if n not in values]
        extra = [k for k in values if k not in names]
        if missing or extra:
            raise ValueError(
                f"{what}: missing {missing}, unknown {extra}; the names are {list(names)}"
            )
        return [float(values[n]) for n in names]
    return [float(v) for v in np.asarray(values, dtype=float).ravel()]


class Model:
    """A compiled model. ``summary`` names its variables by kind, parameters
    and scenarios; the methods are the command line's commands."""

    def __init__(self, native: "_native.Model"):
        self._native = native
        self.summary = json.loads(native.summary_json())

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<nmpcc.Model {s['name']}: {len(s['states'])} states, {len(s['controls'])} controls, "
            f"scenarios {[sc['name'] for sc in s['scenarios']]}>"
        )

    name = property(lambda self: self.summary["name"])
    states = property(lambda self: list(self.summary["states"]))
    algebraics = property(lambda self: list(self.summary["algebraics"]))
    controls = property(lambda self: list(self.summary["controls"]))
    disturbances = property(lambda self: list(self.summary["disturbances"]))
    parameters = property(lambda self: dict(self.summary["parameters"]))
    scenarios = property(lambda self: [s["name"] for s in self.summary["scenarios"]])
    warnings = property(lambda self: list(self._native.warnings))

    def steady(
        self,
        objective: Optional[str] = None,
        fix: Optional[Mapping[str, float]] = None,
        options: Optional[Mapping[str, Any]] = None,
    ) -> "SteadyState":
        """``nmpcc steady``: the optimum of cost ``objective`` at steady state
        with the values ``fix`` held, or without a cost the equilibrium at
        them."""
        fixed = [(str(k), float(v)) for k, v in (fix or {}).items()]
        text = self._native.steady_json(objective, fixed, _options(options))
        return SteadyState(json.loads(text))

    def terminal(
        self,
        scenario: str,
        samples: Optional[int] = None,
        seed: Optional[int] = None,
        bound: Optional[Sequence[float]] = None,
        overrides: Optional[Mapping[str, Any]] = None,
    ) -> dict:
        """``nmpcc terminal --json``: the scenario's QIH terminal region (the
        LQR, the fitted bound ``|phi| <= M |x|^q``, c_f, c_u, the radius), from
        ``samples`` one-step simulations, or from a given ``bound=(M, q)``."""
        text = self._native.terminal_json(
            scenario, samples, seed, _bound(bound), _pairs(overrides)
        )
        return json.loads(text)

    def solve(
        self,
        scenario: str,
        start: Optional["Solution"] = None,
        options: Optional[Mapping[str, Any]] = None,
        overrides: Optional[Mapping[str, Any]] = None,
        samples: Optional[int] = None,
        bound: Optional[Sequence[float]] = None,
    ) -> "Solution":
        """``nmpcc solve --scenario``: the scenario's first NLP (from its
        initial state). ``start``: a solution of the same NLP to start from
        (primal and dual values, the barrier at 1e-6, as ``solve --start``)."""
        warm = None
        if start is not None:
            warm = (list(start.x), list(start.lam), list(start.z_lower), list(start.z_upper))
        text, (x, lam, zl, zu) = self._native.solve(
            scenario, warm, _options(options), _pairs(overrides), samples, _bound(bound)
        )
        return Solution(json.loads(text), x, lam, zl, zu)

    def simulate(
        self,
        scenario: str,
        steps: Optional[int] = None,
        noise_seed: Optional[int] = None,
        overrides: Optional[Mapping[str, Any]] = None,
        options: Optional[Mapping[str, Any]] = None,
        progress: Optional[Callable[[int, int], Any]] = None,
        samples: Optional[int] = None,
        bound: Optional[Sequence[float]] = None,
    ) -> "Simulation":
        """``nmpcc simulate --scenario``: the closed loop. ``overrides`` are
        scenario settings (``{"horizon": 20, "setpoint": "steady(economic)"}``)
        checked as if written in the file; ``options`` solver options by
        IPOPT's names; ``progress(step, steps)`` is called after each step.
        Ctrl-C (KeyboardInterrupt), or an exception ``progress`` raises, ends
        the run after the step in progress and is raised."""
        summary, run, csv = self._native.simulate(
            scenario,
            steps,
            noise_seed,
            _options(options),
            _pairs(overrides),
            progress,
            samples,
            _bound(bound),
        )
        return Simulation(json.loads(summary), json.loads(run), csv)

    def controller(
        self,
        scenario: str,
        options: Optional[Mapping[str, Any]] = None,
        overrides: Optional[Mapping[str, Any]] = None,
        samples: Optional[int] = None,
        bound: Optional[Sequence[float]] = None,
    ) -> "Controller":
        """The scenario's NMPC for a loop of your own: ``u = ctrl.step(x)``.
        Warm starts, fallbacks, plan checks and scheduled setpoints are kept
        inside, as in ``simulate``."""
        native = self._native.controller(
            scenario, _options(options), _pairs(overrides), samples, _bound(bound)
        )
        return Controller(native, self.states, self.controls)

    def plant(self, scenario: str, overrides: Optional[Mapping[str, Any]] = None) -> "Plant":
        """The scenario's plant (its integrator, ``plant_params``, disturbances
        in time): ``x = plant.step(x, u)``."""
        native = self._native.plant(scenario, _pairs(overrides))
        return Plant(native, self.states, self.controls, self.disturbances)

    def nlp(
        self,
        scenario: str,
        overrides: Optional[Mapping[str, Any]] = None,
        samples: Optional[int] = None,
        bound: Optional[Sequence[float]] = None,
    ) -> "Nlp":
        """The scenario's first collocated NLP, for another solver: sizes,
        bounds, its ``.nl`` text, and callbacks with exact derivatives."""
        return Nlp(self._native.nlp(scenario, _pairs(overrides), samples, _bound(bound)))


class SteadyState:
    """A steady state: ``status``, ``objective``, ``iterations``, ``values``
    (every variable by name) and ``units``; ``json`` is ``steady --json``."""

    def __init__(self, data: dict):
        self.json = data
        self.status = data["status"]
        self.objective = data["objective"]
        self.iterations = data["iterations"]
        self.values = dict(data["values"])
        self.units = dict(data["units"])

    @property
    def success(self) -> bool:
        return self.status in ("optimal", "acceptable")

    def __getitem__(self, name: str) -> float:
        return self.values[name]

    def __repr__(self) -> str:
        return f"<nmpcc.SteadyState {self.status}, objective {self.objective}>"


class Solution:
    """A solved NLP: ``status``, ``objective``, ``iterations``; the predicted
    trajectory by name (``states``, ``controls``: NumPy arrays, states at the
    element ends from t = 0, controls per element) and as a DataFrame;
    ``x``, ``lam``, ``z_lower``, ``z_upper`` the NLP's primal and dual values;
    ``json`` is ``solve --scenario --json``."""

    def __init__(self, data: dict, x, lam, z_lower, z_upper):
        self.json = data
        self.status = data["status"]
        self.message = data.get("message")
        self.objective = data["objective"]
        self.iterations = data["iterations"]
        self.seconds = data["solve_seconds"]
        trajectory = data["trajectory"]
        self.time = np.asarray(trajectory["time"], dtype=float)
        self.states = {k: np.asarray(v, dtype=float) for k, v in trajectory["states"].items()}
        self.controls = {k: np.asarray(v, dtype=float) for k, v in trajectory["controls"].items()}
        self.x = np.asarray(x, dtype=float)
        self.lam = np.asarray(lam, dtype=float)
        self.z_lower = np.asarray(z_lower, dtype=float)
        self.z_upper = np.asarray(z_upper, dtype=float)

    @property
    def success(self) -> bool:
        return self.status in ("optimal", "acceptable")

    @property
    def variables(self) -> dict:
        """States and controls by name."""
        return {**self.states, **self.controls}

    @property
    def trajectory(self) -> pd.DataFrame:
        """One row per element end: time, the states, and the controls of
        the element that starts there (none at the last)."""
        frame = pd.DataFrame({"time": self.time, **self.states})
        for name, values in self.controls.items():
            column = np.full(len(self.time), np.nan)
            column[: len(values)] = values
            frame[name] = column
        return frame

    def __repr__(self) -> str:
        return (
            f"<nmpcc.Solution {self.status}, objective {self.objective}, "
            f"{self.iterations} iterations>"
        )


class Simulation:
    """A closed loop's run: ``summary`` (the dict ``nmpcc simulate`` prints),
    ``records`` (the table ``--csv`` writes: a row per step with time,
    states, controls, disturbances, setpoints, costs, solve time,
    iterations, status, horizon, ...; columns by plain name, their units in
    ``units`` and ``records.attrs["units"]``), and ``run`` (``--json FILE``: the
    summary, names, units and every step's record)."""

    def __init__(self, summary: dict, run: dict, csv: str):
        self.summary = summary
        self.run = run
        self.csv = csv
        table = pd.read_csv(io.StringIO(csv), **_EXACT_FLOATS)
        # The CSV's `cA [mol/l]` headers as plain names; the units kept apart.
        units = {}
        names = []
        for column in table.columns:
            found = re.fullmatch(r"(.*) \[(.*)\]", column)
            if found:
                units[found.group(1)] = found.group(2)
                names.append(found.group(1))
            else:
                names.append(column)
        table.columns = names
        table.attrs["units"] = units
        self.records = table
        self.units = units
        self.state_names = list(run["state_names"])
        self.control_names = list(run["control_names"])
        self.final_state = np.asarray(run["final_state"], dtype=float)

    @property
    def states(self) -> np.ndarray:
        """The measured states, one row per step (model order)."""
        return np.asarray([r["x"] for r in self.run["records"]], dtype=float)

    @property
    def controls(self) -> np.ndarray:
        """The applied controls, one row per step (model order)."""
        return np.asarray([r["u"] for r in self.run["records"]], dtype=float)

    def __repr__(self) -> str:
        s = self.summary
        return f"<nmpcc.Simulation {s.get('scenario')}: {s.get('steps')} steps, {s.get('failures')} failed>"


class Controller:
    """NMPC in your loop: ``u = ctrl.step(x)`` (``x`` an array in model order
    or a dict by state name); ``last`` is the step's record (the fields of
    ``Simulation.run["records"]``), ``records`` all of them."""

    def __init__(self, native, states, controls):
        self._native = native
        self.state_names = list(states)
        self.control_names = list(controls)
        self.records: list = []

    def step(self, x: Any, z: Any = None) -> np.ndarray:
        """The move for the measured state ``x`` (with the plant's algebraic
        variables ``z`` where known: recorded costs use them). With
        ``controls = points`` the move has a value per control and
        collocation point, which ``Plant.step`` takes as it is."""
        xs = _vector(x, self.state_names, "x")
        zs = None if z is None else [float(v) for v in np.asarray(z, dtype=float).ravel()]
        record, applied = self._native.step(xs, zs)
        self.records.append(json.loads(record))
        return np.asarray(applied, dtype=float)

    @property
    def last(self) -> Optional[dict]:
        return self.records[-1] if self.records else None

    @property
    def steps_taken(self) -> int:
        return self._native.steps_taken


class Plant:
    """The scenario's plant, one sampling step at a time. It keeps the time
    and the algebraic variables (the next step's guesses) itself:
    ``x = plant.step(x, u, disturbances)``."""

    def __init__(self, native, states, controls, disturbances):
        self._native = native
        self.state_names = list(states)
        self.control_names = list(controls)
        self.disturbance_names = list(disturbances)
        self.step_length = native.step_length
        self.initial_state = np.asarray(native.initial_state, dtype=float)
        self.reset()

    def reset(self, t: float = 0.0) -> None:
        """Back to time ``t`` with the algebraic guesses at their ``init``."""
        self.t = float(t)
        self.z = np.asarray(self._native.initial_algebraics, dtype=float)

    def step(self, x: Any, u: Any, disturbances: Any = None) -> np.ndarray:
        """From states ``x`` one step under move ``u`` (arrays in model order
        or dicts by name) at ``disturbances`` (a dict by name, the others
        nominal; or an array of all; None: nominal). Returns the next states."""
        xs = _vector(x, self.state_names, "x")
        if isinstance(u, Mapping):
            us = _vector(u, self.control_names, "u")
        else:
            us = [float(v) for v in np.asarray(u, dtype=float).ravel()]
        ds = None
        if disturbances is not None:
            if isinstance(disturbances, Mapping):
                nominal = dict(zip(self.disturbance_names, self._native.nominal_disturbances))
                unknown = [k for k in disturbances if k not in nominal]
                if unknown:
                    raise ValueError(
                        f"disturbances: unknown {unknown}; the names are {self.disturbance_names}"
                    )
                nominal.update({k: float(v) for k, v in disturbances.items()})
                ds = [nominal[n] for n in self.disturbance_names]
            else:
                ds = [float(v) for v in np.asarray(disturbances, dtype=float).ravel()]
        x_next, z_next = self._native.step(xs, list(self.z), self.t, us, ds)
        self.z = np.asarray(z_next, dtype=float)
        self.t += self.step_length
        return np.asarray(x_next, dtype=float)


class Nlp:
    """A scenario's collocated NLP:  min f(x)  s.t.  g_L <= g(x) <= g_U,
    x_L <= x <= x_U, with exact first and second derivatives. The Jacobian
    and the Lagrangian's Hessian (lower triangle) come as SciPy COO
    matrices."""

    def __init__(self, native):
        self._native = native
        self.n = native.n
        self.m = native.m
        self.sizes = json.loads(native.sizes_json())
        x_l, x_u, g_l, g_u = native.bounds()
        self.x_l, self.x_u = np.asarray(x_l), np.asarray(x_u)
        self.g_l, self.g_u = np.asarray(g_l), np.asarray(g_u)
        self.x0 = np.asarray(native.initial_point())

    def variable_names(self) -> list:
        return list(self._native.variable_names())

    def constraint_names(self) -> list:
        return list(self._native.constraint_names())

    def nl(self) -> str:
        """The NLP as AMPL's text ``.nl`` (``compile --emit nl``)."""
        return self._native.nl()

    def _x(self, x) -> list:
        return [float(v) for v in np.asarray(x, dtype=float).ravel()]

    def objective(self, x) -> float:
        return self._native.objective(self._x(x))

    def gradient(self, x) -> np.ndarray:
        return np.asarray(self._native.gradient(self._x(x)))

    def constraints(self, x) -> np.ndarray:
        return np.asarray(self._native.constraints(self._x(x)))

    def jacobian(self, x):
        """dg/dx as a SciPy COO matrix (m x n)."""
        import scipy.sparse

        rows, cols, values = self._native.jacobian(self._x(x))
        return scipy.sparse.coo_matrix((values, (rows, cols)), shape=(self.m, self.n))

    def hessian(self, x, lam, obj_factor: float = 1.0):
        """obj_factor * d2f/dx2 + sum_i lam_i d2g_i/dx2, its lower triangle as a
        SciPy COO matrix (n x n); add its strict lower part's transpose for
        the full matrix."""
        import scipy.sparse

        rows, cols, values = self._native.hessian(self._x(x), self._x(lam), float(obj_factor))
        return scipy.sparse.coo_matrix((values, (rows, cols)), shape=(self.n, self.n))
