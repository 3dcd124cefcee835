//! Moves that meet the sampling instant (`realtime`) on the quad tank:
//! advanced-step NMPC equal to ideal NMPC when the plant is the model,
//! FASt's choice of mode under a deterministic clock, the multi-step modes'
//! periods and the delay bound, and the corrections' first-order exactness.

use crate::common;

use nmpcc::control::closed_loop::{LoopRun, LoopSettings, RealtimeRecord, CORRECTION_REFINEMENT};
use nmpcc::model::{MultiStep, MultiStepVariant, Realtime, RealtimeMode, SolveClock};
use nmpcc::pipeline::{Prepare, RegionSource, ScenarioProblem};
use nmpcc::solve::{self, WarmStart};

/// The quad tank's fitted nonlinearity bound (as in adaptive.rs), so that
/// the tests do not sample the region again.
const BOUND: RegionSource = RegionSource::Bound {
    m: 0.00351,
    q: 1.98,
};

fn quad_tank(name: &str) -> ScenarioProblem {
    let compiled = common::compiled("models/quad_tank.nmpc");
    let how = Prepare {
        region: BOUND,
        ..Default::default()
    };
    ScenarioProblem::prepare(&compiled, name, &how).unwrap()
}

/// The quad tank samples every 10 s; its solves take milliseconds, so the
/// clocks below model slower ones.
fn realtime(mode: RealtimeMode, clock: SolveClock) -> Realtime {
    Realtime {
        mode,
        clock,
        period: Some(10.0),
    }
}

fn run(problem: &ScenarioProblem, steps: usize, rt: Option<Realtime>) -> LoopRun {
    let settings = LoopSettings {
        steps: Some(steps),
        realtime: rt,
        ..Default::default()
    };
    problem.closed_loop(&settings, &mut |_| {}).unwrap()
}

fn records(run: &LoopRun) -> Vec<&RealtimeRecord> {
    run.records
        .iter()
        .map(|r| r.realtime.as_ref().expect("a realtime record"))
        .collect()
}

fn largest_move_difference(a: &LoopRun, b: &LoopRun) -> f64 {
    a.records
        .iter()
        .zip(&b.records)
        .flat_map(|(p, q)| p.u.iter().zip(&q.u).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max)
}

const SERIAL: MultiStep = MultiStep {
    variant: MultiStepVariant::Serial,
    max_background: 3,
};

/// With the plant equal to the model and no noise, the predicted state is
/// the measured one: the background solve is ideal NMPC's NLP, and its
/// correction is zero.
#[test]
fn nominal_asnmpc_applies_ideal_nmpcs_moves() {
    let problem = quad_tank("nmpc");
    let ideal = run(&problem, 20, None);
    let advanced = run(
        &problem,
        20,
        Some(realtime(RealtimeMode::Advanced, SolveClock::Wall)),
    );
    let modes = records(&advanced);
    assert_eq!(modes[0].mode, "ideal", "the start-up solve");
    assert!(modes[1..].iter().all(|r| r.mode == "asnmpc" && !r.late));
    // Resets at step 0 only within these 20 steps: x̄ = x afterwards.
    assert!(modes[1..].iter().all(|r| r.state_error == Some(0.0)));
    assert!(largest_move_difference(&ideal, &advanced) < 1e-9);
}

/// The same on a model written elsewhere with a move penalty: do-mpc's CSTR
/// with its `set_rterm` (the background NLP moves from the move applied in
/// the step it predicts). Without the penalty its optimum is flat along
/// the heat duty, and a solve from another start may end elsewhere on it.
#[test]
fn nominal_asnmpc_applies_ideal_nmpcs_moves_on_do_mpcs_cstr() {
    let compiled = common::compiled("models/external/dompc_cstr.nmpc");
    let problem = ScenarioProblem::prepare(&compiled, "dompc", &Prepare::default()).unwrap();
    let ideal = run(&problem, 15, None);
    let rt = Realtime {
        period: Some(18.0),
        ..realtime(RealtimeMode::Advanced, SolveClock::Wall)
    };
    let advanced = run(&problem, 15, Some(rt));
    assert!(records(&advanced)[1..].iter().all(|r| r.mode == "asnmpc"));
    assert!(largest_move_difference(&ideal, &advanced) < 1e-6);
}

/// FASt with a clock that counts no time runs delayed NMPC with no delay:
/// ideal NMPC, bit for bit (noise and resets included).
#[test]
fn fast_with_a_zero_clock_is_ideal_nmpc() {
    let problem = quad_tank("nmpc_noise");
    let ideal = run(&problem, 30, None);
    let mode = RealtimeMode::Fast {
        threshold: 0.0,
        max_delay: 0.0,
        multi: SERIAL,
    };
    let fast = run(
        &problem,
        30,
        Some(realtime(mode, SolveClock::Fixed { seconds: 0.0 })),
    );
    for (a, b) in ideal.records.iter().zip(&fast.records) {
        assert_eq!(a.x, b.x, "step {}", a.step);
        assert_eq!(a.u, b.u, "step {}", a.step);
    }
    assert!(records(&fast)[1..].iter().all(|r| r.mode == "delayed"));
}

/// Threshold 0 and solves shorter than a period: asNMPC at every step after
/// the first; solves of 2.5 periods: amsNMPC with n_s = 3 and, serially,
/// stages 0, 1, 2 of each background solution in turn.
#[test]
fn fast_chooses_the_mode_by_the_predicted_solve_time() {
    let problem = quad_tank("nmpc_noise");
    let fast = |seconds: f64| {
        let mode = RealtimeMode::Fast {
            threshold: 0.0,
            max_delay: 0.0,
            multi: SERIAL,
        };
        run(
            &problem,
            20,
            Some(realtime(mode, SolveClock::Fixed { seconds })),
        )
    };
    let short = fast(4.0);
    assert!(records(&short)[1..].iter().all(|r| r.mode == "asnmpc"));
    let long = fast(25.0);
    let rs = records(&long);
    assert!(rs[1..]
        .iter()
        .all(|r| r.mode == "amsnmpc" && r.periods == 3));
    // Step 0 is the start-up solve; its stages 1, 2 serve steps 1, 2; the
    // first background solution is due at step 3.
    let stages: Vec<usize> = rs.iter().map(|r| r.stage).collect();
    assert_eq!(&stages[..10], &[0, 1, 2, 0, 1, 2, 0, 1, 2, 0]);
    assert!(rs.iter().all(|r| !r.late && !r.bound_exceeded));
    // The same seed and clock: the same run.
    let again = fast(25.0);
    for (a, b) in long.records.iter().zip(&again.records) {
        assert_eq!((&a.x, &a.u), (&b.x, &b.u));
    }
}

/// Parallel amsNMPC: a background solve due every period, each n_s periods
/// after it started; more than `max_background` would be needed, and the
/// record says so.
#[test]
fn parallel_amsnmpc_has_a_solution_due_every_period() {
    let problem = quad_tank("nmpc_noise");
    let parallel = |max_background| {
        let mode = RealtimeMode::MultiStep(MultiStep {
            variant: MultiStepVariant::Parallel,
            max_background,
        });
        run(
            &problem,
            15,
            Some(realtime(mode, SolveClock::Fixed { seconds: 25.0 })),
        )
    };
    let three = parallel(3);
    let rs = records(&three);
    // Steps 1 and 2 wait for the first solves (the shifted start-up plan).
    assert_eq!(rs[1].mode, "none");
    assert_eq!(rs[2].mode, "none");
    assert!(rs[3..].iter().all(|r| r.mode == "amsnmpc" && r.stage == 0));
    assert!(rs[3..]
        .iter()
        .all(|r| r.background == 3 && !r.bound_exceeded));
    let two = parallel(2);
    assert!(records(&two)[3..].iter().any(|r| r.bound_exceeded));
}

/// The delay from measurement to move never exceeds FASt's bound: solves
/// timed by their iterations, some under the threshold (delayed, with
/// their own delay) and some over it (advanced, corrected at the instant).
#[test]
fn fast_keeps_every_delay_within_its_bound() {
    let problem = quad_tank("nmpc_noise");
    let (threshold, max_delay) = (2.0, 3.0);
    let mode = RealtimeMode::Fast {
        threshold,
        max_delay,
        multi: SERIAL,
    };
    let clock = SolveClock::Iterations {
        per_iter: 0.5,
        per_element: 0.0,
    };
    let fast = run(&problem, 60, Some(realtime(mode, clock)));
    let rs = records(&fast);
    assert!(rs.iter().all(|r| r.delay_seconds <= max_delay), "{rs:?}");
    let delayed = rs.iter().filter(|r| r.mode == "delayed").count();
    let advanced = rs.iter().filter(|r| r.mode == "asnmpc").count();
    assert!(
        delayed > 0 && advanced > 0,
        "{delayed} delayed, {advanced} advanced"
    );
    // A delayed move in time arrives when its solve ends, within the bound.
    for r in rs.iter().filter(|r| r.mode == "delayed" && !r.late) {
        assert_eq!(r.delay_seconds, r.clock_seconds);
        assert!(r.clock_seconds <= max_delay);
    }
}

/// Delayed NMPC holds the previous move while it solves: with noise its
/// tracking costs more than ideal NMPC's, and advanced-step NMPC, whose
/// move is on time, comes closer to ideal.
#[test]
fn delayed_moves_cost_more_than_ideal_ones_and_asnmpc_recovers_most() {
    let problem = quad_tank("nmpc_noise");
    let clock = SolveClock::Fixed { seconds: 5.0 };
    let cost = |rt: Option<Realtime>| run(&problem, 80, rt).summary().tracking_cost_sum;
    let ideal = cost(None);
    let delayed = cost(Some(realtime(RealtimeMode::Delayed, clock)));
    let advanced = cost(Some(realtime(RealtimeMode::Advanced, clock)));
    assert!(delayed > ideal, "delayed {delayed} vs ideal {ideal}");
    assert!(
        (advanced - ideal).abs() < (delayed - ideal).abs(),
        "ideal {ideal}, asNMPC {advanced}, delayed {delayed}"
    );
}

/// The asNMPC correction ũ_0 = v̄_0 + du_0 against the NLP re-solved at
/// the measured state: its error falls with |x − x̄|².
#[test]
fn the_advanced_step_correction_is_exact_to_first_order() {
    let problem = quad_tank("nmpc");
    let mut nlp = problem.nlp().unwrap();
    let x_bar = [15.0, 13.0, 15.0, 20.0];
    let direction = [1.0, -0.5, 0.3, 0.8];
    let opts = solve::Options {
        tol: 1e-11,
        keep_factorization: true,
        ..Default::default()
    };
    nlp.set_initial_state(&x_bar);
    let base = solve::solve(&mut nlp, &opts, None);
    assert!(base.status.is_success());
    let (_, controls) = nlp.stage_indices(0).unwrap();
    let step = base.parametric.clone().unwrap();
    let mut errors = Vec::new();
    for h in [0.2, 0.02] {
        let dp: Vec<f64> = direction.iter().map(|d| h * d).collect();
        // The loop's correction: one backsolve, no refinement.
        let change = step
            .lock()
            .unwrap()
            .step_refined(&dp, CORRECTION_REFINEMENT);
        let du = change.unwrap().dx[controls.clone()].to_vec();
        let x: Vec<f64> = x_bar.iter().zip(&dp).map(|(a, b)| a + b).collect();
        nlp.set_initial_state(&x);
        let exact = solve::solve(&mut nlp, &opts, Some(&WarmStart::from_solution(&base)));
        assert!(exact.status.is_success());
        let error = controls
            .clone()
            .zip(&du)
            .map(|(i, d)| (base.x[i] + d - exact.x[i]).abs())
            .fold(0.0, f64::max);
        let moved = controls
            .clone()
            .map(|i| (base.x[i] - exact.x[i]).abs())
            .fold(0.0, f64::max);
        assert!(error < 0.1 * moved, "h = {h}: error {error}, moved {moved}");
        errors.push(error);
    }
    assert!(errors[1] < 0.03 * errors[0], "{errors:?}");
}

/// The first move's sensitivity matrix, built by one backsolve per control
/// (K is symmetric) before the measurement, gives the correction the loop's
/// backsolve for Δp gives: on the quad tank, and on do-mpc's CSTR (a model
/// written elsewhere) with scale factors on its heat duty and temperatures,
/// so that the rows are turned back into the model's units.
#[test]
fn the_first_move_sensitivity_matrix_gives_the_backsolves_correction() {
    let compiled = common::dompc_cstr_with_scale_factors("");
    let cstr = ScenarioProblem::prepare(&compiled, "dompc", &Prepare::default()).unwrap();
    let cases = [
        (
            quad_tank("nmpc"),
            vec![15.0, 13.0, 15.0, 20.0],
            vec![0.4, -0.2, 0.1, 0.3],
        ),
        (
            cstr,
            vec![0.8, 0.5, 134.14, 130.0],
            vec![0.02, -0.01, 0.5, -0.3],
        ),
    ];
    for (problem, x_bar, dp) in cases {
        let mut nlp = problem.nlp().unwrap();
        nlp.set_initial_state(&x_bar);
        let opts = solve::Options {
            keep_factorization: true,
            ..Default::default()
        };
        let base = solve::solve(&mut nlp, &opts, None);
        assert!(base.status.is_success(), "{:?}", base.status);
        let (_, controls) = nlp.stage_indices(0).unwrap();
        let rows: Vec<usize> = controls.clone().collect();
        let step = base.parametric.clone().unwrap();
        let mut step = step.lock().unwrap();
        let matrix = step.primal_rows(&rows).expect("rows in range");
        let from_matrix = matrix.apply(&dp).expect("dp has n_x entries");
        let backsolve = step.step_refined(&dp, 3).unwrap().dx[controls].to_vec();
        let size = backsolve.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(size > 1e-6, "the correction is not trivial: {backsolve:?}");
        for (a, b) in from_matrix.iter().zip(&backsolve) {
            assert!(
                (a - b).abs() <= 1e-8 * size,
                "{from_matrix:?} against {backsolve:?}"
            );
        }
        assert!(
            matrix.apply(&dp[1..]).is_none(),
            "a wrong length is refused"
        );
        assert!(
            step.primal_rows(&[usize::MAX]).is_none(),
            "a row out of range is refused"
        );
    }
}

/// A correction the control bounds cut goes out at once; its model check
/// runs while it is in force, so its seconds are recorded apart from the
/// delay. The quad tank with its pumps narrowed to ±5 cm³/s around the
/// steady flows, so that the reset at k = 50 drives the correction into a
/// bound.
#[test]
fn a_clipped_correction_goes_out_before_its_model_check() {
    let rel = "models/quad_tank.nmpc";
    let text = std::fs::read_to_string(common::root().join(rel))
        .unwrap()
        .replace("[u1ss - 43.4, u1ss + 16.6]", "[u1ss - 5, u1ss + 5]")
        .replace("[u2ss - 35.4, u2ss + 24.6]", "[u2ss - 5, u2ss + 5]");
    let compiled = common::compiled_at(rel, text);
    let how = Prepare {
        region: BOUND,
        ..Default::default()
    };
    let problem = ScenarioProblem::prepare(&compiled, "nmpc", &how).unwrap();
    let rt = realtime(RealtimeMode::Advanced, SolveClock::Wall);
    let run_with = |check: bool| {
        let settings = LoopSettings {
            steps: Some(52),
            realtime: Some(rt),
            check_clipped_corrections: check,
            ..Default::default()
        };
        problem.closed_loop(&settings, &mut |_| {}).unwrap()
    };
    let (checked, unchecked) = (run_with(true), run_with(false));
    let clipped: Vec<usize> = (0..52).filter(|&k| records(&checked)[k].clipped).collect();
    assert!(
        clipped.contains(&50),
        "the reset's correction is cut: {clipped:?}"
    );
    for (k, r) in records(&checked).iter().enumerate() {
        assert_eq!(
            r.delay_seconds, r.correction_seconds,
            "step {k}: the delay is the correction's"
        );
        assert_eq!(
            r.correction_check_seconds > 0.0,
            r.clipped,
            "step {k}: checked iff clipped"
        );
        assert!(!r.rejected_correction, "step {k}: the check passes here");
    }
    assert!(records(&unchecked)
        .iter()
        .all(|r| r.correction_check_seconds == 0.0));
    // A check that passes changes nothing: the same moves, at a bound.
    assert_eq!(largest_move_difference(&checked, &unchecked), 0.0);
    let u = &checked.records[50].u;
    let bounds = [38.4, 48.4, 30.4, 40.4];
    let at_bound = |v: &f64| bounds.iter().any(|b| (v - b).abs() < 1e-9);
    assert!(u.iter().any(at_bound), "a control at its bound: {u:?}");
}

/// Serial amsNMPC's stage correction: stage j's planned move plus the
/// solution's first-stage sensitivity applied to the deviation Δ of z_j.
/// By the principle of optimality the solution from z_j is the NLP at
/// horizon N − j from z_j; against that NLP re-solved from z̄_j + Δ the
/// correction removes nearly all of the move's change (the two horizons'
/// feedbacks differ by the j elements the tail lacks).
#[test]
fn the_stage_correction_follows_the_shrinking_horizon_solution() {
    let problem = quad_tank("nmpc");
    let mut nlp = problem.nlp().unwrap();
    let opts = solve::Options {
        tol: 1e-11,
        keep_factorization: true,
        ..Default::default()
    };
    nlp.set_initial_state(&[15.0, 13.0, 15.0, 20.0]);
    let base = solve::solve(&mut nlp, &opts, None);
    assert!(base.status.is_success());
    let step = base.parametric.clone().unwrap();
    let (_, first) = nlp.stage_indices(0).unwrap();
    let direction = [0.5, -0.4, 0.3, 0.6];
    for j in [1, 2, 5] {
        let (states, controls) = nlp.stage_indices(j).unwrap();
        let z_j: Vec<f64> = states.iter().map(|&i| base.x[i]).collect();
        let mut tail = nlp.with_horizon(nlp.spec.horizon - j).unwrap();
        let (_, tail_controls) = tail.stage_indices(0).unwrap();
        let delta: Vec<f64> = direction.iter().map(|d| 0.5 * d).collect();
        let du = step
            .lock()
            .unwrap()
            .step_refined(&delta, CORRECTION_REFINEMENT)
            .unwrap()
            .dx[first.clone()]
        .to_vec();
        let x: Vec<f64> = z_j.iter().zip(&delta).map(|(a, b)| a + b).collect();
        tail.set_initial_state(&x);
        let exact = solve::solve(&mut tail, &opts, None);
        assert!(exact.status.is_success());
        let (mut error, mut moved) = (0.0f64, 0.0f64);
        for ((planned, corrected), resolved) in controls.clone().zip(&du).zip(tail_controls.clone())
        {
            error = error.max((base.x[planned] + corrected - exact.x[resolved]).abs());
            moved = moved.max((base.x[planned] - exact.x[resolved]).abs());
        }
        assert!(
            error < 0.05 * moved,
            "j = {j}: error {error}, moved {moved}"
        );
    }
}

fn with_scenario(extra: &str) -> nmpcc::lang::Compiled {
    let rel = "models/quad_tank.nmpc";
    let base = std::fs::read_to_string(common::root().join(rel)).unwrap();
    common::compile_at(rel, format!("{base}\n{extra}\n"), &Default::default())
}

/// The three settings fill one `Realtime`, in any order; the adaptive
/// scenario runs asNMPC (serial background solves share its prediction).
#[test]
fn realtime_clock_and_period_are_read_from_the_scenario() {
    let c = with_scenario(
        "scenario rt extends ahnmpc_noise {\n  period = 10\n  clock = iterations(per_iter = 0.5, per_element = 0.02)\n  realtime = fast(threshold = 1, max_delay = 2, variant = serial)\n}",
    );
    let model = c.model.as_ref().expect("compiles");
    let sc = model.scenarios.iter().find(|s| s.name == "rt").unwrap();
    let rt = sc.realtime.expect("realtime");
    assert_eq!(rt.period, Some(10.0));
    assert_eq!(
        rt.clock,
        SolveClock::Iterations {
            per_iter: 0.5,
            per_element: 0.02
        }
    );
    assert_eq!(
        rt.mode,
        RealtimeMode::Fast {
            threshold: 1.0,
            max_delay: 2.0,
            multi: MultiStep {
                variant: MultiStepVariant::Serial,
                max_background: 2
            }
        }
    );
}

/// Bad values are errors at their place, saying what the setting takes.
#[test]
fn bad_realtime_settings_are_located_errors() {
    let cases = [
        (
            "scenario rt extends nmpc {\n  realtime = fast(threshold = 0.1, max_delay = 0.05)\n}",
            "is above `max_delay`",
        ),
        (
            "scenario rt extends nmpc {\n  clock = fixed(secs = 2)\n}",
            "has no argument `secs`",
        ),
        (
            "scenario rt extends nmpc {\n  realtime = asap\n}",
            "`asnmpc`",
        ),
        (
            "scenario rt extends nmpc {\n  realtime = amsnmpc(max_background = 0)\n}",
            "whole number >= 1",
        ),
        ("scenario rt extends nmpc {\n  period = -60\n}", "positive"),
    ];
    for (text, expected) in cases {
        let c = with_scenario(text);
        let shown = common::rendered(&c);
        assert!(c.model.is_none(), "{text} compiled");
        assert!(shown.contains(expected), "{text}:\n{shown}");
        assert!(shown.contains("models/quad_tank.nmpc:"), "{shown}");
    }
}

/// Parallel background solves cannot share an adaptive horizon's
/// prediction: the loop refuses the combination and says what to use.
#[test]
fn parallel_amsnmpc_with_adaptive_horizons_is_refused() {
    let problem = quad_tank("ahnmpc");
    let mode = RealtimeMode::MultiStep(MultiStep {
        variant: MultiStepVariant::Parallel,
        max_background: 2,
    });
    let settings = LoopSettings {
        steps: Some(2),
        realtime: Some(realtime(mode, SolveClock::Wall)),
        ..Default::default()
    };
    let err = problem.closed_loop(&settings, &mut |_| {}).unwrap_err();
    assert!(err.to_string().contains("variant = serial"), "{err}");
}

/// asNMPC with adaptive horizons: the background NLP's horizon is chosen
/// from the prediction for x̄, and the run stays within [N_s, N_max].
#[test]
fn asnmpc_runs_with_adaptive_horizons() {
    let problem = quad_tank("ahnmpc_noise");
    let rt = realtime(RealtimeMode::Advanced, SolveClock::Fixed { seconds: 2.0 });
    let run = run(&problem, 60, Some(rt));
    assert!(run.records.iter().all(|r| (5..=25).contains(&r.horizon)));
    assert!(run.records.iter().any(|r| r.horizon < 25));
    assert!(records(&run)[1..].iter().all(|r| r.mode == "asnmpc"));
    assert_eq!(run.summary().failures, 0);
}
