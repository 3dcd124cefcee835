//! Adaptive horizons (thesis 6, Algorithm 48): after each solve, the KKT
//! factorization of its solution predicts the next problem's states from
//! the plant's next state (one backsolve, 6.9); where the prediction enters
//! the terminal region in force at the next step, the next horizon is that
//! step plus the safety margin N_s, clamped to [N_s, N_max]; otherwise N_max.
//!
//! The NLPs of the horizons used are built once each (scatter plans only,
//! the kernels shared) and kept; a switch is a choice among them and a warm
//! start moved across (6.16-6.19), the tail from the LQR law simulated on
//! the model when the horizon grows.

use super::{apply_inputs, distance, Loop, State};
use crate::model::{Adaptive, HorizonEntry, HorizonTest, VarKind};
use crate::solve::{ParametricStep, Status, WarmStart};
use crate::transcribe::CollocatedNlp;
use serde::Serialize;
use std::sync::{Arc, Mutex};

/// How this step's horizon was chosen, and how good the prediction that
/// chose it was.
#[derive(Debug, Clone, Default, Serialize)]
pub struct HorizonRecord {
    /// Why N_k is what it is: `start` (k = 0), `prediction` (S_T + N_s),
    /// `outside` (the prediction does not reach X_f), `setpoint` or
    /// `reset` (N_max after a setpoint change or state reset at this step),
    /// `no_prediction` (the last step applied a fallback, or the
    /// sensitivity step failed), `retry` (the NLP at N_k failed and was
    /// solved at N_max).
    pub reason: &'static str,
    /// S_T: where the prediction enters X_f (None: it does not).
    pub entry: Option<usize>,
    /// |z̃_N − x_ss| of the prediction, and X_f's radius at this step.
    pub predicted_end_distance: Option<f64>,
    pub region_radius: f64,
    pub in_region: bool,
    /// The sensitivity step that made the prediction: the factorization at
    /// the last solution and the backsolve.
    pub sensitivity_seconds: f64,
    /// max_i |z̃_i − z*_i| between the prediction and this step's solution,
    /// where the horizon did not change.
    pub prediction_error: Option<f64>,
    /// The NLP at the chosen horizon failed with this status before the
    /// retry at N_max.
    pub retried_after: Option<Status>,
    /// Switching to this horizon: the NLP built (first use) or taken from
    /// the ones kept, and the warm start moved across (0: no switch).
    pub switch_seconds: f64,
}

/// The adaptive controller's state between steps.
pub(super) struct AdaptiveState {
    pub settings: Adaptive,
    /// NLPs built so far, by horizon (the one in use is `Loop::nlp`).
    nlps: Vec<Option<CollocatedNlp>>,
    /// The last solve's factorization; None after a fallback. Its solution
    /// is `Loop::warm` and its initial state the NLP's `spec.x0` until the
    /// next solve.
    last: Option<Arc<Mutex<ParametricStep>>>,
    /// The prediction for this step: the horizon it was made at and z̃.
    predicted: Option<(usize, Vec<Vec<f64>>)>,
    /// The record of the step being solved.
    pub record: HorizonRecord,
    /// The warm start across horizons for the next solve.
    pub start: Option<WarmStart>,
}

impl AdaptiveState {
    pub fn new(settings: Adaptive, radius: f64) -> AdaptiveState {
        AdaptiveState {
            settings,
            nlps: Vec::new(),
            last: None,
            predicted: None,
            record: HorizonRecord {
                reason: "start",
                region_radius: radius,
                ..Default::default()
            },
            start: None,
        }
    }
}

/// What Algorithm 48 makes of a predicted state profile z̃_0..z̃_N: S_T, the
/// endpoint's distance, whether the test passed, and the next horizon.
#[derive(Debug, Clone, PartialEq)]
pub struct HorizonChoice {
    pub entry: Option<usize>,
    pub end_distance: f64,
    pub in_region: bool,
    pub next: usize,
}

/// Steps 5-9 of Algorithm 48, with the clamp to [N_s, N_max]. `distances`:
/// |z̃_i − x_ss| for i = 0..N.
pub fn choose_horizon(a: &Adaptive, distances: &[f64], radius: f64) -> HorizonChoice {
    let inside: Vec<bool> = distances.iter().map(|d| *d <= radius).collect();
    let end_distance = distances.last().copied().unwrap_or(f64::INFINITY);
    let reached = match a.test {
        HorizonTest::Endpoint => inside.last().copied().unwrap_or(false),
        HorizonTest::Any => inside.iter().any(|&b| b),
    };
    let entry = match a.entry {
        HorizonEntry::First => inside.iter().position(|&b| b),
        HorizonEntry::Last => {
            let outside_after = inside.iter().rposition(|&b| !b);
            match outside_after {
                None => Some(0),
                Some(i) if i + 1 < inside.len() => Some(i + 1),
                Some(_) => None,
            }
        }
    };
    let next = match entry.filter(|_| reached) {
        Some(s) => (s + a.n_safety).clamp(a.n_safety, a.n_max),
        None => a.n_max,
    };
    HorizonChoice {
        entry: entry.filter(|_| reached),
        end_distance,
        in_region: reached,
        next,
    }
}

impl Loop<'_> {
    /// After a step's decision: keep the solve's factorization for the
    /// prediction (None after a fallback: the next horizon is N_max), and
    /// measure the prediction made for this step against its solution.
    pub(super) fn keep_for_prediction(&mut self, sol: &crate::solve::Solution, ok: bool) {
        let Some(ad) = self.adaptive.as_mut() else {
            return;
        };
        let horizon = self.nlp.spec.horizon;
        ad.record.prediction_error = match &ad.predicted {
            Some((n, predicted)) if ok && *n == horizon => predicted
                .iter()
                .zip(self.nlp.state_profile(&sol.x))
                .map(|(p, a)| distance(p, &a))
                .reduce(f64::max),
            _ => None,
        };
        ad.last = sol.parametric.clone().filter(|_| ok);
    }

    /// Before step k's solve (its schedule applied): predict the NLP's
    /// states from the plant's state by the last solution's sensitivity,
    /// choose N_k against the terminal region in force, and switch to it.
    pub(super) fn adapt_horizon(&mut self, from: &State) -> Result<(), crate::Error> {
        let Some(ad) = self.adaptive.as_mut() else {
            return Ok(());
        };
        let settings = ad.settings;
        let radius = self.nlp.spec.region().map_or(0.0, |r| r.radius);
        let mut record = HorizonRecord {
            region_radius: radius,
            ..Default::default()
        };
        let (nlp, warm) = (&self.nlp, self.warm.as_ref());
        let prediction = ad.last.take().and_then(|step| {
            let mut step = step.lock().ok()?;
            let start = &nlp.spec.x0;
            let dp: Vec<f64> = from.x.iter().zip(start).map(|(a, b)| a - b).collect();
            let change = step.step(&dp)?;
            record.sensitivity_seconds = step.factor_seconds + change.seconds;
            let solution = &warm?.x;
            let predicted: Vec<f64> = solution
                .iter()
                .zip(&change.dx)
                .map(|(a, b)| a + b)
                .collect();
            Some(nlp.state_profile(&predicted))
        });
        let event = self.schedule_event.take();
        let next = match &prediction {
            None => {
                record.reason = event.unwrap_or("no_prediction");
                settings.n_max
            }
            Some(profile) => {
                let target = self.setpoint_states();
                let distances: Vec<f64> = profile.iter().map(|z| distance(z, &target)).collect();
                let choice = choose_horizon(&settings, &distances, radius);
                record.reason = if choice.in_region {
                    "prediction"
                } else {
                    "outside"
                };
                record.entry = choice.entry;
                record.predicted_end_distance = Some(choice.end_distance);
                record.in_region = choice.in_region;
                match event {
                    // After a setpoint change or reset, back to N_max (the
                    // prediction is recorded, not used).
                    Some(why) => {
                        record.reason = why;
                        settings.n_max
                    }
                    None => choice.next,
                }
            }
        };
        let ad = self
            .adaptive
            .as_mut()
            .expect("adaptive state checked above");
        ad.predicted = prediction.map(|p| (self.nlp.spec.horizon, p));
        ad.record = record;
        self.switch_horizon(next, from)
    }

    /// The setpoint's states, in state order.
    fn setpoint_states(&self) -> Vec<f64> {
        self.states
            .iter()
            .map(|v| self.setpoint[v.index()])
            .collect()
    }

    /// Make the NLP at horizon `n` the one in use (built on first use), the
    /// warm start moved across from the plan in force; growing, the new
    /// tail from the LQR law simulated on the model (6.16-6.19).
    pub(super) fn switch_horizon(&mut self, n: usize, from: &State) -> Result<(), crate::Error> {
        let current = self.nlp.spec.horizon;
        if n == current {
            return Ok(());
        }
        let clock = std::time::Instant::now();
        let ad = self
            .adaptive
            .as_mut()
            .expect("switch_horizon of an adaptive loop");
        if ad.nlps.len() <= n.max(current) {
            ad.nlps.resize_with(n.max(current) + 1, || None);
        }
        let mut next = match ad.nlps[n].take() {
            Some(mut nlp) => {
                nlp.set_fixed(self.nlp.spec.fixed.clone());
                nlp.set_setpoint(self.nlp.spec.setpoint.clone());
                if let Some(region) = self.nlp.spec.region() {
                    nlp.set_terminal(region.clone());
                }
                nlp
            }
            None => self
                .nlp
                .with_horizon(n)
                .map_err(|e| crate::Error::new(e.0))?,
        };
        next.set_initial_state(&from.x);
        next.set_previous_control(&from.u);
        let start = match self.warm.take() {
            Some(w) => {
                let mut start = next.shifted_from(&self.nlp, &w, &from.x);
                if n > current {
                    self.lqr_tail(&next, &w.x, current, &mut start.x);
                }
                self.warm = Some(w);
                Some(start)
            }
            None => None,
        };
        let previous = std::mem::replace(&mut self.nlp, next);
        let ad = self
            .adaptive
            .as_mut()
            .expect("adaptive state checked above");
        ad.nlps[current] = Some(previous);
        ad.start = start;
        ad.record.switch_seconds += clock.elapsed().as_secs_f64();
        Ok(())
    }

    /// Elements `old_horizon − 1 ..` of the new NLP's start: from the old
    /// plan's z_N, if it is in X_f, the LQR law u = u_ss − K(z − x_ss)
    /// (clamped to the control bounds) simulated element by element on the
    /// model (one collocation element each) at the nominal disturbances.
    /// Where z_N is outside or the simulation fails, the elements keep the
    /// repeated last element.
    fn lqr_tail(&mut self, next: &CollocatedNlp, old: &[f64], old_horizon: usize, x: &mut [f64]) {
        let Some(region) = self.region.clone() else {
            return;
        };
        let old_profile = self.nlp.state_profile(old);
        let Some(mut z) = old_profile.last().cloned() else {
            return;
        };
        let target = self.setpoint_states();
        // The LQR law is the controller inside X_f (6.16-6.19 assume the
        // old plan ends there). After a setpoint change the old plan ends
        // in the old region, far from the new one, where the clamped law
        // drives the simulation anywhere: the repeated last element then.
        let radius = self.nlp.spec.region().map_or(0.0, |r| r.radius);
        if distance(&z, &target) > radius {
            return;
        }
        let model = &self.code.model;
        let controller_algebraics: Vec<usize> = next
            .code()
            .model
            .vars_of(VarKind::Algebraic)
            .filter_map(|(v, _)| self.algebraics.iter().position(|w| *w == v))
            .collect();
        // One element of the controller's own collocation per step: a warm
        // start needs no error control, and on the train the plant's
        // integrator at 1e-10 took as long as the solve the tail starts
        // (docs/performance.md).
        let options = super::PlantOptions {
            collocation: next.spec.collocation,
            fixed_step: Some(self.step_len),
            ..self.plant_options.clone()
        };
        let mut alg = self.z.clone();
        for e in old_horizon.saturating_sub(1)..next.spec.horizon {
            let u: Vec<f64> = self
                .controls
                .iter()
                .enumerate()
                .map(|(c, v)| {
                    let feedback: f64 = (0..target.len())
                        .map(|s| region.k[(c, s)] * (z[s] - target[s]))
                        .sum();
                    let var = model.var(*v);
                    (self.setpoint[v.index()] - feedback).clamp(var.lo, var.hi)
                })
                .collect();
            let sim = self.model_sim.as_mut().unwrap_or(&mut self.plant);
            apply_inputs(sim, model, &self.controls, &u, None, &self.nominal);
            let Ok(step) = sim.integrate(&z, &alg, self.step_len, &options) else {
                return;
            };
            let algebraics: Vec<f64> = controller_algebraics.iter().map(|&a| step.z[a]).collect();
            next.set_element(x, e, &z, &step.x, &algebraics, &u);
            z = step.x;
            alg = step.z;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(test: HorizonTest, entry: HorizonEntry) -> Adaptive {
        Adaptive {
            n_max: 25,
            n_safety: 5,
            test,
            entry,
        }
    }

    #[test]
    fn algorithm_48_cuts_at_the_entry_plus_the_margin_and_clamps() {
        let a = settings(HorizonTest::Endpoint, HorizonEntry::First);
        // Enters at i = 3 and stays: N = 3 + 5.
        let d = [9.0, 5.0, 2.0, 0.9, 0.5, 0.1];
        assert_eq!(choose_horizon(&a, &d, 1.0).next, 8);
        // The endpoint outside: N_max.
        let c = choose_horizon(&a, &[9.0, 0.5, 2.0], 1.0);
        assert_eq!((c.next, c.in_region, c.entry), (25, false, None));
        // Already inside at i = 0: N_s.
        assert_eq!(choose_horizon(&a, &[0.1, 0.1], 1.0).next, 5);
        // Entering late: clamped to N_max.
        let mut late = vec![5.0; 23];
        late.extend([0.5, 0.5]);
        assert_eq!(choose_horizon(&a, &late, 1.0).next, 25);
    }

    #[test]
    fn the_variants_test_any_state_and_the_permanent_entry() {
        let d = [9.0, 0.5, 2.0, 0.5, 0.5];
        let first = choose_horizon(
            &settings(HorizonTest::Endpoint, HorizonEntry::First),
            &d,
            1.0,
        );
        let last = choose_horizon(
            &settings(HorizonTest::Endpoint, HorizonEntry::Last),
            &d,
            1.0,
        );
        assert_eq!((first.entry, last.entry), (Some(1), Some(3)));
        // `any`: an excursion into X_f counts although the endpoint is out.
        let out = [9.0, 0.5, 2.0];
        let any = choose_horizon(&settings(HorizonTest::Any, HorizonEntry::First), &out, 1.0);
        assert_eq!((any.in_region, any.next), (true, 6));
        let endpoint = choose_horizon(
            &settings(HorizonTest::Endpoint, HorizonEntry::First),
            &out,
            1.0,
        );
        assert_eq!(endpoint.next, 25);
    }
}
