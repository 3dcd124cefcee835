//! The ISS bounds' samples (thesis 3.5.2): initial states drawn uniformly in
//! a box around the setpoint, the scenario's open-loop NLP solved at each
//! from the linear guess, and its optimal value V_N(x) and first stage cost
//! l(x, u_0) recorded. Each sample is independent of the others (no warm
//! start from a neighbour), so a sample's numbers depend on the seed and
//! its index alone, wherever and whenever it was solved.

use crate::control::closed_loop::CostEval;
use crate::control::plant::{Plant, PlantOptions};
use crate::control::sampling::{self, SampleSet};
use crate::jit::ModelCode;
use crate::model::{Guess, VarId, VarKind};
use crate::solve::{self, Status};
use crate::transcribe::scenario::stage_costs;
use crate::transcribe::{CollocatedNlp, OcpSpec};
use rand::Rng;

/// One solved (or failed) sample.
#[derive(Debug, Clone, PartialEq)]
pub struct IssSample {
    pub index: usize,
    /// The initial state (model order).
    pub x: Vec<f64>,
    pub status: Status,
    pub iterations: usize,
    /// V_N(x), the NLP's optimal objective (NaN if it failed).
    pub value: f64,
    /// l(x, u_0): the objective's stage costs at the initial state and the
    /// first move (NaN if it failed).
    pub first_stage: f64,
}

/// The box the initial states are drawn from: center ± half per state.
#[derive(Debug, Clone, PartialEq)]
pub struct StateBox {
    pub center: Vec<f64>,
    pub half: Vec<f64>,
}

impl StateBox {
    /// x_ss ± relative·|x_ss| per state (± relative where x_ss is 0): the
    /// thesis's 0.5 C_ss ≤ C ≤ 1.5 C_ss is `relative = 0.5`.
    pub fn relative(center: &[f64], relative: f64) -> StateBox {
        StateBox {
            center: center.to_vec(),
            half: center
                .iter()
                .map(|c| {
                    if *c == 0.0 {
                        relative
                    } else {
                        relative * c.abs()
                    }
                })
                .collect(),
        }
    }

    /// Sample i, uniform in the box.
    pub fn draw(&self, set: &SampleSet, i: usize) -> Vec<f64> {
        let mut rng = set.rng(i);
        self.center
            .iter()
            .zip(&self.half)
            .map(|(c, h)| c + h * (2.0 * rng.gen::<f64>() - 1.0))
            .collect()
    }

    /// The largest |x − center| in the box (its corner).
    pub fn radius(&self) -> f64 {
        self.half.iter().map(|h| h * h).sum::<f64>().sqrt()
    }
}

/// What the samples are solved with: the model (costs), the controller's
/// code (the NLP), the scenario's first NLP's spec, the solver's options.
pub struct Sampler<'a> {
    pub model: &'a ModelCode,
    pub controller: &'a ModelCode,
    pub spec: &'a OcpSpec,
    pub options: &'a solve::Options,
}

/// One thread's NLP and evaluators.
struct Worker<'a> {
    nlp: CollocatedNlp,
    costs: CostEval<'a>,
    /// Consistent algebraic variables at (x, u_0) where the model has any.
    plant: Option<Plant>,
}

impl Sampler<'_> {
    /// Solve the samples `indices` of `set` in `region` on `threads`
    /// threads; `done` sees each as it finishes. In index order.
    pub fn solve(
        &self,
        set: &SampleSet,
        region: &StateBox,
        indices: &[usize],
        threads: usize,
        done: &(dyn Fn(&IssSample) + Sync),
    ) -> Result<Vec<IssSample>, String> {
        let mut spec = self.spec.clone();
        // Thesis 3.5.2: the NLPs start from states linear in time.
        spec.guess = Guess::Linear;
        let has_algebraics = self
            .model
            .model
            .vars_of(VarKind::Algebraic)
            .next()
            .is_some();
        let init = || -> Result<Worker<'_>, String> {
            Ok(Worker {
                nlp: CollocatedNlp::new(self.controller, spec.clone()).map_err(|e| e.0)?,
                costs: CostEval::new(self.model),
                plant: match has_algebraics {
                    true => Some(Plant::new(self.model).map_err(|e| e.0)?),
                    false => None,
                },
            })
        };
        let job = |w: &mut Worker<'_>, i: usize| self.one(w, region.draw(set, i), i);
        let finished = |_: usize, s: &IssSample| done(s);
        let solved = sampling::run(indices, threads, &init, &job, &finished)?;
        Ok(solved.into_iter().map(|(_, s)| s).collect())
    }

    fn one(&self, w: &mut Worker<'_>, x: Vec<f64>, index: usize) -> IssSample {
        w.nlp.set_initial_state(&x);
        let sol = solve::solve(&mut w.nlp, self.options, None);
        let (value, first_stage) = if sol.status.is_success() {
            let (_, controls) = w.nlp.trajectory(&sol.x);
            let u0 = controls.first().cloned().unwrap_or_default();
            (sol.objective, self.first_stage(w, &x, &u0))
        } else {
            (f64::NAN, f64::NAN)
        };
        IssSample {
            index,
            x,
            status: sol.status,
            iterations: sol.iterations,
            value,
            first_stage,
        }
    }

    /// l(x, u_0) with the model's costs: every variable at the setpoint's
    /// value but the states (x), the controls (u_0) and the algebraic
    /// variables (consistent with them, from a vanishing plant step).
    fn first_stage(&self, w: &mut Worker<'_>, x: &[f64], u0: &[f64]) -> f64 {
        let model = &self.model.model;
        let mut values = self.spec.setpoint.clone();
        let ids = |kind| model.vars_of(kind).map(|(v, _)| v).collect::<Vec<VarId>>();
        for (v, value) in ids(VarKind::State).iter().zip(x) {
            values[v.index()] = *value;
        }
        let controls = ids(VarKind::Control);
        for (v, value) in controls.iter().zip(u0) {
            values[v.index()] = *value;
        }
        if let Some(plant) = w.plant.as_mut() {
            for (i, var) in model.vars.iter().enumerate() {
                if matches!(var.kind, VarKind::Control | VarKind::Disturbance) {
                    plant.set_input(VarId(i as u32), values[i]);
                }
            }
            let algebraics = ids(VarKind::Algebraic);
            let guess: Vec<f64> = algebraics.iter().map(|v| values[v.index()]).collect();
            let tiny = self.spec.step * 1e-9;
            let opts = PlantOptions {
                fixed_step: Some(tiny),
                ..PlantOptions::default()
            };
            if let Ok(step) = plant.integrate(x, &guess, tiny, &opts) {
                for (v, value) in algebraics.iter().zip(&step.z) {
                    values[v.index()] = *value;
                }
            }
        }
        stage_costs(model, &self.model.set, &self.spec.objective)
            .iter()
            .map(|&(weight, kernel)| weight * w.costs.eval(kernel, &values, &self.spec.setpoint))
            .sum()
    }
}

/// α3(s) = λ_min(Q)·s² for the objective's stage costs (Q from their
/// Hessian at the setpoint, as the LQR's): l(x, u) ≥ x'Qx ≥ λ_min(Q)|x|²
/// where the stage cost is quadratic (the thesis's N3 = 1, μ3 = 2 for Q = I).
pub fn quadratic_alpha3(model: &ModelCode, spec: &OcpSpec) -> Result<super::PowerLaw, String> {
    let w = crate::control::terminal::weights(model, &spec.objective, &spec.setpoint)?;
    let lambda_min =
        w.q.symmetric_eigen()
            .eigenvalues
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
    if lambda_min.is_nan() || lambda_min <= 0.0 {
        return Err(format!(
            "the stage cost's Q at the setpoint is not positive definite (smallest eigenvalue {lambda_min:.3e}): give α3 (--alpha3 N3,mu3) or fit it (--alpha3 fit)"
        ));
    }
    Ok(super::PowerLaw {
        n: lambda_min,
        mu: 2.0,
    })
}
