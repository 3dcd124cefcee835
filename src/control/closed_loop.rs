//! The closed loop (thesis 2.17, 3.1, 3.2, 4.28): at every sampling step, solve
//! the scenario's NMPC problem from the plant's state, apply the first control to
//! the plant simulator, add the scenario's mismatch (state noise, disturbance
//! noise, resets), repeat.
//!
//! Invariants: the plant is never left without a control — when an NLP fails,
//! the controller applies the next control of its previous plan (the shifted
//! plan) and the record says so; with no plan yet it holds the initial
//! point's controls (the train's first NLP failing and the new setpoint's
//! controls applied to the old steady state drained a holdup in one step, so
//! the plant left its model's domain). The same seed gives the same
//! trajectory (one seeded generator, drawn in a fixed order).
//!
//! A solved NLP's plan is not applied unchecked: the controller first
//! simulates its model over one step with the plan's first move at the nominal
//! disturbances (it does not know the plant's noise). The NLP sees its states
//! only at collocation points, and an element can hide what happens between
//! them: on the train (terminal_n10_noise, step 101) an acceptable plan with
//! both bottoms flows at 0 and V_B1 = 7.5 ran a tray dry within the minute and
//! the plant left its model's domain. A plan whose simulation fails is
//! rejected like a failed NLP: the shifted previous plan is applied.

use super::plant::{ControlProfile, Plant, PlantOptions};
use super::terminal::{self, TerminalRegion};
use crate::expr::kernel::KernelSet;
use crate::jit::evaluator::{Evaluator, Part};
use crate::model::{Distribution, Model, Scenario, VarId, VarKind};
use crate::solve::{self, Status, WarmStart};
use crate::transcribe::scenario::{base_values, cost_kernel, point_values, stage_costs};
use crate::transcribe::{CollocatedNlp, ModelCode, OcpSpec};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

#[derive(Debug, Clone)]
pub struct LoopSettings {
    /// Sampling steps to run (default: the scenario's `steps`).
    pub steps: Option<usize>,
    pub solver: solve::Options,
    pub plant: PlantOptions,
    /// Replaces the scenario's seed.
    pub seed: Option<u64>,
    /// Steps whose solve is given no iterations: fault injection, to drill the
    /// fallback (and to test it).
    pub inject_failures: Vec<usize>,
    /// The barrier parameter a warm-started solve begins with. The shifted
    /// solution is near the next optimum, and starting at μ = 0.1 throws that
    /// away; smaller values than 1e-3 cost robustness (docs/performance.md,
    /// tuning decisions).
    pub warm_mu_init: f64,
    /// Simulate each new plan's first move on the model before applying it
    /// (see the module's doc). Off only to measure what the check costs.
    pub check_plan: bool,
}

impl Default for LoopSettings {
    fn default() -> LoopSettings {
        LoopSettings {
            steps: None,
            solver: solve::Options {
                max_iter: 500,
                // IPOPT's acceptable_tol (1e-6) stands. The violation an
                // acceptable plan may have is tighter than IPOPT's 1e-2: the
                // plan's states must satisfy the model to be worth applying.
                acceptable_constr_viol_tol: 1e-6,
                // IPOPT's default: the shifted plan's variables and
                // multipliers at least 1e-3 inside their bounds. Closer,
                // pairs with both near zero leave the first Newton step no
                // room (docs/performance.md, tuning decisions).
                warm_start_bound_push: 1e-3,
                ..Default::default()
            },
            plant: PlantOptions::default(),
            seed: None,
            inject_failures: Vec::new(),
            warm_mu_init: 1e-3,
            check_plan: true,
        }
    }
}

/// One sampling step: the state the controller saw, the control it applied.
#[derive(Debug, Clone, Serialize)]
pub struct StepRecord {
    pub step: usize,
    pub time: f64,
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub setpoint_x: Vec<f64>,
    pub setpoint_u: Vec<f64>,
    /// The scenario's objective without its terminal costs, at (x, u): x'Qx +
    /// u'Ru in deviation variables for a tracking cost.
    pub tracking_cost: f64,
    /// L_ec(x, u) - L_ec(setpoint), where the model has a cost `economic`.
    pub economic_cost: Option<f64>,
    /// Squared distance of the state to the setpoint.
    pub distance: f64,
    pub solve_seconds: f64,
    /// The plan check's one-step simulation (0 when there was no plan to
    /// check): controller time on top of the NLP's.
    pub check_seconds: f64,
    pub iterations: usize,
    pub horizon: usize,
    pub status: Status,
    /// The control came from the shifted previous plan (the NLP failed, or
    /// its plan was rejected).
    pub fallback: bool,
    /// Why the NLP's plan was rejected although the solve succeeded: the
    /// error of the model's one-step simulation under its first move.
    pub rejected: Option<String>,
    /// The plan in force after this step: the new solution's controls, or the
    /// shifted previous plan after a failure (its first entry was applied).
    #[serde(skip)]
    pub plan: Vec<Vec<f64>>,
    /// The solver's iteration log of this step (both tries after a failed
    /// warm start), for `simulate --solver-log`.
    #[serde(skip)]
    pub log: Vec<solve::IterLog>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Stat {
    pub mean: f64,
    pub max: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub steps: usize,
    pub tracking_cost_sum: f64,
    pub economic_cost_sum: Option<f64>,
    pub solve_seconds: Stat,
    pub check_seconds: Stat,
    pub iterations: Stat,
    pub failures: usize,
    /// Of the failures, the plans that were solved but failed the one-step
    /// simulation check.
    pub rejected_plans: usize,
    pub final_distance: f64,
    /// How the step NLPs ended, by status (`optimal`, `acceptable`, ...): a
    /// loop of NLPs that only ever end `acceptable` has no failures and is
    /// not converging either.
    pub statuses: std::collections::BTreeMap<String, usize>,
}

#[derive(Debug, Clone)]
pub struct LoopRun {
    pub scenario: String,
    pub state_names: Vec<String>,
    pub control_names: Vec<String>,
    pub step: f64,
    pub records: Vec<StepRecord>,
}

/// Why a closed loop could not run on: the library's located error (with
/// the step where it stopped).
pub type LoopError = crate::Error;

/// Evaluates a cost kernel at a plant point (state, algebraics, controls,
/// disturbances) against a setpoint.
struct CostEval<'a> {
    model: &'a Model,
    set: &'a KernelSet,
    ev: &'a Evaluator,
    inputs: Vec<f64>,
    scratch: Vec<f64>,
}

impl<'a> CostEval<'a> {
    fn new(code: &'a ModelCode) -> CostEval<'a> {
        CostEval {
            model: &code.model,
            set: &code.set,
            ev: &code.ev,
            inputs: code.set.layout.default_inputs(&code.model),
            scratch: Vec::new(),
        }
    }

    /// `values`: every model variable; `setpoint`: every model variable.
    fn eval(&mut self, kernel: usize, values: &[f64], setpoint: &[f64]) -> f64 {
        let layout = &self.set.layout;
        for i in 0..self.model.vars.len() {
            let v = VarId(i as u32);
            self.inputs[layout.var(v) as usize] = values[i];
            self.inputs[layout.setpoint(v) as usize] = setpoint[i];
        }
        let mut out = [0.0];
        self.ev.eval(
            kernel,
            Part::Values,
            &self.inputs,
            &[],
            &mut out,
            &mut self.scratch,
        );
        out[0]
    }
}

fn draw(rng: &mut ChaCha8Rng, d: Distribution) -> f64 {
    match d {
        Distribution::Uniform { lo, hi } => lo + (hi - lo) * rng.gen::<f64>(),
        Distribution::Normal { mean, sd } => mean + sd * super::standard_normal(rng),
    }
}

/// The previous solution moved one element on, from the measured state `x0`.
/// Multipliers move with their element too, as the point is near the next
/// optimum only with them (docs/performance.md, tuning decisions).
fn shift(nlp: &CollocatedNlp, w: &WarmStart, x0: &[f64]) -> WarmStart {
    WarmStart {
        x: nlp.shifted(&w.x, x0),
        lambda: nlp.shifted_rows(&w.lambda),
        z_lower: nlp.shifted_vars(&w.z_lower),
        z_upper: nlp.shifted_vars(&w.z_upper),
    }
}

/// The plant's input over one element: with a value per collocation point
/// (`u_elem` longer than the controls), the polynomial through them.
fn control_profile(
    nlp: &CollocatedNlp,
    u_elem: &[f64],
    nu: usize,
    length: f64,
) -> Option<ControlProfile> {
    (u_elem.len() > nu).then(|| ControlProfile {
        tau: nlp.radau().tau.clone(),
        values: u_elem.chunks(nu).map(<[f64]>::to_vec).collect(),
        length,
    })
}

/// Set the plant's controls (the element's first values, and the profile if
/// any) and its disturbances (from `values`, every model variable).
fn apply_inputs(
    plant: &mut Plant,
    model: &Model,
    controls: &[VarId],
    u_elem: &[f64],
    profile: Option<ControlProfile>,
    values: &[f64],
) {
    for (c, v) in controls.iter().enumerate() {
        plant.set_input(*v, u_elem[c]);
    }
    plant.set_control_profile(profile);
    for (i, var) in model.vars.iter().enumerate() {
        if var.kind == VarKind::Disturbance {
            plant.set_input(VarId(i as u32), values[i]);
        }
    }
}

/// One step's NLP: from the shifted plan (barrier from `warm_mu`) if there is
/// one, and from the cold guess if that fails.
fn solve_step(
    nlp: &mut CollocatedNlp,
    opts: &solve::Options,
    warm_mu: f64,
    start: Option<&WarmStart>,
) -> solve::Solution {
    let Some(start) = start else {
        return solve::solve(nlp, opts, None);
    };
    let warm_opts = solve::Options {
        mu_init: warm_mu,
        ..opts.clone()
    };
    let first = solve::solve(nlp, &warm_opts, Some(start));
    if first.status.is_success() || opts.max_iter == 0 {
        return first;
    }
    // A shifted plan can start the solver in a bad region; the cold guess
    // from the measured state is the second try.
    let mut sol = solve::solve(nlp, opts, None);
    sol.iterations += first.iterations;
    sol.seconds += first.seconds;
    sol.log = [first.log, sol.log].concat();
    sol
}

/// Run a scenario's closed loop from its first NLP's `spec` (terminal
/// conditions in it, computed at the first setpoint: `first_region`).
/// `on_step` sees every record as it is made (for progress bars).
///
/// `plant` is the user's model; `controller` is the model the NLP is built
/// from (the same, or with explicit algebraics substituted: variable ids and
/// kernel order agree, see [`crate::transcribe::controller_model`]).
/// [`crate::pipeline::ScenarioProblem::closed_loop`] prepares all of them.
pub fn run(
    plant: &ModelCode,
    controller: &ModelCode,
    sc: &Scenario,
    spec: OcpSpec,
    first_region: Option<&TerminalRegion>,
    settings: &LoopSettings,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<LoopRun, LoopError> {
    let code = plant;
    let ModelCode { model, set, .. } = code;
    let steps = settings.steps.or(sc.steps).ok_or_else(|| {
        format!(
            "scenario `{}` gives no `steps`: set `steps = N` in it or pass a step count",
            sc.name
        )
    })?;
    let seed = settings.seed.or(sc.seed).unwrap_or(0);
    let step_len = spec.step;
    let stage_objective = stage_costs(model, set, &spec.objective);
    let mut setpoint = spec.setpoint.clone();
    let mut nlp = CollocatedNlp::new(controller, spec).map_err(|e| e.0)?;
    let mut plant = Plant::new(code).map_err(|e| e.0)?;
    let states: Vec<VarId> = model.vars_of(VarKind::State).map(|(v, _)| v).collect();
    let controls: Vec<VarId> = model.vars_of(VarKind::Control).map(|(v, _)| v).collect();
    let algebraics: Vec<VarId> = model.vars_of(VarKind::Algebraic).map(|(v, _)| v).collect();
    let economic = model
        .cost_by_name("economic")
        .and_then(|c| cost_kernel(model, set, c));
    let mut costs = CostEval::new(code);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);

    // The plant's values of every variable: disturbances (nominal + noise),
    // the applied controls, its states and algebraics.
    let mut nominal = base_values(model, sc);
    let mut x: Vec<f64> = nlp.spec.x0.clone();
    let mut z: Vec<f64> = algebraics
        .iter()
        .map(|v| model.var(*v).init.unwrap_or(0.0))
        .collect();
    let mut plan: Vec<Vec<f64>> = Vec::new();
    let mut warm: Option<WarmStart> = None;
    let mut records = Vec::with_capacity(steps);

    for k in 0..steps {
        // Scheduled changes take effect at the start of step k.
        if k > 0 {
            if let Some(d) = sc.disturbance_steps.iter().find(|d| d.at == k) {
                for &(v, val) in &d.value {
                    nominal[v.index()] = val;
                }
                nlp.set_fixed(nominal.clone());
            }
            if let Some(s) = sc.setpoints.iter().find(|s| s.at == k) {
                setpoint = point_values(code, &s.value, &nominal)
                    .map_err(|e| e.context(format!("setpoint at step {k}")).at_step(k))?;
                nlp.set_setpoint(setpoint.clone());
                // Terminal conditions follow the setpoint (4.28).
                if let Some(first) = first_region {
                    let region =
                        terminal::at_new_setpoint(code, &nlp.spec, first).map_err(|e| {
                            crate::Error::new(format!("terminal region at step {k}: {e}"))
                                .at_step(k)
                        })?;
                    nlp.set_terminal(region.spec());
                }
            }
            if let Some(r) = sc.resets.iter().find(|r| r.at == k) {
                for &(v, val) in &r.value {
                    if let Some(s) = states.iter().position(|w| *w == v) {
                        x[s] = val;
                    }
                }
            }
        }

        // The controller.
        nlp.set_initial_state(&x);
        let mut opts = settings.solver.clone();
        if settings.inject_failures.contains(&k) {
            opts.max_iter = 0;
        }
        let start = warm.as_ref().map(|w| shift(&nlp, w, &x));
        let mut sol = solve_step(&mut nlp, &opts, settings.warm_mu_init, start.as_ref());
        let nu = controls.len();
        let mut ok = sol.status.is_success();
        let mut rejected = None;
        let solved_plan = ok.then(|| nlp.trajectory(&sol.x).1);
        let mut check_seconds = 0.0;
        if let Some(candidate) = solved_plan.as_ref().filter(|_| settings.check_plan) {
            // At the plant's own tolerance: at 1e-6 the train's step 101
            // (module doc) stepped over the dry tray and passed.
            let clock = std::time::Instant::now();
            let profile = control_profile(&nlp, &candidate[0], nu, step_len);
            apply_inputs(
                &mut plant,
                model,
                &controls,
                &candidate[0],
                profile,
                &nominal,
            );
            if let Err(e) = plant.integrate(&x, &z, step_len, &settings.plant) {
                rejected = Some(e.0);
                ok = false;
            }
            check_seconds = clock.elapsed().as_secs_f64();
        }
        // The element's control values: one value per control, or pieces
        // (`controls = points`); the initial controls are one value.
        let u_elem: Vec<f64> = match solved_plan.filter(|_| ok) {
            Some(us) => {
                plan = us;
                warm = Some(WarmStart::from_solution(&sol));
                plan[0].clone()
            }
            None => {
                if !plan.is_empty() {
                    // Shift the previous plan: its next control, holding the last.
                    if plan.len() > 1 {
                        plan.remove(0);
                    }
                    warm = start;
                }
                match plan.first() {
                    Some(u) => u.clone(),
                    None => nlp.spec.u0.clone(),
                }
            }
        };

        // With values at the collocation points the plant follows their
        // polynomial; the record shows the first point's values.
        let profile = control_profile(&nlp, &u_elem, nu, step_len);
        let u = u_elem[..nu].to_vec();

        // Stage costs at (x_k, u_k), with the plant's algebraics.
        let mut values = nominal.clone();
        for (s, v) in states.iter().enumerate() {
            values[v.index()] = x[s];
        }
        for (a, v) in algebraics.iter().enumerate() {
            values[v.index()] = z[a];
        }
        for (c, v) in controls.iter().enumerate() {
            values[v.index()] = u[c];
        }
        let tracking_cost: f64 = stage_objective
            .iter()
            .map(|&(w, kern)| w * costs.eval(kern, &values, &setpoint))
            .sum();
        let economic_cost = economic.map(|kern| {
            costs.eval(kern, &values, &setpoint) - costs.eval(kern, &setpoint, &setpoint)
        });
        let distance: f64 = states
            .iter()
            .enumerate()
            .map(|(s, v)| (x[s] - setpoint[v.index()]).powi(2))
            .sum();
        let record = StepRecord {
            step: k,
            time: k as f64 * step_len,
            x: x.clone(),
            u: u.clone(),
            setpoint_x: states.iter().map(|v| setpoint[v.index()]).collect(),
            setpoint_u: controls.iter().map(|v| setpoint[v.index()]).collect(),
            tracking_cost,
            economic_cost,
            distance,
            solve_seconds: sol.seconds,
            check_seconds,
            iterations: sol.iterations,
            horizon: nlp.spec.horizon,
            status: sol.status,
            fallback: !ok,
            rejected,
            plan: plan.clone(),
            log: std::mem::take(&mut sol.log),
        };
        on_step(&record);
        records.push(record);

        // The plant: controls, disturbances with their noise, one step.
        let mut disturbed = nominal.clone();
        for (i, var) in model.vars.iter().enumerate() {
            if var.kind == VarKind::Disturbance {
                let v = VarId(i as u32);
                if let Some(&(_, d)) = sc.disturbance_noise.iter().find(|(w, _)| *w == v) {
                    disturbed[i] += draw(&mut rng, d);
                }
            }
        }
        apply_inputs(&mut plant, model, &controls, &u_elem, profile, &disturbed);
        let next = plant
            .integrate(&x, &z, step_len, &settings.plant)
            .map_err(|e| crate::Error::new(format!("step {k}: {e}")).at_step(k))?;
        x = next.x;
        z = next.z;
        if let Some(noise) = sc.noise {
            for (s, v) in states.iter().enumerate() {
                let scale = if noise.relative {
                    setpoint[v.index()].abs()
                } else {
                    1.0
                };
                x[s] += scale * draw(&mut rng, noise.dist);
            }
        }
    }
    Ok(LoopRun {
        scenario: sc.name.clone(),
        state_names: states.iter().map(|v| model.var(*v).name.clone()).collect(),
        control_names: controls
            .iter()
            .map(|v| model.var(*v).name.clone())
            .collect(),
        step: step_len,
        records,
    })
}

impl LoopRun {
    pub fn summary(&self) -> Summary {
        let n = self.records.len().max(1) as f64;
        let stat = |f: &dyn Fn(&StepRecord) -> f64| Stat {
            mean: self.records.iter().map(f).sum::<f64>() / n,
            max: self.records.iter().map(f).fold(0.0, f64::max),
        };
        let economic = self
            .records
            .iter()
            .map(|r| r.economic_cost)
            .collect::<Option<Vec<f64>>>()
            .map(|v| v.iter().sum());
        Summary {
            scenario: self.scenario.clone(),
            steps: self.records.len(),
            tracking_cost_sum: self.records.iter().map(|r| r.tracking_cost).sum(),
            economic_cost_sum: if self.records.is_empty() {
                None
            } else {
                economic
            },
            solve_seconds: stat(&|r| r.solve_seconds),
            check_seconds: stat(&|r| r.check_seconds),
            iterations: stat(&|r| r.iterations as f64),
            failures: self.records.iter().filter(|r| r.fallback).count(),
            rejected_plans: self.records.iter().filter(|r| r.rejected.is_some()).count(),
            final_distance: self.records.last().map(|r| r.distance).unwrap_or(0.0),
            statuses: self
                .records
                .iter()
                .fold(Default::default(), |mut counts, r| {
                    *counts.entry(r.status.name().to_string()).or_insert(0) += 1;
                    counts
                }),
        }
    }
}
