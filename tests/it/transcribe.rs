//! The collocated NLP: its gradient, Jacobian and Hessian (scattered from the
//! per-point kernels) against finite differences of its own values.

use crate::common;

use nmpcc::expr::kernel::build;
use nmpcc::lang::Options;
use nmpcc::model::{ControlHold, CostSampling, Model, QihSettings, SigmaRule, VarKind};
use nmpcc::solve::{Problem, Status};
use nmpcc::transcribe::{
    controller_model, scenario::ocp_spec, CollocatedNlp, ModelCode, OcpSpec, TerminalCondition,
    TerminalSpec,
};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// sigma * grad f + J' lambda at `x`.
fn lagrangian_gradient(nlp: &mut CollocatedNlp, x: &[f64], sigma: f64, lambda: &[f64]) -> Vec<f64> {
    let mut g = vec![0.0; nlp.n()];
    nlp.gradient(x, &mut g);
    let js = nlp.jacobian_structure();
    let mut jv = vec![0.0; js.len()];
    nlp.jacobian(x, &mut jv);
    let mut out: Vec<f64> = g.iter().map(|v| sigma * v).collect();
    for (k, &(i, c)) in js.iter().enumerate() {
        out[c] += lambda[i] * jv[k];
    }
    out
}

fn check(rel: &str, scenario: &str, horizon: usize, controls: ControlHold) {
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .unwrap();
    check_model(rel, &model, scenario, horizon, controls);
}

/// The NLP's gradient, Jacobian and Hessian of a model's scenario against
/// central differences, variable by variable (`rel` names it in messages).
pub(crate) fn check_model(
    rel: &str,
    model: &Model,
    scenario: &str,
    horizon: usize,
    controls: ControlHold,
) {
    let code = common::code(model);
    let sc = model.scenario_by_name(scenario).unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    spec.horizon = horizon;
    spec.controls = controls;
    if controls == ControlHold::Points {
        spec.sampling = CostSampling::Quadrature;
    }
    // A small penalty keeps the objective's magnitude, and the rounding error of
    // its finite differences, small.
    spec.penalty = 1.0;
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let (n, m) = (nlp.n(), nlp.m());
    let mut rng = StdRng::seed_from_u64(3);
    let x0 = nlp.initial_point();
    let x: Vec<f64> = x0
        .iter()
        .map(|v| v * (1.0 + rng.gen_range(-0.05..0.05)) + rng.gen_range(-0.01..0.01))
        .collect();
    let lambda: Vec<f64> = (0..m).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let sigma = 0.7;
    let js = nlp.jacobian_structure();
    let hs = nlp.hessian_structure();
    let mut jv = vec![0.0; js.len()];
    nlp.jacobian(&x, &mut jv);
    let mut g = vec![0.0; n];
    nlp.gradient(&x, &mut g);
    let mut hv = vec![0.0; hs.len()];
    nlp.hessian(&x, sigma, &lambda, &mut hv);
    assert!(hs.iter().all(|(r, c)| r >= c));
    // Dense versions.
    let mut jd = vec![vec![0.0; n]; m];
    for (k, &(i, j)) in js.iter().enumerate() {
        jd[i][j] += jv[k];
    }
    let mut hd = vec![vec![0.0; n]; n];
    for (k, &(r, c)) in hs.iter().enumerate() {
        hd[r][c] += hv[k];
        if r != c {
            hd[c][r] += hv[k];
        }
    }
    let tol = |a: f64, b: f64| (a - b).abs() <= 1e-5 * 1f64.max(a.abs()).max(b.abs());
    for j in 0..n {
        let h = 1e-6 * 1f64.max(x[j].abs());
        let mut xp = x.clone();
        let mut xm = x.clone();
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (nlp.objective(&xp), nlp.objective(&xm));
        assert!(
            tol(g[j], (fp - fm) / (2.0 * h)),
            "{rel}: gradient {}: {} vs {}",
            nlp.variable_name(j),
            g[j],
            (fp - fm) / (2.0 * h)
        );
        let (mut cp, mut cm) = (vec![0.0; m], vec![0.0; m]);
        nlp.constraints(&xp, &mut cp);
        nlp.constraints(&xm, &mut cm);
        for i in 0..m {
            let fd = (cp[i] - cm[i]) / (2.0 * h);
            assert!(
                tol(jd[i][j], fd),
                "{rel}: d {}/d {}: {} vs {fd}",
                nlp.constraint_name(i),
                nlp.variable_name(j),
                jd[i][j]
            );
        }
        // Hessian column j from the gradient of the Lagrangian.
        let (gp, gm) = (
            lagrangian_gradient(&mut nlp, &xp, sigma, &lambda),
            lagrangian_gradient(&mut nlp, &xm, sigma, &lambda),
        );
        for r in 0..n {
            let fd = (gp[r] - gm[r]) / (2.0 * h);
            assert!(
                tol(hd[r][j], fd),
                "{rel}: Hessian ({}, {}): {} vs {fd}",
                nlp.variable_name(r),
                nlp.variable_name(j),
                hd[r][j]
            );
        }
    }
}

#[test]
fn collocated_derivatives_match_finite_differences() {
    check(
        "models/cstr_periodic.nmpc",
        "tracking",
        3,
        ControlHold::Element,
    );
    check(
        "models/cstr_abcd.nmpc",
        "iss_noise",
        2,
        ControlHold::Element,
    );
    check("models/cstr_abcd.nmpc", "iss_noise", 2, ControlHold::Points);
}

/// `analytic[i]` against `(plus[i] - minus[i]) / 2h`, to 1e-5 relative to
/// the largest analytic entry (at least 1).
fn assert_central_difference(
    label: &str,
    analytic: &[f64],
    plus: &[f64],
    minus: &[f64],
    h: f64,
    name: impl Fn(usize) -> String,
) {
    let scale = analytic.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    for i in 0..analytic.len() {
        let fd = (plus[i] - minus[i]) / (2.0 * h);
        assert!(
            (analytic[i] - fd).abs() <= 1e-5 * scale,
            "{label} at {}: {} vs {fd}",
            name(i),
            analytic[i]
        );
    }
}

/// Gradient, Jacobian and Hessian along random directions against central
/// differences: cheap enough for the train's 246 states, where a dense check
/// is not.
fn check_directions(rel: &str, scenario: &str, horizon: usize) {
    check_directions_of(rel, scenario, horizon, |_| {});
}

/// As `check_directions`, with the scenario's OCP changed by `edit` first.
fn check_directions_of(rel: &str, scenario: &str, horizon: usize, edit: fn(&mut OcpSpec)) {
    check_directions_with(rel, scenario, horizon, edit, None);
}

/// As `check_directions_of`, with eNMPC-sc's stabilizing row active at
/// `bound` when given.
fn check_directions_with(
    rel: &str,
    scenario: &str,
    horizon: usize,
    edit: fn(&mut OcpSpec),
    bound: Option<f64>,
) {
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = model.scenario_by_name(scenario).unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    spec.horizon = horizon;
    spec.penalty = 1.0;
    edit(&mut spec);
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    nlp.set_stabilizing_bound(bound);
    let (n, m) = (nlp.n(), nlp.m());
    let mut rng = StdRng::seed_from_u64(5);
    let x: Vec<f64> = nlp
        .initial_point()
        .iter()
        .map(|v| v * (1.0 + rng.gen_range(-0.02..0.02)) + rng.gen_range(-0.005..0.005))
        .collect();
    let lambda: Vec<f64> = (0..m).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let sigma = 0.7;
    let js = nlp.jacobian_structure();
    let hs = nlp.hessian_structure();
    let mut g = vec![0.0; n];
    nlp.gradient(&x, &mut g);
    let mut jv = vec![0.0; js.len()];
    nlp.jacobian(&x, &mut jv);
    let mut hv = vec![0.0; hs.len()];
    nlp.hessian(&x, sigma, &lambda, &mut hv);
    for trial in 0..3 {
        let d: Vec<f64> = (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let h = 1e-6;
        let xp: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + h * b).collect();
        let xm: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a - h * b).collect();
        let gd: f64 = g.iter().zip(&d).map(|(a, b)| a * b).sum();
        let (fp, fm) = (nlp.objective(&xp), nlp.objective(&xm));
        assert_central_difference(&format!("{scenario}: g'd"), &[gd], &[fp], &[fm], h, |_| {
            "f".into()
        });
        let mut jd = vec![0.0; m];
        for (k, &(i, c)) in js.iter().enumerate() {
            jd[i] += jv[k] * d[c];
        }
        let (mut cp, mut cm) = (vec![0.0; m], vec![0.0; m]);
        nlp.constraints(&xp, &mut cp);
        nlp.constraints(&xm, &mut cm);
        let label = format!("{scenario}, direction {trial}: (J d)");
        assert_central_difference(&label, &jd, &cp, &cm, h, |i| nlp.constraint_name(i));
        let mut hd = vec![0.0; n];
        for (k, &(r, c)) in hs.iter().enumerate() {
            hd[r] += hv[k] * d[c];
            if r != c {
                hd[c] += hv[k] * d[r];
            }
        }
        let lp = lagrangian_gradient(&mut nlp, &xp, sigma, &lambda);
        let lm = lagrangian_gradient(&mut nlp, &xm, sigma, &lambda);
        let label = format!("{scenario}, direction {trial}: (H d)");
        assert_central_difference(&label, &hd, &lp, &lm, h, |r| nlp.variable_name(r));
    }
}

#[test]
fn the_trains_collocated_derivatives_match_finite_differences_along_directions() {
    for scenario in ["endpoint_n25_soft", "endpoint_n25", "bench_n5"] {
        check_directions("models/distillation_train.nmpc", scenario, 2);
    }
    // Values at the collocation points, costs by quadrature.
    check_directions_of(
        "models/distillation_train.nmpc",
        "endpoint_n25",
        2,
        |spec| {
            spec.controls = ControlHold::Points;
            spec.sampling = CostSampling::Quadrature;
        },
    );
}

struct OpenLoop {
    sol: nmpcc::solve::Solution,
    sizes: nmpcc::transcribe::NlpSizes,
    states: nmpcc::transcribe::StatePath,
    controls: Vec<Vec<f64>>,
}

fn open_loop(rel: &str, scenario: &str) -> OpenLoop {
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = model.scenario_by_name(scenario).unwrap();
    let spec = ocp_spec(&code, sc).unwrap();
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    let (states, controls) = nlp.trajectory(&sol.x);
    OpenLoop {
        sizes: nlp.sizes(),
        sol,
        states,
        controls,
    }
}

#[test]
fn the_periodic_cstr_tracking_problem_reaches_its_setpoint() {
    let OpenLoop {
        sol,
        sizes,
        states,
        controls,
    } = open_loop("models/cstr_periodic.nmpc", "tracking");
    assert!(sol.status.is_success(), "{:?}: {}", sol.status, sol.message);
    // Endpoint constraint: the last state is the setpoint (0.5, 0.5).
    let last = &states.last().unwrap().1;
    assert!(
        (last[0] - 0.5).abs() < 1e-6 && (last[1] - 0.5).abs() < 1e-6,
        "{last:?}"
    );
    // The first state is the scenario's initial state (0.1, 1).
    assert!((states[0].1[0] - 0.1).abs() < 1e-6 && (states[0].1[1] - 1.0).abs() < 1e-6);
    assert!(controls
        .iter()
        .all(|u| (10.0 - 1e-9..=20.0 + 1e-9).contains(&u[0])));
    assert_eq!(sizes.horizon, 100);
}

#[test]
fn the_abcd_cstr_problem_solves() {
    let OpenLoop { sol, states, .. } = open_loop("models/cstr_abcd.nmpc", "iss_noise");
    assert!(sol.status.is_success(), "{:?}: {}", sol.status, sol.message);
    // From 1.5 C_ss to the economic steady state (Table 3.2) at the endpoint.
    let last = &states.last().unwrap().1;
    for (x, ss) in last.iter().zip([1.665, 0.200, 1.044, 0.349]) {
        assert!((x - ss).abs() < 2e-3, "{last:?}");
    }
}

#[test]
fn scenarios_the_controller_cannot_run_are_refused() {
    let (rel, scenario) = ("tests/data/adaptive_refused.nmpc", "endpoint_only");
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = model.scenario_by_name(scenario).unwrap();
    let err = ocp_spec(&code, sc).unwrap_err();
    assert!(err.message.contains("terminal region"), "{err}");
    assert_eq!(err.span, Some(sc.span), "the error points at the scenario");
}

/// Every scenario of every model: its NLP's sizes with explicit algebraics
/// substituted (the default), and with `--keep-algebraics` where that differs,
/// or why it is refused. QIH terminal terms get a placeholder P and radius (the
/// sizes do not depend on their values).
#[test]
fn nlp_sizes_of_every_scenario() {
    let mut out = String::new();
    for rel in common::files_in("models", "nmpc") {
        let model = common::compile_repo_file(&rel, &Options::default())
            .model
            .unwrap();
        let code = common::code(&model);
        let plant = code.clone();
        let substituted = controller_model(&model, false).is_some();
        let controller = plant.controller(false).unwrap();
        for sc in &model.scenarios {
            let spec = ocp_spec(&code, sc);
            let sizes = |c: ModelCode| match spec.clone() {
                Err(e) => format!("refused: {e}"),
                Ok(spec) => {
                    serde_json::to_string(&CollocatedNlp::shape(&c, spec).unwrap()).unwrap()
                }
            };
            let default = sizes(controller.clone());
            out.push_str(&format!("{rel} {}: {default}\n", sc.name));
            let kept = sizes(plant.clone());
            if substituted && default != kept {
                out.push_str(&format!("{rel} {} --keep-algebraics: {kept}\n", sc.name));
            }
        }
    }
    insta::assert_snapshot!("nlp_sizes", out);
}

#[test]
fn the_shifted_warm_start_moves_every_element_one_step() {
    let model = common::compile_repo_file("models/scalar_lqr.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = &model.scenarios[0];
    let mut spec = ocp_spec(&code, sc).unwrap();
    spec.guess = nmpcc::transcribe::Guess::Linear;
    let nlp = CollocatedNlp::new(&code, spec).unwrap();
    let x: Vec<f64> = (0..nlp.n()).map(|i| i as f64).collect();
    let s = nlp.shifted(&x, &[42.0]);
    assert_eq!(s[0], 42.0);
    // One state and one control: elements are 3 states + 1 control wide.
    assert_eq!(&s[1..5], &x[5..9]);
    let last = nlp.n() - 4;
    assert_eq!(&s[last..], &x[last..]);
    // The linear guess runs from x_0 = 10 to the setpoint 0.
    let g = nlp.initial_point();
    assert_eq!(g[0], 10.0);
    assert!(
        g[nlp.n() - 2].abs() < 1e-12,
        "end of the linear guess: {}",
        g[nlp.n() - 2]
    );
}

/// The time after the last `@` of a variable or row name (`cB@1.155`,
/// `slack cB@3`), if any.
fn time_of(name: &str) -> Option<f64> {
    name.rsplit_once('@').and_then(|(_, t)| t.parse().ok())
}

/// The name without its time.
fn base_of(name: &str) -> &str {
    name.rsplit_once('@').map_or(name, |(b, _)| b)
}

#[test]
fn the_shift_moves_slacks_and_multipliers_with_their_element() {
    // Soft state bounds (slacks per element) and an endpoint (rows of no element).
    let model = common::compile_repo_file("models/cstr_periodic.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = model
        .scenarios
        .iter()
        .find(|s| s.name == "tracking")
        .unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    let ne = 4;
    spec.horizon = ne;
    let nlp = CollocatedNlp::new(&code, spec).unwrap();
    let check = |count: usize, map: Vec<f64>, name: &dyn Fn(usize) -> String| {
        let mut moved = 0;
        for (i, &src) in map.iter().enumerate() {
            let (to, from) = (name(i), name(src as usize));
            if src as usize == i {
                // Kept: no element (x_0, endpoint), or the last one.
                let t = time_of(&to);
                assert!(
                    t.is_none_or(|t| t == 0.0 || t >= (ne - 1) as f64),
                    "{to} is not shifted"
                );
            } else {
                moved += 1;
                assert_eq!(base_of(&to), base_of(&from), "{to} takes {from}");
                let (t, f) = (time_of(&to).unwrap(), time_of(&from).unwrap());
                assert!((f - t - 1.0).abs() < 1e-12, "{to} takes {from}");
            }
        }
        assert!(moved > count / 2, "only {moved} of {count} moved");
    };
    let vars: Vec<f64> = (0..nlp.n()).map(|i| i as f64).collect();
    let rows: Vec<f64> = (0..nlp.m()).map(|i| i as f64).collect();
    assert!((0..nlp.n()).any(|j| nlp.variable_name(j).starts_with("slack lower cB@1")));
    check(nlp.n(), nlp.shifted_vars(&vars), &|j| nlp.variable_name(j));
    check(nlp.m(), nlp.shifted_rows(&rows), &|i| {
        nlp.constraint_name(i)
    });
}

/// The `.nl` file of a collocated NLP, solved by IPOPT (CasADi, through
/// benches/ipopt_nl.py; `.ci/run` installs CasADi), gives nmpcc's optimum.
/// IPOPT's JSON report (benches/ipopt_nl.py) on the `.nl` text `nl`.
fn ipopt_on(nl: &str, tag: &str) -> serde_json::Value {
    let path = std::env::temp_dir().join(format!("nmpcc_{tag}_{}.nl", std::process::id()));
    std::fs::write(&path, nl).unwrap();
    // Bounds exact, as nmpcc keeps its elastic slacks' (see benches/ipopt_nl.py),
    // and a tight tolerance: IPOPT scales its objective by the slacks' penalty,
    // so at its default tol it stops 2e-6 short of the optimum (nmpcc: 2e-8).
    let v = common::ipopt(&path, &["--tol", "1e-12"]);
    let _ = std::fs::remove_file(&path);
    v
}

/// Also with QIH terminal cost and region (chen_allgower, hicks_reactor) and
/// with explicit algebraics substituted (cstr_abcd, as the CLI writes it).
#[test]
fn ipopt_on_the_nl_file_finds_nmpccs_optimum() {
    for (rel, scenario, substitute) in [
        ("models/scalar_lqr.nmpc", "iss_uniform", false),
        ("models/cstr_abcd.nmpc", "iss_noise", false),
        ("models/cstr_abcd.nmpc", "iss_noise", true),
        ("models/chen_allgower.nmpc", "qih", false),
        ("models/hicks_reactor.nmpc", "qih", false),
    ] {
        let model = common::compile_repo_file(rel, &Options::default())
            .model
            .unwrap();
        let code = common::code(&model);
        let sc = model.scenario_by_name(scenario).unwrap();
        let mut spec = ocp_spec(&code, sc).unwrap();
        let region =
            nmpcc::control::terminal::for_scenario(&code, &spec, 1, Some(500), 2, &|| {}).unwrap();
        if let Some(r) = region {
            spec.set_region(r.spec());
        }
        let plant = code.clone();
        let controller = plant.controller(!substitute).unwrap();
        let c = controller.clone();
        assert_eq!(
            c.model.vars_of(VarKind::Substituted).count() > 0,
            substitute
        );
        let mut nlp = CollocatedNlp::new(&c, spec).unwrap();
        let ours = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
        assert!(ours.status.is_success());
        let v = ipopt_on(&nlp.to_nl(), scenario);
        assert_eq!(v["status"], "Solve_Succeeded", "{v}");
        let theirs = v["objective"].as_f64().unwrap();
        assert!(
            (theirs - ours.objective).abs() <= 1e-7 * theirs.abs().max(1.0),
            "{rel} {scenario}: IPOPT {theirs}, nmpcc {}",
            ours.objective
        );
    }
}

/// The steady-state problem's `.nl` file gives IPOPT the same optimum (Table
/// 3.2's economic steady state of the ABCD CSTR).
#[test]
fn ipopt_on_the_steady_state_nl_file_finds_the_same_optimum() {
    let model = common::compile_repo_file("models/cstr_abcd.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let cost = code
        .set
        .kernels
        .iter()
        .position(|k| k.name == "cost economic")
        .map(|i| nmpcc::expr::kernel::KernelId(i as u32));
    let guess: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.0)).collect();
    let mut nlp = nmpcc::transcribe::steady::SteadyNlp::new(&code, cost, &[], &guess).unwrap();
    let ours = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    assert!(ours.status.is_success());
    let v = ipopt_on(&nlp.to_nl(), "steady");
    let theirs = v["objective"].as_f64().unwrap();
    assert!(
        (theirs - ours.objective).abs() <= 1e-7 * theirs.abs().max(1.0),
        "IPOPT {theirs}, nmpcc {}",
        ours.objective
    );
}

/// A model written in a test, compiled as if it were the file `rel`; its
/// diagnostics are the panic message if it does not compile.
fn model_of(rel: &str, text: &str) -> Model {
    let c = common::compile_at(rel, text.to_string(), &Options::default());
    let Some(model) = c.model.clone() else {
        panic!("{}", common::rendered(&c));
    };
    model
}

fn substituted(text: &str) -> nmpcc::model::substitute::Substitution {
    nmpcc::model::substitute::substitute_algebraics(&model_of("models/subst_test.nmpc", text))
}

fn names(s: &nmpcc::model::substitute::Substitution) -> Vec<String> {
    s.substituted
        .iter()
        .map(|(v, _)| s.model.var(*v).name.clone())
        .collect()
}

#[test]
fn a_chain_of_explicit_algebraics_is_inlined_in_dependency_order() {
    // `a` uses `b`, defined after it; both go, and only the ODE is left.
    let s = substituted(
        "model m\nstate x init 1\ncontrol u init 0\nalgebraic a\nalgebraic b\n\
         a = 2*b\nb = x + u\nder(x) = -a + u\n",
    );
    assert_eq!(names(&s), ["a", "b"]);
    assert_eq!(s.model.equations.len(), 1);
    assert_eq!(s.model.count(VarKind::Algebraic), 0);
    let rhs = s.model.expr_to_string(&s.model.equations[0].rhs);
    assert_eq!(rhs, "-(2*(x + u)) + u");
}

#[test]
fn bounded_and_cyclic_algebraics_are_kept() {
    // `c` has bounds (they would come back as inequalities); `a` and `b` define
    // each other, so one of them must stay a variable.
    let s = substituted(
        "model m\nstate x init 1\ncontrol u init 0\nalgebraic c in [0, 10] guess 1\n\
         algebraic a guess 1\nalgebraic b guess 1\n\
         c = x^2\na = b + x\nb = 2*a - u\nder(x) = -c - a\n",
    );
    assert_eq!(names(&s), ["b"]);
    assert_eq!(s.model.equations.len(), 3);
    let kept: Vec<&str> = s
        .model
        .vars_of(VarKind::Algebraic)
        .map(|(_, v)| v.name.as_str())
        .collect();
    assert_eq!(kept, ["c", "a"]);
}

/// The substituted NLP is the same problem: the ABCD CSTR's first NMPC problem
/// has the same optimum with and without its algebraic F_T, and the train's
/// reduced model keeps the kernel order that cost indices rely on.
#[test]
fn substitution_keeps_the_optimum_and_the_kernel_order() {
    let model = common::compile_repo_file("models/cstr_abcd.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let reduced = common::code(&controller_model(&model, false).expect("F_T is explicit"));
    let sc = &model.scenarios[0];
    let spec = ocp_spec(&code, sc).unwrap();
    let mut full = CollocatedNlp::new(&code, spec.clone()).unwrap();
    let mut small = CollocatedNlp::new(&reduced, spec).unwrap();
    assert!(small.n() < full.n());
    let opts = nmpcc::solve::Options::default();
    let a = nmpcc::solve::solve(&mut full, &opts, None);
    let b = nmpcc::solve::solve(&mut small, &opts, None);
    assert!(a.status.is_success() && b.status.is_success());
    let rel = (a.objective - b.objective).abs() / a.objective.abs().max(1.0);
    assert!(rel < 1e-7, "{} vs {}", a.objective, b.objective);

    let train = common::compile_repo_file("models/distillation_train.nmpc", &Options::default())
        .model
        .unwrap();
    let reduced = controller_model(&train, false).expect("the flows are explicit");
    let kernel_names =
        |m: &Model| -> Vec<String> { build(m).kernels.iter().map(|k| k.name.clone()).collect() };
    assert_eq!(kernel_names(&train), kernel_names(&reduced));
    // V and L of both columns: 2 * (40 + 40).
    assert_eq!(reduced.count(VarKind::Substituted), 160, "substituted");
}

/// A double integrator (x1' = u, x2' = x1, tests/data/double_integrator.nmpc)
/// to be moved from rest at 0 to rest
/// at 1 within one element: an endpoint of two states for one held control
/// value is infeasible (x1(h) = u h and x2(h) = u h^2 / 2 cannot both be what
/// they must), while three values, one per collocation point, can do it. The
/// distillation train's endpoint (246 states, 8 controls) needs this at N = 25.
const DOUBLE_INTEGRATOR: &str = "tests/data/double_integrator.nmpc";

fn double_integrator_model() -> Model {
    common::compile_repo_file(DOUBLE_INTEGRATOR, &Options::default())
        .model
        .unwrap()
}

fn double_integrator(scenario: &str) -> (nmpcc::solve::Solution, Vec<f64>, Vec<String>) {
    let model = double_integrator_model();
    let code = common::code(&model);
    let sc = model.scenario_by_name(scenario).unwrap();
    let spec = ocp_spec(&code, sc).unwrap();
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    let (states, _) = nlp.trajectory(&sol.x);
    (sol, states[1].1.clone(), nlp.control_names())
}

#[test]
fn control_values_at_collocation_points_reach_an_endpoint_one_held_value_cannot() {
    let (held, _, names) = double_integrator("held");
    assert_eq!(held.status, Status::LocallyInfeasible, "{}", held.message);
    assert_eq!(names, ["u"]);
    let (points, end, names) = double_integrator("points");
    assert!(
        points.status.is_success(),
        "{:?}: {}",
        points.status,
        points.message
    );
    assert!(
        (end[0] - 0.0).abs() < 1e-8 && (end[1] - 1.0).abs() < 1e-8,
        "{end:?}"
    );
    assert_eq!(names, ["u@p1", "u@p2", "u@p3"]);
}

#[test]
fn control_values_at_points_need_their_costs_integrated() {
    let text = std::fs::read_to_string(common::root().join(DOUBLE_INTEGRATOR))
        .unwrap()
        .replace("  stage_cost = quadrature\n", "");
    let model = common::compile_at(DOUBLE_INTEGRATOR, text, &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let sc = model.scenario_by_name("points").unwrap();
    let spec = ocp_spec(&code, sc).unwrap();
    let err = CollocatedNlp::new(&code, spec).err().unwrap();
    assert!(err.0.contains("stage_cost = quadrature"), "{}", err.0);
}

/// `guess = linear` (thesis 3.5.2): the cold guess runs from the initial
/// state to the setpoint; the default holds the initial state.
#[test]
fn a_scenario_chooses_the_linear_initial_guess() {
    let model = double_integrator_model();
    let code = common::code(&model);
    let end_guess = |scenario: &str| {
        let sc = model.scenario_by_name(scenario).unwrap();
        let spec = ocp_spec(&code, sc).unwrap();
        let nlp = CollocatedNlp::new(&code, spec).unwrap();
        let x = nlp.initial_point();
        let (states, _) = nlp.trajectory(&x);
        states[1].1.clone()
    };
    assert_eq!(end_guess("held"), [0.0, 0.0]);
    assert_eq!(end_guess("linear"), [0.0, 1.0]);
}

/// Soft bounds of states and algebraics: slacks at the element ends t = 1..N
/// in the dynamic NLP (x_0 is fixed), no bounds on the variables themselves;
/// hard bounds in the steady-state problem.
#[test]
fn soft_bounds_are_penalized_at_element_ends_and_held_at_steady_state() {
    let text = r#"model m
state x in [0, 2] soft init 1
algebraic y in [0, 1] soft guess 0.5
algebraic w in [0, 3] soft 0 guess 1
control u in [0, 1] init 0.5
der(x) = u - x
y*(1 + x) = x
w*w = x + 1
constraint cap: x + u <= 4 soft 0
cost c = (x - ss(x))^2 + (u - ss(u))^2
scenario s {
  horizon = 2
  step = 1
  objective = c
  terminal = none
  setpoint = {x = 0.5, u = 0.5}
}
"#;
    let model = model_of("models/soft_test.nmpc", text);
    let code = common::code(&model);
    let sc = &model.scenarios[0];
    let spec = ocp_spec(&code, sc).unwrap();
    let nlp = CollocatedNlp::new(&code, spec).unwrap();
    let (xl, xu, _, _) = nlp.bounds();
    let named = |prefix: &str| -> Vec<usize> {
        (0..nlp.n())
            .filter(|&j| nlp.variable_name(j).starts_with(prefix))
            .collect()
    };
    let ys = named("y@");
    assert!(!ys.is_empty());
    for j in ys {
        assert!(
            xl[j] == f64::NEG_INFINITY && xu[j] == f64::INFINITY,
            "{}",
            nlp.variable_name(j)
        );
    }
    assert!(named("x@").iter().all(|&j| xl[j] == f64::NEG_INFINITY));
    // Two slacks per variable and element, at t = 1 and t = 2.
    let mut slacks: Vec<String> = named("slack ")
        .into_iter()
        .map(|j| nlp.variable_name(j))
        .collect();
    slacks.sort();
    let expected = [
        "lower x@1",
        "lower x@2",
        "lower y@1",
        "lower y@2",
        "upper x@1",
    ];
    let expected: Vec<String> = expected
        .iter()
        .chain(&["upper x@2", "upper y@1", "upper y@2"])
        .map(|s| format!("slack {s}"))
        .collect();
    assert_eq!(slacks, expected);
    // `soft 0`: no slack, no bound, and the constraint's rows are free.
    assert!(named("w@")
        .iter()
        .all(|&j| xl[j] == f64::NEG_INFINITY && xu[j] == f64::INFINITY));
    let (_, _, gl, gu) = nlp.bounds();
    let caps: Vec<usize> = (0..nlp.m())
        .filter(|&i| nlp.constraint_name(i).starts_with("cap@"))
        .collect();
    assert_eq!(caps.len(), 6);
    assert!(caps
        .iter()
        .all(|&i| gl[i] == f64::NEG_INFINITY && gu[i] == f64::INFINITY));

    let guess: Vec<f64> = model.vars.iter().map(|v| v.init.unwrap_or(0.5)).collect();
    let steady = nmpcc::transcribe::steady::SteadyNlp::new(&code, None, &[], &guess).unwrap();
    let (sl, su, _, _) = steady.bounds();
    let y = (0..steady.n())
        .find(|&j| steady.variable_name(j) == "y")
        .expect("y in the steady-state problem");
    assert_eq!((sl[y], su[y]), (0.0, 1.0));
    let w = (0..steady.n())
        .find(|&j| steady.variable_name(j) == "w")
        .expect("w in the steady-state problem");
    assert_eq!((sl[w], su[w]), (0.0, 3.0));
}

/// The horizon's end state is bounded too: a cost that pays for a large x
/// would otherwise run the last element past a soft bound nothing checks.
#[test]
fn soft_bounds_hold_at_the_end_of_the_horizon() {
    let text = r#"model m
state x in [0, 1] soft 100 init 0.5
control u in [-1, 1] init 0
der(x) = u
cost c = -x + 0.01*u^2
scenario s {
  horizon = 2
  step = 1
  objective = c
  terminal = none
  stage_cost = quadrature
  setpoint = {x = 0.5, u = 0}
}
"#;
    let model = model_of("models/soft_end_test.nmpc", text);
    let code = common::code(&model);
    let spec = ocp_spec(&code, &model.scenarios[0]).unwrap();
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    assert_eq!(sol.status, Status::Optimal);
    let (path, _) = nlp.trajectory(&sol.x);
    let ends: Vec<f64> = path.iter().map(|(_, x)| x[0]).collect();
    // Full speed up to the bound, then held there: x = 0.5, 1, 1.
    assert!((ends[1] - 1.0).abs() < 1e-6, "x at element ends: {ends:?}");
    assert!((ends[2] - 1.0).abs() < 1e-6, "x at element ends: {ends:?}");
}

/// The scalar LQR of thesis 3.5.1 collocated, against the same discrete
/// problem written here from the formulas: Radau IIA with K points is exact
/// on constants, so on x' = a x + b u with u held over an element it maps
/// x_k to R(ah) x_k + (R(ah) − 1)(b/a) u_k, R the method's stability
/// function. With the stage cost at element starts (x_k² + u_k², k < N) and
/// the endpoint x_N = 0, the NLP is an equality-constrained QP whose KKT
/// system is solved here directly; nmpcc's optimum must be its solution.
#[test]
fn the_scalar_lqr_nlp_is_the_discrete_problem_solved_in_closed_form() {
    use nalgebra::{DMatrix, DVector};
    let (ad, bd, h) = (0.75f64, 0.25f64, 1.0f64);
    let a = ad.ln() / h;
    let b = bd * a / (ad - 1.0);
    let z = a * h;
    // Radau IIA stability functions for K = 1, 2, 3.
    let r = |k: usize| match k {
        1 => 1.0 / (1.0 - z),
        2 => (1.0 + z / 3.0) / (1.0 - 2.0 * z / 3.0 + z * z / 6.0),
        _ => {
            (1.0 + 2.0 * z / 5.0 + z * z / 20.0)
                / (1.0 - 3.0 * z / 5.0 + 3.0 * z * z / 20.0 - z * z * z / 60.0)
        }
    };
    let n = 10;
    for k in [1usize, 2, 3] {
        let (rk, sk) = (r(k), (r(k) - 1.0) * b / a);
        // Unknowns x_1..x_N, u_0..u_{N-1}; multipliers of the N dynamics rows
        // and of x_N = 0.
        let (nv, nc) = (2 * n, n + 1);
        let xi = |i: usize| i - 1; // x_i, i = 1..N
        let ui = |i: usize| n + i; // u_i, i = 0..N-1
        let mut kkt = DMatrix::<f64>::zeros(nv + nc, nv + nc);
        let mut rhs = DVector::<f64>::zeros(nv + nc);
        let x0 = 10.0;
        // Objective sum_{i<N} x_i^2 + u_i^2 (x_0's term is a constant).
        for i in 1..n {
            kkt[(xi(i), xi(i))] = 2.0;
        }
        for i in 0..n {
            kkt[(ui(i), ui(i))] = 2.0;
        }
        let mut set = |row: usize, col: usize, v: f64| {
            kkt[(nv + row, col)] = v;
            kkt[(col, nv + row)] = v;
        };
        // x_{i+1} - R x_i - S u_i = 0.
        for i in 0..n {
            set(i, xi(i + 1), 1.0);
            if i > 0 {
                set(i, xi(i), -rk);
            }
            set(i, ui(i), -sk);
        }
        rhs[nv] = rk * x0;
        set(n, xi(n), 1.0);
        let sol = kkt.lu().solve(&rhs).expect("nonsingular KKT system");
        let mut want = x0 * x0;
        for i in 1..n {
            want += sol[xi(i)].powi(2);
        }
        for i in 0..n {
            want += sol[ui(i)].powi(2);
        }

        let model = common::compile_repo_file("models/scalar_lqr.nmpc", &Options::default())
            .model
            .unwrap();
        let code = common::code(&model);
        let sc = model
            .scenarios
            .iter()
            .find(|s| s.name == "iss_constant")
            .unwrap();
        let mut spec = ocp_spec(&code, sc).unwrap();
        spec.collocation = k;
        spec.sampling = CostSampling::ElementStart;
        // The nominal problem (the scenario's disturbance starts at w = 1).
        let w = model.var_by_name("w").unwrap();
        spec.fixed[w.index()] = 0.0;
        let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
        let opts = nmpcc::solve::Options {
            tol: 1e-12,
            ..Default::default()
        };
        let got = nmpcc::solve::solve(&mut nlp, &opts, None);
        assert_eq!(got.status, Status::Optimal, "K = {k}");
        assert!(
            (got.objective - want).abs() <= 1e-6 * want,
            "K = {k}: nmpcc {}, closed form {want}",
            got.objective
        );
        let (states, controls) = nlp.trajectory(&got.x);
        for i in 0..n {
            assert!(
                (controls[i][0] - sol[ui(i)]).abs() <= 1e-6,
                "K = {k}: u_{i} = {} vs {}",
                controls[i][0],
                sol[ui(i)]
            );
        }
        for i in 1..=n {
            let exact = if i == n { 0.0 } else { sol[xi(i)] };
            assert!((states[i].1[0] - exact).abs() <= 1e-6, "K = {k}: x_{i}");
        }
    }
}

/// eNMPC-sc with QIH terminal conditions (5.35f, 5.36): ψ(z_N) = d'Pd is a
/// term of the stabilizing row and of V, with exact derivatives there, and
/// `terminal_cost = drop` (5.37g as printed) leaves it out.
#[test]
fn the_stabilizing_row_holds_the_terminal_cost_under_qih() {
    fn qih(spec: &mut OcpSpec) {
        spec.terminal = TerminalCondition::Qih {
            settings: QihSettings {
                rho_x: 0.0,
                rho_u: 0.0,
                samples: 1,
                sample_radius: None,
                radius: None,
                sigma: SigmaRule::SingularValue,
                cost: None,
            },
            region: Some(TerminalSpec {
                p: vec![2.0, 0.3, 0.3, 1.5],
                radius: 0.5,
            }),
            cost: None,
        };
        if let Some(st) = spec.stabilizing.as_mut() {
            st.terminal_cost = true;
        }
    }
    check_directions_with("models/cstr_periodic.nmpc", "esc", 4, qih, Some(1.0));
    let model = common::compile_repo_file("models/cstr_periodic.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let mut spec = ocp_spec(&code, model.scenario_by_name("esc").unwrap()).unwrap();
    spec.horizon = 4;
    qih(&mut spec);
    let mut with_psi = CollocatedNlp::new(&code, spec.clone()).unwrap();
    spec.stabilizing.as_mut().unwrap().terminal_cost = false;
    let mut without = CollocatedNlp::new(&code, spec).unwrap();
    let x = with_psi.initial_point();
    let (states, _) = with_psi.trajectory(&x);
    let end = &states[4].1;
    let d = [end[0] - 0.5, end[1] - 0.5];
    let psi = 2.0 * d[0] * d[0] + 0.6 * d[0] * d[1] + 1.5 * d[1] * d[1];
    assert!(psi > 1e-3, "the guess ends off the setpoint: {end:?}");
    let (v1, v0) = (
        with_psi.stabilizing_value(&x).unwrap(),
        without.stabilizing_value(&x).unwrap(),
    );
    assert!(
        (v1 - v0 - psi).abs() <= 1e-12 * v1.abs(),
        "{v1} - {v0} against ψ = {psi}"
    );
    assert_eq!(
        with_psi.jacobian_structure().len(),
        without.jacobian_structure().len() + 2
    );
}

/// eNMPC-sc's stabilizing row (5.6g): its derivatives, and its bound Δ as a
/// parameter of one NLP object — left out (Δ = ∞) the NLP is the purely
/// economic one, and a finite Δ between solves constrains Σ L_tr without a
/// new NLP or new native code.
#[test]
fn the_stabilizing_row_is_a_parameter_of_one_nlp() {
    check_directions_with("models/cstr_periodic.nmpc", "esc", 4, |_| {}, Some(1.0));
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let prepare = |name: &str| {
        nmpcc::pipeline::ScenarioProblem::prepare(&compiled, name, &Default::default()).unwrap()
    };
    // The scenarios as they are (N = 100): shorter horizons end only
    // `acceptable` from the cold start, and two acceptable points say little.
    let (esc, economic) = (prepare("esc"), prepare("economic"));
    let mut nlp = esc.nlp().unwrap();
    let evaluator = std::sync::Arc::as_ptr(&nlp.code().ev);
    let opts = nmpcc::solve::Options::default();
    let free = nmpcc::solve::solve(&mut nlp, &opts, None);
    assert!(free.status.is_success(), "{:?}", free.status);
    // Left out, the row changes nothing: its optimum is one of the economic
    // NLP's (the row and its slack come last; the problem is nonconvex, so
    // a cold start of either may end at another local optimum).
    let mut plain = economic.nlp().unwrap();
    let (n, m) = (plain.n(), plain.m());
    assert_eq!((n + 1, m + 1), (nlp.n(), nlp.m()));
    let start = nmpcc::solve::WarmStart {
        x: free.x[..n].to_vec(),
        lambda: free.lambda[..m].to_vec(),
        z_lower: free.z_lower[..n].to_vec(),
        z_upper: free.z_upper[..n].to_vec(),
    };
    let warm = nmpcc::solve::Options {
        mu_init: 1e-9,
        warm_start_bound_push: 1e-9,
        ..Default::default()
    };
    let there = nmpcc::solve::solve(&mut plain, &warm, Some(&start));
    assert!(there.status.is_success(), "{:?}", there.status);
    assert!(
        (there.objective - free.objective).abs() <= 1e-7 * free.objective.abs(),
        "{} against {}",
        there.objective,
        free.objective
    );
    assert!(
        there.iterations <= 5,
        "{} iterations from its optimum",
        there.iterations
    );
    let v_free = nlp.stabilizing_value(&free.x).unwrap();
    nlp.set_stabilizing_bound(Some(0.5 * v_free));
    assert_eq!(nlp.stabilizing_bound(), Some(0.5 * v_free));
    let bounded = nmpcc::solve::solve(&mut nlp, &opts, None);
    assert!(bounded.status.is_success(), "{:?}", bounded.status);
    let v = nlp.stabilizing_value(&bounded.x).unwrap();
    let (slack, multiplier) = nlp
        .stabilizing_slack_and_multiplier(&bounded.x, &bounded.lambda)
        .unwrap();
    assert!(
        v <= 0.5 * v_free + slack + 1e-6,
        "V = {v}, bound {}",
        0.5 * v_free
    );
    assert!(
        multiplier > 0.0,
        "the active row prices stability: {multiplier}"
    );
    assert!(
        bounded.objective > free.objective,
        "a bound costs economic performance"
    );
    assert_eq!(
        std::sync::Arc::as_ptr(&nlp.code().ev),
        evaluator,
        "the same native code"
    );
}
