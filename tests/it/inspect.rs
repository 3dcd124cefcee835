//! `nmpcc inspect` output (snapshots) and `nmpcc eval` at a point.

use crate::common;

use nmpcc::expr::kernel::build;
use nmpcc::jit::evaluator::Evaluator;
use nmpcc::jit::JitOptions;
use nmpcc::report;

use crate::common::model;

#[test]
fn inspect_snapshots() {
    for name in ["cstr_periodic", "quad_tank"] {
        let m = model(&format!("models/{name}.nmpc"));
        let set = build(&m);
        insta::assert_snapshot!(
            format!("inspect_derivatives_{name}"),
            report::derivatives(&m, &set, None)
        );
        insta::assert_snapshot!(
            format!("inspect_sparsity_{name}"),
            report::sparsity(&m, &set, None)
        );
    }
}

#[test]
fn select_picks_one_row_with_its_own_second_derivatives() {
    let m = model("models/quad_tank.nmpc");
    let set = build(&m);
    let text = report::derivatives(&m, &set, Some("der(x3)"));
    assert!(text.contains("# kernel dae: 1 of 4 rows"), "{text}");
    assert!(text.contains("d2[F[der(x3)]]/d[x3]d[x3]"), "{text}");
    // The residual is named apart from its variable.
    assert!(text.contains("F[der(x3)] = der(x3) - "), "{text}");
    assert!(!text.contains("F[der(x1)] ="), "{text}");
    assert!(report::selects_something(&set, "tracking"));
    assert!(!report::selects_something(&set, "nothing_here"));
}

#[test]
fn ir_shows_every_kernel_function() {
    let m = model("models/cstr_periodic.nmpc");
    let set = build(&m);
    let opts = JitOptions {
        keep_ir: true,
        ..JitOptions::default()
    };
    let ev = Evaluator::new(&set, true, &opts).unwrap();
    let ir = report::ir(&set, &ev, Some("dae"));
    assert!(ir.contains("; kernel dae hessian"), "{ir}");
    assert!(ir.contains("fmul"), "{ir}");
}

use crate::common::nmpcc;

#[test]
fn eval_at_the_steady_state_of_the_periodic_cstr() {
    for jit in [true, false] {
        let mut args = vec![
            "eval",
            "models/cstr_periodic.nmpc",
            "--at",
            "tests/points/cstr_periodic.json",
            "--json",
        ];
        if !jit {
            args.push("--no-jit");
        }
        let (code, out, err) = nmpcc(&args);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["jit"], jit);
        let dae = &v["kernels"][0];
        assert_eq!(dae["name"], "dae");
        // At (0.5, 0.5, 12) the CSTR is at steady state: residuals 0.
        for row in dae["values"].as_array().unwrap() {
            assert!(row[1].as_f64().unwrap().abs() < 1e-12, "{row}");
        }
        // d der(cA)/d cA = q/V + k = 1.2 + 1.2.
        let j = dae["jacobian"].as_array().unwrap();
        let e = j
            .iter()
            .find(|e| e["row"] == "der(cA)" && e["column"] == "cA")
            .unwrap();
        assert!((e["value"].as_f64().unwrap() - 2.4).abs() < 1e-12);
        // Hessian of 2 F1 - F2: d2/dq dcA of F1 is 1/V, of F2 is 0.
        let h = dae["hessian"].as_array().unwrap();
        let e = h
            .iter()
            .find(|e| e["row"] == "q" && e["column"] == "cA")
            .unwrap();
        assert!((e["value"].as_f64().unwrap() - 2.0 / 10.0).abs() < 1e-12);
        // The economic cost at the steady state is -q (2 cB - 1/2) = -6.
        let econ = v["kernels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|k| k["name"] == "cost economic")
            .unwrap();
        assert!((econ["values"][0][1].as_f64().unwrap() + 6.0).abs() < 1e-12);
    }
}

#[test]
fn eval_reports_missing_and_unknown_names() {
    let (code, _, err) = nmpcc(&[
        "eval",
        "models/cstr_periodic.nmpc",
        "--at",
        "tests/points/cstr_periodic_missing.json",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("does not give"), "{err}");
    assert!(err.contains("cB") && err.contains("ss(q)"), "{err}");
    let (code, _, err) = nmpcc(&[
        "eval",
        "models/cstr_periodic.nmpc",
        "--at",
        "tests/points/cstr_periodic_unknown.json",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("`qq`") && err.contains("did you mean `q`?"),
        "{err}"
    );
    let (code, _, err) = nmpcc(&[
        "eval",
        "models/cstr_periodic.nmpc",
        "--at",
        "tests/points/nope.json",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("cannot read"), "{err}");
}

#[test]
fn inspect_rejects_an_unknown_selection() {
    let (code, _, err) = nmpcc(&[
        "inspect",
        "models/cstr_periodic.nmpc",
        "--select",
        "trackin",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("did you mean `tracking`?"), "{err}");
}

#[test]
fn inspect_and_eval_work_on_every_model() {
    let mut files = common::files_in("models", "nmpc");
    files.extend(common::files_in("models/nlp", "nmpc"));
    for rel in files {
        let m = model(&rel);
        let set = build(&m);
        assert!(!report::derivatives(&m, &set, None).is_empty(), "{rel}");
        assert!(report::sparsity(&m, &set, None).contains("kernel"), "{rel}");
        // A complete point: every input slot by name, at its default value.
        let code = common::code(&m);
        let x = code.set.layout.default_inputs(&m);
        let mut point = serde_json::Map::new();
        for s in 0..set.layout.n_slots() as u32 {
            // Parameters are optional (and may be infinite, which JSON cannot say).
            if !matches!(code.set.layout.slot(s), nmpcc::expr::kernel::Slot::Param(_)) {
                point.insert(
                    code.set.layout.name(&m, s),
                    serde_json::json!(x[s as usize]),
                );
            }
        }
        let (inputs, lambda) = report::eval::parse_point(&code, &serde_json::Value::Object(point))
            .unwrap_or_else(|e| panic!("{rel}: {e}"));
        let rep = report::eval::evaluate(&code, &inputs, &lambda);
        assert_eq!(rep.kernels.len(), code.set.kernels.len(), "{rel}");
        assert!(!report::eval::render(&rep).is_empty());
    }
}
