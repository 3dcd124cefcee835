//! Adaptive horizons (thesis 6, Algorithm 48) on the quad tank: the
//! sensitivity prediction, the fixed-horizon limit, resets, and the retry at
//! N_max after a failure.

use crate::common;

use nmpcc::control::closed_loop::{LoopRun, LoopSettings};
use nmpcc::pipeline::{Prepare, RegionSource, ScenarioProblem};
use nmpcc::solve::{self, Problem, WarmStart};
use nmpcc::transcribe::CollocatedNlp;

/// Our fit of the quad tank's nonlinearity bound (docs/results.md, Table
/// 6.1), so that the tests do not sample it again; the scenario reduces the
/// region to radius 1 anyway.
const BOUND: RegionSource = RegionSource::Bound {
    m: 0.00351,
    q: 1.98,
};

fn quad_tank(extra: &str, name: &str) -> ScenarioProblem {
    let rel = "models/quad_tank.nmpc";
    let base = std::fs::read_to_string(common::root().join(rel)).unwrap();
    let c = common::compile_at(rel, format!("{base}\n{extra}\n"), &Default::default());
    let model = c.model.clone().expect("compiles");
    let compiled = nmpcc::pipeline::CompiledModel::new(model, c.sources, true).unwrap();
    let how = Prepare {
        region: BOUND,
        ..Default::default()
    };
    ScenarioProblem::prepare(&compiled, name, &how).unwrap()
}

fn run(problem: &ScenarioProblem, steps: usize, inject: &[usize]) -> LoopRun {
    let settings = LoopSettings {
        steps: Some(steps),
        inject_failures: inject.to_vec(),
        ..Default::default()
    };
    problem.closed_loop(&settings, &mut |_| {}).unwrap()
}

/// The predicted solution s* + (ds/dp)Δp against the NLP solved at p + Δp
/// for Δp = h·direction, h = 0.1 and 0.01: the prediction's largest error
/// against the re-solve, per h, each asserted far below how far the
/// solution moved.
fn prediction_errors(nlp: &mut CollocatedNlp, x0: &[f64], direction: &[f64], tol: f64) -> Vec<f64> {
    nlp.set_initial_state(x0);
    let opts = solve::Options {
        tol,
        keep_factorization: true,
        ..Default::default()
    };
    let base = solve::solve(nlp, &opts, None);
    assert!(base.status.is_success(), "{:?}", base.status);
    let step = base.parametric.clone().expect("factorization kept");
    assert_eq!(step.lock().unwrap().n_params(), x0.len());
    let mut errors = Vec::new();
    for h in [0.1, 0.01] {
        let dp: Vec<f64> = direction.iter().map(|d| h * d).collect();
        let change = step.lock().unwrap().step(&dp).unwrap();
        let predicted: Vec<f64> = base.x.iter().zip(&change.dx).map(|(a, b)| a + b).collect();
        let moved: Vec<f64> = x0.iter().zip(&dp).map(|(a, b)| a + b).collect();
        nlp.set_initial_state(&moved);
        let resolved = solve::solve(nlp, &opts, Some(&WarmStart::from_solution(&base)));
        assert!(resolved.status.is_success());
        let n = nlp.n();
        let error = (0..n)
            .map(|j| (predicted[j] - resolved.x[j]).abs())
            .fold(0.0, f64::max);
        let moved_by = (0..n)
            .map(|j| (base.x[j] - resolved.x[j]).abs())
            .fold(0.0, f64::max);
        // The prediction is far better than the old solution ...
        assert!(error < 0.05 * moved_by, "h = {h}: {error} vs {moved_by}");
        errors.push(error);
    }
    errors
}

/// The error of a first-order prediction falls with |Δp|² (thesis 6.9).
#[test]
fn the_sensitivity_prediction_is_exact_to_first_order() {
    let problem = quad_tank("", "nmpc");
    let mut nlp = problem.nlp().unwrap();
    // Near the setpoint, so that no bound becomes active or inactive.
    let x0 = [15.0, 13.0, 15.0, 20.0];
    let errors = prediction_errors(&mut nlp, &x0, &[1.0, -0.5, 0.3, 0.8], 1e-11);
    // ... and its error is second order: a tenth of Δp, a hundredth of it.
    assert!(
        errors[1] < 0.02 * errors[0],
        "errors {errors:?} do not fall quadratically"
    );
}

/// do-mpc's MPC penalizes input moves (`set_rterm(F = 0.1, Q_dot = 1e-3)`,
/// template_mpc.py line 70), which nmpcc's model leaves out; without any
/// input weight the optimum is flat along the heat duty (its cost moves by
/// 1e-3 for 10 kJ/h), and a re-solve does not fix it well enough to compare
/// a prediction with. An input penalty of that order makes it unique.
const EFFORT: &str = "
cost effort = 1e-3*(Q_dot - ss(Q_dot))^2/100 + 0.1*(F - ss(F))^2/100
scenario with_effort extends nominal {
  objective = tracking + mterm + effort
}
";

/// The same on a model written elsewhere: do-mpc's CSTR (algebraic rates,
/// a soft temperature bound, units from kJ/h to mol/l), here with scale
/// factors on the heat duty and the temperatures, so that the step is
/// taken in the solver's scaled units and turned back into the model's.
#[test]
fn the_sensitivity_prediction_is_second_order_on_do_mpcs_cstr_with_scale_factors() {
    let compiled = common::dompc_cstr_with_scale_factors(EFFORT);
    let problem = ScenarioProblem::prepare(&compiled, "with_effort", &Prepare::default()).unwrap();
    let mut nlp = problem.nlp().unwrap();
    // do-mpc's initial state (main.py); a direction in every state.
    let x0 = [0.8, 0.5, 134.14, 130.0];
    let errors = prediction_errors(&mut nlp, &x0, &[0.1, -0.05, 1.0, -0.5], 1e-10);
    assert!(
        errors[1] < 0.02 * errors[0],
        "errors {errors:?} do not fall quadratically"
    );
}

/// With N_s = N_max the horizon never changes, and the run is the
/// fixed-horizon run, step for step.
#[test]
fn with_n_s_equal_to_n_max_the_run_is_the_fixed_horizon_run() {
    let extra = "scenario ah25 extends nmpc { adaptive = horizon(n_max = 25, n_safety = 25) }";
    let fixed = run(&quad_tank(extra, "nmpc"), 20, &[]);
    let adaptive = run(&quad_tank(extra, "ah25"), 20, &[]);
    for (a, b) in fixed.records.iter().zip(&adaptive.records) {
        assert_eq!(a.u, b.u, "step {}", a.step);
        assert_eq!(a.x, b.x, "step {}", a.step);
        assert_eq!(b.horizon, 25);
    }
    assert!(adaptive.records[1..]
        .iter()
        .all(|r| r.adaptive.as_ref().unwrap().reason == "prediction"));
}

/// Table 6.2's resets put the predicted states far from X_f: the horizon
/// is back at N_max at the step after (k = 50 here), and near the setpoint
/// it comes down to N_s; it never leaves [N_s, N_max].
#[test]
fn a_reset_sends_the_horizon_back_to_n_max_and_it_stays_in_range() {
    let r = run(&quad_tank("", "ahnmpc"), 70, &[]);
    let horizons: Vec<usize> = r.records.iter().map(|r| r.horizon).collect();
    assert!(
        horizons.iter().all(|n| (5..=25).contains(n)),
        "{horizons:?}"
    );
    assert_eq!((horizons[0], horizons[50]), (25, 25), "{horizons:?}");
    let at_reset = r.records[50].adaptive.as_ref().unwrap();
    assert_eq!(at_reset.reason, "reset");
    // The prediction itself (made before the reset was known to it, from the
    // reset state) ends far outside X_f too.
    assert!(!at_reset.in_region && at_reset.predicted_end_distance.unwrap() > 1.0);
    assert_eq!(horizons[49], 5, "{horizons:?}");
    assert!(horizons[51] < 25, "{horizons:?}");
    // Where the horizon stays, the prediction is measured against the
    // solution, and it is close.
    let errors: Vec<f64> = r
        .records
        .iter()
        .filter_map(|r| r.adaptive.as_ref()?.prediction_error)
        .collect();
    assert!(
        errors.len() > 20 && errors.iter().all(|e| *e < 0.1),
        "{errors:?}"
    );
    // Every NLP is smaller than the fixed horizon's at N_s.
    let s = r.summary();
    assert_eq!(s.horizon.min, 5);
    assert!(s.horizon.mean < 15.0);
    assert!(r.records[30].nlp_variables < r.records[0].nlp_variables);
}

/// A failure at N_k < N_max is solved again at N_max before any fallback.
#[test]
fn a_failure_at_a_short_horizon_is_retried_at_n_max() {
    let r = run(&quad_tank("", "ahnmpc"), 25, &[20]);
    let step = &r.records[20];
    let record = step.adaptive.as_ref().unwrap();
    assert_eq!(record.reason, "retry");
    assert!(record.retried_after.is_some());
    assert!(r.records[19].horizon < 25);
    assert_eq!(step.horizon, 25);
    assert!(!step.fallback && step.status.is_success());
    assert_eq!(r.summary().retries, Some(1));
}
