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

mod adaptive;
mod realtime;
mod user_loop;

pub use adaptive::{choose_horizon, HorizonChoice, HorizonRecord};
pub use realtime::{RealtimeRecord, CORRECTION_REFINEMENT};
pub use user_loop::{Controller, Simulator};

use super::plant::{ControlProfile, Plant, PlantOptions};
use super::terminal::{self, TerminalRegion};
use crate::expr::kernel::{KernelId, KernelSet};
use crate::jit::evaluator::{Evaluator, Part};
use crate::model::{
    Distribution, Guess, Model, OnDisturbance, OnSetpointChange, PlantModel, Realtime, Scenario,
    Series, SetpointSpec, Start, VarId, VarKind,
};
use crate::solve::{self, Problem, Status, WarmStart};
use crate::transcribe::scenario::{base_values, cost_kernel, point_values, stage_costs};
use crate::transcribe::{CollocatedNlp, ModelCode, OcpSpec, SlackSums};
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
    /// Simulate each new plan's first move on the model before applying it
    /// (see the module's doc). Off only to measure what the check costs.
    pub check_plan: bool,
    /// Solve a step's starts (`starts = [...]`) on separate threads, one
    /// each. Default: when rayon's pool has more than one thread (the
    /// machine's cores, or `RAYON_NUM_THREADS`), so that a user who runs one
    /// loop per core with `RAYON_NUM_THREADS=1` does not get two threads per
    /// loop.
    pub parallel_starts: bool,
    /// eNMPC-sc: at one step, also solve the NLP for other δ with the run's
    /// V_{k-1}, l_{k-1} (thesis Table 5.1); the loop itself goes on with the
    /// scenario's δ.
    pub delta_sweep: Option<DeltaSweep>,
    /// Replaces the scenario's `realtime`, `clock` and `period`.
    pub realtime: Option<Realtime>,
    /// Simulate a correction the control bounds clipped on the model before
    /// applying it (with `check_plan`): safe, but on a large model the
    /// simulation is most of that step's delay.
    pub check_clipped_corrections: bool,
    /// Set (from any thread, or from `on_step`) to end the run before its
    /// next step: a caller's Ctrl-C. [`run`] then returns an error that says
    /// how many steps were made.
    pub stop: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
}

/// The δ of a Table 5.1 sweep and the step at which it is made.
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaSweep {
    pub at: usize,
    pub deltas: Vec<f64>,
}

/// One δ of a sweep: the predicted plan's Σ_{i<N} (L_ec(z_i, v_i) - L_ss)
/// and its first move.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    pub delta: f64,
    pub predicted_economic: Option<f64>,
    pub first_move: Vec<f64>,
    pub status: Status,
    pub iterations: usize,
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
                // The shifted plan stays where it was (1e-9 inside its
                // bounds, not IPOPT's 1e-3, which costs the soft
                // constraints' slacks their penalty), and the pairs
                // below μ's central path are moved onto it: without that,
                // pairs with both near zero leave the first Newton step no
                // room (docs/performance.md, tuning decisions).
                warm_start_bound_push: 1e-9,
                warm_start_recentre: true,
                // The shifted solution is near the next optimum, and
                // starting at μ = 0.1 throws that away; re-centred, 1e-6
                // saves one or two barrier stages a step over 1e-3
                // (docs/performance.md, tuning decisions).
                warm_start_mu_init: 1e-6,
                // ... and from the second step on, at the μ the step before
                // ended at: 1e-6 is large against a small objective, whose
                // barrier optima at 1e-6 and at the final μ lie far apart
                // (docs/performance.md, tuning decisions).
                warm_start_mu_previous: true,
                ..Default::default()
            },
            plant: PlantOptions::default(),
            seed: None,
            inject_failures: Vec::new(),
            parallel_starts: rayon::current_num_threads() > 1,
            check_plan: true,
            delta_sweep: None,
            realtime: None,
            check_clipped_corrections: true,
            stop: None,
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
    /// The disturbances the plant ran with over the step (scheduled values
    /// plus their noise), in model order.
    pub d: Vec<f64>,
    pub setpoint_x: Vec<f64>,
    pub setpoint_u: Vec<f64>,
    /// The scenario's objective without its terminal costs, at (x, u): x'Qx +
    /// u'Ru in deviation variables for a tracking cost.
    pub tracking_cost: f64,
    /// L_ec(x, u) - L_ec(setpoint), where the model has a cost `economic`.
    pub economic_cost: Option<f64>,
    /// Σ of `economic_cost` over the run's steps so far, this one included.
    pub economic_cost_running: Option<f64>,
    /// Its parts: L_ec(x_k, u_k) and L_ss, L_ec at the setpoint in force.
    pub economic_stage: Option<f64>,
    pub economic_setpoint: Option<f64>,
    /// The slacks of the solution applied, by kind (zero after a fallback).
    pub slacks: SlackSums,
    /// Squared distance of the state to the setpoint.
    pub distance: f64,
    /// The same with each deviation divided by the state's size: 1/scale
    /// where the model gives a `scale`, else max(1, |setpoint|), so that a
    /// temperature in K does not drown a concentration.
    pub scaled_distance: f64,
    pub solve_seconds: f64,
    /// The plan check's one-step simulation (0 when there was no plan to
    /// check): controller time on top of the NLP's.
    pub check_seconds: f64,
    pub iterations: usize,
    pub horizon: usize,
    /// The NLP's size at this step (it changes with adaptive horizons).
    pub nlp_variables: usize,
    pub nlp_constraints: usize,
    /// Adaptive horizons: how `horizon` was chosen.
    pub adaptive: Option<HorizonRecord>,
    /// `realtime`: how the move was made and when it reached the plant.
    pub realtime: Option<RealtimeRecord>,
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
    /// eNMPC-sc (5.6): the step's stabilizing bound Δ_k (None: left out),
    /// V_k of the plan in force (5.5), L_tr(x_k, u_k), the row's slack ξ^S
    /// and multiplier (the adaptive regularization weight).
    pub stabilizing: Option<StabilizingRecord>,
    /// The start whose solution was kept (`starts`).
    pub start: &'static str,
    /// The noise the plant got over this step (from x_k to x_{k+1}), as
    /// drawn: the noisy disturbances in model order, then the state noise
    /// per state (scaled if relative); empty without noise. Runs with one
    /// seed draw the same values whatever their controllers do.
    pub noise: Vec<f64>,
}

/// The stabilizing constraint at one step of an eNMPC-sc loop.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct StabilizingRecord {
    pub bound: Option<f64>,
    pub value: f64,
    pub stage_cost: f64,
    pub slack: f64,
    pub multiplier: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Stat {
    pub mean: f64,
    pub max: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct HorizonStat {
    pub mean: f64,
    pub min: usize,
    pub max: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub steps: usize,
    pub tracking_cost_sum: f64,
    /// Σ_{k = sum_from}^{sum_to} (L_ec(x_k, u_k) − L_ec(setpoint)), where the
    /// model has a cost `economic` (the thesis's Σ_{k=0}^{K}: K = 9 is ten
    /// steps).
    pub economic_cost_sum: Option<f64>,
    /// The steps the sums run over, both included.
    pub sum_from: usize,
    pub sum_to: usize,
    pub solve_seconds: Stat,
    pub check_seconds: Stat,
    pub iterations: Stat,
    /// The horizons N_k used (constant without adaptive horizons).
    pub horizon: HorizonStat,
    /// Adaptive horizons: the sensitivity steps (factorization at the
    /// solution and backsolve), on top of `solve_seconds`; the retries at
    /// N_max after a failure at a shorter horizon.
    pub sensitivity_seconds: Option<Stat>,
    pub retries: Option<usize>,
    /// `realtime`: steps by mode, delays, late solves.
    pub realtime: Option<RealtimeSummary>,
    pub failures: usize,
    /// eNMPC-sc: the largest slack ξ^S of the stabilizing row (0 in the
    /// nominal case, Remark 38).
    pub stabilizing_slack_max: Option<f64>,
    /// Of the failures, the plans that were solved but failed the one-step
    /// simulation check.
    pub rejected_plans: usize,
    pub final_distance: f64,
    /// How the step NLPs ended, by status (`optimal`, `acceptable`, ...): a
    /// loop of NLPs that only ever end `acceptable` has no failures and is
    /// not converging either.
    pub statuses: std::collections::BTreeMap<String, usize>,
}

/// A realtime run's steps by mode and its delays from measurement to move.
#[derive(Debug, Clone, Serialize)]
pub struct RealtimeSummary {
    pub steps_by_mode: std::collections::BTreeMap<String, usize>,
    /// By the clock, and the corrections' measured seconds.
    pub delay_seconds: Stat,
    pub correction_seconds: Stat,
    /// The model checks of clipped corrections, run while the corrected
    /// move is in force (not in the delay).
    pub correction_check_seconds: Stat,
    pub late: usize,
    pub bound_exceeded: usize,
    pub clipped: usize,
    /// Clipped corrections that failed the model check (the planned move
    /// replaced them when it ended).
    pub rejected_corrections: usize,
}

#[derive(Debug, Clone)]
pub struct LoopRun {
    pub scenario: String,
    pub state_names: Vec<String>,
    pub control_names: Vec<String>,
    pub disturbance_names: Vec<String>,
    /// The declared units (`unit "..."`, `time_unit = "..."`), for outputs.
    pub units: Units,
    pub step: f64,
    pub records: Vec<StepRecord>,
    /// The plant's state after the last step (at `records.len()` steps).
    pub final_state: Vec<f64>,
    /// The δ sweep, if one was asked for (`LoopSettings::delta_sweep`).
    pub sweep: Vec<SweepRow>,
}

/// The units a model declares, per variable in model order of each kind
/// (None: none declared).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Units {
    pub time: Option<String>,
    pub states: Vec<Option<String>>,
    pub controls: Vec<Option<String>>,
    pub disturbances: Vec<Option<String>>,
}

impl Units {
    pub fn of(model: &Model) -> Units {
        let of = |kind| model.vars_of(kind).map(|(_, v)| v.unit.clone()).collect();
        Units {
            time: model.time_unit.clone(),
            states: of(VarKind::State),
            controls: of(VarKind::Control),
            disturbances: of(VarKind::Disturbance),
        }
    }
}

/// Why a closed loop could not run on: the library's located error (with
/// the step where it stopped).
pub type LoopError = crate::Error;

/// Evaluates a cost kernel at a plant point (state, algebraics, controls,
/// disturbances) against a setpoint.
pub(crate) struct CostEval<'a> {
    model: &'a Model,
    set: &'a KernelSet,
    ev: &'a Evaluator,
    inputs: Vec<f64>,
    scratch: Vec<f64>,
}

impl<'a> CostEval<'a> {
    pub(crate) fn new(code: &'a ModelCode) -> CostEval<'a> {
        CostEval {
            model: &code.model,
            set: &code.set,
            ev: &code.ev,
            inputs: code.set.layout.default_inputs(&code.model),
            scratch: Vec::new(),
        }
    }

    /// `values`: every model variable; `setpoint`: every model variable;
    /// no move (`delta()` = 0).
    pub(crate) fn eval(&mut self, kernel: KernelId, values: &[f64], setpoint: &[f64]) -> f64 {
        self.eval_moved(kernel, values, values, setpoint)
    }

    /// [`eval`](Self::eval) after a move from `previous` (every model
    /// variable; `delta(u)` = u − previous(u)).
    fn eval_moved(
        &mut self,
        kernel: KernelId,
        values: &[f64],
        previous: &[f64],
        setpoint: &[f64],
    ) -> f64 {
        let layout = &self.set.layout;
        for i in 0..self.model.vars.len() {
            let v = VarId(i as u32);
            self.inputs[layout.var(v) as usize] = values[i];
            self.inputs[layout.setpoint(v) as usize] = setpoint[i];
            self.inputs[layout.previous(v) as usize] = previous[i];
        }
        let mut out = [0.0];
        self.ev.eval(
            kernel.index(),
            Part::Values,
            &self.inputs,
            &[],
            &mut out,
            &mut self.scratch,
        );
        out[0]
    }
}

/// |a − b|, Euclidean: the thesis's norm of a deviation (all states, or all
/// controls).
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// A plant state: its states and algebraics, and the control in force as
/// it is reached (the last piece of the move that led there): what
/// `delta()` of the next move is measured from.
#[derive(Debug, Clone)]
pub(crate) struct State {
    pub x: Vec<f64>,
    pub z: Vec<f64>,
    pub u: Vec<f64>,
    /// The time it is reached at (for disturbances given in time).
    pub t: f64,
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

/// One start of a step's NLP (see [`Start`]).
fn solve_from(
    nlp: &mut CollocatedNlp,
    start: Start,
    opts: &solve::Options,
    shifted: Option<&WarmStart>,
) -> solve::Solution {
    match start {
        Start::Shifted => solve_step(nlp, opts, shifted),
        Start::Economic => solve_from_economic_optimum(nlp, opts, shifted),
        Start::Linear => {
            let x = nlp.cold_point(Guess::Linear);
            solve::solve(nlp, opts, Some(&WarmStart::cold(x)))
        }
    }
}

/// The stabilized NLP is nonconvex: from the shifted plan the solver can
/// stop at a local optimum deep inside the trust region. This start: the
/// NLP's economic optimum (the row left out), then the stabilized NLP from
/// there (thesis 5.5 with the spec's remedy, docs/results.md).
fn solve_from_economic_optimum(
    nlp: &mut CollocatedNlp,
    opts: &solve::Options,
    shifted: Option<&WarmStart>,
) -> solve::Solution {
    let bound = nlp.stabilizing_bound();
    nlp.set_stabilizing_bound(None);
    let economic = solve_step(nlp, opts, shifted);
    nlp.set_stabilizing_bound(bound);
    if !economic.status.is_success() {
        return economic;
    }
    let from = WarmStart::from_solution(&economic);
    let mut sol = solve_step(nlp, opts, Some(&from));
    sol.iterations += economic.iterations;
    sol.seconds += economic.seconds;
    sol
}

/// The best successful solution (the lowest objective; the first start's
/// if none succeeded), its iterations and seconds the sums over all.
fn best_of(solutions: Vec<(Start, solve::Solution)>) -> Option<(solve::Solution, Start)> {
    let (iterations, seconds) = solutions.iter().fold((0, 0.0), |(i, s), (_, sol)| {
        (i + sol.iterations, s + sol.seconds)
    });
    let mut all = solutions.into_iter();
    let (mut start, mut best) = all.next()?;
    for (other, sol) in all {
        if sol.status.is_success() && (!best.status.is_success() || sol.objective < best.objective)
        {
            (start, best) = (other, sol);
        }
    }
    best.iterations = iterations;
    best.seconds = seconds;
    Some((best, start))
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
    plant.set_input_series(Vec::new(), 0.0);
    for (i, var) in model.vars.iter().enumerate() {
        if var.kind == VarKind::Disturbance {
            plant.set_input(VarId(i as u32), values[i]);
        }
    }
}

/// Disturbances given in time follow their series over the next
/// integration from time `t`, each with the offset of `values` (its noise)
/// from the series there.
fn follow_profiles(plant: &mut Plant, profiles: &[(VarId, Series)], values: &[f64], t: f64) {
    let series = profiles
        .iter()
        .map(|(v, s)| (*v, s.clone(), values[v.index()] - s.at(t)))
        .collect();
    plant.set_input_series(series, t);
}

/// One step's NLP: from the shifted plan as `opts` say (barrier from
/// `warm_start_mu_init`, pushed and re-centred) if there is one; if that
/// fails, from the shifted plan as IPOPT warm-starts
/// ([`CAUTIOUS_WARM_START`]); then from the cold guess. Each try's
/// iterations, time and log count in the result.
fn solve_step(
    nlp: &mut CollocatedNlp,
    opts: &solve::Options,
    start: Option<&WarmStart>,
) -> solve::Solution {
    let Some(start) = start else {
        return solve::solve(nlp, opts, None);
    };
    let cautious = cautious(opts);
    let same = opts.warm_start_mu_init == cautious.warm_start_mu_init
        && opts.warm_start_bound_push == cautious.warm_start_bound_push
        && !opts.warm_start_recentre;
    // The first try's budget serves only where a second try follows.
    let first = solve::Options {
        max_iter: match opts.warm_start_max_iter {
            0 => opts.max_iter,
            budget => opts.max_iter.min(budget),
        },
        ..opts.clone()
    };
    let tries = if same {
        &[opts][..]
    } else {
        &[&first, &cautious][..]
    };
    let mut spent: Option<solve::Solution> = None;
    for warm_opts in tries {
        let sol = with_tries_before(spent.take(), solve::solve(nlp, warm_opts, Some(start)));
        if sol.status.is_success() || opts.max_iter == 0 {
            return sol;
        }
        spent = Some(sol);
    }
    // A shifted plan can start the solver in a bad region; the cold guess
    // from the measured state is the last try.
    with_tries_before(spent, solve::solve(nlp, opts, None))
}

/// The solve's log shows a try begun at the cautious μ after a first one
/// that was not: the step was handed on. (Its iterations alone do not
/// say so: a step with several starts sums theirs.)
fn began_a_cautious_try(sol: &solve::Solution) -> bool {
    let cautious = CAUTIOUS_WARM_START.log10();
    let at_cautious = |l: &solve::IterLog| (l.lg_mu - cautious).abs() < 1e-9;
    let first_not = sol.log.first().is_some_and(|l| !at_cautious(l));
    first_not
        && sol
            .log
            .iter()
            .skip(1)
            .any(|l| l.iter == 0 && at_cautious(l))
}

/// `opts` with the second try's warm start (below).
fn cautious(opts: &solve::Options) -> solve::Options {
    solve::Options {
        warm_start_mu_init: CAUTIOUS_WARM_START,
        warm_start_bound_push: CAUTIOUS_WARM_START,
        warm_start_recentre: false,
        ..opts.clone()
    }
}

/// The barrier parameter and push of a step's second try: IPOPT's
/// `warm_start_bound_push`, and the μ the loop's warm starts began with
/// until 2026-12-24 (docs/performance.md, tuning decisions). Farther from
/// the shifted plan than the first try, it takes more iterations, and
/// solves some NLPs whose first try's line search failed.
const CAUTIOUS_WARM_START: f64 = 1e-3;

/// The first warm try's budget: four times the (lower) median of the
/// loop's last successful steps (the cold first solve among them, each at
/// most its own budget), at least 30; none (0) before the first. A loop whose steps take hundreds of iterations
/// keeps them; a step far beyond its loop's usual is a shifted plan far
/// from its optimum at a μ too small for it: the train's setpoint change at
/// N = 15 took 244 iterations from μ = 1e-9 (docs/performance.md).
fn warm_budget(recent: &std::collections::VecDeque<usize>) -> usize {
    if recent.is_empty() {
        return 0;
    }
    let mut sorted: Vec<usize> = recent.iter().copied().collect();
    sorted.sort_unstable();
    (WARM_BUDGET_FACTOR * sorted[(sorted.len() - 1) / 2]).max(WARM_BUDGET_FLOOR)
}

/// The steps [`warm_budget`] looks back over, and its factor and floor.
const RECENT_STEPS: usize = 9;
const WARM_BUDGET_FACTOR: usize = 4;
const WARM_BUDGET_FLOOR: usize = 30;

/// `sol` with the iterations, time and log of the failed tries before it.
fn with_tries_before(before: Option<solve::Solution>, mut sol: solve::Solution) -> solve::Solution {
    if let Some(first) = before {
        sol.iterations += first.iterations;
        sol.seconds += first.seconds;
        sol.log = [first.log, sol.log].concat();
    }
    sol
}

/// The models of a closed loop. Variable ids and kernel order agree in all
/// three (see [`crate::transcribe::controller_model`]).
#[derive(Clone, Copy)]
pub struct Codes<'a> {
    /// The user's model as the controller knows it: setpoints, terminal
    /// regions, recorded costs, and the simulations that predict (plan
    /// checks, asNMPC's x̄, LQR tails).
    pub model: &'a ModelCode,
    /// What is simulated as the plant: the model, or the model with other
    /// parameter values (`plant_params`).
    pub plant: &'a ModelCode,
    /// The model the NLP is built from (explicit algebraics substituted).
    pub controller: &'a ModelCode,
}

/// Run a scenario's closed loop from its first NLP's `spec` (terminal
/// conditions in it, computed at the first setpoint: `first_region`).
/// `on_step` sees every record as it is made (for progress bars).
///
/// [`crate::pipeline::ScenarioProblem::closed_loop`] prepares the codes.
pub fn run(
    codes: Codes<'_>,
    sc: &Scenario,
    spec: OcpSpec,
    first_region: Option<&TerminalRegion>,
    settings: &LoopSettings,
    on_step: &mut dyn FnMut(&StepRecord),
) -> Result<LoopRun, LoopError> {
    let steps = settings.steps.or(sc.steps).ok_or_else(|| {
        format!(
            "scenario `{}` gives no `steps`: set `steps = N` in it or pass a step count",
            sc.name
        )
    })?;
    let mut lp = Loop::new(codes, sc, spec, first_region, settings)?;
    let mut records = Vec::with_capacity(steps);
    let mut sweep = Vec::new();
    for k in 0..steps {
        let stopped = settings.stop.as_ref();
        if stopped.is_some_and(|s| s.load(std::sync::atomic::Ordering::Relaxed)) {
            return Err(crate::Error::new(format!(
                "the run was stopped after {k} of {steps} steps"
            )));
        }
        // Scheduled changes take effect at the start of step k.
        if k > 0 {
            lp.apply_schedule(k)?;
        }
        if let Some(ds) = settings.delta_sweep.as_ref().filter(|ds| ds.at == k) {
            sweep = lp.sweep(&ds.deltas);
        }
        let mut decision = lp.realtime_decision(k)?;
        lp.start_background(k, &decision);
        lp.note_background(&mut decision);
        let mut record = lp.record(k, &mut decision);
        (record.noise, record.d) = lp.advance_plant(k, &decision)?;
        on_step(&record);
        records.push(record);
    }
    let mut run = lp.finish(records);
    run.sweep = sweep;
    Ok(run)
}

/// The closed loop's state between steps: the controller's NLP and plan,
/// the plant and its state, the schedule's current values, the noise stream.
struct Loop<'a> {
    code: &'a ModelCode,
    sc: &'a Scenario,
    settings: &'a LoopSettings,
    first_region: Option<&'a TerminalRegion>,
    nlp: CollocatedNlp,
    plant: Plant,
    /// The model's simulator where the plant is another (`plant_params`);
    /// None: the plant is the model.
    model_sim: Option<Plant>,
    costs: CostEval<'a>,
    rng: ChaCha8Rng,
    states: Vec<VarId>,
    controls: Vec<VarId>,
    algebraics: Vec<VarId>,
    /// The objective without its terminal costs, and the model's `economic`.
    stage_objective: Vec<(f64, KernelId)>,
    economic: Option<KernelId>,
    step_len: f64,
    /// Every variable's nominal value (disturbances as scheduled), and the
    /// setpoint in force.
    nominal: Vec<f64>,
    setpoint: Vec<f64>,
    /// The plant's states and algebraics, the control in force, and the
    /// time.
    x: Vec<f64>,
    z: Vec<f64>,
    u: Vec<f64>,
    t: f64,
    /// The plan in force (element control values) and the warm start for the
    /// next solve.
    plan: Vec<Vec<f64>>,
    warm: Option<WarmStart>,
    /// The barrier parameter the solve that gave `warm` ended at (the next
    /// warm start's, with `warm_start_mu_previous`).
    warm_mu: Option<f64>,
    /// The iterations of the last successful steps, for the first warm
    /// try's budget ([`warm_budget`]).
    recent_iterations: std::collections::VecDeque<usize>,
    /// The next step begins with the cautious try: the last one was handed
    /// on to it, or began with it and still took more than the budget's
    /// floor. Far from the optimum for several steps (the start of a loop
    /// far from its setpoint, the steps after a setpoint change), a first
    /// try at a small μ fails its budget every step.
    cautious_first: bool,
    /// eNMPC-sc: V and L_tr of the last step (None: the row is left out at
    /// the next solve, as at k = 0 and after a setpoint change or reset).
    stabilizing_prev: Option<(f64, f64)>,
    /// Σ of the recorded economic stage costs so far.
    economic_running: f64,
    /// eNMPC-sc with `on_change = recompute`: the next Δ_k is V of the
    /// shifted previous plan against the new setpoint.
    recompute_bound: bool,
    /// How the plant is simulated: the settings' integrator, or one element
    /// of the controller's collocation (`plant = collocation`).
    plant_options: PlantOptions,
    /// The QIH terminal region in force (its LQR gain starts the tails of
    /// growing horizons).
    region: Option<TerminalRegion>,
    /// Adaptive horizons (Algorithm 48), when the scenario asks for them.
    adaptive: Option<adaptive::AdaptiveState>,
    /// Moves that meet the sampling instant (`realtime`), when asked for.
    realtime: Option<realtime::RealtimeState>,
    /// A setpoint change or state reset at this step (`setpoint`, `reset`):
    /// the next horizon is N_max whatever the prediction says.
    schedule_event: Option<&'static str>,
}

/// Which simulator a step runs on: the plant (what happens), or the
/// controller's model (what the controller predicts).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Simulated {
    Plant,
    Model,
}

/// What the controller did at one step.
struct Decision {
    /// The element's control values applied: one per control, or pieces.
    u_elem: Vec<f64>,
    sol: solve::Solution,
    /// The solve's plan was applied (else the shifted previous plan).
    ok: bool,
    rejected: Option<String>,
    check_seconds: f64,
    /// eNMPC-sc: Δ_k, V_k of the plan in force, ξ^S and the multiplier.
    stabilizing: Option<(Option<f64>, f64, f64, f64)>,
    /// The start whose solution was kept.
    start: Start,
    slacks: SlackSums,
    /// The previous move, held for this fraction of the step before
    /// `u_elem` reaches the plant (delayed NMPC).
    held: Option<(Vec<f64>, f64)>,
    realtime: Option<RealtimeRecord>,
}

/// One solve and its plan check.
struct Attempt {
    sol: solve::Solution,
    /// The start it solved from (the fallback's warm start).
    start: Option<WarmStart>,
    start_kept: Start,
    /// Solved, and its plan passed the check.
    ok: bool,
    solved_plan: Option<Vec<Vec<f64>>>,
    rejected: Option<String>,
    check_seconds: f64,
}

impl<'a> Loop<'a> {
    fn new(
        codes: Codes<'a>,
        sc: &'a Scenario,
        spec: OcpSpec,
        first_region: Option<&'a TerminalRegion>,
        settings: &'a LoopSettings,
    ) -> Result<Loop<'a>, LoopError> {
        let code = codes.model;
        let ModelCode { model, set, .. } = code;
        let seed = settings.seed.or(sc.seed).unwrap_or(0);
        let step_len = spec.step;
        let stage_objective = stage_costs(model, set, &spec.objective);
        let setpoint = spec.setpoint.clone();
        let plant_options = match sc.plant.unwrap_or_default() {
            PlantModel::Integrator => settings.plant.clone(),
            PlantModel::Collocation => PlantOptions {
                collocation: spec.collocation,
                fixed_step: Some(step_len),
                ..settings.plant.clone()
            },
        };
        let realtime = settings.realtime.or(sc.realtime);
        realtime::refuse_unsupported(realtime.as_ref(), sc)?;
        let nlp = CollocatedNlp::new(codes.controller, spec).map_err(|e| e.0)?;
        let plant = Plant::new(codes.plant).map_err(|e| e.0)?;
        let mismatched = !std::sync::Arc::ptr_eq(&codes.plant.model, &codes.model.model);
        let model_sim = match mismatched {
            true => Some(Plant::new(code).map_err(|e| e.0)?),
            false => None,
        };
        let ids = |kind| model.vars_of(kind).map(|(v, _)| v).collect::<Vec<VarId>>();
        let algebraics = ids(VarKind::Algebraic);
        let z = algebraics
            .iter()
            .map(|v| model.var(*v).init.unwrap_or(0.0))
            .collect();
        Ok(Loop {
            code,
            sc,
            settings,
            first_region,
            x: nlp.spec.x0.clone(),
            z,
            u: nlp.spec.previous.clone(),
            t: 0.0,
            nlp,
            plant,
            model_sim,
            costs: CostEval::new(code),
            rng: ChaCha8Rng::seed_from_u64(seed),
            states: ids(VarKind::State),
            controls: ids(VarKind::Control),
            algebraics,
            stage_objective,
            economic: model
                .cost_by_name("economic")
                .and_then(|c| cost_kernel(model, set, c)),
            step_len,
            nominal: base_values(model, sc),
            setpoint,
            plan: Vec::new(),
            warm: None,
            warm_mu: None,
            recent_iterations: Default::default(),
            cautious_first: false,
            stabilizing_prev: None,
            recompute_bound: false,
            economic_running: 0.0,
            plant_options,
            region: first_region.cloned(),
            adaptive: sc.adaptive.map(|a| {
                let radius = first_region.map_or(0.0, |r| r.radius);
                adaptive::AdaptiveState::new(a, radius)
            }),
            schedule_event: None,
            realtime: realtime.map(|rt| realtime::RealtimeState::new(rt, step_len)),
        })
    }

    /// The scenario's disturbance steps, setpoint changes (terminal
    /// conditions follow, 4.28) and state resets at step k.
    fn apply_schedule(&mut self, k: usize) -> Result<(), LoopError> {
        let sc = self.sc;
        // Disturbances in time: their value now is the nominal one.
        for (v, series) in &sc.profiles {
            self.nominal[v.index()] = series.at(self.t);
        }
        let disturbed = sc.disturbance_steps.iter().find(|d| d.at == k);
        if let Some(d) = disturbed {
            for &(v, val) in &d.value {
                self.nominal[v.index()] = val;
            }
            self.nlp.set_fixed(self.nominal.clone());
        }
        let recompute = disturbed.is_some() && sc.on_disturbance == Some(OnDisturbance::Recompute);
        if let Some(s) = sc.setpoints.iter().find(|s| s.at == k) {
            self.change_setpoint(k, &s.value)?;
        } else if let Some(spec) = self.setpoint_in_force(k).filter(|_| recompute) {
            self.change_setpoint(k, spec)?;
        }
        if let Some(r) = sc.resets.iter().find(|r| r.at == k) {
            self.forget_stabilizing_value();
            self.schedule_event = Some("reset");
            for &(v, val) in &r.value {
                if let Some(s) = self.states.iter().position(|w| *w == v) {
                    self.x[s] = val;
                }
            }
        }
        Ok(())
    }

    /// The setpoint `spec` at the current disturbances, from step k on: in
    /// the NLP, and the terminal conditions at it (4.28).
    fn change_setpoint(&mut self, k: usize, spec: &SetpointSpec) -> Result<(), LoopError> {
        self.setpoint = point_values(self.code, spec, &self.nominal)
            .map_err(|e| e.context(format!("setpoint at step {k}")).at_step(k))?;
        self.forget_stabilizing_value();
        self.schedule_event = Some("setpoint");
        self.nlp.set_setpoint(self.setpoint.clone());
        if let Some(first) = self.first_region {
            let region =
                terminal::at_new_setpoint(self.code, &self.nlp.spec, first).map_err(|e| {
                    crate::Error::new(format!("terminal region at step {k}: {e}")).at_step(k)
                })?;
            self.nlp.set_terminal(region.spec());
            self.region = Some(region);
        }
        Ok(())
    }

    /// The setpoint specification in force at step k: the last scheduled one
    /// at or before k, else the model's.
    fn setpoint_in_force(&self, k: usize) -> Option<&'a SetpointSpec> {
        let sc = self.sc;
        sc.setpoints
            .iter()
            .filter(|s| s.at <= k)
            .max_by_key(|s| s.at)
            .map(|s| &s.value)
            .or(self.code.model.setpoint.as_ref())
    }

    /// V_{k-1} of the old setpoint (or before a reset) means nothing now: the
    /// next stabilizing row is left out or recomputed, as the scenario says.
    fn forget_stabilizing_value(&mut self) {
        if let Some(st) = self.nlp.spec.stabilizing {
            self.stabilizing_prev = None;
            self.recompute_bound = st.on_change == OnSetpointChange::Recompute;
        }
    }

    /// Δ_k of this step: V_{k-1} - δ l_{k-1}; after a setpoint change or
    /// reset with `on_change = recompute`, V of the shifted previous plan
    /// (its last element at the new setpoint) against the new setpoint, the
    /// bound that plan meets (Lemma 36 with δ = 1); `None` leaves the row out.
    fn stabilizing_bound(&mut self, delta: f64) -> Option<f64> {
        if let Some((v, l)) = self.stabilizing_prev {
            return Some(v - delta * l);
        }
        if !std::mem::take(&mut self.recompute_bound) {
            return None;
        }
        let prev = self.warm.as_ref()?;
        let shifted = self.nlp.shifted_to_setpoint(&prev.x, &self.x);
        self.nlp.stabilizing_value(&shifted)
    }

    /// What a successful step tells the next one's warm start (`budget` 0
    /// for a cold solve, which has no first warm try): its iterations for
    /// the budget (a step handed on counts as its budget, so
    /// that a trap does not raise the budget of the steps after it;
    /// cautious-first steps do not count), and whether the next begins
    /// cautious ([`Loop::cautious_first`]).
    fn after_success(&mut self, sol: &solve::Solution, budget: usize, cautious_first: bool) {
        let handed_on = !cautious_first && budget > 0 && began_a_cautious_try(sol);
        self.cautious_first = handed_on || (cautious_first && sol.iterations > WARM_BUDGET_FLOOR);
        if cautious_first {
            return;
        }
        if self.recent_iterations.len() == RECENT_STEPS {
            self.recent_iterations.pop_front();
        }
        let counted = if budget > 0 {
            sol.iterations.min(budget)
        } else {
            sol.iterations
        };
        self.recent_iterations.push_back(counted);
    }

    /// Solve from the plant's state (warm from the shifted solution), check
    /// the plan, and choose the element's controls: the new plan's first, or
    /// the shifted previous plan's after a failure (the initial controls
    /// while there is none). With adaptive horizons, a failure at N_k <
    /// N_max is first solved again at N_max (Assumption 51).
    fn decide(&mut self, k: usize, from: &State) -> Result<Decision, LoopError> {
        let mut opts = self.settings.solver.clone();
        opts.keep_factorization = self.adaptive.is_some() || self.realtime.is_some();
        let cautious_first = self.cautious_first;
        let warm = self.warm.is_some();
        if cautious_first {
            opts = cautious(&opts);
        }
        // A solve may end at a μ above warm_start_mu_init (its scaled KKT
        // error small beside large multipliers): the ceiling stands.
        if let Some(mu) = self
            .warm_mu
            .filter(|_| opts.warm_start_mu_previous && !cautious_first)
        {
            opts.warm_start_mu_init = opts.warm_start_mu_init.min(mu);
        }
        if opts.warm_start_max_iter == 0 {
            opts.warm_start_max_iter = warm_budget(&self.recent_iterations);
        }
        let retry_opts = opts.clone();
        if self.settings.inject_failures.contains(&k) {
            opts.max_iter = 0;
        }
        let mut attempt = self.attempt(&opts, from);
        if !attempt.ok {
            if let Some(n_max) = self
                .adaptive
                .as_ref()
                .map(|a| a.settings.n_max)
                .filter(|&n| n > self.nlp.spec.horizon)
            {
                let failed = attempt.sol.status;
                self.switch_horizon(n_max, from)?;
                let mut retry = self.attempt(&retry_opts, from);
                retry.sol.iterations += attempt.sol.iterations;
                retry.sol.seconds += attempt.sol.seconds;
                retry.sol.log = [std::mem::take(&mut attempt.sol.log), retry.sol.log].concat();
                attempt = retry;
                if let Some(ad) = self.adaptive.as_mut() {
                    ad.record.reason = "retry";
                    ad.record.retried_after = Some(failed);
                }
            }
        }
        let Attempt {
            sol,
            start,
            start_kept,
            ok,
            solved_plan,
            rejected,
            check_seconds,
        } = attempt;
        let u_elem: Vec<f64> = match solved_plan.filter(|_| ok) {
            Some(us) => {
                self.plan = us;
                self.warm = Some(WarmStart::from_solution(&sol));
                self.warm_mu = sol.final_barrier();
                let budget = if warm { opts.warm_start_max_iter } else { 0 };
                self.after_success(&sol, budget, cautious_first);
                self.plan[0].clone()
            }
            None => {
                if !self.plan.is_empty() {
                    // Shift the previous plan: its next control, holding the last.
                    if self.plan.len() > 1 {
                        self.plan.remove(0);
                    }
                    self.warm = start;
                }
                match self.plan.first() {
                    Some(u) => u.clone(),
                    None => self.nlp.spec.u0.clone(),
                }
            }
        };
        self.keep_for_prediction(&sol, ok);
        let stabilizing = self.stabilizing_after(&sol, ok);
        let slacks = if ok {
            self.nlp.slack_sums(&sol.x)
        } else {
            SlackSums::default()
        };
        Ok(Decision {
            slacks,
            u_elem,
            sol,
            ok,
            rejected,
            check_seconds,
            stabilizing,
            start: start_kept,
            held: None,
            realtime: None,
        })
    }

    /// One solve of the NLP in use from the plant's state (from the start
    /// moved across horizons, or the shifted previous solution) and the
    /// check of its plan.
    fn attempt(&mut self, opts: &solve::Options, from: &State) -> Attempt {
        self.nlp.set_time(from.t);
        self.nlp.set_initial_state(&from.x);
        self.nlp.set_previous_control(&from.u);
        if let Some(st) = self.nlp.spec.stabilizing {
            let bound = self.stabilizing_bound(st.delta);
            self.nlp.set_stabilizing_bound(bound);
        }
        let across = self.adaptive.as_mut().and_then(|a| a.start.take());
        let start = across.or_else(|| self.warm.as_ref().map(|w| shift(&self.nlp, w, &from.x)));
        let (sol, start_kept) = self.solve_from_starts(opts, start.as_ref());
        let mut ok = sol.status.is_success();
        let solved_plan = ok.then(|| self.nlp.trajectory(&sol.x).1);
        let (mut rejected, mut check_seconds) = (None, 0.0);
        if let Some(candidate) = solved_plan.as_ref().filter(|_| self.settings.check_plan) {
            (rejected, check_seconds) = self.check_plan(&candidate[0], from);
            ok &= rejected.is_none();
        }
        Attempt {
            sol,
            start,
            start_kept,
            ok,
            solved_plan,
            rejected,
            check_seconds,
        }
    }

    /// The scenario's starts (default: shifted, and economic too while a
    /// stabilizing row is in force), the best successful solution kept; the
    /// iterations and seconds of all of them counted. With
    /// `parallel_starts`, the starts after the first run at once on copies
    /// of the NLP (the same solutions, sooner).
    fn solve_from_starts(
        &mut self,
        opts: &solve::Options,
        shifted: Option<&WarmStart>,
    ) -> (solve::Solution, Start) {
        let default = [Start::Shifted, Start::Economic];
        let row_in_force = self.nlp.stabilizing_bound().is_some();
        let starts: Vec<Start> = self
            .sc
            .starts
            .as_deref()
            .unwrap_or(&default)
            .iter()
            .copied()
            .filter(|&s| s != Start::Economic || row_in_force)
            .collect();
        let mut solutions: Vec<(Start, solve::Solution)> = Vec::with_capacity(starts.len());
        if self.settings.parallel_starts && starts.len() > 1 {
            let mut copies: Vec<CollocatedNlp> =
                starts[1..].iter().map(|_| self.nlp.clone()).collect();
            let nlp = &mut self.nlp;
            std::thread::scope(|scope| {
                let others: Vec<_> = copies
                    .iter_mut()
                    .zip(&starts[1..])
                    .map(|(copy, &start)| {
                        scope.spawn(move || (start, solve_from(copy, start, opts, shifted)))
                    })
                    .collect();
                solutions.push((starts[0], solve_from(nlp, starts[0], opts, shifted)));
                // A start whose thread panicked is left out; the others stand.
                solutions.extend(others.into_iter().filter_map(|h| h.join().ok()));
            });
        } else {
            for &start in &starts {
                solutions.push((start, solve_from(&mut self.nlp, start, opts, shifted)));
            }
        }
        match best_of(solutions) {
            Some(best) => best,
            // No start to solve from (the scenario's list is checked to
            // begin with `shifted`): the shifted one.
            None => (solve_step(&mut self.nlp, opts, shifted), Start::Shifted),
        }
    }

    /// eNMPC-sc after a solve: Δ_k, V_k (5.5) of the plan in force (the
    /// solution's, or the shifted previous plan's after a failure), the
    /// slack and the multiplier.
    fn stabilizing_after(
        &mut self,
        sol: &solve::Solution,
        ok: bool,
    ) -> Option<(Option<f64>, f64, f64, f64)> {
        self.nlp.spec.stabilizing?;
        let bound = self.nlp.stabilizing_bound();
        let (point, slack, multiplier) = if ok {
            let (slack, mult) = self
                .nlp
                .stabilizing_slack_and_multiplier(&sol.x, &sol.lambda)?;
            (&sol.x, slack, mult)
        } else {
            (self.warm.as_ref().map_or(&sol.x, |w| &w.x), 0.0, 0.0)
        };
        let value = self.nlp.stabilizing_value(point)?;
        Some((bound, value, slack, multiplier))
    }

    /// The plan's first move simulated on the model at the nominal
    /// disturbances, at the plant's own tolerance (at 1e-6 the train's step
    /// 101, module doc, stepped over the dry tray and passed): why it fails,
    /// if it does, and the seconds it took.
    fn check_plan(&mut self, first_move: &[f64], from: &State) -> (Option<String>, f64) {
        let clock = std::time::Instant::now();
        let nu = self.controls.len();
        let profile = control_profile(&self.nlp, first_move, nu, self.step_len);
        let model = &self.code.model;
        let sim = self.model_sim.as_mut().unwrap_or(&mut self.plant);
        apply_inputs(
            sim,
            model,
            &self.controls,
            first_move,
            profile,
            &self.nominal,
        );
        follow_profiles(sim, &self.sc.profiles, &self.nominal, from.t);
        let rejected = sim
            .integrate(&from.x, &from.z, self.step_len, &self.plant_options)
            .err()
            .map(|e| e.0);
        (rejected, clock.elapsed().as_secs_f64())
    }

    /// The step's record: state, control (the first point's values with
    /// `controls = points`), setpoint, stage costs at (x_k, u_k) with the
    /// plant's algebraics, and the solve.
    fn record(&mut self, k: usize, d: &mut Decision) -> StepRecord {
        let nu = self.controls.len();
        let u = d.u_elem[..nu].to_vec();
        let mut values = self.nominal.clone();
        for (s, v) in self.states.iter().enumerate() {
            values[v.index()] = self.x[s];
        }
        for (a, v) in self.algebraics.iter().enumerate() {
            values[v.index()] = self.z[a];
        }
        for (c, v) in self.controls.iter().enumerate() {
            values[v.index()] = u[c];
        }
        let mut before = values.clone();
        for (c, v) in self.controls.iter().enumerate() {
            before[v.index()] = self.u[c];
        }
        let setpoint = &self.setpoint;
        let costs = &mut self.costs;
        let tracking_cost: f64 = self
            .stage_objective
            .iter()
            .map(|&(w, kern)| w * costs.eval_moved(kern, &values, &before, setpoint))
            .sum();
        let economic_parts = self.economic.map(|kern| {
            (
                costs.eval(kern, &values, setpoint),
                costs.eval(kern, setpoint, setpoint),
            )
        });
        let economic_cost = economic_parts.map(|(l, l_ss)| l - l_ss);
        let stabilizing = match (d.stabilizing, self.nlp.spec.stabilizing) {
            (Some((bound, value, slack, multiplier)), Some(st)) => {
                let stage_cost = costs.eval_moved(st.kernel, &values, &before, setpoint);
                self.stabilizing_prev = Some((value, stage_cost));
                Some(StabilizingRecord {
                    bound,
                    value,
                    stage_cost,
                    slack,
                    multiplier,
                })
            }
            _ => None,
        };
        let distance: f64 = self
            .states
            .iter()
            .enumerate()
            .map(|(s, v)| (self.x[s] - setpoint[v.index()]).powi(2))
            .sum();
        let model = &self.code.model;
        let scaled_distance: f64 = self
            .states
            .iter()
            .enumerate()
            .map(|(s, v)| {
                let target = setpoint[v.index()];
                let size = model
                    .var(*v)
                    .scale
                    .map_or(target.abs().max(1.0), |f| 1.0 / f.abs());
                ((self.x[s] - target) / size).powi(2)
            })
            .sum();
        StepRecord {
            step: k,
            time: k as f64 * self.step_len,
            x: self.x.clone(),
            u,
            d: Vec::new(),
            setpoint_x: self.states.iter().map(|v| setpoint[v.index()]).collect(),
            setpoint_u: self.controls.iter().map(|v| setpoint[v.index()]).collect(),
            tracking_cost,
            economic_cost,
            economic_cost_running: economic_cost.map(|l| {
                self.economic_running += l;
                self.economic_running
            }),
            economic_stage: economic_parts.map(|p| p.0),
            economic_setpoint: economic_parts.map(|p| p.1),
            slacks: d.slacks,
            distance,
            scaled_distance,
            solve_seconds: d.sol.seconds,
            check_seconds: d.check_seconds,
            iterations: d.sol.iterations,
            horizon: self.nlp.spec.horizon,
            nlp_variables: self.nlp.n(),
            nlp_constraints: self.nlp.m(),
            adaptive: self.adaptive.as_ref().map(|a| a.record.clone()),
            realtime: d.realtime.take(),
            status: d.sol.status,
            fallback: !d.ok,
            rejected: d.rejected.take(),
            plan: self.plan.clone(),
            log: std::mem::take(&mut d.sol.log),
            stabilizing,
            start: d.start.keyword(),
            noise: Vec::new(),
        }
    }

    /// The plant over one step: the element's controls (with values at the
    /// collocation points it follows their polynomial; after a held move,
    /// see [`Self::integrate_step`]), the disturbances with their noise,
    /// then the state noise. Returns the noise drawn
    /// ([`StepRecord::noise`]) and the disturbances it ran with
    /// ([`StepRecord::d`]).
    fn advance_plant(&mut self, k: usize, d: &Decision) -> Result<(Vec<f64>, Vec<f64>), LoopError> {
        let (model, sc) = (&self.code.model, self.sc);
        let mut disturbed = self.nominal.clone();
        let mut drawn = Vec::new();
        for (i, var) in model.vars.iter().enumerate() {
            if var.kind == VarKind::Disturbance {
                let v = VarId(i as u32);
                if let Some(&(_, d)) = sc.disturbance_noise.iter().find(|(w, _)| *w == v) {
                    let w = draw(&mut self.rng, d);
                    disturbed[i] += w;
                    drawn.push(w);
                }
            }
        }
        let from = State {
            x: std::mem::take(&mut self.x),
            z: std::mem::take(&mut self.z),
            u: std::mem::take(&mut self.u),
            t: self.t,
        };
        let next = self
            .integrate_step(
                Simulated::Plant,
                &from,
                d.held.as_ref(),
                &d.u_elem,
                &disturbed,
            )
            .map_err(|e| {
                // A noisy disturbance is the first suspect: say what it was.
                let noisy: Vec<String> = sc
                    .disturbance_noise
                    .iter()
                    .map(|(v, _)| format!("{} = {:.4}", model.var(*v).name, disturbed[v.index()]))
                    .collect();
                let with = if noisy.is_empty() {
                    String::new()
                } else {
                    format!(" (noisy disturbances this step: {})", noisy.join(", "))
                };
                crate::Error::new(format!("step {k}: {e}{with}")).at_step(k)
            })?;
        self.x = next.x;
        self.z = next.z;
        self.u = next.u;
        self.t = next.t;
        if let Some(noise) = sc.noise {
            for (s, v) in self.states.iter().enumerate() {
                let scale = if noise.relative {
                    self.setpoint[v.index()].abs()
                } else {
                    1.0
                };
                let w = scale * draw(&mut self.rng, noise.dist);
                self.x[s] += w;
                drawn.push(w);
            }
        }
        let applied = model
            .vars_of(VarKind::Disturbance)
            .map(|(v, _)| disturbed[v.index()])
            .collect();
        Ok((drawn, applied))
    }

    /// The plant's state now (a copy).
    fn measured_state(&self) -> State {
        State {
            x: self.x.clone(),
            z: self.z.clone(),
            u: self.u.clone(),
            t: self.t,
        }
    }

    /// The plant (or the model, for predictions) over one step from `from`
    /// under the element's controls at the given disturbances. With a held
    /// move, that move first for its fraction of the step, then the new
    /// one held for the rest (a move with values per collocation point
    /// keeps its first values there: its polynomial is the element's, not
    /// the remainder's).
    fn integrate_step(
        &mut self,
        sim: Simulated,
        from: &State,
        held: Option<&(Vec<f64>, f64)>,
        u_elem: &[f64],
        disturbances: &[f64],
    ) -> Result<State, String> {
        let model = &self.code.model;
        let h = self.step_len;
        let mut segments: Vec<(&[f64], f64, bool)> = Vec::with_capacity(2);
        match held {
            Some((u_old, fraction)) if *fraction >= 1.0 => segments.push((u_old, h, false)),
            Some((u_old, fraction)) if *fraction > 0.0 => {
                segments.push((u_old, fraction * h, false));
                segments.push((u_elem, (1.0 - fraction) * h, false));
            }
            _ => segments.push((u_elem, h, true)),
        }
        let mut state = from.clone();
        for (u, length, whole) in segments {
            let profile = if whole {
                control_profile(&self.nlp, u, self.controls.len(), h)
            } else {
                None
            };
            let options = PlantOptions {
                fixed_step: self.plant_options.fixed_step.map(|_| length),
                ..self.plant_options.clone()
            };
            let simulator = match (sim, self.model_sim.as_mut()) {
                (Simulated::Model, Some(m)) => m,
                _ => &mut self.plant,
            };
            apply_inputs(simulator, model, &self.controls, u, profile, disturbances);
            follow_profiles(simulator, &self.sc.profiles, disturbances, state.t);
            let next = simulator
                .integrate(&state.x, &state.z, length, &options)
                .map_err(|e| e.0)?;
            let nu = self.controls.len();
            state = State {
                x: next.x,
                z: next.z,
                u: u[u.len() - nu..].to_vec(),
                t: state.t + length,
            };
        }
        Ok(state)
    }

    fn finish(self, records: Vec<StepRecord>) -> LoopRun {
        let model = &self.code.model;
        let names = |kind| model.vars_of(kind).map(|(_, v)| v.name.clone()).collect();
        LoopRun {
            scenario: self.sc.name.clone(),
            state_names: names(VarKind::State),
            control_names: names(VarKind::Control),
            disturbance_names: names(VarKind::Disturbance),
            units: Units::of(model),
            step: self.step_len,
            records,
            final_state: self.x,
            sweep: Vec::new(),
        }
    }

    /// Table 5.1's sweep at this step: the stabilized NLP at the plant's
    /// state for each δ, with this run's V_{k-1} and l_{k-1} (nothing of the
    /// loop changes). Empty without a stabilizing row in force.
    fn sweep(&mut self, deltas: &[f64]) -> Vec<SweepRow> {
        let Some((v, l)) = self.stabilizing_prev else {
            return Vec::new();
        };
        self.nlp.set_initial_state(&self.x);
        let start = self.warm.as_ref().map(|w| shift(&self.nlp, w, &self.x));
        let opts = self.settings.solver.clone();
        let mut rows = Vec::new();
        for &delta in deltas {
            self.nlp.set_stabilizing_bound(Some(v - delta * l));
            let (sol, _) = self.solve_from_starts(&opts, start.as_ref());
            let (states, controls) = self.nlp.trajectory(&sol.x);
            let nu = self.controls.len();
            let predicted_economic = self.economic.map(|kern| {
                let setpoint = self.setpoint.clone();
                let l_ss = self.costs.eval(kern, &setpoint, &setpoint);
                (0..controls.len())
                    .map(|i| {
                        let mut values = self.nominal.clone();
                        for (s, id) in self.states.iter().enumerate() {
                            values[id.index()] = states[i].1[s];
                        }
                        for (c, id) in self.controls.iter().enumerate() {
                            values[id.index()] = controls[i][c];
                        }
                        self.costs.eval(kern, &values, &setpoint) - l_ss
                    })
                    .sum()
            });
            rows.push(SweepRow {
                delta,
                predicted_economic,
                first_move: controls.first().map_or(Vec::new(), |u| u[..nu].to_vec()),
                status: sol.status,
                iterations: sol.iterations,
            });
        }
        rows
    }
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
        let adaptive = self.records.iter().any(|r| r.adaptive.is_some());
        Summary {
            scenario: self.scenario.clone(),
            steps: self.records.len(),
            tracking_cost_sum: self.records.iter().map(|r| r.tracking_cost).sum(),
            economic_cost_sum: if self.records.is_empty() {
                None
            } else {
                economic
            },
            sum_from: self.records.first().map_or(0, |r| r.step),
            sum_to: self.records.last().map_or(0, |r| r.step),
            solve_seconds: stat(&|r| r.solve_seconds),
            check_seconds: stat(&|r| r.check_seconds),
            iterations: stat(&|r| r.iterations as f64),
            horizon: HorizonStat {
                mean: stat(&|r| r.horizon as f64).mean,
                min: self.records.iter().map(|r| r.horizon).min().unwrap_or(0),
                max: self.records.iter().map(|r| r.horizon).max().unwrap_or(0),
            },
            sensitivity_seconds: adaptive
                .then(|| stat(&|r| r.adaptive.as_ref().map_or(0.0, |a| a.sensitivity_seconds))),
            retries: adaptive.then(|| {
                self.records
                    .iter()
                    .filter(|r| {
                        r.adaptive
                            .as_ref()
                            .is_some_and(|a| a.retried_after.is_some())
                    })
                    .count()
            }),
            realtime: self.realtime_summary(),
            failures: self.records.iter().filter(|r| r.fallback).count(),
            stabilizing_slack_max: self
                .records
                .iter()
                .filter_map(|r| r.stabilizing.map(|s| s.slack))
                .reduce(f64::max),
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

    fn realtime_summary(&self) -> Option<RealtimeSummary> {
        let records: Vec<&RealtimeRecord> = self
            .records
            .iter()
            .filter_map(|r| r.realtime.as_ref())
            .collect();
        if records.is_empty() {
            return None;
        }
        let n = records.len() as f64;
        let stat = |f: &dyn Fn(&RealtimeRecord) -> f64| Stat {
            mean: records.iter().map(|r| f(r)).sum::<f64>() / n,
            max: records.iter().map(|r| f(r)).fold(0.0, f64::max),
        };
        let count = |f: &dyn Fn(&RealtimeRecord) -> bool| records.iter().filter(|r| f(r)).count();
        Some(RealtimeSummary {
            steps_by_mode: records.iter().fold(Default::default(), |mut m, r| {
                *m.entry(r.mode.to_string()).or_insert(0) += 1;
                m
            }),
            delay_seconds: stat(&|r| r.delay_seconds),
            correction_seconds: stat(&|r| r.correction_seconds),
            correction_check_seconds: stat(&|r| r.correction_check_seconds),
            late: count(&|r| r.late),
            bound_exceeded: count(&|r| r.bound_exceeded),
            clipped: count(&|r| r.clipped),
            rejected_corrections: count(&|r| r.rejected_correction),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::warm_budget;

    #[test]
    fn the_warm_budget_is_four_medians_of_the_recent_steps_and_at_least_thirty() {
        let budget = |v: &[usize]| warm_budget(&v.iter().copied().collect());
        assert_eq!(budget(&[]), 0, "no budget before the first solve");
        assert_eq!(budget(&[54]), 216, "four cold solves");
        assert_eq!(budget(&[3, 4, 3]), 30, "the floor");
        // One long step does not move the median.
        assert_eq!(budget(&[19, 20, 244, 21, 18]), 80);
        assert_eq!(budget(&[200, 217, 180, 666]), 4 * 200, "the lower median");
        assert_eq!(
            budget(&[54, 216]),
            216,
            "a trap, counted as its budget, does not raise it"
        );
    }
}
