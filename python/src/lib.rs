//! nmpcc from Python: the native half of the `nmpcc` package. Every call goes
//! through the library's front door (`nmpcc::pipeline`, `nmpcc::report`) as
//! the command line does, so a result here is the command line's, number for
//! number. Results cross as JSON text (exact: both sides print and read the
//! shortest round-trip decimal of a double) and as lists of floats; the
//! Python half (`nmpcc/__init__.py`) makes NumPy arrays, pandas frames and
//! SciPy matrices of them.
//!
//! The GIL is released during compilation, solves, samplings and closed
//! loops. Models and NLP objects are immutable or guarded by PyO3's borrow
//! flag; a `Controller` or `Plant` is used from one thread at a time (PyO3
//! raises if two threads use one at once).

use nmpcc::control::closed_loop::{Controller as LoopController, LoopSettings, StepRecord};
use nmpcc::control::closed_loop::{LoopError, Simulator};
use nmpcc::lang::{self, diag};
use nmpcc::pipeline::{CompiledModel, Prepare, RegionSource, ScenarioProblem};
use nmpcc::report;
use nmpcc::solve::{self, Problem, WarmStart};
use nmpcc::transcribe::CollocatedNlp;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Settings a caller passes by name, as text (the Python half writes them).
type Pairs = Vec<(String, String)>;

/// An NLP's primal and dual values: x, lambda, z_lower, z_upper.
type Point = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

/// A Python exception of the pure-Python module `nmpcc.errors` (classes
/// with attributes a user can read: file, line, column, diagnostics).
fn python_error<'py>(
    py: Python<'py>,
    class: &str,
    args: impl pyo3::call::PyCallArgs<'py>,
) -> PyErr {
    let made = py
        .import("nmpcc.errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1(args));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

/// A library error as a `nmpcc.errors.NmpccError`, rendered against the
/// model's sources (`file:line:col: ...` where it points into them).
fn failed(py: Python<'_>, compiled: &CompiledModel, e: nmpcc::Error) -> PyErr {
    python_error(py, "NmpccError", (e.render(&compiled.sources),))
}

fn text_error(py: Python<'_>, e: impl ToString) -> PyErr {
    python_error(py, "NmpccError", (e.to_string(),))
}

/// Compile `text` (the file at `path`) with parameter values `params`; a
/// model with errors raises `ModelError` with every diagnostic located.
fn compile(
    py: Python<'_>,
    path: &str,
    text: String,
    params: &[(String, f64)],
) -> PyResult<(CompiledModel, Vec<String>)> {
    let opts = lang::Options {
        overrides: params.to_vec(),
    };
    let c = py.detach(|| lang::compile_text(path, text, &opts));
    let located: Vec<diag::DiagnosticJson> = c
        .diags
        .iter()
        .map(|d| diag::to_json(&c.sources, d))
        .collect();
    let Some(model) = c.model else {
        let rendered = diag::render(&c.sources, &c.diags, false);
        let json = serde_json::to_string(&located).map_err(|e| text_error(py, e))?;
        return Err(python_error(py, "ModelError", (rendered, json)));
    };
    let warnings = located
        .iter()
        .map(|d| format!("{}:{}:{}: {}", d.file, d.line, d.column, d.message))
        .collect();
    let sources = c.sources;
    let compiled = py.detach(|| CompiledModel::new(model, sources, true));
    Ok((compiled.map_err(|e| text_error(py, e))?, warnings))
}

/// A compiled model: its file's text and parameter values are kept, so that
/// scenario overrides compile the same model again with one scenario more.
#[pyclass(frozen, module = "nmpcc._native")]
struct Model {
    path: String,
    text: String,
    params: Vec<(String, f64)>,
    compiled: CompiledModel,
    warnings: Vec<String>,
}

/// The name of the scenario that overrides from Python make.
const OVERRIDDEN: &str = "__python";

impl Model {
    /// `scenario` as it stands, or with `overrides` (key, value as `.nmpc`
    /// text) a scenario that extends it, compiled into the model again: the
    /// same checks and errors as a scenario written in the file.
    fn scenario_model(
        &self,
        py: Python<'_>,
        scenario: &str,
        overrides: &Pairs,
    ) -> PyResult<(CompiledModel, String)> {
        self.compiled
            .scenario(scenario)
            .map_err(|e| failed(py, &self.compiled, e))?;
        if overrides.is_empty() {
            return Ok((self.compiled.clone(), scenario.to_string()));
        }
        let mut text = self.text.clone();
        text.push_str(&format!(
            "\n# overrides given from Python\nscenario {OVERRIDDEN} extends {scenario} {{\n"
        ));
        for (key, value) in overrides {
            text.push_str(&format!("  {key} = {value}\n"));
        }
        text.push_str("}\n");
        let (compiled, _) = compile(py, &self.path, text, &self.params)?;
        Ok((compiled, OVERRIDDEN.to_string()))
    }

    /// The scenario prepared as the command line prepares it (its QIH
    /// region sampled on every core, or from a given bound).
    fn problem(
        &self,
        py: Python<'_>,
        scenario: &str,
        overrides: &Pairs,
        region: RegionSource,
    ) -> PyResult<(CompiledModel, ScenarioProblem)> {
        let (compiled, name) = self.scenario_model(py, scenario, overrides)?;
        let how = Prepare {
            region,
            ..Default::default()
        };
        let problem = py.detach(|| ScenarioProblem::prepare(&compiled, &name, &how));
        let problem = problem.map_err(|e| failed(py, &compiled, e))?;
        Ok((compiled, problem))
    }
}

/// Solver options: `base` (a single solve's defaults, or the closed
/// loop's), the scenario's `solver = {...}`, then the caller's by IPOPT's
/// names (as `--option NAME=VALUE`): the command line's order.
fn solver_options(
    py: Python<'_>,
    base: solve::Options,
    compiled: &CompiledModel,
    sc: Option<&nmpcc::model::Scenario>,
    options: &Pairs,
) -> PyResult<solve::Options> {
    let mut opts = base;
    if let Some(sc) = sc {
        nmpcc::control::apply_solver_settings(sc, &mut opts).map_err(|(span, e)| {
            text_error(py, format!("{}: {e}", compiled.sources.location(span)))
        })?;
    }
    for (name, value) in options {
        opts.set_pair(&format!("{name}={value}"))
            .map_err(|e| text_error(py, e))?;
    }
    Ok(opts)
}

/// The closed loop's settings with its solver options: the loop's
/// defaults, the scenario's `solver`, then the caller's (as `simulate`).
fn loop_settings(
    py: Python<'_>,
    compiled: &CompiledModel,
    problem: &ScenarioProblem,
    options: &Pairs,
) -> PyResult<LoopSettings> {
    let mut settings = LoopSettings::default();
    let base = std::mem::take(&mut settings.solver);
    settings.solver = solver_options(py, base, compiled, Some(&problem.scenario), options)?;
    Ok(settings)
}

fn region_source(
    seed: Option<u64>,
    samples: Option<usize>,
    bound: Option<(f64, f64)>,
) -> RegionSource {
    match bound {
        Some((m, q)) => RegionSource::Bound { m, q },
        None => RegionSource::Sample {
            seed,
            samples,
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        },
    }
}

fn json_text(py: Python<'_>, v: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| text_error(py, e))
}

#[pymethods]
impl Model {
    #[new]
    #[pyo3(signature = (path, params = Vec::new()))]
    fn new(py: Python<'_>, path: String, params: Vec<(String, f64)>) -> PyResult<Model> {
        let text = std::fs::read_to_string(&path)
            .map_err(|e| text_error(py, format!("cannot read `{path}`: {e}")))?;
        let (compiled, warnings) = compile(py, &path, text.clone(), &params)?;
        Ok(Model {
            path,
            text,
            params,
            compiled,
            warnings,
        })
    }

    #[getter]
    fn path(&self) -> &str {
        &self.path
    }

    /// Warnings of the compilation, each `file:line:col: message`.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The model's name, variables by kind (with units), parameters and
    /// scenarios, as JSON text.
    fn summary_json(&self, py: Python<'_>) -> PyResult<String> {
        use nmpcc::model::VarKind;
        let m = self.compiled.model();
        let names =
            |kind| -> Vec<String> { m.vars_of(kind).map(|(_, v)| v.name.clone()).collect() };
        let units: serde_json::Map<String, serde_json::Value> = m
            .vars
            .iter()
            .filter_map(|v| v.unit.as_ref().map(|u| (v.name.clone(), u.clone().into())))
            .collect();
        let scenarios: Vec<serde_json::Value> = m
            .scenarios
            .iter()
            .map(|s| serde_json::json!({"name": s.name, "description": s.description}))
            .collect();
        let params: serde_json::Map<String, serde_json::Value> = m
            .params
            .iter()
            .map(|p| (p.name.clone(), serde_json::json!(p.value)))
            .collect();
        let v = serde_json::json!({
            "name": m.name,
            "path": self.path,
            "states": names(VarKind::State),
            "algebraics": names(VarKind::Algebraic),
            "controls": names(VarKind::Control),
            "disturbances": names(VarKind::Disturbance),
            "parameters": params,
            "units": units,
            "time_unit": m.time_unit,
            "scenarios": scenarios,
        });
        json_text(py, &v)
    }

    /// `nmpcc steady --json`: the optimum of cost `objective` at steady
    /// state, or the equilibrium at the fixed values.
    #[pyo3(signature = (objective = None, fix = Vec::new(), options = Vec::new()))]
    fn steady_json(
        &self,
        py: Python<'_>,
        objective: Option<String>,
        fix: Vec<(String, f64)>,
        options: Pairs,
    ) -> PyResult<String> {
        let m = self.compiled.model();
        let fixed = nmpcc::pipeline::fixed_values(m, &fix).map_err(|e| text_error(py, e))?;
        let mut nlp =
            nmpcc::pipeline::steady_nlp(&self.compiled.code, objective.as_deref(), &fixed)
                .map_err(|e| text_error(py, e))?;
        let opts = solver_options(py, Default::default(), &self.compiled, None, &options)?;
        let (sol, values) = py.detach(|| {
            let sol = solve::solve(&mut nlp, &opts, None);
            let values = nlp.values(&sol.x);
            (sol, values)
        });
        json_text(py, &report::steady_json(m, &sol, &values))
    }

    /// `nmpcc terminal --json`: the scenario's QIH terminal region.
    #[pyo3(signature = (scenario, samples = None, seed = None, bound = None, overrides = Vec::new()))]
    fn terminal_json(
        &self,
        py: Python<'_>,
        scenario: &str,
        samples: Option<usize>,
        seed: Option<u64>,
        bound: Option<(f64, f64)>,
        overrides: Pairs,
    ) -> PyResult<String> {
        let (compiled, name) = self.scenario_model(py, scenario, &overrides)?;
        let sc = compiled
            .scenario(&name)
            .map_err(|e| failed(py, &compiled, e))?;
        let spec = nmpcc::transcribe::scenario::ocp_spec(&compiled.code, sc)
            .map_err(|e| failed(py, &compiled, e))?;
        if spec.qih().is_none() {
            return Err(text_error(
                py,
                format!("scenario `{scenario}` has no `terminal = qih(...)`: nothing to compute"),
            ));
        }
        let source = region_source(seed, samples, bound);
        let found = py.detach(|| {
            let region =
                nmpcc::pipeline::terminal_region(&compiled.code, sc, &spec, &source, &|| {})?
                    .ok_or_else(|| nmpcc::Error::new("no QIH terminal conditions"))?;
            let later =
                nmpcc::control::terminal::along_schedule(&compiled.code, sc, &spec, &region)
                    .map_err(nmpcc::Error::new)?;
            report::terminal::region_json(&region, &later).map_err(nmpcc::Error::new)
        });
        let v = found.map_err(|e| failed(py, &compiled, e))?;
        json_text(py, &v)
    }

    /// `nmpcc solve --scenario S --json` and the solution's primal and dual
    /// values (for a warm start: `start`, as `solve --start` reads them).
    #[pyo3(signature = (scenario, start = None, options = Vec::new(), overrides = Vec::new(), samples = None, bound = None))]
    #[allow(clippy::too_many_arguments)]
    fn solve(
        &self,
        py: Python<'_>,
        scenario: &str,
        start: Option<Point>,
        options: Pairs,
        overrides: Pairs,
        samples: Option<usize>,
        bound: Option<(f64, f64)>,
    ) -> PyResult<(String, Point)> {
        let (compiled, problem) = self.problem(
            py,
            scenario,
            &overrides,
            region_source(None, samples, bound),
        )?;
        let mut nlp = problem.nlp().map_err(|e| text_error(py, e))?;
        let mut opts = solver_options(
            py,
            Default::default(),
            &compiled,
            Some(&problem.scenario),
            &options,
        )?;
        let warm = match start {
            Some((x, lambda, z_lower, z_upper)) => {
                let (n, m) = (nlp.n(), nlp.m());
                let sizes = [
                    ("x", x.len(), n),
                    ("lambda", lambda.len(), m),
                    ("z_lower", z_lower.len(), n),
                    ("z_upper", z_upper.len(), n),
                ];
                if let Some((what, got, want)) = sizes.iter().find(|(_, g, w)| g != w) {
                    return Err(PyValueError::new_err(format!(
                        "start: `{what}` has {got} values, the NLP needs {want}: was it solved for this scenario and these overrides?"
                    )));
                }
                opts.for_given_start();
                Some(WarmStart {
                    x,
                    lambda,
                    z_lower,
                    z_upper,
                })
            }
            None => None,
        };
        let sol = py.detach(|| solve::solve(&mut nlp, &opts, warm.as_ref()));
        let json = json_text(py, &report::scenario_solution_json(&nlp, &sol))?;
        Ok((json, (sol.x, sol.lambda, sol.z_lower, sol.z_upper)))
    }

    /// `nmpcc simulate --scenario S`: the summary (stdout's JSON), the run
    /// (`--json FILE`) and the records (`--csv FILE`), as text. `progress`
    /// is called with (step, steps) after each step.
    #[pyo3(signature = (scenario, steps = None, seed = None, options = Vec::new(), overrides = Vec::new(), progress = None, samples = None, bound = None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        py: Python<'_>,
        scenario: &str,
        steps: Option<usize>,
        seed: Option<u64>,
        options: Pairs,
        overrides: Pairs,
        progress: Option<Py<PyAny>>,
        samples: Option<usize>,
        bound: Option<(f64, f64)>,
    ) -> PyResult<(String, String, String)> {
        let (compiled, problem) = self.problem(
            py,
            scenario,
            &overrides,
            region_source(seed, samples, bound),
        )?;
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let settings = LoopSettings {
            steps,
            seed,
            stop: Some(stop.clone()),
            ..loop_settings(py, &compiled, &problem, &options)?
        };
        let total = steps.or(problem.scenario.steps).unwrap_or(0);
        let mut csv = report::closed_loop::csv_header_of(compiled.model());
        let mut callback_error: Option<PyErr> = None;
        let run = py.detach(|| {
            // Ctrl-C, or an exception of the callback, ends the run after
            // this step; the exception is raised when it has ended.
            let mut on_step = |r: &StepRecord| {
                csv.push_str(&report::closed_loop::csv_row(r));
                Python::attach(|py| {
                    let called = match &progress {
                        Some(f) => f.call1(py, (r.step + 1, total)).map(|_| ()),
                        None => Ok(()),
                    };
                    if let Err(e) = called.and_then(|_| py.check_signals()) {
                        callback_error.get_or_insert(e);
                        stop.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                });
            };
            problem.closed_loop(&settings, &mut on_step)
        });
        if let Some(e) = callback_error {
            return Err(e);
        }
        let run = run.map_err(|e| failed(py, &compiled, e))?;
        let summary = json_text(py, &run.summary())?;
        let whole = report::closed_loop::run_json(&run).map_err(|e| text_error(py, e))?;
        Ok((summary, whole, csv))
    }

    /// A controller for the caller's own loop.
    #[pyo3(signature = (scenario, options = Vec::new(), overrides = Vec::new(), samples = None, bound = None))]
    fn controller(
        &self,
        py: Python<'_>,
        scenario: &str,
        options: Pairs,
        overrides: Pairs,
        samples: Option<usize>,
        bound: Option<(f64, f64)>,
    ) -> PyResult<Controller> {
        let (compiled, problem) = self.problem(
            py,
            scenario,
            &overrides,
            region_source(None, samples, bound),
        )?;
        let settings = loop_settings(py, &compiled, &problem, &options)?;
        let cell = ControllerCell::try_new((problem, settings), |(problem, settings)| {
            problem.controller(settings)
        });
        let cell = cell.map_err(|e| failed(py, &compiled, e))?;
        Ok(Controller { cell, compiled })
    }

    /// The scenario's plant simulator, one step at a time.
    #[pyo3(signature = (scenario, overrides = Vec::new()))]
    fn plant(&self, py: Python<'_>, scenario: &str, overrides: Pairs) -> PyResult<Plant> {
        let (compiled, name) = self.scenario_model(py, scenario, &overrides)?;
        let problem = py.detach(|| ScenarioProblem::for_plant(&compiled, &name));
        let problem = problem.map_err(|e| failed(py, &compiled, e))?;
        let step = problem.spec.step;
        let x0 = problem.spec.x0.clone();
        let cell = PlantCell::try_new((problem, LoopSettings::default()), |(problem, settings)| {
            problem.simulator(settings)
        });
        let cell = cell.map_err(|e| failed(py, &compiled, e))?;
        Ok(Plant {
            cell,
            compiled,
            step,
            x0,
        })
    }

    /// The scenario's first NLP, for another solver.
    #[pyo3(signature = (scenario, overrides = Vec::new(), samples = None, bound = None))]
    fn nlp(
        &self,
        py: Python<'_>,
        scenario: &str,
        overrides: Pairs,
        samples: Option<usize>,
        bound: Option<(f64, f64)>,
    ) -> PyResult<Nlp> {
        let (_, problem) = self.problem(
            py,
            scenario,
            &overrides,
            region_source(None, samples, bound),
        )?;
        let nlp = problem.nlp().map_err(|e| text_error(py, e))?;
        Ok(Nlp { nlp })
    }
}

/// The problem and settings a controller borrows, and the controller.
type Owned = (ScenarioProblem, LoopSettings);
type ControllerOf<'a> = LoopController<'a>;
type SimulatorOf<'a> = Simulator<'a>;

self_cell::self_cell!(
    struct ControllerCell {
        owner: Owned,
        #[not_covariant]
        dependent: ControllerOf,
    }
);

self_cell::self_cell!(
    struct PlantCell {
        owner: Owned,
        #[not_covariant]
        dependent: SimulatorOf,
    }
);

/// NMPC of one scenario in the caller's loop: `step(x)` gives the move.
#[pyclass(module = "nmpcc._native")]
struct Controller {
    cell: ControllerCell,
    compiled: CompiledModel,
}

#[pymethods]
impl Controller {
    /// The move for measured states `x` (and the plant's algebraic variables
    /// `z` where known): the step's record as JSON text, and the applied
    /// move's values (per collocation point with `controls = points`).
    #[pyo3(signature = (x, z = None))]
    fn step(
        &mut self,
        py: Python<'_>,
        x: Vec<f64>,
        z: Option<Vec<f64>>,
    ) -> PyResult<(String, Vec<f64>)> {
        let cell = &mut self.cell;
        let stepped: Result<StepRecord, LoopError> =
            py.detach(|| cell.with_dependent_mut(|_, c| c.step(&x, z.as_deref())));
        let record = stepped.map_err(|e| failed(py, &self.compiled, e))?;
        let applied = record
            .plan
            .first()
            .cloned()
            .unwrap_or_else(|| record.u.clone());
        Ok((json_text(py, &record)?, applied))
    }

    #[getter]
    fn steps_taken(&self) -> usize {
        self.cell.with_dependent(|_, c| c.steps_taken())
    }
}

/// The scenario's plant, stepped by the caller.
#[pyclass(module = "nmpcc._native")]
struct Plant {
    cell: PlantCell,
    compiled: CompiledModel,
    step: f64,
    x0: Vec<f64>,
}

#[pymethods]
impl Plant {
    /// One sampling step from (x, z) at time t under move u and
    /// disturbances d (None: nominal): the next states and algebraics.
    #[pyo3(signature = (x, z, t, u, d = None))]
    fn step(
        &mut self,
        py: Python<'_>,
        x: Vec<f64>,
        z: Vec<f64>,
        t: f64,
        u: Vec<f64>,
        d: Option<Vec<f64>>,
    ) -> PyResult<(Vec<f64>, Vec<f64>)> {
        let cell = &mut self.cell;
        let next =
            py.detach(|| cell.with_dependent_mut(|_, s| s.step(&x, &z, t, &u, d.as_deref())));
        next.map_err(|e| failed(py, &self.compiled, e))
    }

    /// The sampling time h.
    #[getter]
    fn step_length(&self) -> f64 {
        self.step
    }

    /// The scenario's initial state.
    #[getter]
    fn initial_state(&self) -> Vec<f64> {
        self.x0.clone()
    }

    #[getter]
    fn initial_algebraics(&self) -> Vec<f64> {
        self.cell.with_dependent(|_, s| s.initial_algebraics())
    }

    #[getter]
    fn nominal_disturbances(&self) -> Vec<f64> {
        self.cell.with_dependent(|_, s| s.nominal_disturbances())
    }
}

/// A scenario's collocated NLP: sizes, bounds, the `.nl` text, and the
/// functions and exact derivatives a solver calls.
#[pyclass(module = "nmpcc._native")]
struct Nlp {
    nlp: CollocatedNlp,
}

impl Nlp {
    fn check(&self, what: &str, got: usize, want: usize) -> PyResult<()> {
        if got == want {
            return Ok(());
        }
        Err(PyValueError::new_err(format!(
            "`{what}` has {got} values; the NLP has {want}"
        )))
    }
}

#[pymethods]
impl Nlp {
    #[getter]
    fn n(&self) -> usize {
        self.nlp.n()
    }

    #[getter]
    fn m(&self) -> usize {
        self.nlp.m()
    }

    fn sizes_json(&self, py: Python<'_>) -> PyResult<String> {
        json_text(py, &self.nlp.sizes())
    }

    /// x_L, x_U, g_L, g_U.
    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        self.nlp.bounds()
    }

    fn initial_point(&self) -> Vec<f64> {
        self.nlp.initial_point()
    }

    fn variable_names(&self) -> Vec<String> {
        (0..self.nlp.n())
            .map(|j| self.nlp.variable_name(j))
            .collect()
    }

    fn constraint_names(&self) -> Vec<String> {
        (0..self.nlp.m())
            .map(|i| self.nlp.constraint_name(i))
            .collect()
    }

    /// The NLP as AMPL's text `.nl` (what `compile --emit nl` writes).
    fn nl(&mut self) -> String {
        self.nlp.to_nl()
    }

    fn objective(&mut self, x: Vec<f64>) -> PyResult<f64> {
        self.check("x", x.len(), self.nlp.n())?;
        Ok(self.nlp.objective(&x))
    }

    fn gradient(&mut self, x: Vec<f64>) -> PyResult<Vec<f64>> {
        self.check("x", x.len(), self.nlp.n())?;
        let mut g = vec![0.0; self.nlp.n()];
        self.nlp.gradient(&x, &mut g);
        Ok(g)
    }

    fn constraints(&mut self, x: Vec<f64>) -> PyResult<Vec<f64>> {
        self.check("x", x.len(), self.nlp.n())?;
        let mut c = vec![0.0; self.nlp.m()];
        self.nlp.constraints(&x, &mut c);
        Ok(c)
    }

    /// The constraint Jacobian as (rows, cols, values).
    fn jacobian(&mut self, x: Vec<f64>) -> PyResult<(Vec<usize>, Vec<usize>, Vec<f64>)> {
        self.check("x", x.len(), self.nlp.n())?;
        let (rows, cols): (Vec<usize>, Vec<usize>) =
            self.nlp.jacobian_structure().into_iter().unzip();
        let mut values = vec![0.0; rows.len()];
        self.nlp.jacobian(&x, &mut values);
        Ok((rows, cols, values))
    }

    /// The Lagrangian's Hessian σ∇²f + Σ λ_i ∇²g_i, lower triangle, as
    /// (rows, cols, values).
    #[pyo3(signature = (x, lam, obj_factor = 1.0))]
    fn hessian(
        &mut self,
        x: Vec<f64>,
        lam: Vec<f64>,
        obj_factor: f64,
    ) -> PyResult<(Vec<usize>, Vec<usize>, Vec<f64>)> {
        self.check("x", x.len(), self.nlp.n())?;
        self.check("lam", lam.len(), self.nlp.m())?;
        let (rows, cols): (Vec<usize>, Vec<usize>) =
            self.nlp.hessian_structure().into_iter().unzip();
        let mut values = vec![0.0; rows.len()];
        self.nlp.hessian(&x, obj_factor, &lam, &mut values);
        Ok((rows, cols, values))
    }
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_class::<Controller>()?;
    m.add_class::<Plant>()?;
    m.add_class::<Nlp>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
