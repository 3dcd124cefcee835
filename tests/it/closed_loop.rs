//! The closed loop: convergence in the nominal case, reproducibility under a
//! seed, the fallback on a failed NLP, and a thesis number (Table 5.2).

use crate::common;

use nmpcc::control::closed_loop::{LoopRun, LoopSettings};
use nmpcc::pipeline::{Prepare, RegionSource, ScenarioProblem};
use nmpcc::solve::Status;

fn simulate(rel: &str, scenario: &str, settings: &LoopSettings) -> LoopRun {
    try_simulate(rel, scenario, settings).expect("closed loop runs")
}

fn try_simulate(
    rel: &str,
    scenario: &str,
    settings: &LoopSettings,
) -> Result<LoopRun, nmpcc::control::closed_loop::LoopError> {
    let compiled = common::compiled(rel);
    // As the command line prepares it: explicit algebraics substituted, the
    // region sampled with the run's seed.
    let how = Prepare {
        region: RegionSource::Sample {
            seed: settings.seed,
            samples: None,
            threads: 2,
        },
        ..Default::default()
    };
    let problem = ScenarioProblem::prepare(&compiled, scenario, &how)?;
    problem.closed_loop(settings, &mut |_| {})
}

/// With the plant simulated as the thesis's AMPL does (one collocation
/// element per step), Table 5.2's tracking row comes out to its printed digits.
#[test]
fn table_5_2s_tracking_row_with_the_collocation_plant() {
    let run = simulate(
        "models/cstr_periodic.nmpc",
        "tracking_colloc",
        &LoopSettings::default(),
    );
    let summary = run.summary();
    let econ = summary.economic_cost_sum.expect("economic cost");
    assert!((econ - (-14.0177)).abs() < 5e-5, "{econ}");
    // The thesis's Σ_{k=0}^{9}: ten terms.
    assert_eq!((summary.sum_from, summary.sum_to), (0, 9));
}

#[test]
fn tracking_nmpc_reaches_the_setpoint_and_reproduces_table_5_2() {
    let run = simulate(
        "models/cstr_periodic.nmpc",
        "tracking",
        &LoopSettings::default(),
    );
    let s = run.summary();
    assert_eq!(s.steps, 10);
    assert_eq!(s.failures, 0);
    // From (0.1, 1) to (0.5, 0.5) in ten 1-minute steps.
    let first = &run.records[0];
    assert!((first.x[0] - 0.1).abs() < 1e-12 && (first.x[1] - 1.0).abs() < 1e-12);
    assert!(
        s.final_distance < 1e-8,
        "final |x - x_ss|^2 = {}",
        s.final_distance
    );
    // Thesis Table 5.2, tracking row without uncertainty: -14.0177. We get
    // -13.993 (0.18% above); the difference is discussed in docs/results.md.
    let econ = s.economic_cost_sum.expect("the model has an economic cost");
    assert!(
        (econ / -14.0177 - 1.0).abs() < 0.0019,
        "economic cost sum {econ}"
    );
    // Each record's cost is the objective's stage cost at (x_k, u_k).
    assert!(run.records.iter().all(|r| r.tracking_cost >= 0.0));
}

/// Scenario `name` of the model file `rel` with `extra` text appended (a
/// scenario written for the test), prepared as the command line prepares it.
fn with_scenario(rel: &str, extra: &str, name: &str) -> ScenarioProblem {
    let base = std::fs::read_to_string(common::root().join(rel)).unwrap();
    let c = common::compile_at(rel, format!("{base}\n{extra}\n"), &Default::default());
    let model = c.model.clone().expect("compiles");
    let compiled = nmpcc::pipeline::CompiledModel::new(model, c.sources, true).unwrap();
    ScenarioProblem::prepare(&compiled, name, &Prepare::default()).unwrap()
}

/// Scenario `name` of `compiled`, prepared with the defaults and run with
/// the default settings.
fn run_default(compiled: &nmpcc::pipeline::CompiledModel, name: &str) -> LoopRun {
    let problem = ScenarioProblem::prepare(compiled, name, &Prepare::default()).unwrap();
    problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap()
}

fn noisy(seed: u64) -> LoopRun {
    simulate(
        "models/cstr_abcd.nmpc",
        "iss_noise",
        &LoopSettings {
            steps: Some(8),
            seed: Some(seed),
            ..Default::default()
        },
    )
}

#[test]
fn the_same_seed_gives_the_same_trajectory() {
    let (a, b, c) = (noisy(7), noisy(7), noisy(8));
    let states = |r: &LoopRun| r.records.iter().map(|x| x.x.clone()).collect::<Vec<_>>();
    assert_eq!(states(&a), states(&b));
    assert_ne!(states(&a), states(&c));
    assert_eq!(a.summary().failures, 0);
    // The noise moves the state from step to step.
    let r = &a.records;
    assert!(r.len() == 8 && r[1].x != r[0].x);
}

#[test]
fn a_plan_that_leaves_the_model_domain_within_the_step_is_rejected() {
    // The NLP (implicit Euler) predicts a smooth descent to the new setpoint
    // at step 2; the plant swings through p = 0 within the minute.
    let unchecked = LoopSettings {
        check_plan: false,
        ..Default::default()
    };
    let e = try_simulate("tests/data/oscillator_wall.nmpc", "drop", &unchecked)
        .expect_err("without the check the plant leaves its domain");
    assert!(
        e.message.starts_with("step 2: the plant simulation failed"),
        "{e}"
    );
    assert_eq!(e.step, Some(2), "the error says where the run stopped");

    let run = simulate(
        "tests/data/oscillator_wall.nmpc",
        "drop",
        &LoopSettings::default(),
    );
    let r = &run.records;
    assert_eq!(r.len(), 4);
    for k in [0, 1] {
        assert!(!r[k].fallback && r[k].rejected.is_none(), "step {k}");
    }
    for k in [2, 3] {
        // Solved, but rejected: the shifted steady plan (u = 100) holds p = 1.
        assert!(r[k].status.is_success(), "step {k}");
        let why = r[k].rejected.as_deref().expect("the plan is rejected");
        assert!(why.contains("plant simulation failed"), "{why}");
        assert!(r[k].fallback && r[k].check_seconds > 0.0);
        assert!(
            (r[k].u[0] - 100.0).abs() < 1e-6,
            "step {k}: u = {:?}",
            r[k].u
        );
    }
    assert!((r[3].x[0] - 1.0).abs() < 1e-6);
    let s = run.summary();
    assert_eq!((s.failures, s.rejected_plans), (2, 2));
}

#[test]
fn a_failed_nlp_applies_the_shifted_previous_plan() {
    let nominal = noisy(3);
    let faulty = simulate(
        "models/cstr_abcd.nmpc",
        "iss_noise",
        &LoopSettings {
            steps: Some(6),
            seed: Some(3),
            inject_failures: vec![3, 4],
            ..Default::default()
        },
    );
    let (n, f) = (&nominal.records, &faulty.records);
    for k in 0..3 {
        assert_eq!(n[k].u, f[k].u, "step {k} precedes the failure");
        assert!(!f[k].fallback);
    }
    for k in [3, 4] {
        assert!(f[k].fallback, "step {k}");
        assert_eq!(f[k].status, Status::MaxIterations);
    }
    // Step 3 applies the second control of step 2's plan, step 4 the third.
    assert_eq!(f[3].u, n[2].plan[1]);
    assert_eq!(f[4].u, n[2].plan[2]);
    // The controller recovers at step 5.
    assert!(!f[5].fallback);
    assert_eq!(faulty.summary().failures, 2);

    // Before any plan exists the plant keeps the initial point's controls
    // (cstr_abcd's `init` values here), not the setpoint's.
    let first = simulate(
        "models/cstr_abcd.nmpc",
        "iss_noise",
        &LoopSettings {
            steps: Some(2),
            seed: Some(3),
            inject_failures: vec![0],
            ..Default::default()
        },
    );
    assert!(first.records[0].fallback);
    assert_eq!(first.records[0].u, vec![14.65, 9.305, 0.0]);
    assert_ne!(first.records[0].u, first.records[0].setpoint_u);
}

#[test]
fn qih_nmpc_on_the_hicks_reactor_converges_inside_its_terminal_region() {
    let run = simulate("models/hicks_reactor.nmpc", "qih", &LoopSettings::default());
    let s = run.summary();
    assert_eq!((s.steps, s.failures), (30, 0));
    // The controls saturate for the first 20 steps, so the approach is slow
    // but monotone.
    let d: Vec<f64> = run.records.iter().map(|r| r.distance).collect();
    assert!(d.windows(2).all(|w| w[1] < w[0]), "{d:?}");
    assert!(
        d[29] < 0.1 * d[0],
        "|x - x_ss|^2 from {} to {}",
        d[0],
        d[29]
    );
}

#[test]
fn the_quad_tank_recovers_from_every_reset_of_table_6_2() {
    let run = simulate("models/quad_tank.nmpc", "nmpc", &LoopSettings::default());
    let s = run.summary();
    assert_eq!((s.steps, s.failures), (150, 0));
    let r = &run.records;
    // The resets at k = 0, 50, 100 put the state far away; by the next reset
    // the controller has brought it back.
    for k in [0, 50, 100] {
        assert!(r[k].distance > 100.0, "step {k}: {}", r[k].distance);
        assert!(
            r[k + 49].distance < 1e-3,
            "step {}: {}",
            k + 49,
            r[k + 49].distance
        );
    }
}

/// Control values at the collocation points (`controls = points`): a double
/// integrator moved from rest at 0 to rest at 1 with an endpoint one element
/// ahead (one held value could not meet it; see tests/transcribe.rs). The
/// plant follows the values' polynomial, for which the collocation is exact
/// here, so the plant lands on the setpoint after one step and stays.
#[test]
fn a_closed_loop_with_control_values_at_points_reaches_its_endpoint() {
    let run = simulate(
        "tests/data/double_integrator.nmpc",
        "closed_loop",
        &LoopSettings::default(),
    );
    let s = run.summary();
    assert_eq!(s.failures, 0);
    assert!(run.records[0].distance > 0.99);
    for r in &run.records[1..] {
        assert!(
            r.distance < 1e-20,
            "step {}: |x - x_ss|^2 = {}",
            r.step,
            r.distance
        );
    }
    // A plan holds three values per element; the record shows the first.
    let r = &run.records[0];
    assert_eq!(r.plan[0].len(), 3);
    assert_eq!(r.u, r.plan[0][..1]);
}

/// `tracking_cost` is the stage cost x'Qx + u'Ru at each recorded (x, u),
/// computed here by hand from the record; the terminal cost in the objective
/// is not part of it.
#[test]
fn the_tracking_cost_is_the_stage_cost_without_terminal_costs() {
    let dir = std::env::temp_dir().join(format!("nmpcc-tc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let json = dir.join("run.json");
    let (code, _, err) = common::nmpcc(&[
        "simulate",
        "tests/data/terminal_cost.nmpc",
        "--scenario",
        "both",
        "--quiet",
        "--json",
        json.to_str().unwrap_or_default(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("json");
    let records = v["records"].as_array().expect("records");
    assert_eq!(records.len(), 4);
    let mut sum = 0.0;
    for r in records {
        let x: Vec<f64> = r["x"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let u = r["u"][0].as_f64().unwrap();
        let want = 3.0 * x[0] * x[0] + 0.5 * x[1] * x[1] + 0.2 * u * u;
        let got = r["tracking_cost"].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 1e-12 * want.max(1.0),
            "{got} vs {want}"
        );
        sum += got;
    }
    let total = v["tracking_cost_sum"].as_f64().unwrap();
    assert!((total - sum).abs() <= 1e-12 * sum, "{total} vs {sum}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `starts = [...]`: each step's NLP solved from every start, the best kept
/// and named in the record; a wrong list is an error at its place.
#[test]
fn starts_are_tried_and_the_kept_one_is_recorded() {
    let base = std::fs::read_to_string(common::root().join("models/cstr_periodic.nmpc")).unwrap();
    let problem = with_scenario(
        "models/cstr_periodic.nmpc",
        "scenario both extends tracking_colloc \"two starts\" { starts = [shifted, linear] }",
        "both",
    );
    let run = problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap();
    assert!(run
        .records
        .iter()
        .all(|r| r.start == "shifted" || r.start == "linear"));
    let econ = run.summary().economic_cost_sum.unwrap();
    assert!((econ - (-14.0177)).abs() < 5e-5, "{econ}");
    for (list, says) in [
        ("[economic, shifted]", "`shifted` first"),
        ("shifted", "a list of"),
        ("[shifted, shifted]", "a list of"),
        ("[shifted, fast]", "a list of"),
    ] {
        let text = format!("{base}\nscenario bad extends tracking {{ starts = {list} }}\n");
        let c = common::compile_at("models/cstr_periodic_bad.nmpc", text, &Default::default());
        assert!(c.model.is_none(), "{list}");
        let shown = common::rendered(&c);
        assert!(shown.contains(says), "{list}: {shown}");
    }
}

/// Lemma 36: with δ = 1 and an endpoint, the previous plan shifted one step
/// and padded with the setpoint meets the stabilizing row with equality in
/// the nominal case (the plant is the controller's own collocation), so the
/// stabilized NLP is feasible without its slack; and the loop's Δ_1 is
/// V_0 - δ L_tr(x_0, u_0).
#[test]
fn the_shifted_plan_meets_the_stabilizing_row_with_equality_at_delta_1() {
    let problem = with_scenario(
        "models/cstr_periodic.nmpc",
        "scenario lemma extends esc \"delta = 1\" { stabilizing = sc(tracking, delta = 1)\n starts = [shifted]\n steps = 2 }",
        "lemma",
    );
    let settings = LoopSettings::default();
    let run = problem.closed_loop(&settings, &mut |_| {}).unwrap();
    let (r0, r1) = (&run.records[0], &run.records[1]);
    let (s0, s1) = (r0.stabilizing.unwrap(), r1.stabilizing.unwrap());
    assert_eq!(s0.bound, None, "left out at k = 0");
    let delta_1 = s0.value - s0.stage_cost;
    assert_eq!(s1.bound, Some(delta_1));
    // The record's parts: L_ec − L_ss from its two terms, ξ^S among the slacks.
    for r in &run.records {
        let (l, l_ss) = (r.economic_stage.unwrap(), r.economic_setpoint.unwrap());
        assert_eq!(r.economic_cost, Some(l - l_ss));
        assert_eq!(l_ss, -6.0, "L_ss of the periodic CSTR's steady state");
        assert_eq!(r.slacks.stabilizing, r.stabilizing.unwrap().slack);
    }
    // The first NLP again, on its own: the loop's step 0.
    let mut nlp = problem.nlp().unwrap();
    let first = nmpcc::solve::solve(&mut nlp, &settings.solver, None);
    assert_eq!(first.status, Status::Optimal);
    let v0 = nlp.stabilizing_value(&first.x).unwrap();
    assert!((v0 - s0.value).abs() <= 1e-9 * v0, "{v0} vs {}", s0.value);
    let (states, _) = nlp.trajectory(&first.x);
    let drift: f64 = states[1]
        .1
        .iter()
        .zip(&r1.x)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        drift <= 1e-7,
        "the plant follows the plan's first element: {drift}"
    );
    let shifted = nlp.shifted_to_setpoint(&first.x, &r1.x);
    let v_shifted = nlp.stabilizing_value(&shifted).unwrap();
    assert!(
        (v_shifted - delta_1).abs() <= 1e-6 * delta_1.abs().max(1.0),
        "V of the shifted plan {v_shifted} against Δ_1 = {delta_1}"
    );
    assert!(
        s1.slack <= 1e-6,
        "feasible without the slack: ξ^S = {}",
        s1.slack
    );
    // A setpoint change at k = 1 (to the same setpoint): by default the row
    // is left out once; `on_change = recompute` takes V of the shifted plan,
    // which at δ = 1 is the Δ_1 of the run without a change.
    for (on_change, want) in [("drop", None), ("recompute", Some(delta_1))] {
        let extra = format!(
            "scenario change extends esc \"\" {{ stabilizing = sc(tracking, delta = 1, on_change = {on_change})\n starts = [shifted]\n steps = 2\n setpoint at 1 = {{cA = 0.5, cB = 0.5, q = 12}} }}"
        );
        let problem = with_scenario("models/cstr_periodic.nmpc", &extra, "change");
        let run = problem.closed_loop(&settings, &mut |_| {}).unwrap();
        let got = run.records[1].stabilizing.unwrap().bound;
        match (got, want) {
            (None, None) => {}
            (Some(g), Some(w)) => {
                assert!((g - w).abs() <= 1e-6 * w.abs(), "{on_change}: {g} vs {w}")
            }
            _ => panic!("{on_change}: Δ_1 = {got:?}, expected {want:?}"),
        }
    }
}

/// `sc(..., slack = hard)` (5.4f as written): the row has no slack, so the
/// NLP has one variable fewer, and in Lemma 36's nominal loop (δ = 1), where
/// the shifted plan meets the row, every step solves with the row holding
/// without one (V_k ≤ Δ_k); a bad `slack` value names its place. (The moves
/// are not compared with the soft row's: the economic NLP is nonconvex and
/// the two NLPs' iterates, one variable apart, may end at different local
/// optima.)
#[test]
fn a_hard_stabilizing_row_has_no_slack_and_holds_in_the_nominal_loop() {
    let settings = LoopSettings::default();
    let nlp_size = |slack: &str| {
        let extra = format!(
            "scenario lemma extends esc \"delta = 1\" {{ stabilizing = sc(tracking, delta = 1{slack})\n starts = [shifted]\n steps = 4 }}"
        );
        let problem = with_scenario("models/cstr_periodic.nmpc", &extra, "lemma");
        (nmpcc::solve::Problem::n(&problem.nlp().unwrap()), problem)
    };
    let (n_soft, _) = nlp_size("");
    let (n_hard, hard) = nlp_size(", slack = hard");
    assert_eq!(n_hard + 1, n_soft, "no ξ^S");
    let run = hard.closed_loop(&settings, &mut |_| {}).unwrap();
    let mut in_force = 0;
    for r in &run.records {
        assert!(
            r.status.is_success() && !r.fallback,
            "step {}: {:?}",
            r.step,
            r.status
        );
        let st = r.stabilizing.unwrap();
        assert_eq!((st.slack, r.slacks.stabilizing), (0.0, 0.0));
        if let Some(bound) = st.bound {
            in_force += 1;
            assert!(
                st.value <= bound + 1e-6 * bound.abs().max(1.0),
                "step {}: V = {} above Δ = {bound}",
                r.step,
                st.value
            );
        }
    }
    assert_eq!(in_force, 3, "the row is in force after k = 0");
    let base = std::fs::read_to_string(common::root().join("models/cstr_periodic.nmpc")).unwrap();
    let text = format!(
        "{base}\nscenario bad extends esc {{ stabilizing = sc(tracking, delta = 0.5, slack = firm) }}\n"
    );
    let c = common::compile_at("models/cstr_periodic_bad.nmpc", text, &Default::default());
    assert!(c.model.is_none());
    let shown = common::rendered(&c);
    assert!(shown.contains("`slack = penalized`"), "{shown}");
    assert!(shown.contains("cstr_periodic_bad.nmpc:"), "{shown}");
}

/// Starts solved on separate threads give the sequential run's steps: the
/// same kept start, the same controls and the same iteration counts.
#[test]
fn parallel_starts_give_the_sequential_result() {
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let problem = ScenarioProblem::prepare(&compiled, "esc", &Prepare::default()).unwrap();
    let run = |parallel_starts| {
        let settings = LoopSettings {
            steps: Some(3),
            parallel_starts,
            ..Default::default()
        };
        problem.closed_loop(&settings, &mut |_| {}).unwrap()
    };
    let (parallel, sequential) = (run(true), run(false));
    for (p, s) in parallel.records.iter().zip(&sequential.records) {
        assert_eq!(
            (p.start, p.iterations, &p.u),
            (s.start, s.iterations, &s.u),
            "step {}",
            p.step
        );
    }
    assert_eq!(parallel.records.len(), 3);
}

/// eNMPC-sc with QIH terminal conditions (5.37) in the closed loop: a
/// "economic" cost u (so the stabilizing row does the stabilizing), ψ(z_N)
/// in the row and in V_k (5.36), the terminal region built from the
/// stabilizing cost (the objective has no curvature); every step's V_k is
/// within its Δ_k plus the slack, V falls, and the state approaches the
/// setpoint.
#[test]
fn enmpc_sc_with_a_terminal_region_converges() {
    let problem = with_scenario(
        "models/chen_allgower.nmpc",
        "cost economic = u\nscenario sc_qih extends qih \"\" { objective = economic\n stabilizing = sc(tracking, delta = 0.5)\n steps = 15\n terminal = qih(rho_x = 1.1, rho_u = 1, samples = 200, sample_radius = 0.5) }",
        "sc_qih",
    );
    assert!(problem.spec.stabilizing.unwrap().terminal_cost);
    let run = problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap();
    for r in &run.records {
        let s = r.stabilizing.unwrap();
        assert!(!r.fallback, "step {}: {:?}", r.step, r.status);
        if let Some(bound) = s.bound {
            assert!(
                s.value <= bound + s.slack + 1e-6,
                "step {}: V {} > Δ {bound}",
                r.step,
                s.value
            );
        }
    }
    let values: Vec<f64> = run
        .records
        .iter()
        .map(|r| r.stabilizing.unwrap().value)
        .collect();
    assert!(values[14] < 0.1 * values[0], "V falls: {values:?}");
    let d: Vec<f64> = run.records.iter().map(|r| r.distance).collect();
    assert!(d[14] < 0.1 * d[0], "{d:?}");
    // V_k <= Δ_k = V_{k-1} - δ l_{k-1}: V falls at every step with the row.
    assert!(
        values.windows(2).skip(1).all(|w| w[1] <= w[0] + 1e-9),
        "{values:?}"
    );
}

/// Plant–model mismatch: `plant_params` compiles the plant again with
/// other parameter values. Off rate constants change the run; the model's
/// own values give the nominal run, step for step.
#[test]
fn a_mismatched_plant_differs_and_an_agreeing_one_does_not() {
    let rel = "models/external/dompc_cstr.nmpc";
    let text = std::fs::read_to_string(common::root().join(rel)).unwrap()
        + "scenario off extends dompc \"\" { plant_params = {alpha = 1.05, beta = 1.1}  steps = 15 }\n\
           scenario agree extends dompc \"\" { plant_params = {alpha = 1, beta = 1}  steps = 15 }\n\
           scenario nominal15 extends dompc \"\" { steps = 15 }\n";
    let compiled = common::compiled_at(rel, text);
    let run = |name: &str| run_default(&compiled, name);
    let (nominal, off, agree) = (run("nominal15"), run("off"), run("agree"));
    for (a, b) in nominal.records.iter().zip(&agree.records) {
        assert_eq!((&a.x, &a.u), (&b.x, &b.u), "step {}", a.step);
    }
    // The first move is the same (the controller is the nominal model's);
    // the plant's faster rates take C_b elsewhere from the first step on.
    assert_eq!(nominal.records[0].u, off.records[0].u);
    let c_b = |r: &LoopRun| r.records[5].x[1];
    assert!((c_b(&nominal) - c_b(&off)).abs() > 1e-3);
}

/// `on_disturbance = recompute`: after a disturbance step the `steady()`
/// setpoint is computed again at the new disturbance, so the state returns
/// to its target; kept (the default), the old setpoint's control leaves
/// an offset.
#[test]
fn a_recomputed_setpoint_removes_the_offset_of_a_disturbance() {
    let text = "model d \"x' = -x + u + w\"
state x in [-10, 10] init 1
control u in [-5, 5] init 1
disturbance w init 0
der(x) = -x + u + w
cost target = (x - 1)^2
cost track = (x - ss(x))^2 + (u - ss(u))^2
setpoint = steady(target)
scenario keep \"\" {
  horizon = 10
  step = 0.5
  collocation = 2
  objective = track
  terminal = none
  steps = 30
  disturbance at 5 = {w = 0.5}
}
scenario recompute extends keep \"\" { on_disturbance = recompute }
";
    let compiled = common::compiled_at("d.nmpc", text.into());
    let run = |name: &str| run_default(&compiled, name);
    let (keep, recompute) = (run("keep"), run("recompute"));
    let last = |r: &LoopRun| r.records.last().unwrap().clone();
    // Kept: u_ss = 1 against w = 0.5 settles at x = 1.25 (the minimizer
    // of (x − 1)² + (u − 1)² on x = u + 0.5).
    assert!(
        (last(&keep).x[0] - 1.25).abs() < 1e-3,
        "{:?}",
        last(&keep).x
    );
    // Recomputed: u_ss = 0.5, and x returns to 1.
    let r = last(&recompute);
    assert!((r.x[0] - 1.0).abs() < 1e-4, "{:?}", r.x);
    assert!((r.setpoint_u[0] - 0.5).abs() < 1e-6);
    assert_eq!(keep.records[4].u, recompute.records[4].u, "before the step");
}

/// A disturbance given in time (`profile`): the controller's NLP reads it
/// at its collocation points' times from the measurement's, the plant at
/// its own. With x' = d and d(t) = t (a ramp, then constant), x(t) = t²/2
/// exactly (Radau is exact on it): in the NLP's prediction from t = 0 and
/// from t = 2, and in the plant's trajectory.
#[test]
fn a_disturbance_in_time_is_read_at_the_right_times() {
    let dir = std::env::temp_dir().join(format!("nmpcc_profile_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("ramp.csv"), "time,d\n0,0\n10,10\n").unwrap();
    let text = "model ramp \"x' = d + u\"
state x in [-100, 100] init 0
control u in [-1, 1] init 0
disturbance d init 0
der(x) = d + u
cost c = u^2
scenario inline \"\" {
  horizon = 3
  step = 1
  collocation = 2
  objective = c
  terminal = none
  steps = 5
  profile = {d = [[0, 0], [10, 10]]}
}
scenario file extends inline \"\" { profile = {d = \"ramp.csv\"} }
";
    let path = dir.join("ramp.nmpc");
    std::fs::write(&path, text).unwrap();
    let compiled = common::compiled_at(path.to_str().unwrap(), text.into());
    for name in ["inline", "file"] {
        let problem = ScenarioProblem::prepare(&compiled, name, &Prepare::default()).unwrap();
        let mut nlp = problem.nlp().unwrap();
        for t0 in [0.0, 2.0] {
            nlp.set_time(t0);
            nlp.set_initial_state(&[t0 * t0 / 2.0]);
            let sol = nmpcc::solve::solve(&mut nlp, &Default::default(), None);
            assert!(sol.status.is_success());
            let (states, _) = nlp.trajectory(&sol.x);
            for (t, x) in &states {
                let at = t0 + t;
                assert!(
                    (x[0] - at * at / 2.0).abs() < 1e-8,
                    "{name}: x({at}) = {}",
                    x[0]
                );
            }
        }
        let run = problem
            .closed_loop(&LoopSettings::default(), &mut |_| {})
            .unwrap();
        for r in &run.records {
            assert!(
                (r.x[0] - r.time * r.time / 2.0).abs() < 1e-8,
                "{name}: step {}",
                r.step
            );
            assert!(
                (r.d[0] - r.time).abs() < 1e-12,
                "the record's d at step {}",
                r.step
            );
        }
        assert!((run.final_state[0] - 12.5).abs() < 1e-8);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `plant_model`: another file as the plant. The tutorial's CSTR with its
/// heat transfer edited in a copy gives the run that `plant_params` gives.
#[test]
fn another_model_file_as_the_plant() {
    let dir = std::env::temp_dir().join(format!("nmpcc_plant_model_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(common::root().join("docs/tutorial/cstr.nmpc")).unwrap();
    let plant = text.replace("param UA = 5e4", "param UA = 4.75e4");
    assert_ne!(plant, text);
    std::fs::write(dir.join("plant.nmpc"), plant).unwrap();
    let model = format!(
        "{text}\nscenario other_file extends track \"\" {{ plant_model = \"plant.nmpc\"  steps = 8 }}\n\
         scenario by_params extends fouled \"\" {{ steps = 8 }}\n"
    );
    let path = dir.join("cstr.nmpc");
    std::fs::write(&path, &model).unwrap();
    let compiled = common::compiled_at(path.to_str().unwrap(), model);
    let run = |name: &str| run_default(&compiled, name);
    let (a, b) = (run("other_file"), run("by_params"));
    for (p, q) in a.records.iter().zip(&b.records) {
        assert_eq!((&p.x, &p.u), (&q.x, &q.u), "step {}", p.step);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// do-mpc's CSTR, scenario `dompc`, for `steps` steps with the loop's
/// solver options changed by `set`.
fn dompc(steps: usize, set: impl Fn(&mut nmpcc::solve::Options)) -> LoopRun {
    let mut settings = LoopSettings {
        steps: Some(steps),
        ..Default::default()
    };
    set(&mut settings.solver);
    simulate("models/external/dompc_cstr.nmpc", "dompc", &settings)
}

/// With `warm_start_mu_previous` (the loop's default) a warm step begins at
/// the barrier parameter the step before ended at (at most
/// `warm_start_mu_init`), not at `warm_start_mu_init` itself. On do-mpc's
/// CSTR, whose objective is about 1e-5, the barrier solutions at μ = 1e-6
/// and at the final 1e-9 lie far apart, and beginning at 1e-6 costs most of
/// a warm step's iterations.
#[test]
fn a_warm_step_begins_at_the_barrier_parameter_the_step_before_ended_at() {
    let run = |previous: bool| dompc(6, |o| o.warm_start_mu_previous = previous);
    let (fixed, previous) = (run(false), run(true));
    let ceiling = settings_ceiling();
    for w in previous.records.windows(2) {
        let ended = w[0].log.last().expect("a logged solve").lg_mu;
        let began = w[1].log[0].lg_mu;
        assert!(
            (began - ended.min(ceiling)).abs() < 1e-12,
            "step {}: began at lg mu {began}, the step before ended at {ended}",
            w[1].step
        );
    }
    for r in &fixed.records[1..] {
        assert!((r.log[0].lg_mu - ceiling).abs() < 1e-12, "step {}", r.step);
    }
    let warm_mean = |r: &LoopRun| {
        let warm = &r.records[1..];
        warm.iter().map(|s| s.iterations).sum::<usize>() as f64 / warm.len() as f64
    };
    assert!(
        2.0 * warm_mean(&previous) < warm_mean(&fixed),
        "{} against {}",
        warm_mean(&previous),
        warm_mean(&fixed)
    );
    // The same controller, up to the solver's tolerance: the objective is
    // flat in Q_dot near its bound 0 (both runs' Q_dot end a few kJ/h apart
    // of its range of 8500), and the runs' costs agree.
    let cost = |r: &LoopRun| r.records.iter().map(|s| s.tracking_cost).sum::<f64>();
    let (a, b) = (cost(&fixed), cost(&previous));
    assert!((a - b).abs() <= 1e-3 * a.abs(), "{a} against {b}");
}

/// log10 of the loop's `warm_start_mu_init`.
fn settings_ceiling() -> f64 {
    LoopSettings::default().solver.warm_start_mu_init.log10()
}

/// A first warm try that runs past `warm_start_max_iter` hands the step to
/// the cautious second try from the same shifted plan (μ and push 1e-3);
/// the next step then begins cautious, until a cautious step takes no more
/// than the budget's floor (30). The loop's moves stay those of the
/// unbudgeted run. do-mpc's CSTR (a model written elsewhere) with a budget
/// of two iterations, which most of its warm steps exceed.
#[test]
fn a_warm_try_past_its_budget_hands_the_step_to_the_cautious_try() {
    let run = |budget: usize| dompc(10, |o| o.warm_start_max_iter = budget);
    let (free, budgeted) = (run(100_000), run(2));
    let at_1e_3 = |line: &nmpcc::solve::IterLog| (line.lg_mu + 3.0).abs() < 1e-9;
    let (mut handed, mut cautious) = (0, 0);
    let mut expect_cautious = false;
    for r in &budgeted.records[1..] {
        assert_eq!(r.status, nmpcc::solve::Status::Optimal, "step {}", r.step);
        let began_cautious = at_1e_3(&r.log[0]);
        assert_eq!(began_cautious, expect_cautious, "step {}", r.step);
        let restarts: Vec<usize> = (1..r.log.len())
            .filter(|&i| r.log[i].iter == 0 && at_1e_3(&r.log[i]))
            .collect();
        expect_cautious = match (began_cautious, &restarts[..]) {
            (true, []) => {
                cautious += 1;
                r.iterations > 30
            }
            (false, []) => {
                assert!(
                    r.iterations <= 2,
                    "step {}: {} iterations",
                    r.step,
                    r.iterations
                );
                false
            }
            // Iterations 0, 1, 2 of the first try, then the second's.
            (false, [3]) => {
                handed += 1;
                true
            }
            _ => panic!("step {}: tries begin at log lines {restarts:?}", r.step),
        };
    }
    assert!(
        handed >= 2 && cautious >= 2,
        "{handed} handed on, {cautious} cautious"
    );
    let cost = |r: &LoopRun| r.records.iter().map(|s| s.tracking_cost).sum::<f64>();
    let (a, b) = (cost(&free), cost(&budgeted));
    assert!((a - b).abs() <= 1e-3 * a.abs(), "{a} against {b}");
}

/// A point read from a CSV file (`point p = "p.csv"`) is the plant's
/// initial state: comments and a header line are skipped, a name may be
/// quoted (as the run CSVs quote `col1.x[1,A]`), and what the file leaves
/// out keeps its `init` value.
#[test]
fn a_point_from_a_file_is_the_initial_state() {
    let dir = std::env::temp_dir().join(format!("nmpcc_point_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("start.csv"),
        "# measured at 06:00\nname,value\nx[1], 0.75\n\"x[2]\",-0.5\n",
    )
    .unwrap();
    let text = "model two \"x' = u - x\"
set I = {1, 2, 3}
state x[i in I] in [-10, 10] init 0.1
control u in [-1, 1] init 0
der(x[i]) = u - x[i]          for i in I
cost c = sum{i in I} x[i]^2 + u^2
point start = \"start.csv\"
scenario s \"\" {
  horizon = 3
  step = 1
  collocation = 2
  objective = c
  terminal = none
  steps = 2
  initial = start
}
";
    let path = dir.join("two.nmpc");
    std::fs::write(&path, text).unwrap();
    let compiled = common::compiled_at(path.to_str().unwrap(), text.into());
    let problem = ScenarioProblem::prepare(&compiled, "s", &Prepare::default()).unwrap();
    let run = problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap();
    assert_eq!(run.records[0].x, vec![0.75, -0.5, 0.1]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same on a model written elsewhere, do-mpc's CSTR
/// (models/external/dompc_cstr.nmpc): a point file with two of its four
/// states starts its `dompc` loop there, the others at their `init`.
#[test]
fn a_point_file_starts_do_mpcs_cstr() {
    let dir = std::env::temp_dir().join(format!("nmpcc_point_dompc_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("start.csv"), "C_a,1.2\nT_R,120.5\n").unwrap();
    let text = std::fs::read_to_string(common::root().join("models/external/dompc_cstr.nmpc"))
        .unwrap()
        + "point start = \"start.csv\"\nscenario from_file extends dompc \"\" { initial = start  steps = 1 }\n";
    let path = dir.join("dompc_cstr.nmpc");
    std::fs::write(&path, &text).unwrap();
    let compiled = common::compiled_at(path.to_str().unwrap(), text);
    let problem = ScenarioProblem::prepare(&compiled, "from_file", &Prepare::default()).unwrap();
    let run = problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap();
    assert_eq!(run.records[0].x, vec![1.2, 0.5, 120.5, 130.0]);
    let _ = std::fs::remove_dir_all(&dir);
}
