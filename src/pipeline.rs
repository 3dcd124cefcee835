//! The front door: how a model file becomes compiled code, and how a scenario
//! of it becomes a solvable NLP and a controller. The command line, the tests
//! and the benches all go through here, so that every way in builds the same
//! problem the same way.
//!
//! ```text
//! file ──lang──▶ Model ──CompiledModel::new──▶ ModelCode (kernels, native code)
//!                                                   │
//!                        ScenarioProblem::prepare ◀─┘  scenario name, Prepare
//!                           spec (OcpSpec), terminal region, controller code
//!                           ├── nlp()         the first NLP (CollocatedNlp)
//!                           └── closed_loop() the controller against the plant
//! ```
//!
//! Invariant: a `ScenarioProblem`'s spec already holds its terminal
//! conditions (the region computed as `Prepare` asked), so its NLP is the one
//! `nmpcc solve --scenario`, `compile --emit nl` and the closed loop's first
//! step all solve.

use crate::control::closed_loop::{self, LoopError, LoopRun, LoopSettings, StepRecord};
use crate::control::terminal::{self, TerminalRegion};
use crate::jit::{JitError, ModelCode};
use crate::lang::diag::Diagnostic;
use crate::model::{Model, Scenario, SetpointSpec, VarId, VarKind};
use crate::source::Sources;
use crate::transcribe::scenario::ocp_spec;
use crate::transcribe::{CollocatedNlp, OcpSpec, TranscribeError};
use crate::Error;

/// A checked model with its kernels and evaluator, and the sources its
/// spans point into (for messages in the model's own lines).
#[derive(Clone)]
pub struct CompiledModel {
    pub code: ModelCode,
    pub sources: Sources,
}

impl CompiledModel {
    /// Kernels and evaluator for a checked model (native code if `jit`).
    pub fn new(model: Model, sources: Sources, jit: bool) -> Result<CompiledModel, JitError> {
        Ok(CompiledModel {
            code: ModelCode::new(model, jit)?,
            sources,
        })
    }

    pub fn model(&self) -> &Model {
        &self.code.model
    }

    /// The scenario `name`, or an error that names the closest one (or all).
    pub fn scenario(&self, name: &str) -> Result<&Scenario, Error> {
        find_scenario(self.model(), name)
    }
}

/// The plant of a scenario with `plant_params` or `plant_model`: the
/// model's main file (or the plant model's) compiled again with those
/// values on top of the model's own overrides
/// (derived parameters follow), and checked to have the same variables in
/// the same order, so that every vector by variable means the same in
/// both. None without `plant_params`. The controller, its setpoint and its
/// terminal region stay the nominal model's: the mismatch is the plant's.
fn mismatched_plant(compiled: &CompiledModel, sc: &Scenario) -> Result<Option<ModelCode>, Error> {
    if sc.plant_params.is_empty() && sc.plant_model.is_none() {
        return Ok(None);
    }
    let model = compiled.model();
    let main = compiled.sources.file(model.span.file);
    let (path, text) = match &sc.plant_model {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| {
                Error::new(format!(
                    "scenario `{}`: cannot read its plant_model `{p}`: {e}",
                    sc.name
                ))
            })?;
            (p.clone(), text)
        }
        None => (main.path.clone(), main.text.clone()),
    };
    let mut overrides = model.overrides.clone();
    overrides.retain(|(name, _)| !sc.plant_params.iter().any(|(n, _)| n == name));
    overrides.extend(sc.plant_params.iter().cloned());
    let opts = crate::lang::Options { overrides };
    let c = crate::lang::compile_text(&path, text, &opts);
    let Some(plant) = c.model else {
        return Err(Error::new(format!(
            "scenario `{}`: its plant (`{path}` with its plant_params) does not compile:\n{}",
            sc.name,
            crate::lang::diag::render(&c.sources, &c.diags, false)
        )));
    };
    let same = plant.vars.len() == model.vars.len()
        && plant
            .vars
            .iter()
            .zip(&model.vars)
            .all(|(a, b)| a.name == b.name && a.kind == b.kind);
    if !same {
        return Err(Error::new(format!(
            "scenario `{}`: its plant (`{path}` with its plant_params) has other variables than the controller's model; the plant must have the same variables in the same order (a structural parameter such as a tray count changes them)",
            sc.name
        )));
    }
    let jit = compiled.code.ev.code().is_some();
    ModelCode::new(plant, jit)
        .map(Some)
        .map_err(|e| Error::new(e.to_string()))
}

/// A scenario by name, or an error naming the closest one (or all of them).
pub(crate) fn find_scenario<'m>(model: &'m Model, name: &str) -> Result<&'m Scenario, Error> {
    model.scenario_by_name(name).ok_or_else(|| {
        let names: Vec<&str> = model.scenarios.iter().map(|s| s.name.as_str()).collect();
        let hint = crate::text::closest(name, names.iter().copied())
            .map(|c| format!("; did you mean `{c}`?"))
            .unwrap_or_else(|| format!("; the scenarios are: {}", names.join(", ")));
        Error::new(format!(
            "model `{}` has no scenario `{name}`{hint}",
            model.name
        ))
    })
}

/// How a scenario's QIH terminal region is obtained.
#[derive(Debug, Clone, PartialEq)]
pub enum RegionSource {
    /// One-step simulations from sampled states (thesis 4.2.1): `seed` and
    /// `samples` replace the scenario's where given.
    Sample {
        seed: Option<u64>,
        samples: Option<usize>,
        threads: usize,
    },
    /// A given nonlinearity bound |phi| <= M |x|^q, without sampling.
    Bound { m: f64, q: f64 },
}

impl Default for RegionSource {
    fn default() -> RegionSource {
        RegionSource::Sample {
            seed: None,
            samples: None,
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        }
    }
}

/// What [`ScenarioProblem::prepare`] is asked to do besides the defaults.
pub struct Prepare<'p> {
    /// Keep every algebraic variable in the controller's NLP (default: the
    /// explicit, unbounded ones are substituted where they are used).
    pub keep_algebraics: bool,
    pub region: RegionSource,
    /// Called once per sampled one-step simulation (progress bars).
    pub on_sample: &'p (dyn Fn() + Sync),
}

impl Default for Prepare<'_> {
    fn default() -> Self {
        Prepare {
            keep_algebraics: false,
            region: RegionSource::default(),
            on_sample: &|| {},
        }
    }
}

/// A scenario ready to solve: its first NLP's spec with the terminal
/// conditions in it, the region they came from, the plant's code and the
/// controller's (the plant's model with explicit algebraics substituted).
pub struct ScenarioProblem {
    pub scenario: Scenario,
    pub spec: OcpSpec,
    pub region: Option<TerminalRegion>,
    /// The user's model, as the controller knows it.
    pub model: ModelCode,
    /// What the closed loop simulates: `model`, or with `plant_params` the
    /// model compiled with other parameter values.
    pub plant: ModelCode,
    pub controller: ModelCode,
}

impl ScenarioProblem {
    /// Resolve scenario `name` of `compiled` to numbers, compute its terminal
    /// region as `how` says, and build the controller's code.
    pub fn prepare(
        compiled: &CompiledModel,
        name: &str,
        how: &Prepare,
    ) -> Result<ScenarioProblem, Error> {
        let scenario = compiled.scenario(name)?.clone();
        let spec = ocp_spec(&compiled.code, &scenario)?;
        Self::from_spec(&compiled.code, scenario, spec, how)?.with_plant_of(compiled)
    }

    /// Scenario `name` for its plant alone ([`simulator`](Self::simulator)):
    /// without its terminal conditions, so that no region is sampled for a
    /// controller that will not run.
    pub fn for_plant(compiled: &CompiledModel, name: &str) -> Result<ScenarioProblem, Error> {
        let scenario = compiled.scenario(name)?.clone();
        let mut spec = ocp_spec(&compiled.code, &scenario)?;
        spec.terminal = crate::transcribe::TerminalCondition::Free;
        Self::from_spec(&compiled.code, scenario, spec, &Prepare::default())?
            .with_plant_of(compiled)
    }

    /// The plant the scenario asks for: with `plant_params`, `compiled`'s
    /// model compiled again with them ([`mismatched_plant`]); else as it is.
    /// Every way to a closed loop ends here, so that a mismatch is never
    /// dropped.
    pub fn with_plant_of(mut self, compiled: &CompiledModel) -> Result<ScenarioProblem, Error> {
        if let Some(plant) = mismatched_plant(compiled, &self.scenario)? {
            self.plant = plant;
        }
        Ok(self)
    }

    /// As [`ScenarioProblem::prepare`], from a spec already made (and perhaps
    /// changed: `nmpcc terminal --rho-x`).
    pub fn from_spec(
        model: &ModelCode,
        scenario: Scenario,
        spec: OcpSpec,
        how: &Prepare,
    ) -> Result<ScenarioProblem, Error> {
        let controller = model
            .controller(how.keep_algebraics)
            .map_err(|e| Error::new(e.to_string()))?;
        Self::with_controller(model, controller, scenario, spec, how)
    }

    /// As [`from_spec`](Self::from_spec) with the controller's code given
    /// (`model.controller(how.keep_algebraics)`): several scenarios of one
    /// model share it instead of compiling it once each (seconds on the train).
    pub fn with_controller(
        model: &ModelCode,
        controller: ModelCode,
        scenario: Scenario,
        mut spec: OcpSpec,
        how: &Prepare,
    ) -> Result<ScenarioProblem, Error> {
        let region = terminal_region(model, &scenario, &spec, &how.region, how.on_sample)?;
        if let Some(r) = &region {
            spec.set_region(r.spec());
        }
        Ok(ScenarioProblem {
            scenario,
            spec,
            region,
            model: model.clone(),
            plant: model.clone(),
            controller,
        })
    }

    /// The scenario's first NLP (from its initial state).
    pub fn nlp(&self) -> Result<CollocatedNlp, TranscribeError> {
        CollocatedNlp::new(&self.controller, self.spec.clone())
    }

    fn codes(&self) -> closed_loop::Codes<'_> {
        closed_loop::Codes {
            model: &self.model,
            plant: &self.plant,
            controller: &self.controller,
        }
    }

    /// The closed loop: NMPC on this problem against the plant simulator.
    pub fn closed_loop(
        &self,
        settings: &LoopSettings,
        on_step: &mut dyn FnMut(&StepRecord),
    ) -> Result<LoopRun, LoopError> {
        closed_loop::run(
            self.codes(),
            &self.scenario,
            self.spec.clone(),
            self.region.as_ref(),
            settings,
            on_step,
        )
    }

    /// The controller of [`closed_loop`](Self::closed_loop) for a loop of
    /// the caller's own: one measured state in, one move out.
    pub fn controller<'p>(
        &'p self,
        settings: &'p LoopSettings,
    ) -> Result<closed_loop::Controller<'p>, LoopError> {
        closed_loop::Controller::new(
            self.codes(),
            &self.scenario,
            self.spec.clone(),
            self.region.as_ref(),
            settings,
        )
    }

    /// The open-loop NLPs of ISS sampling (thesis 3.4): this problem's,
    /// from sampled initial states, solved with `options`.
    pub fn iss_sampler<'p>(
        &'p self,
        options: &'p crate::solve::Options,
    ) -> crate::control::iss::Sampler<'p> {
        crate::control::iss::Sampler {
            model: &self.model,
            controller: &self.controller,
            spec: &self.spec,
            options,
        }
    }

    /// The plant of [`closed_loop`](Self::closed_loop), one step at a time.
    pub fn simulator<'p>(
        &'p self,
        settings: &'p LoopSettings,
    ) -> Result<closed_loop::Simulator<'p>, LoopError> {
        closed_loop::Simulator::new(self.codes(), &self.scenario, self.spec.clone(), settings)
    }
}

/// The QIH terminal region of a scenario's spec (`None` without QIH terminal
/// conditions), sampled or from a given bound.
pub fn terminal_region(
    code: &ModelCode,
    scenario: &Scenario,
    spec: &OcpSpec,
    source: &RegionSource,
    on_sample: &(dyn Fn() + Sync),
) -> Result<Option<TerminalRegion>, Error> {
    if spec.qih().is_none() {
        return Ok(None);
    }
    let located = |e: String| Error::new(e).context("terminal region").at(scenario.span);
    match *source {
        RegionSource::Bound { m, q } => terminal::from_bound(code, spec, m, q)
            .map(Some)
            .map_err(located),
        RegionSource::Sample {
            seed,
            samples,
            threads,
        } => terminal::for_scenario(
            code,
            spec,
            seed.or(scenario.seed).unwrap_or(0),
            samples,
            threads,
            on_sample,
        )
        .map_err(located),
    }
}

/// Given setpoints that are not steady states, as warnings for `check`
/// (the model's functions interpreted: no native code for a check).
pub fn setpoint_diagnostics(model: &Model) -> Result<Vec<Diagnostic>, JitError> {
    let given = model.setpoint_span.is_some()
        || model.scenarios.iter().any(|sc| {
            sc.setpoints
                .iter()
                .any(|sp| matches!(sp.value, SetpointSpec::Values(_)))
        });
    if model.is_static_nlp() || !given {
        return Ok(Vec::new());
    }
    let code = ModelCode::new(model.clone(), false)?;
    Ok(crate::transcribe::scenario::setpoint_warnings(&code)
        .into_iter()
        .map(|(span, message)| Diagnostic::warning(span, message).with_label("not an equilibrium"))
        .collect())
}

/// How many orders of magnitude apart variables may be before `check`
/// suggests `scale` factors (the solver's steps and tolerances are in the
/// variables' units).
const VARIABLE_SPREAD: f64 = 1e3;

/// A variable's typical size: its `init`, else its largest finite bound;
/// None where it has neither (or is scaled already).
fn typical_size(v: &crate::model::Var) -> Option<f64> {
    if v.scale.is_some() {
        return None;
    }
    let bounds = [v.lo, v.hi]
        .into_iter()
        .filter(|b| b.is_finite())
        .map(f64::abs);
    let size = match v.init {
        Some(x) if x != 0.0 => x.abs(),
        _ => bounds.fold(0.0, f64::max),
    };
    (size > 0.0).then_some(size)
}

/// `check`'s scaling hints: where the variables' typical sizes (their
/// `init`, else their bounds) span more than [`VARIABLE_SPREAD`], each
/// variable of order 100 or more, or 0.01 or less, gets a warning with the
/// `scale` that brings it to order 1.
pub fn scaling_diagnostics(model: &Model) -> Vec<Diagnostic> {
    use crate::model::VarKind;
    let sized: Vec<(&crate::model::Var, f64)> = model
        .vars
        .iter()
        .filter(|v| !matches!(v.kind, VarKind::Disturbance | VarKind::Substituted))
        .filter_map(|v| typical_size(v).map(|s| (v, s)))
        .collect();
    let (lo, hi) = sized
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), (_, s)| {
            (a.min(*s), b.max(*s))
        });
    if sized.is_empty() || hi / lo <= VARIABLE_SPREAD {
        return Vec::new();
    }
    let smallest = sized
        .iter()
        .find(|(_, s)| *s == lo)
        .map(|(v, _)| v.name.clone());
    sized
        .iter()
        .filter(|(_, s)| s.log10().abs() >= 2.0)
        .map(|(v, s)| {
            let order = s.log10().round() as i32;
            Diagnostic::warning(
                v.span,
                format!(
                    "`{}` is of order 1e{order}, the model's variables span {:.0e} to {:.0e}",
                    v.name, lo, hi
                ),
            )
            .with_label("badly scaled for the solver")
            .with_hint(format!(
                "`scale 1e{}` on it makes it of order 1 for the solver (its values and outputs keep their units){}",
                -order,
                smallest.as_ref().map_or(String::new(), |n| format!("; the smallest is `{n}`"))
            ))
        })
        .collect()
}

/// How many orders of magnitude an equation's size may be from the median
/// equation's before `check` suggests its `scale`.
const ROW_SPREAD: f64 = 1e4;

/// `check`'s row hints: each DAE equation's size at the model's initial
/// point, the largest |d row / d v| times v's typical size over the
/// variables it contains (what a relative change of each variable moves
/// it by); an equation more than [`ROW_SPREAD`] from the median gets a
/// warning with the `scale` that brings it to the median's order.
pub fn row_scaling_diagnostics(model: &Model) -> Result<Vec<Diagnostic>, JitError> {
    use crate::expr::kernel::{KernelKind, Slot};
    use crate::jit::evaluator::Part;
    if model.is_static_nlp() || model.equations.len() < 2 {
        return Ok(Vec::new());
    }
    let code = ModelCode::new(model.clone(), false)?;
    let (set, ev) = (&code.set, &code.ev);
    let Some(k) = set.kernels.iter().position(|k| k.kind == KernelKind::Dae) else {
        return Ok(Vec::new());
    };
    let kernel = &set.kernels[k];
    let mut jac = vec![0.0; kernel.jac.nnz()];
    let inputs = set.layout.default_inputs(model);
    ev.eval(k, Part::Jac, &inputs, &[], &mut jac, &mut Vec::new());
    let size_of = |slot: u32| match set.layout.slot(slot) {
        Slot::Var(v) | Slot::Der(v) | Slot::Previous(v) => {
            typical_size(model.var(v)).unwrap_or(1.0)
        }
        _ => 1.0,
    };
    let mut rows = vec![0.0f64; kernel.rows.len()];
    for (&(r, c), &value) in kernel.jac.entries.iter().zip(&jac) {
        let size = (value * size_of(kernel.columns[c as usize])).abs();
        if size.is_finite() {
            rows[r as usize] = rows[r as usize].max(size);
        }
    }
    let mut sorted: Vec<f64> = rows.iter().copied().filter(|r| *r > 0.0).collect();
    sorted.sort_by(f64::total_cmp);
    let Some(&median) = sorted.get(sorted.len() / 2) else {
        return Ok(Vec::new());
    };
    let flagged = rows
        .iter()
        .enumerate()
        .filter(|(i, r)| {
            **r > 0.0
                && (*r / median).log10().abs() > ROW_SPREAD.log10()
                && model.equations.get(*i).is_some_and(|e| e.scale.is_none())
        })
        .map(|(i, r)| {
            let order = (r / median).log10().round() as i32;
            Diagnostic::warning(
                kernel.row_spans[i],
                format!(
                    "equation `{}` is of order 1e{} at the initial point, the median equation 1e{}",
                    kernel.rows[i],
                    r.log10().round() as i32,
                    median.log10().round() as i32
                ),
            )
            .with_label("badly scaled row")
            .with_hint(format!(
                "`scale 1e{}` after the equation brings it to the median's order for the solver",
                -order
            ))
        })
        .collect();
    Ok(flagged)
}

/// Every scenario's `solver` settings checked against the solver's options,
/// as diagnostics for `check`.
/// `check`'s warnings on eNMPC-sc settings: δ > 1 is allowed (the thesis's
/// Table 5.4 runs 2.5) but the shifted plan may then violate the row.
/// `check` only: every command compiles the whole file, and a scenario not
/// being run should not speak up.
pub fn stabilizing_diagnostics(model: &Model) -> Vec<Diagnostic> {
    model
        .scenarios
        .iter()
        .filter_map(|sc| sc.stabilizing.as_ref())
        .filter(|st| st.delta > 1.0)
        .map(|st| {
            Diagnostic::warning(st.delta_span, delta_note(st.delta))
                .with_label("above 1")
                .with_hint("allowed (the thesis's Table 5.4 runs delta = 2.5); the row's slack keeps the NLP feasible")
        })
        .collect()
}

/// What δ > 1 costs, in words (`check`'s warning, the run's note).
pub fn delta_note(delta: f64) -> String {
    format!("delta = {delta} > 1: the stabilizing row can then exclude the shifted plan, so recursive feasibility (Lemma 36) is not guaranteed")
}

pub fn solver_setting_diagnostics(model: &Model) -> Vec<Diagnostic> {
    model
        .scenarios
        .iter()
        .filter_map(|sc| {
            let mut opts = crate::solve::Options::default();
            crate::control::apply_solver_settings(sc, &mut opts).err()
        })
        .map(|(span, e)| {
            Diagnostic::error(span, e)
                .with_label("solver option")
                .with_hint("solver options go by IPOPT's names: docs/language.md, `solver`")
        })
        .collect()
}

/// The sizes of a scenario's first NLP without computing its terminal
/// region: the NLP's shape does not depend on the region's P or radius.
pub fn nlp_sizes(
    compiled: &CompiledModel,
    name: &str,
    keep_algebraics: bool,
) -> Result<crate::transcribe::NlpSizes, Error> {
    let sc = compiled.scenario(name)?;
    let spec = ocp_spec(&compiled.code, sc)?;
    let controller = compiled
        .code
        .controller(keep_algebraics)
        .map_err(|e| Error::new(e.to_string()))?;
    CollocatedNlp::shape(&controller, spec).map_err(|e| Error::new(e.0).at(sc.span))
}

/// The steady-state problem of `nmpcc steady` (and Python's `steady`): the
/// optimum of cost `objective` at steady state with the `fixed` values, or
/// without a cost the equilibrium at them, which must then leave no degree
/// of freedom (else the error names the free controls).
pub fn steady_nlp(
    code: &crate::jit::ModelCode,
    objective: Option<&str>,
    fixed: &[(VarId, f64)],
) -> Result<crate::transcribe::steady::SteadyNlp, String> {
    let m = &code.model;
    let cost = match objective {
        Some(name) => {
            let id = m.cost_by_name(name).ok_or_else(|| {
                let names = m.costs.iter().map(|c| c.name.as_str());
                let hint = crate::text::closest(name, names)
                    .map(|c| format!("; did you mean `{c}`?"))
                    .unwrap_or_default();
                format!("the model has no cost `{name}`{hint}")
            })?;
            Some(
                crate::transcribe::scenario::cost_kernel(m, &code.set, id)
                    .ok_or("cost kernel missing")?,
            )
        }
        None => None,
    };
    let guess: Vec<f64> = m.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let nlp = crate::transcribe::steady::SteadyNlp::new(code, cost, fixed, &guess)
        .ok_or("the model has no DAE equations")?;
    if cost.is_none() {
        degrees_of_freedom(m, &nlp, fixed)?;
    }
    Ok(nlp)
}

/// Values by variable name (`--fix NAME=VALUE`, Python's `fix={...}`) as
/// the model's variables.
pub fn fixed_values(model: &Model, named: &[(String, f64)]) -> Result<Vec<(VarId, f64)>, String> {
    named
        .iter()
        .map(|(name, x)| {
            let v = model.var_by_name(name.trim()).ok_or_else(|| {
                let names = model.vars.iter().map(|v| v.name.as_str());
                let hint = crate::text::closest(name.trim(), names)
                    .map(|c| format!("; did you mean `{c}`?"))
                    .unwrap_or_default();
                format!("the model has no variable `{name}`{hint}")
            })?;
            Ok((v, *x))
        })
        .collect()
}

/// An equilibrium without a cost must be determined by what is fixed.
fn degrees_of_freedom(
    m: &Model,
    nlp: &crate::transcribe::steady::SteadyNlp,
    fixed: &[(VarId, f64)],
) -> Result<(), String> {
    use crate::solve::Problem;
    let equations = nlp.equations();
    let (xl, xu, _, _) = nlp.bounds();
    let unknowns = (0..nlp.n()).filter(|&j| xl[j] < xu[j]).count();
    let free = unknowns.saturating_sub(equations);
    if free == 0 {
        return Ok(());
    }
    let controls: Vec<String> = m
        .vars_of(VarKind::Control)
        .filter(|(v, _)| !fixed.iter().any(|(f, _)| f == v))
        .map(|(_, var)| var.name.clone())
        .collect();
    let setpoint = match &m.setpoint {
        Some(SetpointSpec::Steady { .. }) => {
            " (the model's own `setpoint = steady(...)` says how its setpoint is found: `nmpcc compile FILE` prints it)"
        }
        _ => "",
    };
    Err(format!(
        "the steady state has {free} degree(s) of freedom left ({unknowns} unknowns, {equations} equations; free controls: {}): fix them (`--fix NAME=VALUE`, in Python `fix={{...}}`), or choose the best with a cost (`--objective COST`, `objective=`){setpoint}",
        if controls.is_empty() { "none".to_string() } else { controls.join(", ") }
    ))
}
