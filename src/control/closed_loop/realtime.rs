//! Moves that meet the sampling instant (`realtime`): delayed NMPC,
//! advanced-step NMPC (asNMPC, Zavala & Biegler 2009), advanced-multi-step
//! NMPC (amsNMPC, Yang & Biegler 2013, serial and parallel) and FASt-NMPC,
//! which chooses among them by the predicted solve time. The thesis (7.2.1)
//! proposes FASt-NMPC without equations; the timing semantics, the switching
//! rule and the serial stage correction here are the project's design.
//!
//! The simulation runs in program order: a background solve that in a real
//! controller runs during the periods before step t is computed when step t
//! is reached, from only what was known when it started (the predicted
//! state x̄_t, the warm start then, the schedule, which is known ahead). Its
//! time is taken from the clock and compared with the periods it had; a
//! solve that would not have finished in time is not used at t (`late`).
//! The correction at t (one backsolve) is measured on the wall clock: that
//! is the delay from measurement to move.
//!
//! Invariant: a deterministic clock makes the trajectory independent of the
//! machine (only the measured correction seconds differ between runs).

use super::{distance, Decision, Loop, Simulated, State};
use crate::model::{MultiStepVariant, Realtime, RealtimeMode, SolveClock};
use crate::solve::{self, ParametricStep, RowSensitivity, WarmStart};
use serde::Serialize;
use std::collections::{BTreeMap, VecDeque};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// How one step's move was made and when it reached the plant.
#[derive(Debug, Clone, Default, Serialize)]
pub struct RealtimeRecord {
    /// `ideal` (no delay), `delayed` (solved from this step's measurement,
    /// applied when the solve ends), `asnmpc` (a background solve for the
    /// predicted state, corrected), `amsnmpc` (the same, n_s periods ahead,
    /// or a stage of its solution: `stage`), `none` (no solution ready: the
    /// shifted plan).
    pub mode: &'static str,
    /// The stage of the serving solution this move comes from (0: its
    /// first move; serial amsNMPC: j periods after it).
    pub stage: usize,
    /// n_s: the periods the serving background solve had.
    pub periods: usize,
    /// The solve time predicted when the serving solve was started, and
    /// its time by the clock.
    pub predicted_seconds: Option<f64>,
    pub clock_seconds: f64,
    /// Building the first move's sensitivity matrix after the solve
    /// (measured; in the clock's seconds of a background solve).
    pub first_move_sensitivity_seconds: f64,
    /// From measurement to move, by the clock (the correction's measured
    /// seconds with `clock = wall`, 0 with a deterministic clock).
    pub delay_seconds: f64,
    /// The correction (the kept sensitivity times Δp, or a backsolve) and
    /// its clipping, measured.
    pub correction_seconds: f64,
    /// The model check of a clipped correction, measured: it runs while
    /// the corrected move is already in force, so it is not in the delay.
    pub correction_check_seconds: f64,
    /// |x − x̄|: the measured state against the state the move was solved
    /// for (None where it was solved from the measurement).
    pub state_error: Option<f64>,
    /// |ũ − v̄|: the correction's size, and whether the control bounds cut it.
    pub correction: Option<f64>,
    pub clipped: bool,
    /// The solve's result was not ready in time (its solve time above the
    /// periods it had, or above `max_delay`): this step applied the held or
    /// shifted move instead.
    pub late: bool,
    /// n_s exceeded `max_background`.
    pub bound_exceeded: bool,
    /// A clipped correction failed the one-step model check from the
    /// measured state: the planned move replaced it when the check ended.
    pub rejected_correction: bool,
    /// Background solves in flight after this step.
    pub background: usize,
}

/// The realtime controller's state between steps.
pub(super) struct RealtimeState {
    pub settings: Realtime,
    /// Wall seconds of one sampling period.
    pub period: f64,
    /// Background solves started and not yet due, by due step.
    pending: VecDeque<Pending>,
    /// Serial amsNMPC: the solution whose later stages serve the steps
    /// until the next background solve is due.
    serving: Option<Serving>,
    /// The last solve times (by the clock) at each horizon, up to
    /// `TIMES_KEPT`, and the mean of all: t̂.
    times: BTreeMap<usize, VecDeque<f64>>,
    total: (f64, usize),
    /// The factorization of the last solution used, for the corrections
    /// of the serving solution's stages.
    last: Option<Arc<Mutex<ParametricStep>>>,
    /// The first move's sensitivity to the initial state on that
    /// factorization, built in the background after the solve: the
    /// correction at the sampling instant is then a product of n_u × n_x,
    /// microseconds where a backsolve on the train takes tens of
    /// milliseconds.
    first_move: Option<RowSensitivity>,
    /// The last move applied: the one held while a delayed solve runs.
    pub applied: Option<Vec<f64>>,
    /// The status of the solve whose plan is in force (for the steps that
    /// solve nothing).
    status: solve::Status,
}

/// A background solve: started after step `started`'s move, due at `due`.
struct Pending {
    due: usize,
    periods: usize,
    predicted: State,
    /// The warm start known when it started (parallel solves cannot see
    /// each other's results).
    warm: Option<WarmStart>,
    predicted_seconds: Option<f64>,
    bound_exceeded: bool,
}

/// A solution applied stage by stage (serial amsNMPC): its states z̄_j and
/// its moves v̄_j, from step `first`.
struct Serving {
    first: usize,
    states: Vec<Vec<f64>>,
    moves: Vec<Vec<f64>>,
    status: solve::Status,
}

/// Solve times kept per horizon for t̂.
const TIMES_KEPT: usize = 3;

/// The median of three (or the last of fewer) times.
fn median_or_last(times: &VecDeque<f64>) -> Option<f64> {
    if times.len() < TIMES_KEPT {
        return times.back().copied();
    }
    let mut sorted: Vec<f64> = times.iter().copied().collect();
    sorted.sort_by(f64::total_cmp);
    Some(sorted[sorted.len() / 2])
}

impl RealtimeState {
    pub fn new(settings: Realtime, step_len: f64) -> RealtimeState {
        RealtimeState {
            settings,
            period: settings.period.unwrap_or(step_len),
            pending: VecDeque::new(),
            serving: None,
            times: BTreeMap::new(),
            total: (0.0, 0),
            last: None,
            first_move: None,
            applied: None,
            status: solve::Status::Optimal,
        }
    }

    /// A solve's time by the clock: measured (the solve, its plan check
    /// and its factorization at the solution), fixed, or from its iterations.
    fn seconds_of(&self, sol: &solve::Solution, check: f64, horizon: usize) -> f64 {
        match self.settings.clock {
            SolveClock::Wall => {
                let factor = sol
                    .parametric
                    .as_ref()
                    .and_then(|p| p.lock().ok().map(|p| p.factor_seconds))
                    .unwrap_or(0.0);
                sol.seconds + check + factor
            }
            SolveClock::Fixed { seconds } => seconds,
            SolveClock::Iterations {
                per_iter,
                per_element,
            } => sol.iterations as f64 * (per_iter + per_element * horizon as f64),
        }
    }

    fn remember(&mut self, horizon: usize, seconds: f64) {
        let kept = self.times.entry(horizon).or_default();
        if kept.len() == TIMES_KEPT {
            kept.pop_front();
        }
        kept.push_back(seconds);
        self.total.0 += seconds;
        self.total.1 += 1;
    }

    /// t̂ at a horizon: the median of its last three solve times (with
    /// fewer, the last), else the mean of all, else unknown. The median is
    /// ours (spec d.3 takes the last time): one solve after a setpoint
    /// change can take minutes where the warm solves around it take
    /// seconds, and with the last time alone FASt left the train's plant
    /// open loop on that solve's plan for four periods, until it left the
    /// model's domain (docs/results.md).
    fn predicted(&self, horizon: usize) -> Option<f64> {
        self.times
            .get(&horizon)
            .and_then(median_or_last)
            .or_else(|| (self.total.1 > 0).then(|| self.total.0 / self.total.1 as f64))
    }

    /// A move solved from the measurement arrives `clock_seconds` after it,
    /// the previous move held until then. Not in time (a period or longer,
    /// or above FASt's `max_delay`): plain delayed NMPC holds the previous
    /// move over the step; FASt applies the shifted previous plan at its
    /// delay bound. The late solution arrives during the step and is the
    /// plan (and warm start) from the next step on.
    fn delay(&self, d: &mut Decision, record: &mut RealtimeRecord, previous_plan: &[Vec<f64>]) {
        let seconds = record.clock_seconds;
        let held = self.applied.clone();
        let max_delay = self.max_delay();
        if seconds == 0.0 || (seconds <= max_delay && seconds < self.period) {
            record.delay_seconds = seconds;
            d.held = held
                .map(|u| (u, seconds / self.period))
                .filter(|(_, f)| *f > 0.0);
            return;
        }
        record.late = true;
        let fast = matches!(self.settings.mode, RealtimeMode::Fast { .. });
        let shifted = previous_plan.get(1).or(previous_plan.first()).cloned();
        match (fast, shifted, held) {
            (true, Some(u), held) => {
                record.delay_seconds = max_delay;
                d.held = held
                    .map(|h| (h, max_delay / self.period))
                    .filter(|(_, f)| *f > 0.0);
                d.u_elem = u;
            }
            (_, _, Some(held)) => {
                record.delay_seconds = self.period;
                d.u_elem = held;
            }
            // No move before this one (the first step): it is applied.
            _ => record.delay_seconds = seconds,
        }
    }

    /// Deterministic clocks count no time for the correction.
    fn delay_of_correction(&self, measured: f64) -> f64 {
        match self.settings.clock {
            SolveClock::Wall => measured,
            _ => 0.0,
        }
    }

    /// The longest a move may wait after its measurement in the short
    /// branch of FASt (a period for plain delayed NMPC).
    fn max_delay(&self) -> f64 {
        match self.settings.mode {
            RealtimeMode::Fast { max_delay, .. } => max_delay,
            _ => self.period,
        }
    }
}

/// Parallel background solves each start from what was known when they
/// started; an adaptive horizon is chosen from the last solution's
/// factorization, which they do not share: the two are not combined.
pub(super) fn refuse_unsupported(
    rt: Option<&Realtime>,
    sc: &crate::model::Scenario,
) -> Result<(), crate::Error> {
    let parallel = rt
        .and_then(|r| r.mode.multi())
        .is_some_and(|m| m.variant == MultiStepVariant::Parallel);
    if parallel && sc.adaptive.is_some() {
        return Err(crate::Error::new(format!(
            "scenario `{}` combines adaptive horizons with parallel amsNMPC, whose background solves cannot share the horizon prediction: use `variant = serial`",
            sc.name
        )));
    }
    Ok(())
}

/// Refinement steps of the correction's backsolve: none beyond the
/// residual check (the correction is first-order anyway; each step is
/// another backsolve, on the train a large part of the delay).
pub const CORRECTION_REFINEMENT: usize = 0;

/// Each value clamped to its control's bounds (pieces in control order);
/// whether any was cut.
fn clip(values: &mut [f64], bounds: &[(f64, f64)]) -> bool {
    let mut clipped = false;
    for (i, v) in values.iter_mut().enumerate() {
        let (lo, hi) = bounds[i % bounds.len()];
        let c = v.clamp(lo, hi);
        clipped |= c != *v;
        *v = c;
    }
    clipped
}

impl Loop<'_> {
    /// Step k's move under the realtime mode: the background solve due now
    /// corrected for the measurement, a stage of the serving solution, a
    /// solve from the measurement (ideal, delayed, and the first step of
    /// the advanced modes: the controller's start-up), or the shifted plan
    /// when nothing is ready.
    pub(super) fn realtime_decision(&mut self, k: usize) -> Result<Decision, crate::Error> {
        let Some(rt) = self.realtime.as_mut() else {
            return self.solve_now(k);
        };
        let mode = rt.settings.mode;
        if rt.pending.front().is_some_and(|p| p.due == k) {
            let p = rt.pending.pop_front().expect("front checked");
            return self.advanced(k, p);
        }
        if let Some(j) = rt
            .serving
            .as_ref()
            .map(|s| k - s.first)
            .filter(|&j| j > 0 && rt.pending.front().is_some_and(|p| p.due > k))
        {
            return Ok(self.stage(j));
        }
        // FASt solves from the measurement when it chose its short branch
        // (nothing in the background); with a solve pending and nothing to
        // serve (a late one), its core is busy: the shifted plan.
        let busy = !rt.pending.is_empty();
        match mode {
            RealtimeMode::Ideal => self.measured(k, "ideal"),
            RealtimeMode::Delayed if k > 0 => self.measured(k, "delayed"),
            RealtimeMode::Fast { .. } if k > 0 && !busy => self.measured(k, "delayed"),
            _ if k == 0 => self.measured(k, "ideal"),
            _ => Ok(self.nothing_ready()),
        }
    }

    /// Ideal NMPC's step: predict the horizon (adaptive) and solve from the
    /// measured state.
    pub(super) fn solve_now(&mut self, k: usize) -> Result<Decision, crate::Error> {
        let from = self.measured_state();
        if k > 0 {
            self.adapt_horizon(&from)?;
        }
        self.decide(k, &from)
    }

    /// Solved from the measurement: with no delay (`ideal`, and the first
    /// step of the advanced modes), or applied when the solve ends
    /// (`delayed`), the previous move held until then.
    fn measured(&mut self, k: usize, mode: &'static str) -> Result<Decision, crate::Error> {
        let previous_plan = self.plan.clone();
        let serial = self.multi_variant() == Some(MultiStepVariant::Serial);
        let mut d = self.solve_now(k)?;
        let horizon = self.nlp.spec.horizon;
        let rt = self.realtime.as_mut().expect("realtime state");
        let predicted_seconds = rt.predicted(horizon);
        let seconds = rt.seconds_of(&d.sol, d.check_seconds, horizon);
        rt.remember(horizon, seconds);
        // Its stages serve the next steps (serial) only after the move.
        let sensitivity_seconds = self.keep_for_corrections(&d, serial);
        let rt = self.realtime.as_mut().expect("realtime state");
        let mut record = RealtimeRecord {
            mode,
            predicted_seconds,
            clock_seconds: seconds,
            first_move_sensitivity_seconds: sensitivity_seconds,
            ..Default::default()
        };
        if mode == "delayed" {
            rt.delay(&mut d, &mut record, &previous_plan);
        }
        rt.serving = (d.ok && !record.late && serial).then(|| Serving {
            first: k,
            states: self.nlp.state_profile(&d.sol.x),
            moves: self.plan.clone(),
            status: d.sol.status,
        });
        rt.status = d.sol.status;
        d.realtime = Some(record);
        Ok(d)
    }

    /// A background solve due now: solved from the predicted state with the
    /// warm start it had, its first move corrected for the measured state by
    /// one backsolve and clipped to the control bounds.
    fn advanced(&mut self, k: usize, p: Pending) -> Result<Decision, crate::Error> {
        let previous_plan = self.plan.clone();
        let parallel = self.multi_variant() == Some(MultiStepVariant::Parallel);
        let own_warm = parallel.then(|| std::mem::replace(&mut self.warm, p.warm.clone()));
        // The warm start moves on n_s elements: n_s − 1 here, one in the solve.
        if let Some(mut w) = self.warm.take() {
            for _ in 1..p.periods {
                w = super::shift(&self.nlp, &w, &p.predicted.x);
            }
            self.warm = Some(w);
        }
        if self.adaptive.is_some() {
            self.adapt_horizon(&p.predicted)?;
        }
        let mut d = self.decide(k, &p.predicted)?;
        if let (Some(own), false) = (own_warm, d.ok) {
            // A failed parallel solve leaves the warm start the loop had.
            self.warm = own;
        }
        let horizon = self.nlp.spec.horizon;
        // The first move's sensitivity is background work, before t_k.
        let sensitivity_seconds = self.keep_for_corrections(&d, true);
        let rt = self.realtime.as_mut().expect("realtime state");
        let seconds = rt.seconds_of(&d.sol, d.check_seconds, horizon)
            + rt.delay_of_correction(sensitivity_seconds);
        rt.remember(horizon, seconds);
        rt.status = d.sol.status;
        let mut record = RealtimeRecord {
            mode: if p.periods > 1 { "amsnmpc" } else { "asnmpc" },
            periods: p.periods,
            predicted_seconds: p.predicted_seconds,
            clock_seconds: seconds,
            first_move_sensitivity_seconds: sensitivity_seconds,
            bound_exceeded: p.bound_exceeded,
            state_error: Some(distance(&self.x, &p.predicted.x)),
            ..Default::default()
        };
        let late = seconds > p.periods as f64 * rt.period;
        // A solution late by less than a period is there at the next step:
        // from then on it serves its stages (serial).
        let serves = d.ok && !parallel && seconds <= (p.periods + 1) as f64 * rt.period;
        if late {
            // Not ready at t_k: the shifted previous plan now; the solution
            // is the plan from the next step on.
            record.late = true;
            if let Some(u) = previous_plan.get(1).or(previous_plan.first()) {
                d.u_elem = u.clone();
            }
        } else if d.ok {
            self.correct_first_move(&mut d, &p.predicted.x, &mut record);
        }
        let rt = self.realtime.as_mut().expect("realtime state");
        rt.serving = serves.then(|| Serving {
            first: k,
            states: self.nlp.state_profile(&d.sol.x),
            moves: self.plan.clone(),
            status: d.sol.status,
        });
        d.realtime = Some(record);
        Ok(d)
    }

    /// ũ_0 = v̄_0 + du_0 for Δp = x − x̄ (one backsolve on the kept
    /// factorization), clipped; the plan's first move becomes it.
    fn correct_first_move(
        &mut self,
        d: &mut Decision,
        predicted: &[f64],
        record: &mut RealtimeRecord,
    ) {
        let clock = Instant::now();
        let planned = d.u_elem.clone();
        let Some(du) = self.first_move_change(predicted) else {
            return;
        };
        for (u, du) in d.u_elem.iter_mut().zip(&du) {
            *u += du;
        }
        self.clip_correction(&mut d.u_elem, &planned, record);
        record.correction_seconds = clock.elapsed().as_secs_f64();
        record.delay_seconds = self.correction_delay(record.correction_seconds);
        d.held = self.guard_clipped(&mut d.u_elem, &planned, record);
        if let Some(first) = self.plan.first_mut() {
            first.clone_from(&d.u_elem);
        }
    }

    /// Keep a solution's factorization for the corrections of the steps it
    /// serves and, when `sensitivity`, build its first move's sensitivity
    /// on it (n_u backsolves); returns the seconds that took.
    fn keep_for_corrections(&mut self, d: &Decision, sensitivity: bool) -> f64 {
        let controls = self
            .nlp
            .stage_indices(0)
            .map(|(_, c)| c.collect::<Vec<_>>());
        let Some(rt) = self.realtime.as_mut() else {
            return 0.0;
        };
        rt.last = d.sol.parametric.clone().filter(|_| d.ok);
        rt.first_move = match (&rt.last, controls) {
            (Some(last), Some(rows)) if sensitivity => {
                last.lock().ok().and_then(|mut p| p.primal_rows(&rows))
            }
            _ => None,
        };
        rt.first_move.as_ref().map_or(0.0, |s| s.seconds)
    }

    /// The first move's first-order change for the measured state against
    /// `reference` (the state the serving solution assumed there): the
    /// kept sensitivity times Δp, or else one backsolve on the last
    /// solution's kept factorization. None without either.
    fn first_move_change(&self, reference: &[f64]) -> Option<Vec<f64>> {
        let dp: Vec<f64> = self.x.iter().zip(reference).map(|(a, b)| a - b).collect();
        let rt = self.realtime.as_ref()?;
        if let Some(change) = rt.first_move.as_ref().and_then(|s| s.apply(&dp)) {
            return Some(change);
        }
        let (_, controls) = self.nlp.stage_indices(0)?;
        let last = rt.last.clone()?;
        let change = last.lock().ok()?.step_refined(&dp, CORRECTION_REFINEMENT)?;
        Some(change.dx[controls].to_vec())
    }

    /// Clip a corrected move to the control bounds and record how far it
    /// moved.
    fn clip_correction(&self, u: &mut [f64], planned: &[f64], record: &mut RealtimeRecord) {
        let bounds = self.control_bounds();
        record.clipped = clip(u, &bounds);
        record.correction = Some(distance(u, planned));
    }

    fn correction_delay(&self, measured: f64) -> f64 {
        self.realtime
            .as_ref()
            .map_or(measured, |rt| rt.delay_of_correction(measured))
    }

    /// Serial amsNMPC between background results: stage j of the serving
    /// solution, its move corrected for the measured state against z̄_j by
    /// the solution's own first-stage sensitivity (one backsolve, as asNMPC:
    /// the feedback of the tail from z_j is that of the whole horizon up to
    /// the j elements it lacks). The exact shrinking-horizon correction, the
    /// KKT system bordered by z_j = x, is not defined until j·n_u ≥ n_x
    /// (the first j moves cannot place z_j): never on the train.
    fn stage(&mut self, j: usize) -> Decision {
        let clock = Instant::now();
        let rt = self.realtime.as_ref().expect("realtime state");
        let s = rt.serving.as_ref().expect("serving checked");
        let planned = s.moves[j.min(s.moves.len() - 1)].clone();
        let reference = s.states[j.min(s.states.len() - 1)].clone();
        let (status, periods) = (s.status, rt.pending.front().map_or(0, |p| p.periods));
        let mut u = planned.clone();
        let change = self.first_move_change(&reference);
        if let Some(du) = &change {
            for (value, du) in u.iter_mut().zip(du) {
                *value += du;
            }
        }
        let mut record = RealtimeRecord {
            mode: "amsnmpc",
            stage: j,
            periods,
            state_error: Some(distance(&self.x, &reference)),
            ..Default::default()
        };
        self.clip_correction(&mut u, &planned, &mut record);
        if change.is_none() {
            record.correction = None;
        }
        record.correction_seconds = clock.elapsed().as_secs_f64();
        record.delay_seconds = self.correction_delay(record.correction_seconds);
        let held = self.guard_clipped(&mut u, &planned, &mut record);
        if self.plan.len() > 1 {
            self.plan.remove(0);
        }
        if let Some(first) = self.plan.first_mut() {
            first.clone_from(&u);
        }
        let mut d = self.no_solve_decision(u, status, true, record);
        d.held = held;
        d
    }

    /// A correction the control bounds cut is a linearization used beyond
    /// its reach (a state reset, a large disturbance): with the plan check
    /// on, it is simulated on the model from the measured state. The move
    /// goes out first and the check runs while it is in force (a simulation
    /// of the step at the plant's tolerance, on the train far longer than
    /// the delay a move may have); where
    /// the check fails, the planned move replaces it for the rest of the
    /// step. Returns the corrected move and the fraction of the step it was
    /// in force (by the clock: none with a deterministic one, whose planned
    /// move then holds from the sampling instant), to hold before `u`.
    fn guard_clipped(
        &mut self,
        u: &mut [f64],
        planned: &[f64],
        record: &mut RealtimeRecord,
    ) -> Option<(Vec<f64>, f64)> {
        let checked = self.settings.check_plan && self.settings.check_clipped_corrections;
        if !record.clipped || !checked {
            return None;
        }
        let from = self.measured_state();
        let (rejected, seconds) = self.check_plan(u, &from);
        record.correction_check_seconds = seconds;
        rejected.as_ref()?;
        record.rejected_correction = true;
        let corrected = u.to_vec();
        u.copy_from_slice(planned);
        let rt = self.realtime.as_ref()?;
        let fraction =
            (rt.delay_of_correction(record.delay_seconds + seconds) / rt.period).min(1.0);
        (fraction > 0.0).then_some((corrected, fraction))
    }

    /// No solution is ready (a parallel solve not yet due): the shifted plan.
    fn nothing_ready(&mut self) -> Decision {
        if self.plan.len() > 1 {
            self.plan.remove(0);
        }
        let u = self
            .plan
            .first()
            .cloned()
            .unwrap_or_else(|| self.nlp.spec.u0.clone());
        let record = RealtimeRecord {
            mode: "none",
            ..Default::default()
        };
        let status = self
            .realtime
            .as_ref()
            .map_or(solve::Status::Optimal, |rt| rt.status);
        self.no_solve_decision(u, status, false, record)
    }

    fn no_solve_decision(
        &self,
        u: Vec<f64>,
        status: solve::Status,
        ok: bool,
        record: RealtimeRecord,
    ) -> Decision {
        Decision {
            u_elem: u,
            sol: solve::Solution::not_solved(status),
            ok,
            rejected: None,
            check_seconds: 0.0,
            stabilizing: None,
            start: crate::model::Start::Shifted,
            slacks: Default::default(),
            held: None,
            realtime: Some(record),
        }
    }

    /// The serial or parallel variant of the multi-step modes.
    fn multi_variant(&self) -> Option<MultiStepVariant> {
        Some(self.realtime.as_ref()?.settings.mode.multi()?.variant)
    }

    /// Each control's bounds, in control order.
    fn control_bounds(&self) -> Vec<(f64, f64)> {
        let model = &self.code.model;
        self.controls
            .iter()
            .map(|v| (model.var(*v).lo, model.var(*v).hi))
            .collect()
    }

    /// After step k's move (before the plant moves on): start the
    /// background solve the mode calls for, for the state predicted n_s
    /// steps ahead from the measured state, the move applied and the plan's
    /// next moves at the nominal disturbances.
    pub(super) fn start_background(&mut self, k: usize, d: &Decision) {
        let Some(rt) = self.realtime.as_mut() else {
            return;
        };
        rt.applied = Some(d.u_elem.clone());
        let horizon = self.nlp.spec.horizon;
        // With adaptive horizons the background NLP's horizon is chosen when
        // it starts solving, from the prediction for x̄, and may be N_max:
        // t̂ is the larger of the two horizons' times, so that a solve sent
        // to the background is not late for having grown (at thesis-scale
        // solve times a t̂ of the short horizon let every N_max solve run
        // past its periods, and the plant went open loop).
        let n_max = self.adaptive.as_ref().map(|a| a.settings.n_max);
        let predicted_seconds = match n_max.and_then(|n| rt.times.get(&n).and_then(median_or_last))
        {
            Some(at_max) => Some(rt.predicted(horizon).map_or(at_max, |t| t.max(at_max))),
            None => rt.predicted(horizon),
        };
        let t_hat = predicted_seconds.unwrap_or(0.0);
        let (multi, threshold) = match rt.settings.mode {
            RealtimeMode::Ideal | RealtimeMode::Delayed => return,
            RealtimeMode::Advanced => (None, None),
            RealtimeMode::MultiStep(m) => (Some(m), None),
            RealtimeMode::Fast {
                threshold, multi, ..
            } => (Some(multi), Some(threshold)),
        };
        if threshold.is_some_and(|tau| t_hat <= tau) && rt.pending.is_empty() {
            rt.serving = None;
            return;
        }
        let periods = match multi {
            None => 1,
            Some(_) => ((t_hat / rt.period).ceil() as usize).max(1),
        };
        let max_background = multi.map_or(1, |m| m.max_background);
        let parallel = multi.is_some_and(|m| m.variant == MultiStepVariant::Parallel);
        let due = k + periods;
        let free = if parallel {
            rt.pending.len() < max_background && rt.pending.back().is_none_or(|p| p.due < due)
        } else {
            rt.pending.is_empty()
        };
        if !free {
            return;
        }
        let moves: Vec<Vec<f64>> = (0..periods)
            .map(|j| match j {
                0 => d.u_elem.clone(),
                _ => self
                    .plan
                    .get(j)
                    .or(self.plan.last())
                    .cloned()
                    .unwrap_or_default(),
            })
            .collect();
        let Some(predicted) = self.predict(&d.held, &moves) else {
            return;
        };
        let rt = self.realtime.as_mut().expect("realtime state");
        rt.pending.push_back(Pending {
            due,
            periods,
            predicted,
            warm: parallel.then(|| self.warm.clone()).flatten(),
            predicted_seconds,
            bound_exceeded: periods > max_background,
        });
    }

    /// The background solves in flight, into the step's record.
    pub(super) fn note_background(&self, d: &mut Decision) {
        if let (Some(rt), Some(record)) = (self.realtime.as_ref(), d.realtime.as_mut()) {
            record.background = rt.pending.len();
        }
    }

    /// The model from the measured state under `moves` (one per step; the
    /// first after `held` for its fraction of the step), at the nominal
    /// disturbances. None when the simulation fails (no background solve
    /// is started: the next step falls back).
    fn predict(&mut self, held: &Option<(Vec<f64>, f64)>, moves: &[Vec<f64>]) -> Option<State> {
        let mut state = self.measured_state();
        let nominal = self.nominal.clone();
        for (j, u) in moves.iter().enumerate() {
            let held = if j == 0 { held.as_ref() } else { None };
            state = self
                .integrate_step(Simulated::Model, &state, held, u, &nominal)
                .ok()?;
        }
        Some(state)
    }
}

impl solve::Solution {
    /// A step whose move came from no solve of its own (a stage of an
    /// earlier solution, or the shifted plan).
    pub(crate) fn not_solved(status: solve::Status) -> solve::Solution {
        solve::Solution {
            status,
            x: Vec::new(),
            lambda: Vec::new(),
            z_lower: Vec::new(),
            z_upper: Vec::new(),
            objective: f64::NAN,
            iterations: 0,
            constraint_violation: 0.0,
            dual_infeasibility: 0.0,
            seconds: 0.0,
            eval_seconds: 0.0,
            linear_solver_seconds: 0.0,
            log: Vec::new(),
            message: String::new(),
            sensitivity: None,
            parametric: None,
            inertia_checks: None,
            delayed_pivots: 0,
            objective_scaling: 1.0,
            row_scaling: Vec::new(),
            times: solve::SolveTimes::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::median_or_last;
    use std::collections::VecDeque;

    #[test]
    fn one_long_solve_among_three_does_not_move_the_prediction() {
        let times = |v: &[f64]| v.iter().copied().collect::<VecDeque<f64>>();
        assert_eq!(median_or_last(&times(&[14.7, 12.8, 233.4])), Some(14.7));
        // Two long ones in a row do: the solves have become slow.
        assert_eq!(median_or_last(&times(&[12.8, 233.4, 75.7])), Some(75.7));
        // Fewer than three: the last.
        assert_eq!(median_or_last(&times(&[12.8, 233.4])), Some(233.4));
        assert_eq!(median_or_last(&times(&[])), None);
    }
}
