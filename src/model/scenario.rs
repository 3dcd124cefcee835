//! Controller scenarios, typed and checked: what `scenario NAME { ... }` says.
//!
//! Invariant: every id refers to the model the scenario belongs to, and every
//! number is in its documented range (checked by the front end).

use super::{CostId, VarId};
use crate::source::Span;

/// A value that takes effect at a sampling step (`key at K = ...`).
#[derive(Debug, Clone)]
pub struct Scheduled<T> {
    pub at: usize,
    pub value: T,
    pub span: Span,
}

/// A point in the model's variables: given values, or the optimum of a cost at
/// steady state (with some disturbances or parameters fixed to given values).
#[derive(Debug, Clone)]
pub enum SetpointSpec {
    Values(Vec<(VarId, f64)>),
    /// With no cost: the equilibrium at the fixed values (no degrees of freedom left).
    Steady {
        cost: Option<CostId>,
        fixed: Vec<(VarId, f64)>,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub enum Terminal {
    /// No terminal conditions (thesis 2.17).
    None,
    /// `z_N = x_ss` (thesis 2.21).
    Endpoint,
    /// `z_N = x_ss` softened (thesis 3.2g with c_f = 0): the scenario's penalty
    /// times `|z_N - x_ss|_1`, so that noise can never make the NLP infeasible.
    SoftEndpoint,
    /// Quasi-infinite-horizon terminal cost and region from LQR (thesis 4.2.1, 6.2.1).
    Qih(QihSettings),
}

/// A scenario's `terminal = qih(...)` settings (thesis 4.2.1, 6.2.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QihSettings {
    /// The LQR weights are (1 + rho_x) Q and (1 + rho_u) R.
    pub rho_x: f64,
    pub rho_u: f64,
    /// One-step simulations for the nonlinearity bound.
    pub samples: usize,
    /// Radius of the ball around the setpoint in which initial states are sampled.
    pub sample_radius: Option<f64>,
    /// A given terminal radius, replacing the computed one (thesis 6.5.2 uses 1).
    pub radius: Option<f64>,
    /// Which norm of A_K enters eq. 4.16.
    pub sigma: SigmaRule,
    /// The cost Q and R come from (`qih(cost = tracking)`); default: the
    /// stabilizing constraint's, else the objective's.
    pub cost: Option<CostId>,
}

/// The contraction factor of A_K = A - BK in eq. 4.16 (`qih(sigma = ...)`).
///
/// Eq. 4.12 bounds P with the largest singular value, the only choice for
/// which the region is proven invariant. The thesis's distillation tables
/// (4.7, 6.4) print A_K's spectral radius under that name (0.9096 for
/// setpoint 1, where the singular value is 1.378 and no region exists), so the
/// spectral radius is offered to reproduce them, as a heuristic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SigmaRule {
    #[default]
    SingularValue,
    SpectralRadius,
}

impl SigmaRule {
    pub(crate) fn keyword(self) -> &'static str {
        match self {
            SigmaRule::SingularValue => "singular_value",
            SigmaRule::SpectralRadius => "spectral_radius",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    Normal { mean: f64, sd: f64 },
    Uniform { lo: f64, hi: f64 },
}

/// Additive noise on every state; `relative` scales it by |setpoint| per state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    pub dist: Distribution,
    pub relative: bool,
}

/// eNMPC with a stabilizing constraint (thesis 5.6 and 5.37).
#[derive(Debug, Clone, PartialEq)]
pub struct Stabilizing {
    pub cost: CostId,
    pub delta: f64,
    /// Where δ is written (`check` warns about δ > 1 there).
    pub delta_span: Span,
    /// With QIH terminal conditions, ψ(z_N) in the row and in V_k (5.35f,
    /// 5.36); `false` follows (5.37g) as printed, which leaves it out.
    pub terminal_cost: bool,
    pub on_change: OnSetpointChange,
    pub slack: RowSlack,
}

/// Whether the stabilizing row may be violated at a price.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowSlack {
    /// With the slack ξ^S, penalized by the scenario's penalty (5.6g): the NLP
    /// stays feasible whatever Δ_k, noise and setpoint changes do.
    Soft,
    /// Without a slack (5.4f as written): Δ_k is a hard bound on the plan's
    /// tracking cost. Under noise the NLP can be infeasible, and the loop then
    /// applies its fallback.
    Hard,
}

/// What the stabilizing row does at a setpoint change or state reset, where
/// V_{k-1} was computed against the old setpoint (the thesis is silent).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnSetpointChange {
    /// Left out once, as at k = 0.
    Drop,
    /// Δ_k from the shifted previous plan evaluated against the new setpoint
    /// (Lemma 36's shifted plan, with δ = 1 its own value).
    Recompute,
}

/// Adaptive horizons (thesis Algorithm 48): N_{k+1} = S_T + N_s, clamped to
/// [N_s, N_max], where S_T is where the predicted states enter X_f.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Adaptive {
    pub n_max: usize,
    pub n_safety: usize,
    pub test: HorizonTest,
    pub entry: HorizonEntry,
}

/// How the closed loop meets the sampling instant (`realtime`, `clock`,
/// `period`). The thesis's section 7.2.1 proposes FASt-NMPC as a concept
/// without equations; these semantics are the project's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Realtime {
    pub mode: RealtimeMode,
    pub clock: SolveClock,
    /// Wall seconds of one sampling step (None: the step length, read as
    /// seconds).
    pub period: Option<f64>,
}

/// Where a step's move comes from and when it reaches the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RealtimeMode {
    /// Solved from the measured state and applied at the sampling instant:
    /// computation takes no time (every closed loop of the thesis).
    Ideal,
    /// Solved from the measured state; the previous move is held until the
    /// solve ends, and for the whole step if it takes a period or longer.
    Delayed,
    /// Advanced-step NMPC (Zavala & Biegler 2009): the NLP for the predicted
    /// next state solved during the step, corrected at the sampling instant
    /// by one backsolve.
    Advanced,
    /// Advanced-multi-step NMPC (Yang & Biegler 2013): an NLP that takes n_s
    /// periods is solved for the state predicted n_s steps ahead.
    MultiStep(MultiStep),
    /// FASt-NMPC: per step, by the predicted solve time: delayed NMPC below
    /// `threshold` seconds, else advanced-step, else multi-step.
    Fast {
        threshold: f64,
        max_delay: f64,
        multi: MultiStep,
    },
}

impl RealtimeMode {
    /// The multi-step settings of the modes that have them.
    pub fn multi(&self) -> Option<MultiStep> {
        match *self {
            RealtimeMode::MultiStep(m) | RealtimeMode::Fast { multi: m, .. } => Some(m),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MultiStep {
    pub variant: MultiStepVariant,
    /// The most background solves a step may wait for: periods one solve
    /// may span (serial), or solves in flight at once (parallel).
    pub max_background: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MultiStepVariant {
    /// One solve in the background at a time; between its results, the
    /// moves of the last solution stage by stage, each corrected for the
    /// measured state at its stage.
    Serial,
    /// A solve started every period, each for the state n_s steps ahead: one
    /// finishes every period.
    Parallel,
}

/// What a solve's time is taken to be, for the delay and the mode decisions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveClock {
    /// Measured (solve, plan check and factorization at the solution).
    Wall,
    /// Every solve takes these seconds: runs that are the same on any machine.
    Fixed { seconds: f64 },
    /// iterations × (per_iter + per_element × N): deterministic, and growing
    /// with the horizon as real solve times do.
    Iterations { per_iter: f64, per_element: f64 },
}

/// When the prediction counts as reaching the terminal region.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HorizonTest {
    /// Its endpoint z̃_N is in X_f (Algorithm 48, step 5).
    Endpoint,
    /// Any of its states is (the thesis's body text; a soft terminal
    /// constraint can leave the endpoint slightly outside).
    Any,
}

/// Which step of the prediction is S_T.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HorizonEntry {
    /// The first state in X_f (Algorithm 48, step 6).
    First,
    /// The first from which every later state stays in X_f.
    Last,
}

/// How a stage cost enters the collocated NLP.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CostSampling {
    /// Integrated with the collocation quadrature over each element.
    Quadrature,
    /// Sampled at the start of each element, as the thesis's AMPL models do.
    ElementStart,
}

/// A starting point of a step's NLP (`starts = [shifted, economic, linear]`):
/// the stabilized NLP of eNMPC-sc is nonconvex, and the best successful
/// solution of several starts is kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The previous solution shifted one element (the cold guess at k = 0).
    Shifted,
    /// The NLP's economic optimum (the stabilizing row left out), then the
    /// stabilized NLP from there.
    Economic,
    /// The cold linear guess (states linear in time to the setpoint).
    Linear,
}

impl Start {
    pub fn keyword(self) -> &'static str {
        match self {
            Start::Shifted => "shifted",
            Start::Economic => "economic",
            Start::Linear => "linear",
        }
    }
}

/// What the closed loop simulates the plant with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlantModel {
    /// Radau IIA with step doubling to a relative error of 1e-10: the plant
    /// as accurate as the model allows.
    #[default]
    Integrator,
    /// The controller's own discretization: one Radau element of the
    /// scenario's collocation per sampling step, as the thesis's AMPL models
    /// simulate the plant with an extra element.
    Collocation,
}

/// What the setpoint does when a scheduled disturbance step changes the
/// conditions it was computed at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnDisturbance {
    /// The setpoint stays: a `steady()` setpoint of the old conditions,
    /// which the plant may no longer be able to hold (an offset remains).
    #[default]
    Keep,
    /// The setpoint in force is computed again at the new disturbance
    /// values (a `steady()` setpoint moves; given values stay), and the
    /// terminal conditions follow as at a setpoint change.
    Recompute,
}

/// The cold initial guess of a scenario's NLP (the first one of a closed
/// loop, and any re-solve after a failed warm start).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Guess {
    /// Every state at the initial state; controls and algebraics at their
    /// `init` values.
    #[default]
    Constant,
    /// States linear in time from the initial state to the setpoint (thesis
    /// 3.5.2), controls and algebraics at the setpoint's.
    Linear,
}

/// A value in time: points (t, value), t increasing, linear between them
/// and constant before the first and after the last.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub points: Vec<(f64, f64)>,
}

impl Series {
    pub fn at(&self, t: f64) -> f64 {
        let p = &self.points;
        match p.iter().position(|&(ti, _)| ti > t) {
            Some(0) => p[0].1,
            None => p.last().map_or(0.0, |q| q.1),
            Some(i) => {
                let ((t0, v0), (t1, v1)) = (p[i - 1], p[i]);
                v0 + (v1 - v0) * (t - t0) / (t1 - t0)
            }
        }
    }
}

/// Where in each element rows of a kind hold: at the element's end (the
/// sampling instant), or at every collocation point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowsAt {
    Ends,
    Points,
}

/// How the controls vary within an element of the collocated NLP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ControlHold {
    /// One value per element, held over it (a zero-order hold at the
    /// sampling time: what a plant's control system applies).
    #[default]
    Element,
    /// One value per collocation point (Biegler's simultaneous approach), so
    /// an element has K times the control freedom; the plant follows the
    /// polynomial through the values, which is what the collocation
    /// equations discretize (held within the bounds). An endpoint
    /// constraint on nx states needs nu * N >= nx with `Element` but only
    /// nu * K * N >= nx with `Points`.
    Points,
}

#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub description: Option<String>,
    pub span: Span,
    pub horizon: Option<usize>,
    pub step: Option<f64>,
    pub collocation: Option<usize>,
    pub steps: Option<usize>,
    pub seed: Option<u64>,
    /// A weighted sum of costs.
    pub objective: Vec<(f64, CostId)>,
    pub terminal: Option<Terminal>,
    /// Penalty rho of soft constraints and slacks (thesis 3.2).
    pub penalty: Option<f64>,
    pub stabilizing: Option<Stabilizing>,
    pub setpoints: Vec<Scheduled<SetpointSpec>>,
    pub initial: Option<SetpointSpec>,
    /// Where `initial` is written (for messages about it).
    pub initial_span: Option<Span>,
    pub resets: Vec<Scheduled<Vec<(VarId, f64)>>>,
    /// Controls in force before the first step, where not the initial
    /// point's: what `delta()` of the first move is measured from.
    pub previous: Vec<(VarId, f64)>,
    /// The plant's parameter values where they differ from the controller's
    /// model (plant–model mismatch), by flat name; the plant is the model
    /// compiled again with them (derived parameters follow).
    pub plant_params: Vec<(String, f64)>,
    /// Another model file as the plant (its path from the working
    /// directory), with `plant_params` applied to it.
    pub plant_model: Option<String>,
    /// Disturbances given in time (forecasts, prices): the controller
    /// reads each at its collocation points' times, the plant at its own.
    pub profiles: Vec<(VarId, Series)>,
    pub noise: Option<Noise>,
    /// Random additive changes of disturbances at every step.
    pub disturbance_noise: Vec<(VarId, Distribution)>,
    /// Scheduled disturbance values.
    pub disturbance_steps: Vec<Scheduled<Vec<(VarId, f64)>>>,
    pub adaptive: Option<Adaptive>,
    /// How moves meet the sampling instant (None: ideal).
    pub realtime: Option<Realtime>,
    pub stage_cost: Option<CostSampling>,
    pub controls: Option<ControlHold>,
    /// Where soft bounds of states and algebraics hold (default: element ends).
    pub soft_at: Option<RowsAt>,
    /// Where path constraints hold (default: every collocation point).
    pub constraints_at: Option<RowsAt>,
    pub guess: Option<Guess>,
    /// What the closed loop simulates the plant with (default: the integrator).
    pub plant: Option<PlantModel>,
    /// The setpoint after a scheduled disturbance step (default: kept).
    pub on_disturbance: Option<OnDisturbance>,
    /// The starts of each step's NLP (default: shifted, and economic too for
    /// eNMPC-sc).
    pub starts: Option<Vec<Start>>,
    /// Solver options by IPOPT's names (`solver = {tol = 1e-10}`), checked
    /// by the solver when the scenario's NLPs are set up.
    pub solver: Vec<SolverSetting>,
}

/// One `name = value` of a scenario's `solver` block, where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverSetting {
    pub name: String,
    pub value: String,
    pub span: Span,
}
