//! Pyomo solves through nmpcc as an AMPL solver (`SolverFactory('asl:nmpcc')`
//! with nmpcc on PATH): Pyomo writes the `.nl` file, runs `nmpcc STUB -AMPL`,
//! and reads the `.sol` file back. The objective, the point and the duals
//! Pyomo reports must be the known ones. Skipped, saying so, when Pyomo is
//! not importable (`.ci/run` installs it).

use std::path::Path;
use std::process::Command;

/// Runs in Python: each problem of tests/data/nl/make.py through nmpcc; one
/// JSON line of what Pyomo read back.
const SCRIPT: &str = r#"
import json, sys
sys.path.insert(0, "tests/data/nl")
import pyomo.environ as pyo
import make

out = {}
for name in ["hs071", "funcs"]:
    m = getattr(make, name)()
    m.dual = pyo.Suffix(direction=pyo.Suffix.IMPORT)
    solver = pyo.SolverFactory("asl:nmpcc")
    r = solver.solve(m, options={"tol": 1e-9})
    cons = list(m.component_data_objects(pyo.Constraint, active=True))
    out[name] = {
        "termination": str(r.solver.termination_condition),
        "objective": pyo.value(next(m.component_data_objects(pyo.Objective))),
        "x": [pyo.value(v) for v in m.component_data_objects(pyo.Var)],
        "duals": [m.dual[c] for c in cons],
    }
out["version"] = list(pyo.SolverFactory("asl:nmpcc").version())
print(json.dumps(out))
"#;

fn pyomo_available() -> bool {
    Command::new("python3")
        .args(["-c", "import pyomo.environ"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[test]
fn pyomo_solves_hs071_and_a_maximization_through_nmpcc() {
    if !pyomo_available() {
        eprintln!("SKIPPED: pyomo is not importable (pip install pyomo)");
        return;
    }
    let bin = Path::new(env!("CARGO_BIN_EXE_nmpcc"));
    let dir = bin.parent().expect("the binary's folder");
    let path = format!(
        "{}:{}",
        dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("python3")
        .args(["-c", SCRIPT])
        .env("PATH", path)
        .env_remove("nmpcc_options")
        .output()
        .expect("python3 runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout.lines().last().unwrap_or("");
    let v: serde_json::Value = serde_json::from_str(line).expect("JSON from the script");
    let nums = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .map(|a| a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
            .unwrap_or_default()
    };
    // HS071 (published: 17.0140173 at (1, 4.743, 3.82115, 1.37941)); AMPL's
    // duals: +0.5523 for c1 >= 25, -0.1615 for c2 = 40, 0 for the inactive.
    let h = &v["hs071"];
    assert_eq!(h["termination"], "optimal", "{line}");
    assert!(
        close(h["objective"].as_f64().unwrap_or(0.0), 17.0140173, 1e-7),
        "{line}"
    );
    let x = nums(&h["x"]);
    for (a, b) in x.iter().zip([1.0, 4.7429994, 3.8211503, 1.3794082]) {
        assert!(close(*a, b, 1e-6), "x {x:?}");
    }
    let d = nums(&h["duals"]);
    for (a, b) in d.iter().zip([0.55229366, -0.16146856, 0.0, 0.0]) {
        assert!((a - b).abs() < 1e-6, "duals {d:?}");
    }
    // The maximization: IPOPT (CasADi) finds -0.0402964722, with multipliers
    // 0.0533715 and -0.0458025 on the active c3 and c4 (AMPL's sign for a
    // maximum is IPOPT's lambda of the minimized negation).
    let f = &v["funcs"];
    assert_eq!(f["termination"], "optimal", "{line}");
    assert!(
        close(f["objective"].as_f64().unwrap_or(0.0), -0.0402964722, 1e-7),
        "{line}"
    );
    let d = nums(&f["duals"]);
    for (a, b) in d.iter().zip([0.0, 0.0, 0.0533715, -0.0458025]) {
        assert!((a - b).abs() < 1e-6, "duals {d:?}");
    }
    // `nmpcc -v` gives Pyomo the crate's version.
    let version: Vec<String> = v["version"]
        .as_array()
        .map(|a| a.iter().map(|x| x.to_string()).collect())
        .unwrap_or_default();
    let expected: Vec<String> = env!("CARGO_PKG_VERSION")
        .split('.')
        .map(str::to_string)
        .collect();
    assert_eq!(&version[..3], &expected[..], "{line}");
}
