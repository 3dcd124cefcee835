//! The closed loop taken apart for a user's own loop: a [`Controller`] that
//! maps each measured state to a move, and a [`Simulator`] that advances a
//! plant by one sampling step. Both are the loop of [`super::run`] with the
//! other half left to the caller, so that a hand-written loop of
//! `controller.step` and `simulator.step` makes `run`'s trajectory (noise
//! and scheduled resets are the caller's: a plant's business).

use super::{Codes, Loop, LoopError, LoopSettings, Simulated, State, StepRecord};
use crate::control::terminal::TerminalRegion;
use crate::model::{Scenario, VarKind};
use crate::transcribe::OcpSpec;

/// NMPC on a scenario, one measured state at a time: the same decision
/// (warm starts, fallbacks, plan checks, scheduled setpoints, stabilizing
/// rows, adaptive horizons, realtime modes) as a step of
/// [`super::run`], from the caller's measurement instead of the plant
/// simulator's state.
pub struct Controller<'a> {
    lp: Loop<'a>,
    k: usize,
}

impl<'a> Controller<'a> {
    pub fn new(
        codes: Codes<'a>,
        sc: &'a Scenario,
        spec: OcpSpec,
        first_region: Option<&'a TerminalRegion>,
        settings: &'a LoopSettings,
    ) -> Result<Controller<'a>, LoopError> {
        Ok(Controller {
            lp: Loop::new(codes, sc, spec, first_region, settings)?,
            k: 0,
        })
    }

    /// The steps taken so far (the index of the next).
    pub fn steps_taken(&self) -> usize {
        self.k
    }

    /// The move for measured states `x` (model order) and, where the caller
    /// knows them, the plant's algebraic variables `z` (recorded costs use
    /// them; without, the last ones given, or their `init` values, stand).
    /// The record's `u` is the move to apply over the next step; with
    /// `controls = points`, [`StepRecord::plan`]'s first entry holds its
    /// values at the collocation points.
    pub fn step(&mut self, x: &[f64], z: Option<&[f64]>) -> Result<StepRecord, LoopError> {
        let lp = &mut self.lp;
        check_len("measured states", x.len(), lp.states.len())?;
        if let Some(z) = z {
            check_len("algebraic variables", z.len(), lp.algebraics.len())?;
        }
        let k = self.k;
        if k > 0 {
            lp.apply_schedule(k)?;
        }
        lp.x = x.to_vec();
        if let Some(z) = z {
            lp.z = z.to_vec();
        }
        let mut decision = lp.realtime_decision(k)?;
        lp.start_background(k, &decision);
        lp.note_background(&mut decision);
        let mut record = lp.record(k, &mut decision);
        record.d = lp.nominal_disturbances();
        let nu = lp.controls.len();
        lp.u = decision.u_elem[decision.u_elem.len() - nu..].to_vec();
        lp.t += lp.step_len;
        self.k += 1;
        Ok(record)
    }
}

/// The scenario's plant over one sampling step at a time: the integrator
/// (or collocation) of `plant = ...`, with `plant_params`, and disturbances
/// given in time, as [`super::run`] simulates it.
pub struct Simulator<'a> {
    lp: Loop<'a>,
}

impl<'a> Simulator<'a> {
    pub fn new(
        codes: Codes<'a>,
        sc: &'a Scenario,
        spec: OcpSpec,
        settings: &'a LoopSettings,
    ) -> Result<Simulator<'a>, LoopError> {
        Ok(Simulator {
            lp: Loop::new(codes, sc, spec, None, settings)?,
        })
    }

    /// The disturbances' nominal values (model order) at the start: what a
    /// step without given disturbances runs with.
    pub fn nominal_disturbances(&self) -> Vec<f64> {
        self.lp.nominal_disturbances()
    }

    /// The algebraic variables' starting guesses (their `init` values).
    pub fn initial_algebraics(&self) -> Vec<f64> {
        self.lp.z.clone()
    }

    /// From states `x` with algebraic guesses `z` at time `t`, one sampling
    /// step under move `u` (a value per control, or per control and
    /// collocation point with `controls = points`) at disturbances `d`
    /// (model order; None: the nominal ones). Returns the states and the
    /// consistent algebraic variables at the step's end.
    pub fn step(
        &mut self,
        x: &[f64],
        z: &[f64],
        t: f64,
        u: &[f64],
        d: Option<&[f64]>,
    ) -> Result<(Vec<f64>, Vec<f64>), LoopError> {
        let lp = &mut self.lp;
        let nu = lp.controls.len();
        check_len("states", x.len(), lp.states.len())?;
        check_len("algebraic variables", z.len(), lp.algebraics.len())?;
        if u.is_empty() || !u.len().is_multiple_of(nu.max(1)) {
            return Err(crate::Error::new(format!(
                "a move has one value per control ({nu}), or one per control and collocation point; got {}",
                u.len()
            )));
        }
        let mut values = lp.nominal.clone();
        if let Some(d) = d {
            let ids: Vec<usize> = lp
                .code
                .model
                .vars_of(VarKind::Disturbance)
                .map(|(v, _)| v.index())
                .collect();
            check_len("disturbances", d.len(), ids.len())?;
            for (i, value) in ids.into_iter().zip(d) {
                values[i] = *value;
            }
        }
        let from = State {
            x: x.to_vec(),
            z: z.to_vec(),
            u: u[u.len() - nu..].to_vec(),
            t,
        };
        let next = lp
            .integrate_step(Simulated::Plant, &from, None, u, &values)
            .map_err(crate::Error::new)?;
        Ok((next.x, next.z))
    }
}

fn check_len(what: &str, got: usize, want: usize) -> Result<(), LoopError> {
    if got == want {
        return Ok(());
    }
    Err(crate::Error::new(format!(
        "expected {want} {what} (model order), got {got}"
    )))
}

impl Loop<'_> {
    /// The disturbances' values in force (model order), without noise.
    fn nominal_disturbances(&self) -> Vec<f64> {
        self.code
            .model
            .vars_of(VarKind::Disturbance)
            .map(|(v, _)| self.nominal[v.index()])
            .collect()
    }
}
