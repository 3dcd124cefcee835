//! The closed loop taken apart (`Controller`, `Simulator`): a hand-written
//! loop of one controller step and one plant step makes the trajectory of
//! `closed_loop` itself, to the last bit.

use crate::common;

use nmpcc::control::closed_loop::{LoopRun, LoopSettings};
use nmpcc::pipeline::{Prepare, ScenarioProblem};

/// Per step, the state measured and the move applied.
type Steps = Vec<(Vec<f64>, Vec<f64>)>;

/// The run of `closed_loop` and that of the hand-written loop, `steps` each.
fn both(rel: &str, scenario: &str, steps: usize) -> (LoopRun, Steps) {
    let compiled = common::compiled(rel);
    let problem = ScenarioProblem::prepare(&compiled, scenario, &Prepare::default()).unwrap();
    let settings = LoopSettings {
        steps: Some(steps),
        ..Default::default()
    };
    let run = problem.closed_loop(&settings, &mut |_| {}).unwrap();
    let mut controller = problem.controller(&settings).unwrap();
    let mut plant = problem.simulator(&settings).unwrap();
    let mut x = problem.spec.x0.clone();
    let mut z = plant.initial_algebraics();
    let mut by_hand = Vec::new();
    for k in 0..steps {
        let record = controller.step(&x, Some(&z)).unwrap();
        by_hand.push((x.clone(), record.u.clone()));
        let t = k as f64 * problem.spec.step;
        (x, z) = plant.step(&x, &z, t, &record.plan[0], None).unwrap();
    }
    assert_eq!(controller.steps_taken(), steps);
    (run, by_hand)
}

fn assert_same(run: &LoopRun, by_hand: &Steps) {
    assert_eq!(run.records.len(), by_hand.len());
    for (r, (x, u)) in run.records.iter().zip(by_hand) {
        assert_eq!(&r.x, x, "step {}", r.step);
        assert_eq!(&r.u, u, "step {}", r.step);
    }
}

#[test]
fn a_hand_written_loop_makes_the_closed_loop_with_moves_and_algebraics() {
    // do-mpc's CSTR: move penalties from the last applied control.
    let (run, by_hand) = both("models/external/dompc_cstr.nmpc", "dompc", 6);
    assert_same(&run, &by_hand);
}

#[test]
fn a_hand_written_loop_makes_the_closed_loop_with_a_stabilizing_constraint() {
    // eNMPC-sc: Δ_k from the last step's V and L_tr, and two starts a step.
    let (run, by_hand) = both("models/cstr_periodic.nmpc", "esc", 5);
    assert_same(&run, &by_hand);
}

#[test]
fn a_measurement_of_the_wrong_size_is_an_error() {
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let problem = ScenarioProblem::prepare(&compiled, "tracking", &Prepare::default()).unwrap();
    let settings = LoopSettings::default();
    let mut controller = problem.controller(&settings).unwrap();
    let e = controller.step(&[0.1], None).unwrap_err().to_string();
    assert!(e.contains("expected 2 measured states"), "{e}");
    let mut plant = problem.simulator(&settings).unwrap();
    let e = plant
        .step(&[0.1, 1.0], &[], 0.0, &[], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("one value per control"), "{e}");
}

#[test]
fn a_run_stops_after_the_step_that_asks_it_to() {
    use std::sync::atomic::{AtomicBool, Ordering};
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let problem = ScenarioProblem::prepare(&compiled, "tracking", &Prepare::default()).unwrap();
    let stop = std::sync::Arc::new(AtomicBool::new(false));
    let settings = LoopSettings {
        stop: Some(stop.clone()),
        ..Default::default()
    };
    let mut seen = 0;
    let e = problem
        .closed_loop(&settings, &mut |r| {
            seen += 1;
            if r.step == 2 {
                stop.store(true, Ordering::Relaxed);
            }
        })
        .unwrap_err()
        .to_string();
    assert_eq!(seen, 3);
    assert!(e.contains("stopped after 3 of 10 steps"), "{e}");
}
