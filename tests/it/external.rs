//! Models written by other people (models/external, tests/external): the
//! solver must do on them what IPOPT does.

use crate::common;

use common::{ipopt_nl, nmpcc, nmpcc_json};

/// The two CSTRs nobody in this project wrote, each scenario's first NLP
/// (do-mpc's with and without its input-change penalty).
const CSTRS: [(&str, &str); 3] = [
    ("models/external/dompc_cstr.nmpc", "nominal"),
    ("models/external/dompc_cstr.nmpc", "dompc"),
    ("models/external/vdv_cstr_kj.nmpc", "tracking"),
];

/// IPOPT (exact bounds) on a scenario's NLP as `compile --emit nl` writes it
/// into `dir`: its JSON line.
fn ipopt_on_export(file: &str, scenario: &str, dir: &std::path::Path) -> serde_json::Value {
    let nl = dir.join(format!("{scenario}.nl"));
    let (code, _, err) = nmpcc(&[
        "compile",
        file,
        "--scenario",
        scenario,
        "--emit",
        "nl",
        "-o",
        nl.to_str().unwrap_or_default(),
    ]);
    assert_eq!(code, 0, "{file}: {err}");
    ipopt_nl(&nl)
}

#[test]
fn the_external_cstrs_solve_to_ipopts_optimum_in_ipopts_iterations() {
    let dir = std::env::temp_dir().join(format!("nmpcc_external_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (file, scenario) in CSTRS {
        let ours = nmpcc_json(&["solve", file, "--scenario", scenario]);
        assert_eq!(ours["status"], "optimal", "{file}: {ours}");
        let ipopt = ipopt_on_export(file, scenario, &dir);
        assert_eq!(ipopt["status"], "Solve_Succeeded", "{file}: {ipopt}");
        let (f, g) = (
            ours["objective"].as_f64().unwrap(),
            ipopt["objective"].as_f64().unwrap(),
        );
        assert!(
            (f - g).abs() <= 1e-8 * g.abs().max(1.0),
            "{file}: {f} against IPOPT's {g}"
        );
        let (k, l) = (
            ours["iterations"].as_u64().unwrap(),
            ipopt["iterations"].as_u64().unwrap(),
        );
        assert!(
            k <= l + l / 10,
            "{file}: {k} iterations against IPOPT's {l}"
        );
    }
}

#[test]
fn the_external_cstrs_closed_loops_end_every_nlp_optimal() {
    for (file, scenario) in CSTRS {
        let (code, out, err) = nmpcc(&["simulate", file, "--scenario", scenario, "--quiet"]);
        assert_eq!(code, 0, "{file}: {err}");
        let summary: serde_json::Value = serde_json::from_str(&out).unwrap();
        let steps = summary["steps"].as_u64().unwrap();
        assert!(steps >= 20, "{file}: {steps} steps");
        assert_eq!(summary["failures"], 0, "{file}: {summary}");
        assert_eq!(
            summary["statuses"]["optimal"].as_u64(),
            Some(steps),
            "{file}: {summary}"
        );
        // IPOPT re-solves such warm steps in tens of iterations, not hundreds.
        assert!(
            summary["iterations"]["mean"].as_f64().unwrap() < 30.0,
            "{file}: {summary}"
        );
    }
}

/// do-mpc's own closed loop of its CSTR example (its MPC with `set_rterm`
/// and its CVODES simulator, nominal; `benches/dompc_cstr.py` ran it into
/// tests/external/dompc_cstr_closed_loop.csv) against nmpcc's `dompc`
/// scenario: the same 50 states and moves, to the solvers' tolerances.
#[test]
fn do_mpcs_cstr_closed_loop_is_do_mpcs() {
    let dir = std::env::temp_dir().join(format!("nmpcc_dompc_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let (code, _, err) = nmpcc(&[
        "simulate",
        "models/external/dompc_cstr.nmpc",
        "--scenario",
        "dompc",
        "--quiet",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let table = |path: &std::path::Path| -> Vec<std::collections::HashMap<String, f64>> {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        lines
            .map(|l| {
                // nmpcc's header gives units: `C_b [mol/l]`.
                header
                    .iter()
                    .map(|h| h.split(" [").next().unwrap_or(h))
                    .zip(l.split(','))
                    .filter_map(|(h, v)| Some((h.to_string(), v.parse().ok()?)))
                    .collect()
            })
            .collect()
    };
    let ours = table(&csv);
    let theirs = table(&common::root().join("tests/external/dompc_cstr_closed_loop.csv"));
    assert_eq!(theirs.len(), 50);
    // Absolute tolerances per variable (mol/l, degC, 1/h, kJ/h), about
    // twice the differences measured (docs/results.md). Q_dot is the
    // optimum's weak direction (its move costs 1e-3 (ΔQ/2000)²): do-mpc's
    // own run moves by 20 kJ/h when IPOPT's tol goes from 1e-8 to 1e-12.
    let tolerance = [
        ("C_a", 1e-5),
        ("C_b", 1e-5),
        ("T_R", 0.05),
        ("T_K", 0.05),
        ("F", 0.03),
        ("Q_dot", 40.0),
    ];
    for (a, b) in ours.iter().zip(&theirs) {
        for (name, tol) in tolerance {
            let (x, y) = (a[name], b[name]);
            assert!(
                (x - y).abs() <= tol,
                "step {}: {name} {x} against do-mpc's {y}",
                b["step"]
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The check of every factorization's inertia against the eigenvalues
/// (`check_inertia`), on the two CSTRs whose KKT matrices defeated the
/// unpivoted factorization, and on the Hock–Schittkowski set.
#[test]
fn the_inertia_agrees_with_the_eigenvalues_on_every_factorization() {
    let mut runs: Vec<Vec<&str>> = CSTRS
        .iter()
        .map(|(file, scenario)| vec!["solve", *file, "--scenario", *scenario])
        .collect();
    let hs = common::files_in("models/nlp", "nmpc");
    runs.extend(hs.iter().map(|f| vec!["solve", f.as_str()]));
    let mut checked = 0;
    for mut args in runs {
        args.extend(["--option", "check_inertia=yes"]);
        let (_, out, err) = nmpcc(&[args.as_slice(), &["--json"]].concat());
        let v: serde_json::Value =
            serde_json::from_str(&out).unwrap_or_else(|_| panic!("{args:?}: {err}"));
        let checks = &v["inertia_checks"];
        assert_eq!(checks["disagreed"], 0, "{args:?}: {checks}");
        checked += checks["checked"].as_u64().unwrap();
    }
    assert!(checked > 500, "only {checked} factorizations checked");
}

/// The factor IPOPT scaled `nl`'s objective by, read off its log (the scaled
/// against the unscaled objective).
fn ipopts_objective_scaling(nl: &str, log: &std::path::Path) -> f64 {
    let out = std::process::Command::new("python3")
        .args(["benches/ipopt_nl.py", nl, "--log", log.to_str().unwrap()])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("python3 (pip install casadi)");
    assert!(
        out.status.success(),
        "{nl}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(log).unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("Objective...."))
        .unwrap_or_else(|| panic!("{nl}: no objective line in IPOPT's log"));
    let nums: Vec<f64> = line
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    nums[0] / nums[1]
}

/// IPOPT's gradient-based scaling of the objective on corpus problems whose
/// gradients exceed nlp_scaling_max_gradient; nmpcc's factor is the same.
#[test]
fn the_objective_scaling_is_ipopts() {
    let dir = std::env::temp_dir().join(format!("nmpcc_scaling_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["hs099", "cute_avion2", "williams_otto", "cute_palmer1"] {
        let nl = format!("tests/external/nl/{name}.nl");
        let ours = nmpcc_json(&["solve", &nl]);
        let factor = ours["objective_scaling"].as_f64().unwrap();
        let ipopt = ipopts_objective_scaling(&nl, &dir.join(format!("{name}.log")));
        assert!(
            (factor - ipopt).abs() <= 1e-6 * ipopt.abs(),
            "{name}: nmpcc scales the objective by {factor}, IPOPT by {ipopt}"
        );
        assert!(factor < 1.0, "{name}: a problem that needs no scaling");
    }
}

/// IPOPT counts the elastic slacks' penalty (1e4 in the quad tank) in the
/// objective's gradient scaling; nmpcc does so only with
/// `nlp_scaling_elastic=yes`, and then by IPOPT's factor on the `.nl`
/// export of the same NLP, to the same optimum.
#[test]
fn with_nlp_scaling_elastic_the_objective_scaling_counts_the_penalties_as_ipopts() {
    let dir = std::env::temp_dir().join(format!("nmpcc_elastic_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let nl = dir.join("quad_tank.nl");
    let nl = nl.to_str().unwrap();
    let file = "models/quad_tank.nmpc";
    let (code, _, err) = nmpcc(&[
        "compile",
        file,
        "--emit",
        "nl",
        "--scenario",
        "nmpc",
        "-o",
        nl,
    ]);
    assert_eq!(code, 0, "{err}");
    let solve = |elastic: &str| {
        let option = format!("nlp_scaling_elastic={elastic}");
        nmpcc_json(&["solve", file, "--scenario", "nmpc", "--option", &option])
    };
    let (without, with) = (solve("no"), solve("yes"));
    let factor = |v: &serde_json::Value| v["objective_scaling"].as_f64().unwrap();
    let ipopt = ipopts_objective_scaling(nl, &dir.join("quad_tank.log"));
    assert!(
        (factor(&with) - ipopt).abs() <= 1e-9 * ipopt,
        "with the option nmpcc scales by {}, IPOPT by {ipopt}",
        factor(&with)
    );
    assert!(
        factor(&without) > 10.0 * ipopt,
        "without the option the penalty must not set the factor: {}",
        factor(&without)
    );
    for v in [&without, &with] {
        assert_eq!(v["status"], "optimal", "{v}");
    }
    let (a, b) = (
        without["objective"].as_f64().unwrap(),
        with["objective"].as_f64().unwrap(),
    );
    assert!((a - b).abs() <= 1e-6 * a.abs(), "objectives {a} and {b}");
}

/// Every built-in function in one collocated NLP: IPOPT on nmpcc's `.nl`
/// export reaches nmpcc's optimum (the functions are written out and
/// differentiated by two independent implementations).
#[test]
fn every_function_solves_to_ipopts_optimum() {
    let dir = std::env::temp_dir().join(format!("nmpcc_every_function_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = "tests/data/every_function.nmpc";
    let ours = nmpcc_json(&["solve", model, "--scenario", "s"]);
    assert_eq!(ours["status"], "optimal");
    let theirs = ipopt_on_export(model, "s", &dir);
    assert_eq!(theirs["status"], "Solve_Succeeded", "{theirs}");
    let (a, b) = (
        ours["objective"].as_f64().unwrap(),
        theirs["objective"].as_f64().unwrap(),
    );
    assert!(
        (a - b).abs() <= 1e-8 * b.abs().max(1.0),
        "nmpcc {a}, IPOPT {b}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// IPOPT's `c` and `d` scaling vectors (its log at print level 8) against
/// nmpcc's gradient-based row factors, equalities and inequalities each in
/// row order; a vector IPOPT does not print is all ones. One deliberate
/// difference: where the Jacobian at the start has non-finite entries
/// (`idaes_flash` starts at T = 0 K), IPOPT computes no row factors at all,
/// nmpcc scales each row by its finite entries (17 iterations there against
/// IPOPT's 53); the test checks that IPOPT says so.
#[test]
fn the_row_scaling_is_ipopts() {
    let script = "import sys\n\
sys.path.insert(0, 'benches')\n\
from ipopt_nl import without_comments\n\
import casadi as ca\n\
b = ca.NlpBuilder(); b.import_nl(without_comments(sys.argv[1]))\n\
x = ca.vertcat(*b.x)\n\
s = ca.nlpsol('s', 'ipopt', {'x': x, 'f': b.f, 'g': ca.vertcat(*b.g)}, {'ipopt.print_level': 0, 'print_time': False, 'ipopt.output_file': sys.argv[2], 'ipopt.file_print_level': 8, 'ipopt.max_iter': 0})\n\
s(x0=b.x_init, lbx=b.x_lb, ubx=b.x_ub, lbg=b.g_lb, ubg=b.g_ub)\n";
    let dir = std::env::temp_dir().join(format!("nmpcc_rowscaling_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut scaled_rows = 0;
    for name in [
        "hs099",
        "cute_avion2",
        "williams_otto",
        "hs116",
        "idaes_flash",
    ] {
        let nl = format!("tests/external/nl/{name}.nl");
        let log = dir.join(format!("{name}.log"));
        let out = std::process::Command::new("python3")
            .args(["-c", script, &nl, log.to_str().unwrap()])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .expect("python3 (pip install casadi)");
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(&log).unwrap();
        let vector = |label: &str| -> Vec<f64> {
            text.lines()
                .filter(|l| l.starts_with(label) && l.contains("]="))
                .filter_map(|l| l.rsplit('=').next().and_then(|v| v.trim().parse().ok()))
                .collect()
        };
        let (c, d) = (vector("c scaling vector["), vector("d scaling vector["));
        if name == "idaes_flash" {
            assert!(
                text.contains("Error evaluating Jacobian of equality constraints at user provided starting point"),
                "{name}: IPOPT evaluated its Jacobian after all"
            );
            continue;
        }

        let p = nmpcc::nl::read(&nl).expect("readable");
        let code = common::code(&p.model);
        let mut nlp = nmpcc::transcribe::StaticNlp::new(&code);
        let (_, _, gl, gu) = nmpcc::solve::Problem::bounds(&nlp);
        let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
        let (mut eq, mut ineq) = (Vec::new(), Vec::new());
        for (i, f) in sol.row_scaling.iter().enumerate() {
            if gl[i] == gu[i] {
                eq.push(*f)
            } else {
                ineq.push(*f)
            }
        }
        for (ours, theirs, what) in [(&eq, &c, "c"), (&ineq, &d, "d")] {
            let theirs = if theirs.is_empty() {
                vec![1.0; ours.len()]
            } else {
                theirs.clone()
            };
            assert_eq!(ours.len(), theirs.len(), "{name}: {what} vector length");
            for (a, b) in ours.iter().zip(&theirs) {
                assert!(
                    (a - b).abs() <= 1e-9 * b,
                    "{name}: {what} factor {a}, IPOPT {b}"
                );
                scaled_rows += usize::from(*b < 1.0);
            }
        }
    }
    assert!(
        scaled_rows > 10,
        "only {scaled_rows} rows are scaled: the test checks little"
    );
}
