//! Move suppression and rate limits, `delta(u)`: the NLP's objective against
//! a hand computation, its derivatives against finite differences, the
//! applied control as a parameter that the closed loop updates, and
//! do-mpc's CSTR with its input-change penalty.

use crate::common;
use crate::transcribe::check_model;

use nmpcc::control::closed_loop::LoopSettings;
use nmpcc::model::ControlHold;
use nmpcc::pipeline::{CompiledModel, Prepare, ScenarioProblem};
use nmpcc::solve::{self, Problem};

/// x' = u − x with a move penalty; three elements of one Radau point, so
/// that the NLP's variables are x@0, x@1..3 (element ends), u@0..2 and the
/// applied control.
const SCALAR: &str = r#"model moves "x' = u - x, with a move penalty"
state x in [-10, 10] init 0
control u in [-5, 5] init 0.5
der(x) = u - x
cost track = (x - 1)^2
cost moves = 3*delta(u)^2
constraint rate: -0.4 <= delta(u) <= 0.4
scenario s "moves penalized and limited" {
  horizon = 3
  step = 0.5
  collocation = 1
  objective = track + moves
  terminal = none
  stage_cost = element_start
  steps = 6
}
"#;

fn scalar() -> CompiledModel {
    common::compiled_at("moves.nmpc", SCALAR.to_string())
}

fn index_of(nlp: &impl Problem, name: &str) -> usize {
    (0..nlp.n())
        .find(|&j| nlp.variable_name(j) == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// Σ_{e<3} (x_e − 1)² + 3 (u_e − u_{e−1})², u_{−1} the applied control:
/// the NLP's objective at a point, written out.
#[test]
fn the_move_penalty_is_the_sum_written_out() {
    let compiled = scalar();
    let problem = ScenarioProblem::prepare(&compiled, "s", &Prepare::default()).unwrap();
    let mut nlp = problem.nlp().unwrap();
    let mut w = nlp.initial_point();
    let x = ["x@0", "x@1", "x@2"].map(|n| index_of(&nlp, n));
    let u = ["u@0", "u@1", "u@2"].map(|n| index_of(&nlp, n));
    let applied = index_of(&nlp, "applied u");
    for (k, (&i, &j)) in x.iter().zip(&u).enumerate() {
        w[i] = 0.3 * k as f64 - 0.2;
        w[j] = [1.5, -0.7, 2.25][k];
    }
    let by_hand = |w: &[f64], before: f64| -> f64 {
        let mut prev = before;
        let mut f = 0.0;
        for e in 0..3 {
            f += (w[x[e]] - 1.0).powi(2) + 3.0 * (w[u[e]] - prev).powi(2);
            prev = w[u[e]];
        }
        f
    };
    w[applied] = 0.5;
    assert!((nlp.objective(&w) - by_hand(&w, 0.5)).abs() < 1e-12);
    // The applied control is a parameter: its row holds it, and a new one
    // moves the first element's penalty only.
    w[applied] = -1.25;
    assert!((nlp.objective(&w) - by_hand(&w, -1.25)).abs() < 1e-12);
    nlp.set_previous_control(&[-1.25]);
    let (_, _, gl, gu) = nlp.bounds();
    let row = (0..nlp.m())
        .find(|&i| nlp.constraint_name(i) == "applied u")
        .expect("the applied control's row");
    assert_eq!((gl[row], gu[row]), (-1.25, -1.25));
    // The rate rows: u_e − u_{e−1} at the element's point.
    let mut g = vec![0.0; nlp.m()];
    nlp.constraints(&w, &mut g);
    let rates: Vec<f64> = (0..nlp.m())
        .filter(|&i| nlp.constraint_name(i).starts_with("rate"))
        .map(|i| g[i])
        .collect();
    assert_eq!(rates.len(), 3);
    for (e, r) in rates.iter().enumerate() {
        let before = if e == 0 { w[applied] } else { w[u[e - 1]] };
        assert!((r - (w[u[e]] - before)).abs() < 1e-12, "element {e}: {r}");
    }
}

/// Solved, the rate limit holds against the applied control, which the
/// NLP's solution keeps at its value.
#[test]
fn the_first_move_is_limited_against_the_applied_control() {
    let compiled = scalar();
    let problem = ScenarioProblem::prepare(&compiled, "s", &Prepare::default()).unwrap();
    let mut nlp = problem.nlp().unwrap();
    nlp.set_previous_control(&[-2.0]);
    let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
    assert!(sol.status.is_success(), "{:?}", sol.status);
    let (_, plan) = nlp.trajectory(&sol.x);
    assert!((sol.x[index_of(&nlp, "applied u")] + 2.0).abs() < 1e-9);
    // The state wants u near 1: from −2 the first move is at its limit
    // 0.4, and no later one exceeds it.
    assert!(
        (plan[0][0] - (-1.6)).abs() < 1e-6,
        "first move {:?}",
        plan[0]
    );
    for e in 1..plan.len() {
        let step = plan[e][0] - plan[e - 1][0];
        assert!(step.abs() <= 0.4 + 1e-7, "move {e}: {step}");
    }
}

/// Derivatives of the NLP with moves (the previous controls' columns map to
/// the element before and to the applied control), held and per point.
#[test]
fn derivatives_with_moves_match_finite_differences() {
    let model = scalar().model().clone();
    check_model("moves.nmpc", &model, "s", 3, ControlHold::Element);
    let rel = "models/external/dompc_cstr.nmpc";
    let text = std::fs::read_to_string(common::root().join(rel)).unwrap()
        + "constraint rate_F: -1 <= delta(F) <= 1\n";
    let c = common::compile_at(rel, text, &Default::default());
    let model = c.model.clone().expect("compiles");
    check_model(rel, &model, "dompc", 2, ControlHold::Element);
    check_model(rel, &model, "dompc", 2, ControlHold::Points);
}

/// In the closed loop each NLP moves from the control applied at the last
/// step: step k's move re-solved from its state with u_{k−1} applied is the
/// recorded move, and with the initial control instead it is not.
#[test]
fn the_closed_loop_moves_from_the_last_applied_control() {
    let compiled = scalar();
    let problem = ScenarioProblem::prepare(&compiled, "s", &Prepare::default()).unwrap();
    let run = problem
        .closed_loop(&LoopSettings::default(), &mut |_| {})
        .unwrap();
    let r = &run.records;
    let u: Vec<f64> = r.iter().map(|s| s.u[0]).collect();
    // From 0.5 towards the u = 1 the state wants, at most 0.4 per step.
    for k in 1..u.len() {
        assert!((u[k] - u[k - 1]).abs() <= 0.4 + 1e-7, "step {k}: {u:?}");
    }
    let k = 1;
    let resolve = |before: f64| {
        let mut nlp = problem.nlp().unwrap();
        nlp.set_initial_state(&r[k].x);
        nlp.set_previous_control(&[before]);
        let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
        assert!(sol.status.is_success());
        nlp.trajectory(&sol.x).1[0][0]
    };
    assert!((resolve(u[k - 1]) - u[k]).abs() < 1e-6);
    assert!((resolve(0.5) - u[k]).abs() > 1e-3);
    // The recorded stage cost counts the move: (x_k − 1)² + 3 (u_k − u_{k−1})².
    let expected = (r[k].x[0] - 1.0).powi(2) + 3.0 * (u[k] - u[k - 1]).powi(2);
    assert!((r[k].tracking_cost - expected).abs() < 1e-12);
}

/// A model with `delta()` prints it back (compile --emit dae) and reads
/// back to the same model.
#[test]
fn delta_prints_as_written() {
    let compiled = scalar();
    let text = compiled.model().to_string();
    assert!(text.contains("3*delta(u)^2"), "{text}");
    assert!(text.contains("-0.4 <= delta(u) <= 0.4"), "{text}");
    let again = common::compile_at("again.nmpc", text.clone(), &Default::default());
    let model = again.model.expect("reads back");
    assert_eq!(model.to_string(), text);
}

/// `constraints_at = ends` holds a rate limit once per element instead of
/// at each of its K collocation points (the same row K times for a held
/// control): the same optimum with K times fewer rows; `soft_at = points`
/// puts soft bounds at every point.
#[test]
fn rows_at_ends_or_points() {
    let rel = "models/external/dompc_cstr.nmpc";
    let text = std::fs::read_to_string(common::root().join(rel)).unwrap()
        + "constraint rate_F: -1 <= delta(F) <= 1\n\
           scenario rated extends dompc \"\" { previous = {F = 18.83, Q_dot = -4495.7} }\n\
           scenario once extends rated \"\" { constraints_at = ends }\n\
           scenario everywhere extends rated \"\" { soft_at = points }\n";
    let compiled = common::compiled_at(rel, text);
    let solved = |name: &str| {
        let problem = ScenarioProblem::prepare(&compiled, name, &Prepare::default()).unwrap();
        let mut nlp = problem.nlp().unwrap();
        let count = |prefix: &str| {
            (0..nlp.m())
                .filter(|&i| nlp.constraint_name(i).starts_with(prefix))
                .count()
        };
        let counts = (count("rate_F"), count("soft upper T_R"));
        let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
        assert!(sol.status.is_success(), "{name}: {:?}", sol.status);
        (counts, sol.objective, nlp.trajectory(&sol.x).1)
    };
    let (points, f_points, plan_points) = solved("rated");
    let (ends, f_ends, plan_ends) = solved("once");
    let (everywhere, _, _) = solved("everywhere");
    // N = 20 elements of K = 2 points; the soft bound of T_R at the 20 ends.
    assert_eq!(points, (40, 20));
    assert_eq!(ends, (20, 20));
    assert_eq!(everywhere, (40, 40));
    assert!(
        (f_points - f_ends).abs() <= 1e-6 * f_points.abs().max(1.0),
        "{f_points} against {f_ends}"
    );
    assert!((plan_points[0][0] - plan_ends[0][0]).abs() < 1e-6);
}
