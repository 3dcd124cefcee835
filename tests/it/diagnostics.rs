//! The corpus of bad inputs in tests/bad: each one's diagnostics, as a user sees
//! them, are a snapshot. Files named `warn_*` must compile with warnings only;
//! every other file must fail, and every diagnostic names file, line and column.

use crate::common;

use nmpcc::lang::Options;

fn options_for(name: &str) -> Options {
    if name.starts_with("override_") {
        Options {
            overrides: vec![("NT".to_string(), 3.0)],
        }
    } else {
        Options::default()
    }
}

#[test]
fn bad_inputs() {
    let files = common::files_in("tests/bad", "nmpc");
    assert!(files.len() >= 25, "the corpus has {} files", files.len());
    for rel in files {
        let name = rel
            .trim_start_matches("tests/bad/")
            .trim_end_matches(".nmpc")
            .to_string();
        let compiled = common::compile_repo_file(&rel, &options_for(&name));
        let text = common::rendered(&compiled);
        let errors = compiled.diags.iter().filter(|d| d.is_error()).count();
        if name.starts_with("warn_") {
            assert_eq!(errors, 0, "{rel} should only warn:\n{text}");
            assert!(compiled.model.is_some());
            assert!(!compiled.diags.is_empty(), "{rel} should warn");
        } else {
            assert!(errors > 0, "{rel} should fail but compiled");
            assert!(compiled.model.is_none());
        }
        for d in &compiled.diags {
            let loc = compiled.sources.location(d.span);
            assert!(
                text.contains(&loc),
                "{rel}: the rendering does not name {loc}:\n{text}"
            );
        }
        insta::assert_snapshot!(name, text);
    }
}

/// `check`'s scaling hints: do-mpc's CSTR (concentrations of order 0.5,
/// temperatures 130 degC, a heat duty of 4500 kJ/h) gets the `scale` of each
/// badly scaled variable; with those scales given there is nothing to say,
/// and the tutorial's CSTR (0.5 mol/l, 350 K) spans too little to warn.
#[test]
fn badly_scaled_variables_get_a_scale_suggestion() {
    let rel = "models/external/dompc_cstr.nmpc";
    let hints = nmpcc::pipeline::scaling_diagnostics(&common::model(rel));
    let text: Vec<String> = hints.iter().map(|d| format!("{d:?}")).collect();
    assert_eq!(hints.len(), 3, "{text:?}");
    assert!(
        text.iter()
            .any(|t| t.contains("`Q_dot`") && t.contains("scale 1e-4")),
        "{text:?}"
    );
    assert!(
        text.iter()
            .any(|t| t.contains("`T_R`") && t.contains("scale 1e-2")),
        "{text:?}"
    );
    let scaled = std::fs::read_to_string(common::root().join(rel))
        .unwrap()
        .replace("init -4495.7 unit", "init -4495.7 scale 1e-4 unit")
        .replace("init 134.14 unit", "init 134.14 scale 1e-2 unit")
        .replace("init 130.0 unit", "init 130.0 scale 1e-2 unit");
    let c = common::compile_at(rel, scaled, &Options::default());
    assert!(nmpcc::pipeline::scaling_diagnostics(&c.model.unwrap()).is_empty());
    let tutorial = common::model("docs/tutorial/cstr.nmpc");
    assert!(nmpcc::pipeline::scaling_diagnostics(&tutorial).is_empty());
}

/// An equation written in other units than the rest (here a balance
/// multiplied through by 1e8) gets the `scale` that brings it to the
/// median equation's order; with it given, nothing.
#[test]
fn a_badly_scaled_equation_gets_a_scale_suggestion() {
    let text = |scale: &str| {
        format!(
            "model rows \"one row 1e8 times the others\"
state a in [0, 10] init 1
state b in [0, 10] init 1
algebraic r init 1
control u in [0, 1] init 0.5
der(a) = u - a
der(b) = a - b
1e8*r = 1e8*(a*b) {scale}
"
        )
    };
    let hints = |t: String| {
        let c = common::compile_at("rows.nmpc", t, &Options::default());
        let m = c
            .model
            .clone()
            .unwrap_or_else(|| panic!("{}", common::rendered(&c)));
        nmpcc::pipeline::row_scaling_diagnostics(&m).unwrap()
    };
    let found: Vec<String> = hints(text("")).iter().map(|d| format!("{d:?}")).collect();
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains("scale 1e-8"), "{found:?}");
    assert!(hints(text("scale 1e-8")).is_empty());
}
