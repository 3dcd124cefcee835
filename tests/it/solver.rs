//! The interior-point solver on the Hock-Schittkowski set and on problems that
//! must end with a clear status.

use crate::common;

use nmpcc::lang::Options;
use nmpcc::solve::{self, Solution, Status};
use nmpcc::transcribe::StaticNlp;

fn solve_file(rel: &str, jit: bool, opts: &solve::Options) -> Solution {
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .expect("compiles");
    solve_model(&model, jit, opts)
}

fn solve_model(model: &nmpcc::model::Model, jit: bool, opts: &solve::Options) -> Solution {
    let code = nmpcc::jit::ModelCode::new(model.clone(), jit).expect("jit");
    let mut nlp = StaticNlp::new(&code);
    solve::solve(&mut nlp, opts, None)
}

fn stated(text: &str, key: &str) -> Option<f64> {
    text.lines()
        .find_map(|l| l.split(key).nth(1))
        .and_then(|v| v.trim().parse().ok())
}

#[test]
fn hock_schittkowski_problems_reach_their_optima() {
    let mut published = 0;
    let mut points = 0;
    let mut report = String::new();
    let files: Vec<String> = common::files_in("models/nlp", "nmpc")
        .into_iter()
        .filter(|f| f.contains("/hs"))
        .collect();
    for rel in &files {
        let text = std::fs::read_to_string(common::root().join(rel)).unwrap();
        let optimum = stated(&text, "# optimum:").expect("optimum");
        // Where IPOPT converges to a local solution from the standard start, the
        // file says so, and nmpcc must find that same solution.
        let expected = stated(&text, "# local optimum from the standard start:").unwrap_or(optimum);
        // Degenerate problems say how well the feasibility tolerance fixes their
        // objective.
        let tolerance = stated(&text, "# objective tolerance:").unwrap_or(1e-6);
        let sol = solve_file(rel, true, &solve::Options::default());
        // Optimal, not merely acceptable, and feasible to 1e-6.
        let ok = sol.status == Status::Optimal
            && sol.constraint_violation <= 1e-6
            && (sol.objective - expected).abs() <= tolerance * 1f64.max(expected.abs());
        report.push_str(&format!(
            "{rel}: {:?} {} in {} iterations (expected {expected})\n",
            sol.status, sol.objective, sol.iterations
        ));
        assert!(
            ok,
            "{rel}: {:?}, objective {}, expected {expected}; {}",
            sol.status, sol.objective, sol.message
        );
        if (sol.objective - optimum).abs() <= 1e-6 * 1f64.max(optimum.abs()) {
            published += 1;
        }
        // Where the book's solution point is unique, the file gives it (to
        // the digits printed there) and nmpcc must reach it.
        if let Some(line) = text.lines().find_map(|l| l.strip_prefix("# solution:")) {
            let want: Vec<f64> = line
                .split(',')
                .map(|v| v.trim().parse().expect("a number"))
                .collect();
            assert_eq!(want.len(), sol.x.len(), "{rel}");
            for (j, (x, w)) in sol.x.iter().zip(&want).enumerate() {
                assert!(
                    (x - w).abs() <= 1e-6 * w.abs().max(1.0),
                    "{rel}: x[{}] = {x}, published {w}",
                    j + 1
                );
            }
            points += 1;
        }
    }
    assert!(
        published >= 25,
        "only {published} problems reach the published optimum:\n{report}"
    );
    assert!(points >= 7, "only {points} files give a solution point");
}

#[test]
fn hs071_is_optimal_with_the_published_objective_native_and_interpreted() {
    let native = solve_file("models/nlp/hs071.nmpc", true, &solve::Options::default());
    let interp = solve_file("models/nlp/hs071.nmpc", false, &solve::Options::default());
    for s in [&native, &interp] {
        assert_eq!(s.status, Status::Optimal);
        assert!((s.objective - 17.0140173).abs() <= 1e-6 * 17.0140173);
    }
    assert_eq!(native.iterations, interp.iterations);
}

#[test]
fn an_infeasible_problem_ends_infeasible() {
    let sol = solve_file(
        "models/nlp/infeasible_circle.nmpc",
        true,
        &solve::Options::default(),
    );
    assert_eq!(sol.status, Status::LocallyInfeasible, "{}", sol.message);
    assert!(sol.constraint_violation > 0.1);
}

#[test]
fn nan_away_from_the_solution_is_stepped_around() {
    let sol = solve_file("models/nlp/nan_away.nmpc", true, &solve::Options::default());
    assert_eq!(sol.status, Status::Optimal, "{}", sol.message);
    assert!(sol.objective.abs() < 1e-10);
    assert!((sol.x[0] - 1.0).abs() < 1e-6);
}

#[test]
fn iteration_and_time_limits_return_the_best_point_with_a_status() {
    let opts = solve::Options {
        max_iter: 3,
        ..Default::default()
    };
    let sol = solve_file("models/nlp/hs071.nmpc", true, &opts);
    assert_eq!(sol.status, Status::MaxIterations);
    assert_eq!(sol.x.len(), 4);
    assert!(sol.x.iter().all(|v| v.is_finite()));
    let opts = solve::Options {
        max_seconds: 0.0,
        ..Default::default()
    };
    let sol = solve_file("models/nlp/hs071.nmpc", true, &opts);
    assert_eq!(sol.status, Status::MaxTime);
}

#[test]
fn a_nan_at_the_start_is_an_evaluation_error_naming_the_function() {
    let text =
        "model m \"\"\nvar x init -1\nminimize f = x^2\nsubject to c: log(x) >= 0\n".to_string();
    let model = common::compile_at("models/nlp/tmp.nmpc", text, &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let mut nlp = StaticNlp::new(&code);
    let sol = solve::solve(&mut nlp, &solve::Options::default(), None);
    assert_eq!(sol.status, Status::EvaluationError);
    assert!(sol.message.contains("constraint c"), "{}", sol.message);
}

/// HS71 with its constraint levels as parameters: x*(b, c) from the KKT system at
/// the solution vs central differences of re-solved problems.
#[test]
fn sensitivities_agree_with_finite_differences_of_resolved_problems() {
    let text = "model hs071p \"HS71 with parameters\"\nparam b = 25\nparam c = 40\nset I = 1..4\n\
        var x[i in I] in [1, 5] init [1, 5, 5, 1]\n\
        minimize f = x[1]*x[4]*(x[1] + x[2] + x[3]) + x[3]\n\
        subject to prod: x[1]*x[2]*x[3]*x[4] >= b\n\
        subject to norm: sum{i in I} x[i]^2 = c\n";
    let tight = solve::Options {
        tol: 1e-11,
        sensitivity: true,
        ..Default::default()
    };
    let solve_at = |b: f64, c: f64| {
        let opts = Options {
            overrides: vec![("b".into(), b), ("c".into(), c)],
        };
        let model = common::compile_at("models/nlp/tmp.nmpc", text.to_string(), &opts)
            .model
            .unwrap();
        let code = common::code(&model);
        let mut nlp = StaticNlp::new(&code);
        let names: Vec<String> = model.params.iter().map(|p| p.name.clone()).collect();
        (solve::solve(&mut nlp, &tight, None), names)
    };
    let (base, names) = solve_at(25.0, 40.0);
    assert_eq!(base.status, Status::Optimal);
    let sens = base.sensitivity.as_ref().expect("sensitivity");
    let h = 1e-4;
    for (k, name) in names.iter().enumerate() {
        let (bp, cp) = if name == "b" {
            (25.0 + h, 40.0)
        } else {
            (25.0, 40.0 + h)
        };
        let (bm, cm) = if name == "b" {
            (25.0 - h, 40.0)
        } else {
            (25.0, 40.0 - h)
        };
        let (plus, _) = solve_at(bp, cp);
        let (minus, _) = solve_at(bm, cm);
        for j in 0..4 {
            let fdv = (plus.x[j] - minus.x[j]) / (2.0 * h);
            let exact = sens.dx_dp[k][j];
            assert!(
                (fdv - exact).abs() <= 1e-5 * 1f64.max(exact.abs()) + 1e-6,
                "dx[{}]/d{name}: sensitivity {exact}, finite differences {fdv}",
                j + 1
            );
        }
        for i in 0..2 {
            let fdv = (plus.lambda[i] - minus.lambda[i]) / (2.0 * h);
            let exact = sens.dlambda_dp[k][i];
            assert!(
                (fdv - exact).abs() <= 1e-4 * 1f64.max(exact.abs()) + 1e-6,
                "dlambda[{i}]/d{name}: sensitivity {exact}, finite differences {fdv}"
            );
        }
    }
}

#[test]
fn a_warm_start_from_the_solution_converges_in_a_few_iterations() {
    let model = common::compile_repo_file("models/nlp/hs071.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&model);
    let mut nlp = StaticNlp::new(&code);
    let cold = solve::solve(&mut nlp, &solve::Options::default(), None);
    assert_eq!(cold.status, Status::Optimal);
    let warm_opts = solve::Options {
        mu_init: 1e-6,
        ..Default::default()
    };
    let ws = solve::WarmStart::from_solution(&cold);
    let warm = solve::solve(&mut nlp, &warm_opts, Some(&ws));
    assert_eq!(warm.status, Status::Optimal, "{}", warm.message);
    assert!((warm.objective - cold.objective).abs() < 1e-7);
    assert!(
        warm.iterations < cold.iterations / 2,
        "warm {} vs cold {}",
        warm.iterations,
        cold.iterations
    );
}

/// The derivatives both two-variable test problems share: one row
/// x0 + x1 (constant Jacobian) and an objective of curvature 2 in each
/// variable.
macro_rules! sum_row_and_unit_curvature {
    () => {
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            vec![(0, 0), (0, 1)]
        }
        fn jacobian(&mut self, _x: &[f64], values: &mut [f64]) {
            values.copy_from_slice(&[1.0, 1.0]);
        }
        fn hessian_structure(&self) -> Vec<(usize, usize)> {
            vec![(0, 0), (1, 1)]
        }
        fn hessian(&mut self, _x: &[f64], sigma: f64, _lambda: &[f64], values: &mut [f64]) {
            values.copy_from_slice(&[2.0 * sigma, 2.0 * sigma]);
        }
    };
}

/// min (x0 - 1)^2 + (x1 - 2)^2 s.t. x0 + x1 = 3, x >= 0, whose functions turn
/// NaN everywhere after `healthy` objective evaluations: a solver that breaks
/// down on its way.
struct BreaksDown {
    healthy: usize,
    evaluations: usize,
}

impl BreaksDown {
    fn broken(&self) -> bool {
        self.evaluations > self.healthy
    }
}

impl solve::Problem for BreaksDown {
    fn n(&self) -> usize {
        2
    }
    fn m(&self) -> usize {
        1
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        (vec![0.0; 2], vec![f64::INFINITY; 2], vec![0.0], vec![0.0])
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![5.0, 5.0]
    }
    fn objective(&mut self, x: &[f64]) -> f64 {
        self.evaluations += 1;
        if self.broken() {
            return f64::NAN;
        }
        (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 1.0);
        g[1] = 2.0 * (x[1] - 2.0);
    }
    fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        c[0] = if self.broken() {
            f64::NAN
        } else {
            x[0] + x[1] - 3.0
        };
    }
    sum_row_and_unit_curvature!();
}

#[test]
fn a_solve_that_breaks_down_returns_its_last_acceptable_iterate() {
    // Never optimal (tol 1e-30), every iterate acceptable, and no count of
    // acceptable iterations ends it: it ends when the functions break down.
    let opts = solve::Options {
        tol: 1e-30,
        acceptable_tol: 1e3,
        acceptable_iter: 1000,
        ..Default::default()
    };
    let mut p = BreaksDown {
        healthy: 6,
        evaluations: 0,
    };
    let sol = solve::solve(&mut p, &opts, None);
    assert_eq!(sol.status, Status::Acceptable, "{}", sol.message);
    assert!(
        sol.message.contains("returned iteration"),
        "{}",
        sol.message
    );
    assert!(sol.x.iter().all(|v| v.is_finite()), "{:?}", sol.x);
    // The point is an iterate of the healthy phase: feasible for the linear
    // constraint (a Newton step satisfies it exactly).
    assert!((sol.x[0] + sol.x[1] - 3.0).abs() < 1e-6, "{:?}", sol.x);
    // The line search failed at that feasible point, so the restoration phase
    // (which judges only the violation) was not entered.
    assert!(
        sol.message.contains("at a feasible point"),
        "{}",
        sol.message
    );
    // Without an acceptable iterate it is a failure, not a success.
    let strict = solve::Options {
        acceptable_tol: 0.0,
        ..opts.clone()
    };
    let mut p = BreaksDown {
        healthy: 6,
        evaluations: 0,
    };
    let sol = solve::solve(&mut p, &strict, None);
    // A status of its own: the restoration phase was not entered.
    assert_eq!(sol.status, Status::LineSearchFailed, "{}", sol.message);
    // Broken from the first trial on: only the start (violation 7) was seen,
    // acceptable unless its violation is held against it.
    for (viol_tol, success) in [(1e2, true), (1.0, false)] {
        let opts = solve::Options {
            acceptable_constr_viol_tol: viol_tol,
            ..opts.clone()
        };
        let mut p = BreaksDown {
            healthy: 1,
            evaluations: 0,
        };
        let sol = solve::solve(&mut p, &opts, None);
        assert_eq!(
            sol.status.is_success(),
            success,
            "{viol_tol}: {}",
            sol.message
        );
    }
}

fn solve_text(name: &str, text: &str, opts: &solve::Options) -> Solution {
    let model = common::compile_at(name, text.to_string(), &Options::default())
        .model
        .expect("compiles");
    solve_model(&model, true, opts)
}

/// HS071 with x in thousands and the constraints a million and 1e12 times
/// too large, each `scale`d back: the solver sees exactly HS071, so it takes
/// HS071's iterations and returns HS071's point in the model's own units.
#[test]
fn scale_factors_make_a_badly_scaled_model_the_well_scaled_one() {
    let plain = "model hs071
set I = 1..4
var x[i in I] in [1, 5] init [1, 5, 5, 1]
minimize f = x[1]*x[4]*(x[1] + x[2] + x[3]) + x[3]
subject to prod: x[1]*x[2]*x[3]*x[4] >= 25
subject to norm: sum{i in I} x[i]^2 = 40
";
    let big = "model hs071_in_thousands
set I = 1..4
var x[i in I] in [1000, 5000] init [1000, 5000, 5000, 1000] scale 1e-3
minimize f = x[1]*x[4]*(x[1] + x[2] + x[3])/1e9 + x[3]/1e3
subject to prod: x[1]*x[2]*x[3]*x[4] >= 25e12 scale 1e-12
subject to norm: sum{i in I} x[i]^2 = 40e6 scale 1e-6
";
    let opts = solve::Options::default();
    let a = solve_text("plain.nmpc", plain, &opts);
    let b = solve_text("big.nmpc", big, &opts);
    assert_eq!(a.status, Status::Optimal);
    assert_eq!(b.status, Status::Optimal, "{}", b.message);
    assert_eq!(a.iterations, b.iterations);
    assert!((a.objective - b.objective).abs() <= 1e-12 * a.objective);
    for (xa, xb) in a.x.iter().zip(&b.x) {
        assert!((1e3 * xa - xb).abs() <= 1e-9 * xb, "{xa} vs {xb}");
    }
    // Multipliers in the problem's units: a row a million times larger has a
    // multiplier a million times smaller.
    let ratio = a.lambda[1] / b.lambda[1];
    assert!((ratio / 1e6 - 1.0).abs() <= 1e-8, "{ratio}");
    // Without the factors the solver works on the problem as written.
    let none = solve::Options {
        scaling: solve::ScalingMethod::None,
        ..opts.clone()
    };
    let c = solve_text("big.nmpc", big, &none);
    assert_ne!(c.iterations, b.iterations, "the factors changed nothing");
}

#[test]
fn the_kkt_analysis_is_kept_across_solves_whose_first_matrix_pairs_alike() {
    use nmpcc::pipeline::{Prepare, ScenarioProblem};
    use nmpcc::solve::WarmStart;
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let problem = ScenarioProblem::prepare(&compiled, "tracking", &Prepare::default()).unwrap();
    let opts = solve::Options::default();
    let mut nlp = problem.nlp().unwrap();
    let cold = solve::solve(&mut nlp, &opts, None);
    assert_eq!(cold.status, Status::Optimal);
    assert_eq!(cold.times.symbolic_analyses, 1);
    assert!(cold.times.symbolic_analysis > 0.0);
    // The same start again: the same pairs, the kept analysis.
    let again = solve::solve(&mut nlp, &opts, None);
    assert_eq!(again.times.symbolic_analyses, 0);
    assert_eq!(again.times.symbolic_analysis, 0.0);
    // A warm start may pair its weak columns otherwise (then it is analysed
    // again and counted); a second solve from it, and a clone's, keep that.
    let start = WarmStart::from_solution(&cold);
    let warm = solve::solve(&mut nlp, &opts, Some(&start));
    let warm_again = solve::solve(&mut nlp, &opts, Some(&start));
    let mut copy = nlp.clone();
    let on_copy = solve::solve(&mut copy, &opts, Some(&start));
    assert_eq!(warm_again.times.symbolic_analyses, 0);
    assert_eq!(on_copy.times.symbolic_analyses, 0);
    assert_eq!(nlp.kkt_analyses(), 1 + warm.times.symbolic_analyses);
    // Every solve is the one an NLP of its own makes.
    let fresh_cold = solve::solve(&mut problem.nlp().unwrap(), &opts, None);
    let fresh_warm = solve::solve(&mut problem.nlp().unwrap(), &opts, Some(&start));
    for (sol, fresh) in [
        (&again, &fresh_cold),
        (&warm_again, &fresh_warm),
        (&on_copy, &fresh_warm),
    ] {
        assert_eq!(sol.status, fresh.status);
        assert_eq!(sol.iterations, fresh.iterations);
        let rel = (sol.objective - fresh.objective).abs() / fresh.objective.abs().max(1.0);
        assert!(rel <= 1e-8, "{} vs {}", sol.objective, fresh.objective);
    }
    // The parts of the solve's time add up to at most its whole.
    let t = &cold.times;
    let parts = t.evaluations + t.kkt_assembly + t.factorization + t.backsolves + t.line_search;
    assert!(parts <= cold.seconds && t.other >= 0.0);
    assert!(t.symbolic_analysis <= t.factorization);
    assert!(t.factorizations >= cold.iterations);
}

/// min x0^2 + (x1 - 2 - p)^2 s.t. x0 + x1 >= 1, x >= 0: x0 = 0 sits at its
/// bound with a zero multiplier (a pair with both near zero at the
/// solution), the constraint is inactive. `p` moves the solution, as the
/// next sampling step moves a controller's.
struct Degenerate {
    p: f64,
}

impl solve::Problem for Degenerate {
    fn n(&self) -> usize {
        2
    }
    fn m(&self) -> usize {
        1
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
        (
            vec![0.0; 2],
            vec![f64::INFINITY; 2],
            vec![1.0],
            vec![f64::INFINITY],
        )
    }
    fn initial_point(&self) -> Vec<f64> {
        vec![3.0, 3.0]
    }
    fn objective(&mut self, x: &[f64]) -> f64 {
        x[0] * x[0] + (x[1] - 2.0 - self.p).powi(2)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * x[0];
        g[1] = 2.0 * (x[1] - 2.0 - self.p);
    }
    fn constraints(&mut self, x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1];
    }
    sum_row_and_unit_curvature!();
}

#[test]
fn a_recentred_warm_start_at_a_small_barrier_parameter_takes_the_few_iterations() {
    let mut p = Degenerate { p: 0.0 };
    let first = solve::solve(&mut p, &solve::Options::default(), None);
    assert_eq!(first.status, Status::Optimal, "{}", first.message);
    // The next problem, solved cold for the reference.
    p.p = 0.1;
    let cold = solve::solve(&mut p, &solve::Options::default(), None);
    assert_eq!(cold.status, Status::Optimal, "{}", cold.message);
    let warm = |recentre: bool, p: &mut Degenerate| {
        let opts = solve::Options {
            warm_start_mu_init: 1e-6,
            warm_start_bound_push: 1e-9,
            warm_start_recentre: recentre,
            ..Default::default()
        };
        solve::solve(p, &opts, Some(&solve::WarmStart::from_solution(&first)))
    };
    let plain = warm(false, &mut p);
    let recentred = warm(true, &mut p);
    for sol in [&plain, &recentred] {
        assert_eq!(sol.status, Status::Optimal, "{}", sol.message);
        assert!((sol.objective - cold.objective).abs() < 1e-8);
        assert!((sol.x[1] - 2.1).abs() < 1e-6, "{:?}", sol.x);
    }
    eprintln!(
        "cold {}, warm {}, warm recentred {}",
        cold.iterations, plain.iterations, recentred.iterations
    );
    assert!(
        recentred.iterations <= plain.iterations && recentred.iterations < cold.iterations,
        "recentred {} plain {} cold {}",
        recentred.iterations,
        plain.iterations,
        cold.iterations
    );
}
