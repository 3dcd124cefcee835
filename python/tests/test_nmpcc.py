"""nmpcc from Python against the command line: the same model, solve, run and
files, number for number; the controller in a hand-written loop; errors with
their places.

The command line is the `nmpcc` binary of this checkout (NMPCC_BIN, else
target/debug/nmpcc, which `cargo test` builds)."""

import io
import json
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import scipy.sparse

import nmpcc

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("NMPCC_BIN", str(ROOT / "target" / "debug" / "nmpcc"))

# What a clock measures differs between two runs of the same thing.
TIMES = re.compile(r"seconds|^solve_seconds$|_seconds$")


def cli(*args, check=True):
    if not Path(BIN).exists():
        pytest.skip(f"no nmpcc binary at {BIN} (run `cargo build` or set NMPCC_BIN)")
    done = subprocess.run([BIN, *args], cwd=ROOT, capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"nmpcc {' '.join(args)} failed:\n{done.stderr}")
    return done


def without_times(value):
    """A JSON value with every clock reading left out."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if not TIMES.search(k)}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def model(rel, **kw):
    return nmpcc.load(str(ROOT / rel), **kw)


@pytest.fixture(scope="module")
def cstr():
    return model("models/cstr_periodic.nmpc")


def test_load_names_the_variables_and_scenarios(cstr):
    assert cstr.name == "cstr_periodic"
    assert cstr.states == ["cA", "cB"]
    assert cstr.controls == ["q"]
    assert "tracking" in cstr.scenarios and "esc" in cstr.scenarios
    assert cstr.summary["time_unit"] == "min"


def test_parameters_given_at_load_change_the_model():
    base = model("models/cstr_periodic.nmpc")
    name, value = next(iter(base.parameters.items()))
    changed = model("models/cstr_periodic.nmpc", params={name: 2 * value + 1})
    assert changed.parameters[name] == 2 * value + 1


def test_a_model_with_errors_raises_with_file_line_and_column():
    bad = "tests/bad/scenario_unknown_cost.nmpc"
    with pytest.raises(nmpcc.ModelError) as caught:
        model(bad)
    e = caught.value
    # The command line's `check` points at the same place.
    shown = cli("check", bad, check=False).stderr
    place = re.search(r"─ (\S+):(\d+):(\d+)", shown)
    assert e.file.endswith(place.group(1))
    assert (e.line, e.column) == (int(place.group(2)), int(place.group(3))) == (7, 15)
    assert e.message == "the model has no cost `trackin`"
    assert "7 │   objective = trackin" in str(e)
    assert any(d["severity"] == "error" for d in e.diagnostics)


def test_a_bad_override_is_a_model_error_naming_the_setting(cstr):
    with pytest.raises(nmpcc.ModelError) as caught:
        cstr.solve("tracking", overrides={"horizon": "ten"})
    assert "horizon" in str(caught.value)


def test_an_unknown_scenario_says_the_closest(cstr):
    with pytest.raises(nmpcc.NmpccError, match="did you mean `tracking`"):
        cstr.solve("trackin")


def test_solve_matches_the_command_lines_json_to_the_last_digit(cstr):
    sol = cstr.solve("tracking")
    shown = json.loads(cli("solve", "models/cstr_periodic.nmpc", "--scenario", "tracking", "--json").stdout)
    assert without_times(sol.json) == without_times(shown)
    assert sol.success and sol.status == "optimal"
    assert sol.objective == shown["objective"]
    np.testing.assert_array_equal(sol.states["cA"], shown["trajectory"]["states"]["cA"])
    assert len(sol.time) == 101 and len(sol.controls["q"]) == 100
    frame = sol.trajectory
    assert list(frame.columns) == ["time", "cA", "cB", "q"]
    assert np.isnan(frame["q"].iloc[-1])


def test_a_warm_start_from_the_solution_takes_few_iterations(cstr):
    cold = cstr.solve("tracking")
    warm = cstr.solve("tracking", start=cold)
    assert warm.success
    assert warm.iterations < cold.iterations / 3
    assert abs(warm.objective - cold.objective) < 1e-8 * max(1.0, abs(cold.objective))


def test_overrides_and_solver_options_reach_the_nlp(cstr):
    short = cstr.solve("tracking", overrides={"horizon": 20})
    assert len(short.controls["q"]) == 20
    capped = cstr.solve("tracking", options={"max_iter": 2})
    assert capped.status == "max_iterations" and not capped.success


def test_simulate_equals_the_command_lines_summary_and_csv(cstr, tmp_path):
    ticks = []
    run = cstr.simulate("tracking", progress=lambda k, n: ticks.append((k, n)))
    assert ticks == [(k, 10) for k in range(1, 11)]
    csv = tmp_path / "run.csv"
    shown = cli("simulate", "models/cstr_periodic.nmpc", "--scenario", "tracking", "--quiet", "--csv", str(csv))
    assert without_times(run.summary) == without_times(json.loads(shown.stdout))
    table = pd.read_csv(csv, **nmpcc._EXACT_FLOATS)
    table.columns = [re.sub(r" \[.*\]$", "", c) for c in table.columns]
    assert list(run.records.columns) == list(table.columns)
    timed = [c for c in table.columns if TIMES.search(c)]
    pd.testing.assert_frame_equal(run.records.drop(columns=timed), table.drop(columns=timed))
    assert run.units["cA"] == "mol/l" and run.units["time"] == "min"
    np.testing.assert_array_equal(run.states[:, 0], run.records["cA"].to_numpy())


def test_simulate_with_noise_seed_and_overrides(cstr):
    a = cstr.simulate("noise", steps=4, noise_seed=3)
    b = cstr.simulate("noise", steps=4, noise_seed=3)
    c = cstr.simulate("noise", steps=4, noise_seed=4)
    np.testing.assert_array_equal(a.states, b.states)
    assert not np.array_equal(a.states, c.states)
    shorter = cstr.simulate("tracking", overrides={"steps": 3, "horizon": 30})
    assert len(shorter.records) == 3 and set(shorter.records["horizon"]) == {30}


def test_a_progress_callback_that_raises_ends_the_run_and_is_raised(cstr):
    seen = []

    def fail(k, n):
        seen.append(k)
        if k == 2:
            raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        cstr.simulate("tracking", progress=fail)
    # The run ended after the step whose callback raised, not after all ten.
    assert seen == [1, 2]


def test_the_controller_in_a_hand_written_loop_reproduces_simulate():
    dompc = model("models/external/dompc_cstr.nmpc")
    steps = 6
    run = dompc.simulate("dompc", steps=steps)
    ctrl = dompc.controller("dompc")
    plant = dompc.plant("dompc")
    x = plant.initial_state
    for k in range(steps):
        u = ctrl.step(x, z=plant.z)
        np.testing.assert_array_equal(x, run.states[k])
        np.testing.assert_array_equal(u, run.controls[k])
        x = plant.step(x, u)
    np.testing.assert_array_equal(x, run.final_state)
    assert ctrl.steps_taken == steps
    assert ctrl.last["status"] == run.run["records"][-1]["status"]


def test_the_plant_takes_states_and_moves_by_name_and_disturbances():
    dompc = model("models/external/dompc_cstr.nmpc")
    plant = dompc.plant("nominal")
    x0 = dict(zip(dompc.states, plant.initial_state))
    u = {name: 10.0 if i == 0 else -1000.0 for i, name in enumerate(dompc.controls)}
    a = plant.step(x0, u)
    plant.reset()
    b = plant.step(plant.initial_state, [u[n] for n in dompc.controls])
    np.testing.assert_array_equal(a, b)
    # do-mpc's CSTR has no disturbance: the scalar system's w.
    scalar = model("models/scalar_lqr.nmpc")
    plant = scalar.plant("iss_uniform")
    assert scalar.disturbances == ["w"]
    a = plant.step(plant.initial_state, [0.0])
    plant.reset()
    c = plant.step(plant.initial_state, [0.0], {"w": 1.2 * plant._native.nominal_disturbances[0] + 1.0})
    assert not np.array_equal(a, c)
    with pytest.raises(ValueError, match="missing"):
        plant.step({"nope": 1.0}, u)


def test_steady_matches_the_command_line(cstr):
    ss = cstr.steady(objective="economic")
    shown = json.loads(cli("steady", "models/cstr_periodic.nmpc", "--objective", "economic", "--json").stdout)
    assert ss.json == shown
    assert ss.success and ss["q"] == shown["values"]["q"]
    with pytest.raises(nmpcc.NmpccError, match="degree"):
        cstr.steady()


def test_terminal_from_a_given_bound_matches_the_command_line():
    chen = model("models/chen_allgower.nmpc")
    region = chen.terminal("qih", bound=(0.1, 2.0))
    shown = json.loads(cli("terminal", "models/chen_allgower.nmpc", "--scenario", "qih", "--bound", "0.1,2", "--json").stdout)
    assert region == shown


def test_the_nlp_hands_exact_derivatives_and_its_nl_to_another_solver(cstr, tmp_path):
    nlp = cstr.nlp("tracking", overrides={"horizon": 5})
    sizes = nlp.sizes
    rows = sizes["equality_constraints"] + sizes["inequality_constraints"]
    assert (nlp.n, nlp.m) == (sizes["variables"], rows) and sizes["horizon"] == 5
    assert len(nlp.variable_names()) == nlp.n and len(nlp.constraint_names()) == nlp.m
    x = np.clip(nlp.x0 + 0.01, nlp.x_l, nlp.x_u)
    rng = np.random.default_rng(1)
    d = rng.standard_normal(nlp.n) * 1e-6
    # Directional derivatives against central differences.
    fd = (nlp.objective(x + d) - nlp.objective(x - d)) / 2
    assert abs(nlp.gradient(x) @ d - fd) <= 1e-6 * max(1e-12, abs(fd)) + 1e-14
    jac = nlp.jacobian(x).tocsr()
    assert jac.shape == (nlp.m, nlp.n)
    fd = (nlp.constraints(x + d) - nlp.constraints(x - d)) / 2
    np.testing.assert_allclose(jac @ d, fd, rtol=1e-5, atol=1e-12)
    lam = rng.standard_normal(nlp.m)
    lower = nlp.hessian(x, lam, obj_factor=1.0).tocsr()
    full = (lower + lower.T - scipy.sparse.diags(lower.diagonal())).toarray()
    lagrangian_grad = lambda y: nlp.gradient(y) + nlp.jacobian(y).T @ lam
    fd = (lagrangian_grad(x + d) - lagrangian_grad(x - d)) / 2
    np.testing.assert_allclose(full @ d, fd, rtol=1e-4, atol=1e-12)
    with pytest.raises(ValueError, match="values"):
        nlp.objective([1.0, 2.0])
    # The same `.nl` the command line writes.
    path = tmp_path / "base.nmpc"
    text = (ROOT / "models/cstr_periodic.nmpc").read_text()
    path.write_text(text + '\nscenario short extends tracking "N = 5" { horizon = 5 }\n')
    shown = cli("compile", str(path), "--emit", "nl", "--scenario", "short").stdout
    assert nlp.nl() == shown
