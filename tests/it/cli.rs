//! The `nmpcc` binary as a user runs it: exit codes, JSON keys, emitted text.

use crate::common::nmpcc;
use std::process::Command;

#[test]
fn check_passes_on_the_library_and_prints_one_line_per_model() {
    let (code, out, err) = nmpcc(&[
        "check",
        "models/cstr_periodic.nmpc",
        "models/nlp/hs071.nmpc",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 2, "{out}");
    assert!(out.contains("model cstr_periodic"));
    assert!(out.contains("model hs071: 4 variables, 2 constraints"));
}

#[test]
fn check_json_reports_the_train() {
    let (code, out, err) = nmpcc(&["check", "--json", "models/distillation_train.nmpc"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).expect("one JSON object");
    for key in [
        "model",
        "states",
        "algebraics",
        "controls",
        "disturbances",
        "parameters",
        "equations",
        "scenarios",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}: {v}");
    }
    assert_eq!(v["states"], 246);
    assert_eq!(v["controls"], 8);
    assert_eq!(v["model"], "distillation_train");
    assert!(v["scenarios"]
        .as_array()
        .unwrap()
        .iter()
        .any(|s| s == "bench_n25"));
}

#[test]
fn check_fails_with_exit_code_1_and_a_located_message() {
    let (code, out, err) = nmpcc(&["check", "tests/bad/undefined_name.nmpc"]);
    assert_eq!(code, 1);
    assert!(
        out.contains("failed tests/bad/undefined_name.nmpc: 1 error(s)"),
        "{out}"
    );
    assert!(err.contains("tests/bad/undefined_name.nmpc:5:5"), "{err}");
    assert!(err.contains("did you mean `Kbf`?"), "{err}");
}

#[test]
fn check_json_reports_diagnostics_of_a_bad_file() {
    let (code, out, _) = nmpcc(&["check", "--json", "tests/bad/undefined_name.nmpc"]);
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(out.trim()).expect("JSON");
    assert_eq!(v["ok"], false);
    let d = &v["diagnostics"][0];
    assert_eq!(d["line"], 5);
    assert_eq!(d["column"], 5);
}

#[test]
fn a_missing_file_is_an_error_not_a_panic() {
    let (code, _, err) = nmpcc(&["check", "models/no_such_model.nmpc"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("cannot read `models/no_such_model.nmpc`"),
        "{err}"
    );
}

#[test]
fn compile_emits_the_flat_dae() {
    let (code, out, err) = nmpcc(&["compile", "models/quad_tank.nmpc", "--emit", "dae"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("model quad_tank"));
    assert!(out.contains("der(x1) = -a1/A1*sqrt(2*g*x1)"), "{out}");
}

#[test]
fn param_overrides_apply_and_unknown_ones_are_errors() {
    let (code, out, err) = nmpcc(&[
        "check",
        "--json",
        "--param",
        "NT=11",
        "--param",
        "NF=6",
        "models/distillation_train.nmpc",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["states"], 66);
    let (code, _, err) = nmpcc(&[
        "check",
        "--param",
        "NTT=11",
        "models/distillation_train.nmpc",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("did you mean `NT`?"), "{err}");
    let (code, _, err) = nmpcc(&["check", "--param", "NT", "models/distillation_train.nmpc"]);
    assert_eq!(code, 1);
    assert!(err.contains("expected NAME=VALUE"), "{err}");
}

#[test]
fn solve_hs071_reports_json_with_the_published_objective() {
    let (code, out, err) = nmpcc(&["solve", "models/nlp/hs071.nmpc", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in [
        "status",
        "objective",
        "iterations",
        "solve_seconds",
        "variables",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["status"], "optimal");
    let f = v["objective"].as_f64().unwrap();
    assert!((f - 17.0140173).abs() <= 1e-6 * 17.0140173, "{f}");
    assert!(v["variables"]["x[1]"].as_f64().unwrap() > 0.99);
}

#[test]
fn solve_logs_iterations_with_verbose() {
    let (code, out, err) = nmpcc(&["solve", "models/nlp/hs071.nmpc", "-v", "--json"]);
    assert_eq!(code, 0);
    assert!(
        err.contains("inf_pr") && err.contains("lg(mu)") && err.contains("alpha_pr"),
        "{err}"
    );
    // The header, then one line per iterate (0 to the last), written as the
    // solve goes.
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let iterations = v["iterations"].as_u64().unwrap() as usize;
    assert_eq!(err.lines().count(), iterations + 2, "{err}");
}

#[test]
fn a_failed_solve_names_the_constraints_and_lines() {
    let (code, _, err) = nmpcc(&["solve", "models/nlp/infeasible_circle.nmpc"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("the solver stopped: locally_infeasible"),
        "{err}"
    );
    assert!(
        err.contains("models/nlp/infeasible_circle.nmpc:8:1: far"),
        "{err}"
    );
}

#[test]
fn solve_refuses_a_dynamic_model_with_a_clear_message() {
    let (code, _, err) = nmpcc(&["solve", "models/cstr_periodic.nmpc"]);
    assert_eq!(code, 1);
    assert!(err.contains("dynamic model"), "{err}");
    // It says what to do instead: which scenarios there are.
    assert!(
        err.contains("--scenario NAME") && err.contains("tracking"),
        "{err}"
    );
}

#[test]
fn open_loop_simulation_applies_the_controls_of_a_csv() {
    let (code, out, err) = nmpcc(&[
        "simulate",
        "models/scalar_lqr.nmpc",
        "--open-loop",
        "--controls",
        "tests/data/scalar_controls.csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<f64>> = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    // x+ = 0.75 x + 0.25 u from 10.
    let want = [10.0, 7.5, 6.125, 5.09375];
    for (r, w) in rows.iter().zip(want) {
        assert!((r[1] - w).abs() < 1e-8, "{r:?} vs {w}");
    }
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/scalar_lqr.nmpc",
        "--open-loop",
        "--controls",
        "tests/data/nope.csv",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("cannot read"), "{err}");
}

#[test]
fn steady_reproduces_table_3_2() {
    let (code, out, err) = nmpcc(&[
        "steady",
        "models/cstr_abcd.nmpc",
        "--objective",
        "economic",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["status"], "optimal");
    let val = |n: &str| v["values"][n].as_f64().unwrap();
    for (n, table) in [
        ("CA", 1.665),
        ("CB", 0.200),
        ("CC", 1.044),
        ("CD", 0.349),
        ("FA", 14.650),
        ("FB", 9.305),
        ("FW", 0.0),
    ] {
        assert!(
            (val(n) - table).abs() < 1e-3 + 1e-3 * table,
            "{n} = {} vs {table}",
            val(n)
        );
    }
    assert!((v["objective"].as_f64().unwrap() + 1.044).abs() < 1e-3);
}

/// The train's economic steady state: its first KKT matrix is singular (a
/// rank-deficient Jacobian), which the quasi-definite regularization of the
/// solver handles. The thesis (with Table 5.3): L_ss = -0.223; IPOPT on the same NLP
/// (`--nl`) gives -0.22354828712883.
#[test]
fn steady_finds_the_trains_economic_steady_state() {
    let (code, out, err) = nmpcc(&[
        "steady",
        "models/distillation_train.nmpc",
        "--objective",
        "economic",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["status"], "optimal");
    let objective = v["objective"].as_f64().unwrap();
    assert!((objective + 0.223).abs() < 1e-3, "{objective}");
    assert!((objective + 0.22354828712883).abs() < 1e-8, "{objective}");
}

/// `nmpcc inspect ... | head -1`: the reader goes away after one line, and
/// nmpcc must stop quietly (as `cat` does), not panic in `println!`.
#[test]
fn a_closed_output_pipe_ends_the_program_without_a_panic() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_nmpcc"))
        .args(["inspect", "models/distillation_train.nmpc", "--what", "ir"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run nmpcc");
    let mut first = String::new();
    BufReader::new(child.stdout.take().expect("stdout"))
        .read_line(&mut first)
        .expect("one line");
    assert!(first.starts_with("; kernel"), "{first}");
    let out = child.wait_with_output().expect("wait");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn simulate_runs_the_closed_loop_and_writes_csv_json_and_a_plot() {
    let dir = std::env::temp_dir().join(format!("nmpcc_sim_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, json, svg) = (dir.join("t.csv"), dir.join("t.json"), dir.join("t.svg"));
    let log = dir.join("t.log");
    let (code, out, err) = nmpcc(&[
        "simulate",
        "models/cstr_periodic.nmpc",
        "--scenario",
        "tracking",
        "--steps",
        "4",
        "--solver-log",
        log.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    for key in [
        "steps",
        "tracking_cost_sum",
        "economic_cost_sum",
        "solve_seconds",
        "iterations",
        "failures",
    ] {
        assert!(
            summary.get(key).is_some(),
            "summary lacks `{key}`: {summary}"
        );
    }
    assert_eq!(summary["steps"], 4);
    assert!(summary["solve_seconds"]["max"].as_f64().unwrap() > 0.0);
    // Standard output carries the same summary.
    let printed: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(printed["steps"], 4);
    let table = std::fs::read_to_string(&csv).unwrap();
    let mut lines = table.lines();
    let header = lines.next().unwrap();
    // Declared units follow the names (the model's time is in minutes).
    for col in [
        "time [min]",
        "cA [mol/l]",
        "q [l/min]",
        "ss(cA) [mol/l]",
        "tracking_cost",
        "solve_seconds",
        "iterations",
        "horizon",
        "status",
    ] {
        assert!(
            header.split(',').any(|c| c == col),
            "no column {col}: {header}"
        );
    }
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 4);
    // Every step's iteration log, as many lines as the CSV says it iterated.
    let text = std::fs::read_to_string(&log).unwrap();
    let iterations_col = header.split(',').position(|c| c == "iterations").unwrap();
    for (k, row) in rows.iter().enumerate() {
        let iterations: usize = row.split(',').nth(iterations_col).unwrap().parse().unwrap();
        let block = text
            .split(&format!("step {k} ("))
            .nth(1)
            .unwrap_or_else(|| panic!("no log of step {k}: {text}"));
        let block = block.split("\nstep ").next().unwrap();
        let lines: Vec<&str> = block
            .lines()
            .filter(|l| l.trim_start().starts_with(char::is_numeric))
            .collect();
        // A step whose first try failed logs each try from its iteration 0.
        let tries = lines
            .iter()
            .filter(|l| l.split_whitespace().next() == Some("0"));
        let tries = tries.count();
        assert!(tries >= 1, "step {k}: {block}");
        assert_eq!(lines.len(), iterations + tries, "step {k}: {block}");
    }
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg") && picture.contains("polyline"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_without_a_scenario_says_what_to_pass() {
    let (code, _, err) = nmpcc(&["simulate", "models/cstr_periodic.nmpc"]);
    assert_eq!(code, 1);
    assert!(err.contains("--scenario"), "{err}");
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/cstr_periodic.nmpc",
        "--scenario",
        "trackng",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("did you mean `tracking`"), "{err}");
}

#[test]
fn keep_algebraics_reports_the_unreduced_nlp() {
    let sizes = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec![
            "compile",
            "models/cstr_abcd.nmpc",
            "--scenario",
            "iss_noise",
            "--emit",
            "nlp",
            "--json",
        ];
        args.extend_from_slice(extra);
        let (code, out, err) = nmpcc(&args);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).expect("JSON")
    };
    let reduced = sizes(&[]);
    let kept = sizes(&["--keep-algebraics"]);
    // F_T = F_A + F_B + F_W at 3 points of 50 elements: 150 variables and rows.
    assert_eq!(
        kept["variables"].as_u64().unwrap() - reduced["variables"].as_u64().unwrap(),
        150
    );
    assert_eq!(
        kept["equality_constraints"].as_u64().unwrap()
            - reduced["equality_constraints"].as_u64().unwrap(),
        150
    );
}

#[test]
fn usage_errors_exit_with_1_and_the_terminal_flags_are_checked() {
    let (code, _, err) = nmpcc(&["frobnicate"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("unrecognized subcommand"), "{err}");
    let (code, _, err) = nmpcc(&[
        "terminal",
        "models/hicks_reactor.nmpc",
        "--scenario",
        "qih",
        "--rho-u=-1",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("--rho-u must be a finite number >= 0"),
        "{err}"
    );
    let (code, _, _) = nmpcc(&["--help"]);
    assert_eq!(code, 0);
}

/// A tuning sweep from the command line: --rho-u replaces the scenario's, so
/// c_f changes (Table 4.3's trend: smaller regions for larger rho_u).
#[test]
fn terminal_rho_overrides_change_the_region() {
    let c_f = |rho_u: &str| -> f64 {
        let (code, out, err) = nmpcc(&[
            "terminal",
            "models/hicks_reactor.nmpc",
            "--scenario",
            "qih",
            "--samples",
            "500",
            "--rho-u",
            rho_u,
            "--json",
            "-q",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["c_f"].as_f64().unwrap()
    };
    assert!(c_f("20") > c_f("100"));
}

/// `--bound M,q` skips the sampling: with the thesis's bound for Table 4.3's
/// rho_u = 35 row (M = 25.79, q = 2.2), eq. 4.16 gives the thesis's c_f =
/// 0.00204 within 2%, so LQR and eq. 4.16 agree and only the fit differs.
#[test]
fn terminal_with_a_given_bound_reproduces_table_4_3() {
    let (code, out, err) = nmpcc(&[
        "terminal",
        "models/hicks_reactor.nmpc",
        "--scenario",
        "qih",
        "--bound",
        "25.79,2.2",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["samples"], 0);
    let c_f = v["c_f"].as_f64().unwrap();
    assert!((c_f / 0.00204 - 1.0).abs() < 0.02, "c_f = {c_f}");
    let (code, _, err) = nmpcc(&[
        "terminal",
        "models/hicks_reactor.nmpc",
        "--scenario",
        "qih",
        "--bound",
        "25.79",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("--bound takes `M,q`"), "{err}");
}

/// `--linearization` writes the one-step map's Jacobians. Chen and Allgower's
/// system linearized at the origin is x' = [[0, 1], [1, 0]] x + [mu, mu] u,
/// so over T: A = [[cosh T, sinh T], [sinh T, cosh T]] and
/// B = mu (e^T - 1) [1, 1].
#[test]
fn terminal_writes_the_linearized_one_step_map() {
    let path = std::env::temp_dir().join(format!("nmpcc_lin_{}.json", std::process::id()));
    let (code, _, err) = nmpcc(&[
        "terminal",
        "models/chen_allgower.nmpc",
        "--scenario",
        "qih",
        "--bound",
        "1,2",
        "--linearization",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    std::fs::remove_file(&path).ok();
    assert_eq!(v["states"], serde_json::json!(["x1", "x2"]));
    assert_eq!(v["controls"], serde_json::json!(["u"]));
    let t: f64 = 0.1;
    assert_eq!(v["step"].as_f64(), Some(t));
    let (c, s, b) = (t.cosh(), t.sinh(), 0.5 * (t.exp() - 1.0));
    let expected = [("A", [[c, s], [s, c]].concat()), ("B", vec![b, b])];
    for (name, want) in expected {
        let got: Vec<f64> = v[name]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
            .collect();
        assert_eq!(got.len(), want.len(), "{name}");
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-8, "{name}: {got:?} against {want:?}");
        }
    }
}

/// IPOPT on `nl` with exact bounds at tolerance 1e-12, and one more option
/// naming a file (`--solution` to write, `--start` to read): its JSON line.
fn ipopt_nl(nl: &std::path::Path, flag: &str, file: &std::path::Path) -> serde_json::Value {
    let file = file.to_string_lossy();
    crate::common::ipopt(nl, &["--tol", "1e-12", flag, &file])
}

/// `solve --start` takes IPOPT's solution of nmpcc's own `.nl` file
/// (benches/ipopt_nl.py --solution) and stays at it, and IPOPT takes ours
/// (`solve --write-point`, `ipopt_nl.py --start`): the way to tell whether
/// two solvers' different optima are both local optima of the same NLP.
#[test]
fn solve_starts_from_ipopts_solution_and_stays_there() {
    let dir = std::env::temp_dir().join(format!("nmpcc_start_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (nl, sol) = (dir.join("abcd.nl"), dir.join("ipopt.json"));
    // `nmpcc CMD models/cstr_abcd.nmpc --scenario iss_noise ARGS...`
    let abcd = |cmd: &str, args: &[&str]| {
        let mut all = vec![cmd, "models/cstr_abcd.nmpc", "--scenario", "iss_noise"];
        all.extend_from_slice(args);
        nmpcc(&all)
    };
    let (code, _, err) = abcd("compile", &["--emit", "nl", "-o", nl.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let ipopt = ipopt_nl(&nl, "--solution", &sol);
    let (code, out, err) = abcd("solve", &["--json", "--start", sol.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (ours, theirs) = (
        v["objective"].as_f64().unwrap(),
        ipopt["objective"].as_f64().unwrap(),
    );
    assert!(
        (ours - theirs).abs() <= 1e-7 * theirs.abs(),
        "{ours} vs {theirs}"
    );
    // A cold solve takes 23 iterations.
    assert!(v["iterations"].as_u64().unwrap() <= 10, "{v}");

    // A start written for another NLP is refused with both sizes.
    std::fs::write(&sol, r#"{"x": [1, 2, 3]}"#).unwrap();
    let (code, _, err) = abcd("solve", &["--start", sol.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("`x` has 3 values, the NLP needs 762"), "{err}");

    // The other way round: IPOPT from nmpcc's point (`--write-point`).
    let ours_point = dir.join("nmpcc.json");
    let (code, out, err) = abcd(
        "solve",
        &[
            "--json",
            "--tol",
            "1e-12",
            "--write-point",
            ours_point.to_str().unwrap(),
        ],
    );
    assert_eq!(code, 0, "{err}");
    let cold: serde_json::Value = serde_json::from_str(&out).unwrap();
    let warm = ipopt_nl(&nl, "--start", &ours_point);
    let (ours, theirs) = (
        cold["objective"].as_f64().unwrap(),
        warm["objective"].as_f64().unwrap(),
    );
    assert_eq!(warm["status"], "Solve_Succeeded", "{warm}");
    assert!(
        (ours - theirs).abs() <= 1e-7 * ours.abs(),
        "{ours} vs {theirs}"
    );
    // IPOPT's cold solve at this tolerance takes 30 iterations; from our
    // point 14 (it tightens the complementarity from its own μ = 1e-6).
    assert!(warm["iterations"].as_u64().unwrap() <= 20, "{warm}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A function that is NaN at the start of a collocated NLP is reported in the
/// model's terms: its line, where in the horizon, the operation and the values.
#[test]
fn a_non_finite_function_names_its_model_line_point_operation_and_values() {
    let (code, _, err) = nmpcc(&[
        "solve",
        "tests/data/log_of_negative.nmpc",
        "--scenario",
        "s",
    ]);
    assert_eq!(code, 1, "{err}");
    for want in [
        "tests/data/log_of_negative.nmpc:5:1: `der(cA)` is NaN at element 1, collocation point 1 (t = 0.0333333)",
        "the first non-finite operation: log(cA) with operand(s) -5e-1",
        "cA = -0.5, q = 0.5",
        "and at 9 more point(s), from t = 0.1 to t = 0.5",
    ] {
        assert!(err.contains(want), "missing `{want}` in:\n{err}");
    }
}

#[test]
fn a_scenarios_solver_options_apply_and_the_command_line_overrides_them() {
    let json = |out: &str| -> serde_json::Value { serde_json::from_str(out).expect("json") };
    let file = "tests/data/solver_settings.nmpc";
    // solver = {max_iter = 2, tol = 1e-10}
    let (code, out, _) = nmpcc(&["solve", file, "--scenario", "tight", "--json"]);
    assert_eq!(code, 1);
    let v = json(&out);
    assert_eq!(v["status"], "max_iterations");
    assert_eq!(v["iterations"], 2);
    // --option replaces the scenario's value; its tol = 1e-10 stays.
    let (code, out, err) = nmpcc(&[
        "solve",
        file,
        "--scenario",
        "tight",
        "--option",
        "max_iter=50",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["status"], "optimal");
    assert!(v["dual_infeasibility"].as_f64().unwrap_or(1.0) <= 1e-10);
    // `extends` replaces the whole solver map; quoted values take IPOPT's
    // words with hyphens.
    let (code, out, err) = nmpcc(&["solve", file, "--scenario", "loose", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["status"], "optimal");
    // A misspelled option is a located error of check, with the near name.
    let (code, _, err) = nmpcc(&["check", "tests/data/scenario_unknown_solver_option.nmpc"]);
    assert_eq!(code, 1);
    assert!(
        err.contains("scenario_unknown_solver_option.nmpc:10:25"),
        "{err}"
    );
    assert!(err.contains("did you mean `max_iter`"), "{err}");
}

#[test]
fn solve_csv_writes_a_static_nlps_variables() {
    let dir = std::env::temp_dir().join(format!("nmpcc-static-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("hs071.csv");
    let (code, _, err) = nmpcc(&[
        "solve",
        "models/nlp/hs071.nmpc",
        "--csv",
        csv.to_str().unwrap_or_default(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).expect("csv written");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("variable,value,z_lower,z_upper"));
    let x: Vec<f64> = lines
        .map(|l| {
            l.split(',')
                .nth(1)
                .and_then(|v| v.parse().ok())
                .expect("value")
        })
        .collect();
    // HS071's published solution.
    let want = [1.0, 4.742_999_64, 3.821_149_98, 1.379_408_29];
    assert_eq!(x.len(), 4);
    for (a, b) in x.iter().zip(want) {
        assert!((a - b).abs() < 1e-6, "{x:?}");
    }
    assert!(text.contains("x[1],"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn lqr_prints_a_b_k_p_and_a_minus_bk_consistently() {
    let (code, out, err) = nmpcc(&[
        "lqr",
        "models/hicks_reactor.nmpc",
        "--scenario",
        "qih",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    let m = |key: &str| -> Vec<Vec<f64>> {
        v[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key}"))
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            })
            .collect()
    };
    let (a, b, k, p, ak) = (m("A"), m("B"), m("K"), m("P"), m("A_K"));
    assert_eq!((a.len(), b[0].len(), k.len(), k[0].len()), (2, 2, 2, 2));
    for i in 0..2 {
        for j in 0..2 {
            let bk: f64 = (0..2).map(|c| b[i][c] * k[c][j]).sum();
            let diff = ak[i][j] - (a[i][j] - bk);
            assert!(
                diff.abs() < 1e-12,
                "A_K != A - BK at ({i}, {j}): {diff:e}; {a:?} {b:?} {k:?} {ak:?}"
            );
            assert!(
                (p[i][j] - p[j][i]).abs() <= 1e-9 * p[i][j].abs(),
                "P not symmetric"
            );
        }
    }
    // The spectral radius of the 2x2 A_K from its characteristic polynomial.
    let (tr, det) = (
        ak[0][0] + ak[1][1],
        ak[0][0] * ak[1][1] - ak[0][1] * ak[1][0],
    );
    let disc = tr * tr / 4.0 - det;
    let rho = if disc >= 0.0 {
        (tr / 2.0).abs() + disc.sqrt()
    } else {
        det.sqrt()
    };
    let got = v["spectral_radius_AK"].as_f64().unwrap_or(f64::NAN);
    assert!((got - rho).abs() < 1e-9, "{got} vs {rho}");
    assert!(v["sigma_max_AK"].as_f64().unwrap_or(0.0) >= got - 1e-12);
    // The same numbers as the terminal region's, which also reports K and P.
    let (code, out, err) = nmpcc(&[
        "terminal",
        "models/hicks_reactor.nmpc",
        "--scenario",
        "qih",
        "--bound",
        "1,2",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let t: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(t["spectral_radius_AK"], v["spectral_radius_AK"]);
    assert_eq!(t["K"], v["K"]);
    assert_eq!(t["P"], v["P"]);
    // Text: every matrix named.
    let (code, out, _) = nmpcc(&["lqr", "models/hicks_reactor.nmpc", "--scenario", "qih"]);
    assert_eq!(code, 0);
    for title in [
        "A = dx+/dx",
        "B = dx+/du",
        "K (",
        "P (",
        "A_K = A - BK",
        "spectral radius of A_K",
    ] {
        assert!(out.contains(title), "{title} missing:\n{out}");
    }
}

#[test]
fn open_loop_refuses_closed_loop_flags_and_plots() {
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/scalar_lqr.nmpc",
        "--open-loop",
        "--controls",
        "tests/data/scalar_controls.csv",
        "--json",
        "x.json",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("--json applies to closed-loop runs"), "{err}");
    // --plot works for the open loop too: the states and the inputs given.
    let svg = std::env::temp_dir().join(format!("nmpcc_open_{}.svg", std::process::id()));
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/scalar_lqr.nmpc",
        "--open-loop",
        "--controls",
        "tests/data/scalar_controls.csv",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("states") && text.contains("inputs"));
    let _ = std::fs::remove_file(svg);
}

#[test]
fn text_output_counts_in_words_and_prints_plain_numbers() {
    let (code, out, err) = nmpcc(&["check", "models/scalar_lqr.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("1 state, 0 algebraics, 1 control, 1 disturbance, 1 equation"),
        "{out}"
    );
    let (code, out, err) = nmpcc(&["solve", "models/nlp/hs071.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("status: optimal\n"), "{out}");
    assert!(out.contains("objective: 17.014017"), "{out}");
    assert!(
        out.contains("x[1] = 1\n") || out.contains("x[1] = 0.99999999"),
        "{out}"
    );
}

#[test]
fn a_given_radius_needs_no_c_f_and_the_sigma_error_points_at_lqr() {
    let (code, out, err) = nmpcc(&[
        "terminal",
        "tests/data/nonnormal.nmpc",
        "--scenario",
        "given",
        "--bound",
        "1,2",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["radius"], 0.05);
    assert!(v["c_f"].is_null(), "{v}");
    assert!(v["sigma_max_AK"].as_f64().unwrap_or(0.0) > 1.0);
    assert!(v["spectral_radius_AK"].as_f64().unwrap_or(1.0) < 1.0);
    let (code, _, err) = nmpcc(&[
        "terminal",
        "tests/data/nonnormal.nmpc",
        "--scenario",
        "fitted",
        "--bound",
        "1,2",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("sigma = spectral_radius") && err.contains("nmpcc lqr"),
        "{err}"
    );
}

#[test]
fn maximize_reports_the_objective_in_the_models_sense() {
    let (code, out, err) = nmpcc(&["solve", "tests/data/maximize.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("objective: 3\n"), "{out}");
    let (code, out, err) = nmpcc(&["solve", "tests/data/maximize.nmpc", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(
        (v["objective"].as_f64().unwrap_or(0.0) - 3.0).abs() < 1e-9,
        "{v}"
    );
}

#[test]
fn check_warns_about_a_setpoint_that_is_not_a_steady_state() {
    let (code, out, err) = nmpcc(&["check", "tests/data/setpoint_not_steady.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("1 warning(s)"), "{out}");
    assert!(err.contains("not a steady state"), "{err}");
    assert!(err.contains("setpoint_not_steady.nmpc:6:1"), "{err}");
    // The scenario's own setpoint (x = u = 0.5) is one.
    assert!(!err.contains(":7:"), "{err}");
}

#[test]
fn steady_refuses_free_degrees_of_freedom_and_names_what_blocks_it() {
    let (code, _, err) = nmpcc(&["steady", "models/cstr_abcd.nmpc"]);
    assert_eq!(code, 1);
    assert!(err.contains("3 degree(s) of freedom left"), "{err}");
    assert!(err.contains("free controls: FA, FB, FW"), "{err}");
    let (code, out, err) = nmpcc(&["steady", "tests/data/steady_blocked.nmpc", "--fix", "u=0.5"]);
    assert_eq!(code, 1, "{out}");
    assert!(err.contains("locally_infeasible"), "{err}");
    assert!(err.contains("der(x) = "), "{err}");
    assert!(err.contains("variables at a bound: x = "), "{err}");
}

#[test]
fn simulate_says_when_nlps_end_acceptable_rather_than_optimal() {
    let (code, out, err) = nmpcc(&[
        "simulate",
        "tests/data/double_integrator.nmpc",
        "--scenario",
        "closed_loop",
        "--quiet",
        "--option",
        "tol=1e-15",
        "--option",
        "acceptable_tol=1e-1",
        "--option",
        "acceptable_iter=1",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["failures"], 0);
    assert_eq!(v["statuses"]["acceptable"], 3);
    assert!(err.contains("3 of 3 NLPs did not end optimal"), "{err}");
}

/// A scenario the library refuses is named by its place in the file, as
/// every other bad input is.
#[test]
fn a_refused_scenario_is_named_by_file_line_and_column() {
    let file = "tests/data/adaptive_refused.nmpc";
    let (code, _, err) = nmpcc(&["solve", file, "--scenario", "endpoint_only"]);
    assert_eq!(code, 1);
    assert!(
        err.contains(&format!("error: {file}:11:1: scenario `endpoint_only`")),
        "{err}"
    );
    assert!(err.contains("terminal = qih"), "{err}");
}

/// The tables of docs/results.md that benches/docs_tables.py generates are
/// what the commands give today: the docs' numbers cannot drift from the code.
#[test]
fn the_generated_tables_of_the_docs_are_current() {
    let out = Command::new("python3")
        .args(["benches/docs_tables.py", "--check", "--fast", "--nmpcc"])
        .arg(env!("CARGO_BIN_EXE_nmpcc"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("python3");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "docs/results.md is out of date ({stdout}{}): rerun `python3 benches/docs_tables.py`",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("changed: none"), "{stdout}");
}

/// Thesis 5.5.1's regularization weights (1.01, 0.01, 1.01) are the
/// Gershgorin bounds of the rotated stage cost at the economic steady state.
#[test]
fn regularize_gives_the_periodic_cstrs_weights() {
    let (code, out, err) = nmpcc(&["regularize", "models/cstr_periodic.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(
            "cost tracking = 1.01*(cA - ss(cA))^2 + 0.01*(cB - ss(cB))^2 + 1.01*(q - ss(q))^2"
        ),
        "{out}"
    );
    // Its Hessian is constant: sampled points change nothing.
    let (code, sampled, err) = nmpcc(&[
        "regularize",
        "models/cstr_periodic.nmpc",
        "--samples",
        "20",
        "--name",
        "regularization",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(sampled.contains("and 20 more points"), "{sampled}");
    assert!(
        sampled.contains("cost regularization = 1.01*(cA - ss(cA))^2 + 0.01*(cB"),
        "{sampled}"
    );
    let (code, _, err) = nmpcc(&["regularize", "models/cstr_periodic.nmpc", "--cost", "nope"]);
    assert_eq!(code, 1);
    assert!(err.contains("no cost `nope`"), "{err}");
    let (code, _, err) = nmpcc(&["regularize", "models/cstr_periodic.nmpc", "--space", "half"]);
    assert_eq!(code, 1);
    assert!(err.contains("`reduced` or `full`"), "{err}");
}

/// On the train (320 algebraic variables) the reduced space's weights are
/// for the 254 states and controls, and they do what they are for: the
/// rotated cost's reduced Hessian plus diag(w) is positive definite; the
/// full space weighs all 574 variables and makes the full Hessian so.
#[test]
fn regularization_weights_make_the_trains_rotated_hessian_positive_definite() {
    use nmpcc::control::regularize::{sufficient_weights, Sampling, Space};
    let compiled = crate::common::compiled("models/distillation_train.nmpc");
    let m = compiled.model();
    let cost = m.cost_by_name("economic").unwrap();
    let kernel = nmpcc::transcribe::scenario::cost_kernel(m, &compiled.code.set, cost).unwrap();
    for (space, n) in [(Space::Reduced, 254), (Space::Full, 574)] {
        let r =
            sufficient_weights(&compiled.code, kernel, 0.01, space, Sampling::default()).unwrap();
        assert_eq!(r.weights.len(), n);
        let h = nalgebra::DMatrix::from_fn(n, n, |i, j| {
            r.hessian[i][j] + if i == j { r.weights[i] } else { 0.0 }
        });
        let smallest = h.symmetric_eigenvalues().min();
        assert!(smallest > 0.0, "{space:?}: smallest eigenvalue {smallest}");
        assert!(
            r.weights.iter().any(|&w| w > 0.5),
            "{space:?}: the bounds are not all the margin"
        );
    }
}

/// `--sweep-delta` is checked before anything runs, and only eNMPC-sc
/// scenarios take it.
#[test]
fn sweep_delta_is_checked() {
    for (args, says) in [
        (
            vec!["--scenario", "esc", "--sweep-delta", "5:0.9,x"],
            "--sweep-delta takes `K:D1,D2,...`",
        ),
        (
            vec!["--scenario", "tracking", "--sweep-delta", "5:0.9"],
            "needs an eNMPC-sc scenario",
        ),
    ] {
        let mut all = vec!["simulate", "models/cstr_periodic.nmpc", "--quiet"];
        all.extend(args);
        let (code, _, err) = nmpcc(&all);
        assert_eq!(code, 1, "{err}");
        assert!(err.contains(says), "{err}");
    }
}

/// `compare` prints the table and writes its figure and JSON; a wrong case
/// list or name is an error with exit code 1.
#[test]
fn compare_prints_the_table_and_refuses_unknown_cases() {
    let dir = std::env::temp_dir().join(format!("nmpcc_compare_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, json) = (dir.join("c.svg"), dir.join("c.json"));
    let (code, out, err) = nmpcc(&[
        "compare",
        "models/cstr_periodic.nmpc",
        "--cases",
        "tracking_colloc, economic",
        "--uncertainty",
        "noise",
        "--steps",
        "2",
        "--quiet",
        "--plot",
        svg.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--csv-dir",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(dir.join("economic+noise.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "a header and two steps:\n{csv}");
    assert!(
        out.contains("| case | scenario | nominal | with uncertainty (`noise`) |"),
        "{out}"
    );
    assert!(out.contains("| average |"), "{out}");
    let svg = std::fs::read_to_string(svg).unwrap();
    assert!(
        svg.contains("with uncertainty: |x - x_ss|^2"),
        "the figure's second column"
    );
    let table: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    assert_eq!(table["groups"][0].as_array().unwrap().len(), 2);
    for (cases, says) in [(" ; ", "no cases"), ("trackin", "did you mean `tracking`")] {
        let (code, _, err) = nmpcc(&["compare", "models/cstr_periodic.nmpc", "--cases", cases]);
        assert_eq!(code, 1, "{err}");
        assert!(err.contains(says), "{err}");
    }
}

/// δ > 1 (the thesis's Table 5.4 runs 2.5) is allowed: `check` warns at its
/// place, and a run of that scenario notes it; other commands stay quiet.
#[test]
fn check_warns_about_delta_above_1() {
    let (code, out, err) = nmpcc(&["check", "models/distillation_train.nmpc"]);
    assert_eq!(code, 0, "{err}");
    let shown = format!("{out}{err}");
    assert!(shown.contains("delta = 2.5 > 1"), "{shown}");
    assert!(
        shown.contains("models/distillation_train.nmpc:"),
        "located: {shown}"
    );
    let (code, _, err) = nmpcc(&["regularize", "models/cstr_periodic.nmpc"]);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("warning"), "{err}");
}

/// An eNMPC-sc run's figure has its stabilizing row: V_k against Δ_k, and ω_k.
#[test]
fn an_enmpc_sc_figure_shows_the_stabilizing_row() {
    let svg = std::env::temp_dir().join(format!("nmpcc_esc_{}.svg", std::process::id()));
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/cstr_periodic.nmpc",
        "--scenario",
        "esc",
        "--steps",
        "2",
        "--quiet",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("stabilizing row: V_k"), "V_k panel");
    assert!(text.contains("price of stability"), "ω_k panel");
    let _ = std::fs::remove_file(svg);
}

/// On a model written elsewhere, do-mpc's CSTR (models/external, with its
/// three Arrhenius rates as algebraic variables), given an economic cost
/// (−F C_b, the production rate of B): the rotated cost's reduced Hessian
/// is indefinite at the economic steady state, and the weights, over 50
/// sampled points too, make it positive definite.
#[test]
fn regularization_weights_on_do_mpcs_cstr() {
    use nmpcc::control::regularize::{sufficient_weights, Sampling, Space};
    let rel = "models/external/dompc_cstr.nmpc";
    let base = std::fs::read_to_string(crate::common::root().join(rel)).unwrap();
    let c = crate::common::compile_at(
        rel,
        format!("{base}\ncost econ = -F*C_b\n"),
        &Default::default(),
    );
    let model = c.model.clone().expect("compiles");
    let compiled = nmpcc::pipeline::CompiledModel::new(model, c.sources, true).unwrap();
    let m = compiled.model();
    let cost = m.cost_by_name("econ").unwrap();
    let kernel = nmpcc::transcribe::scenario::cost_kernel(m, &compiled.code.set, cost).unwrap();
    let sampling = Sampling {
        samples: 50,
        ..Default::default()
    };
    let r = sufficient_weights(&compiled.code, kernel, 0.01, Space::Reduced, sampling).unwrap();
    assert_eq!(r.names, ["C_a", "C_b", "T_R", "T_K", "F", "Q_dot"]);
    assert_eq!(r.points, 51, "every sampled point's algebraics solved");
    let n = r.weights.len();
    let h = nalgebra::DMatrix::from_fn(n, n, |i, j| r.hessian[i][j]);
    assert!(
        h.clone().symmetric_eigenvalues().min() < -1.0,
        "indefinite without weights"
    );
    let w = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(r.weights.clone()));
    assert!((h + w).symmetric_eigenvalues().min() > 0.0);
}

/// `simulate --scenario ahnmpc` writes the horizon decisions in its CSV and
/// JSON and draws the four panels; `compare` of the fixed and the adaptive
/// horizon prints the saving in solve time.
#[test]
fn adaptive_horizons_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("nmpcc_ah_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, json, svg) = (dir.join("a.csv"), dir.join("a.json"), dir.join("a.svg"));
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/quad_tank.nmpc",
        "--scenario",
        "ahnmpc",
        "--bound",
        "0.00351,1.98",
        "--steps",
        "20",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let table = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = table.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let row20: Vec<&str> = table.lines().last().unwrap().split(',').collect();
    assert_eq!(row20[column("horizon_reason")], "prediction");
    assert_eq!(row20[column("horizon")], "5");
    assert_eq!(row20[column("in_region")], "true");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(summary["horizon"]["max"], 25);
    assert_eq!(summary["horizon"]["min"], 5);
    assert!(summary["sensitivity_seconds"]["mean"].as_f64().unwrap() > 0.0);
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("horizon N_k"));
    let (code, out, err) = nmpcc(&[
        "compare",
        "models/quad_tank.nmpc",
        "--cases",
        "nmpc, ahnmpc",
        "--bound",
        "0.00351,1.98",
        "--steps",
        "20",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("nominal: `ahnmpc`") && out.contains("% less"),
        "{out}"
    );
}

/// Any scenario in any realtime mode from the command line: the CSV's
/// realtime columns, the summary by mode, the ribbon in the figure; bad
/// flags are errors with exit code 1 that say what they take.
#[test]
fn realtime_modes_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("nmpcc_rt_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, svg) = (dir.join("r.csv"), dir.join("r.svg"));
    let (code, out, err) = nmpcc(&[
        "simulate",
        "models/quad_tank.nmpc",
        "--scenario",
        "nmpc_noise",
        "--bound",
        "0.00351,1.98",
        "--steps",
        "8",
        "--realtime",
        "amsnmpc",
        "--clock",
        "fixed:15",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{err}");
    let summary: serde_json::Value = serde_json::from_str(&out).unwrap();
    // Step 0 starts up; solves of 1.5 periods are due two steps ahead.
    assert_eq!(summary["realtime"]["steps_by_mode"]["ideal"], 1);
    assert_eq!(summary["realtime"]["steps_by_mode"]["amsnmpc"], 7);
    let table = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = table.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = table
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let periods: Vec<&str> = rows.iter().map(|r| r[column("periods")]).collect();
    assert_eq!(&periods[2..], &["2"; 6]);
    let stages: Vec<&str> = rows.iter().map(|r| r[column("stage")]).collect();
    assert_eq!(stages, ["0", "1", "0", "1", "0", "1", "0", "1"]);
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("ribbon: mode"));
    for (flags, says) in [
        (
            vec!["--realtime", "soon"],
            "--realtime takes ideal, delayed",
        ),
        (
            vec!["--realtime", "fast", "--clock", "fixed"],
            "--clock takes `wall`",
        ),
        (
            vec!["--realtime", "fast", "--threshold", "2", "--max-delay", "1"],
            "is above --max-delay",
        ),
        (
            vec!["--realtime", "amsnmpc", "--variant", "both"],
            "--variant takes",
        ),
    ] {
        let mut all = vec![
            "simulate",
            "models/quad_tank.nmpc",
            "--scenario",
            "nmpc",
            "--bound",
            "0.00351,1.98",
            "--quiet",
        ];
        all.extend(flags);
        let (code, _, err) = nmpcc(&all);
        assert_eq!(code, 1, "{err}");
        assert!(err.contains(says), "{err}");
    }
}

/// The closed-loop figure has a panel per declared unit (read back from
/// the SVG's titles and axis labels), time in the model's unit, and the
/// inputs drawn held; the JSON carries the units.
#[test]
fn the_plot_has_an_axis_per_unit() {
    let dir = std::env::temp_dir().join(format!("nmpcc_units_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (svg, json) = (dir.join("u.svg"), dir.join("u.json"));
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/external/dompc_cstr.nmpc",
        "--scenario",
        "dompc",
        "--steps",
        "3",
        "--quiet",
        "--plot",
        svg.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    for title in [
        "states [mol/l]",
        "states [degC]",
        "controls [1/h]",
        "controls [kJ/h]",
        "time [h]",
    ] {
        assert!(text.contains(title), "no `{title}` in the figure");
    }
    let run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(run["units"]["time"], "h");
    // The distance drawn divides each deviation by max(1, |setpoint|).
    let r0 = &run["records"][0];
    let by_hand: f64 = (0..4)
        .map(|s| {
            let (x, ss) = (
                r0["x"][s].as_f64().unwrap(),
                r0["setpoint_x"][s].as_f64().unwrap(),
            );
            ((x - ss) / ss.abs().max(1.0)).powi(2)
        })
        .sum();
    assert!((r0["scaled_distance"].as_f64().unwrap() - by_hand).abs() < 1e-12 * by_hand.max(1.0));
    // The same figure as PNG, where the file name says so.
    let png = dir.join("u.png");
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/external/dompc_cstr.nmpc",
        "--scenario",
        "dompc",
        "--steps",
        "3",
        "--quiet",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "a PNG file");
    // The IHDR chunk: 1100 pixels wide, as the SVG.
    assert_eq!(
        u32::from_be_bytes([bytes[16], bytes[17], bytes[18], bytes[19]]),
        1100
    );
    assert_eq!(run["units"]["states"][2], "degC");
    assert_eq!(run["final_state"].as_array().map(Vec::len), Some(4));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Without declared units, variables whose magnitudes differ by more than
/// a factor 100 get panels of their own (a concentration of 0.5 and a
/// temperature of 350 are not drawn on one axis).
#[test]
fn variables_without_units_are_grouped_by_magnitude() {
    let dir = std::env::temp_dir().join(format!("nmpcc_magnitude_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("m.nmpc");
    std::fs::write(
        &model,
        "model m \"two magnitudes\"
state c in [0, 1] init 0.5
state T in [300, 400] init 350
control q in [0, 1] init 0.5
der(c) = q - c
der(T) = 10*(q - 0.5) - 0.1*(T - 350)
cost track = (c - 0.6)^2 + 1e-4*(T - 350)^2
scenario s { horizon = 5  step = 1  objective = track  terminal = none  steps = 3 }
",
    )
    .unwrap();
    let svg = dir.join("m.svg");
    let (code, _, err) = nmpcc(&[
        "simulate",
        model.to_str().unwrap(),
        "--scenario",
        "s",
        "--quiet",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(
        text.matches("states; dashed: setpoint").count(),
        2,
        "two state panels"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A failed solve of a badly scaled model says so, with `check`'s hints.
#[test]
fn a_failed_solve_of_a_badly_scaled_model_suggests_scales() {
    let (code, _, err) = nmpcc(&[
        "solve",
        "models/external/dompc_cstr.nmpc",
        "--scenario",
        "nominal",
        "--option",
        "max_iter=2",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("the model may be badly scaled"), "{err}");
    assert!(err.contains("`scale 1e-4`"), "{err}");
}
