//! "Sufficient" regularization weights for eNMPC-reg (thesis 5.3): diagonal
//! weights W that make the rotated stage cost's Hessian ∇²(L_ec + νᵀF) + W
//! positive definite at the economic steady state, by the Gershgorin circle
//! theorem: w_i = Σ_{j≠i} |H_ij| − H_ii + margin where that is positive, the
//! margin otherwise. ν are the multipliers of the steady-state problem (5.1).
//!
//! The thesis takes its weights from the literature ([84], [87]); at the
//! periodic CSTR's steady state this construction gives them exactly (1.01,
//! 0.01, 1.01 for c_A, c_B, q).
//!
//! With algebraic variables z (defined by g(x, z, u) = 0) the stage cost is a
//! function of (x, u) alone, and its curvature is the reduced Hessian ZᵀHZ,
//! Z = [I; −g_z⁻¹ g_(x,u)] (`Space::Reduced`, the default): weights on states
//! and controls, which a stage cost sampled at element starts can carry. The
//! full space (`Space::Full`) bounds H over (x, z, u), as the thesis's AMPL
//! regularizes algebraic variables too.
//!
//! With samples, H is also taken at random points around the steady state
//! (each state and control scaled by 1 + U(−r, r), the algebraics solved
//! from g = 0 there, the steady state's multipliers kept) and each weight is
//! the largest over the points: the thesis asks for positive definiteness
//! over the operating region, not at one point.

use crate::expr::kernel::KernelId;
use crate::jit::ModelCode;
use crate::model::{Expr, VarKind};
use crate::solve::{self, Problem};
use crate::transcribe::steady::SteadyNlp;
use crate::Error;
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use serde::Serialize;

/// The weights, per variable (states, algebraics in the full space,
/// controls).
#[derive(Debug, Clone, Serialize)]
pub struct Regularization {
    pub names: Vec<String>,
    /// The economic steady state.
    pub values: Vec<f64>,
    /// Gershgorin weights w_i.
    pub weights: Vec<f64>,
    /// The rotated stage cost's Hessian at the steady state (dense, rows).
    pub hessian: Vec<Vec<f64>>,
    pub margin: f64,
    /// Points the weights are the largest over (the steady state is one).
    pub points: usize,
    pub space: Space,
}

/// Where the Hessian is bounded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Space {
    /// States and controls, the algebraics eliminated (ZᵀHZ).
    #[default]
    Reduced,
    /// States, algebraics and controls.
    Full,
}

/// How [`sufficient_weights`] is asked to sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Random points besides the steady state.
    pub samples: usize,
    /// Relative half-width r of the box around the steady state.
    pub radius: f64,
    pub seed: u64,
}

impl Default for Sampling {
    fn default() -> Sampling {
        Sampling {
            samples: 0,
            radius: 0.1,
            seed: 0,
        }
    }
}

/// The weights at the optimum of `cost` at steady state (with the model's
/// `init` values as the guess).
pub fn sufficient_weights(
    code: &ModelCode,
    cost: KernelId,
    margin: f64,
    space: Space,
    sampling: Sampling,
) -> Result<Regularization, Error> {
    let model = &code.model;
    let guess: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let mut nlp = SteadyNlp::new(code, Some(cost), &[], &guess)
        .ok_or_else(|| Error::new("the model has no DAE equations"))?;
    let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
    if !sol.status.is_success() {
        return Err(Error::new(format!(
            "the economic steady-state problem failed: {} ({})",
            sol.status.name(),
            sol.message
        )));
    }
    let split = Split::of(code, &nlp);
    let curvature = |nlp: &mut SteadyNlp, x: &[f64]| -> DMatrix<f64> {
        let h = lagrangian_hessian(nlp, x, &sol.lambda);
        match space {
            Space::Full => h,
            Space::Reduced => split.reduced(nlp, x, &h),
        }
    };
    let h0 = curvature(&mut nlp, &sol.x);
    let mut weights = gershgorin(&h0, margin);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(sampling.seed);
    let mut points = 1;
    for _ in 0..sampling.samples {
        let mut x = sol.x.clone();
        for &j in split.states.iter().chain(&split.controls) {
            x[j] *= 1.0 + rng.gen_range(-sampling.radius..=sampling.radius);
        }
        if !split.solve_algebraics(&mut nlp, &mut x) {
            continue;
        }
        let w = gershgorin(&curvature(&mut nlp, &x), margin);
        weights.iter_mut().zip(&w).for_each(|(a, b)| *a = a.max(*b));
        points += 1;
    }
    let kept = split.kept(space);
    Ok(Regularization {
        names: kept.iter().map(|&j| nlp.variable_name(j)).collect(),
        values: kept.iter().map(|&j| sol.x[j]).collect(),
        weights,
        hessian: (0..h0.nrows())
            .map(|r| h0.row(r).iter().copied().collect())
            .collect(),
        margin,
        points,
        space,
    })
}

/// w_i = (Σ_{j≠i} |H_ij| − H_ii)_+ + margin.
fn gershgorin(h: &DMatrix<f64>, margin: f64) -> Vec<f64> {
    (0..h.nrows())
        .map(|i| {
            let off: f64 = (0..h.ncols())
                .filter(|&j| j != i)
                .map(|j| h[(i, j)].abs())
                .sum();
            (off - h[(i, i)]).max(0.0) + margin
        })
        .collect()
}

/// The Hessian of the steady-state problem's Lagrangian at `x` (dense).
fn lagrangian_hessian(nlp: &mut SteadyNlp, x: &[f64], lambda: &[f64]) -> DMatrix<f64> {
    let n = nlp.n();
    let pattern = nlp.hessian_structure();
    let mut values = vec![0.0; pattern.len()];
    nlp.hessian(x, 1.0, lambda, &mut values);
    let mut h = DMatrix::zeros(n, n);
    for (&(r, c), v) in pattern.iter().zip(&values) {
        h[(r, c)] += v;
        if r != c {
            h[(c, r)] += v;
        }
    }
    h
}

/// The steady-state NLP's variables by kind, and its algebraic rows (the
/// DAE equations without a derivative).
struct Split {
    states: Vec<usize>,
    algebraics: Vec<usize>,
    controls: Vec<usize>,
    algebraic_rows: Vec<usize>,
}

impl Split {
    fn of(code: &ModelCode, nlp: &SteadyNlp) -> Split {
        let model = &code.model;
        let kinds: Vec<VarKind> = (0..nlp.n())
            .map(|j| {
                model
                    .var_by_name(&nlp.variable_name(j))
                    .map_or(VarKind::State, |v| model.var(v).kind)
            })
            .collect();
        let of = |kind| (0..kinds.len()).filter(|&j| kinds[j] == kind).collect();
        let has_der = |e: &Expr| {
            let mut found = false;
            e.visit(&mut |n| found |= matches!(n, Expr::Der(_)));
            found
        };
        Split {
            states: of(VarKind::State),
            algebraics: of(VarKind::Algebraic),
            controls: of(VarKind::Control),
            algebraic_rows: (0..model.equations.len())
                .filter(|&i| !has_der(&model.equations[i].lhs) && !has_der(&model.equations[i].rhs))
                .collect(),
        }
    }

    /// The variables the weights are for, in order.
    fn kept(&self, space: Space) -> Vec<usize> {
        let mut kept = self.states.clone();
        if space == Space::Full {
            kept.extend(&self.algebraics);
        }
        kept.extend(&self.controls);
        kept
    }

    /// The Jacobian of the algebraic rows at `x`, columns as the NLP's.
    fn algebraic_jacobian(&self, nlp: &mut SteadyNlp, x: &[f64]) -> DMatrix<f64> {
        let pattern = nlp.jacobian_structure();
        let mut values = vec![0.0; pattern.len()];
        nlp.jacobian(x, &mut values);
        let mut at = vec![None; nlp.m()];
        for (i, &r) in self.algebraic_rows.iter().enumerate() {
            at[r] = Some(i);
        }
        let mut j = DMatrix::zeros(self.algebraic_rows.len(), nlp.n());
        for (&(r, c), v) in pattern.iter().zip(&values) {
            if let Some(i) = at[r] {
                j[(i, c)] += v;
            }
        }
        j
    }

    /// ZᵀHZ over (states, controls): z's response dz = −g_z⁻¹ g_w dw. Falls
    /// back to the full space's (x, u) block where g_z is singular or not
    /// square (no algebraics, or a model that is not index 1).
    fn reduced(&self, nlp: &mut SteadyNlp, x: &[f64], h: &DMatrix<f64>) -> DMatrix<f64> {
        let w: Vec<usize> = self.kept(Space::Reduced);
        let n = nlp.n();
        let mut z = DMatrix::zeros(n, w.len());
        for (k, &j) in w.iter().enumerate() {
            z[(j, k)] = 1.0;
        }
        if !self.algebraics.is_empty() && self.algebraics.len() == self.algebraic_rows.len() {
            let jac = self.algebraic_jacobian(nlp, x);
            let gz = jac.select_columns(&self.algebraics);
            let gw = jac.select_columns(&w);
            if let Some(dz) = gz.lu().solve(&(-gw)) {
                for (a, &j) in self.algebraics.iter().enumerate() {
                    for k in 0..w.len() {
                        z[(j, k)] = dz[(a, k)];
                    }
                }
            }
        }
        z.transpose() * h * z
    }

    /// Newton on g(x, z, u) = 0 for z at the given states and controls;
    /// false if it does not converge (the point is then skipped).
    fn solve_algebraics(&self, nlp: &mut SteadyNlp, x: &mut [f64]) -> bool {
        if self.algebraics.is_empty() {
            return true;
        }
        if self.algebraics.len() != self.algebraic_rows.len() {
            return false;
        }
        let mut c = vec![0.0; nlp.m()];
        for _ in 0..30 {
            nlp.constraints(x, &mut c);
            let g = DVector::from_iterator(
                self.algebraic_rows.len(),
                self.algebraic_rows.iter().map(|&r| c[r]),
            );
            if g.amax() <= 1e-10 {
                return true;
            }
            let gz = self
                .algebraic_jacobian(nlp, x)
                .select_columns(&self.algebraics);
            let Some(dz) = gz.lu().solve(&(-g)) else {
                return false;
            };
            for (a, &j) in self.algebraics.iter().enumerate() {
                x[j] += dz[a];
            }
        }
        false
    }
}
