//! The model library: every file checks cleanly, and the flat DAE of each model
//! is a snapshot.

use crate::common;

use nmpcc::lang::Options;

#[test]
fn every_model_and_library_file_checks_cleanly() {
    let mut files = common::files_in("models", "nmpc");
    files.extend(common::files_in("models/nlp", "nmpc"));
    assert!(files.len() >= 7 + 25);
    for rel in files {
        let c = common::compile_repo_file(&rel, &Options::default());
        // Hock and Schittkowski publish some starting points outside the
        // bounds (HS013's x = (-2, -2) with x >= 0): the problems keep them,
        // and `check` says so.
        let published_start = |d: &nmpcc::lang::diag::Diagnostic| {
            rel.starts_with("models/nlp/")
                && !d.is_error()
                && d.message.contains("outside its bounds")
        };
        assert!(
            c.diags.iter().all(published_start),
            "{rel}:\n{}",
            common::rendered(&c)
        );
        assert!(c.model.is_some(), "{rel} produced no model");
    }
}

#[test]
fn stdlib_files_are_libraries_that_parse() {
    for rel in common::files_in("stdlib", "nmpc") {
        let text = std::fs::read_to_string(common::root().join(&rel)).unwrap();
        let (file, diags) = nmpcc::lang::parse::parse_file(nmpcc::lang::source::FileId(0), &text);
        assert!(diags.is_empty(), "{rel}: {diags:?}");
        assert!(!file.items.is_empty(), "{rel} is empty");
        // Used from a model, a library compiles with it.
        let file = rel.trim_start_matches("stdlib/");
        let model = format!(
            "model uses_{} \"\"\nuse \"{file}\"\n",
            file.trim_end_matches(".nmpc")
        );
        let c = common::compile_at("models/uses.nmpc", model, &Options::default());
        assert!(
            !c.diags.iter().any(|d| d.is_error()),
            "{rel}:\n{}",
            common::rendered(&c)
        );
    }
}

#[test]
fn flat_dae_snapshots() {
    for rel in common::files_in("models", "nmpc") {
        let c = common::compile_repo_file(&rel, &Options::default());
        let model = c.model.expect("compiles");
        let name = rel
            .trim_start_matches("models/")
            .trim_end_matches(".nmpc")
            .to_string();
        insta::assert_snapshot!(format!("dae_{name}"), model.to_string());
    }
}

#[test]
fn distillation_train_has_the_thesis_size() {
    let c = common::compile_repo_file("models/distillation_train.nmpc", &Options::default());
    let s = c.model.expect("compiles").summary();
    assert_eq!(s.states, 246);
    assert_eq!(s.controls, 8);
    // Per column: y 2*40, V 40, L 40.
    assert_eq!(s.algebraics, 2 * 160);
    assert_eq!(s.equations, s.states + s.algebraics);
}

#[test]
fn hock_schittkowski_set_states_published_optima() {
    let files = common::files_in("models/nlp", "nmpc");
    let hs: Vec<&String> = files.iter().filter(|f| f.contains("/hs")).collect();
    assert!(hs.len() >= 25, "{} HS problems", hs.len());
    assert!(files.iter().any(|f| f.ends_with("/hs071.nmpc")));
    for rel in hs {
        let text = std::fs::read_to_string(common::root().join(rel)).unwrap();
        let line = text
            .lines()
            .find(|l| l.contains("optimum:"))
            .unwrap_or_else(|| panic!("{rel} states no optimum"));
        let value = line.split("optimum:").nth(1).unwrap().trim();
        assert!(
            value.parse::<f64>().is_ok(),
            "{rel}: optimum `{value}` is not a number"
        );
        let c = common::compile_repo_file(rel, &Options::default());
        assert!(c.model.expect("compiles").objective.is_some(), "{rel}");
    }
}

#[test]
fn param_overrides_change_the_model() {
    let opts = Options {
        overrides: vec![("NT".to_string(), 11.0), ("NF".to_string(), 6.0)],
    };
    let c = common::compile_repo_file("models/distillation_train.nmpc", &opts);
    let s = c.model.expect("compiles").summary();
    // 2 columns * 11 stages * (M + 2 x).
    assert_eq!(s.states, 2 * 11 * 3);
}

#[test]
fn every_example_in_the_language_reference_parses() {
    let doc = std::fs::read_to_string(common::root().join("docs/language.md")).unwrap();
    let mut blocks = 0;
    let mut rest = doc.as_str();
    while let Some(start) = rest.find("```nmpc\n") {
        let body = &rest[start + 8..];
        let end = body.find("```").expect("closed code block");
        let code = &body[..end];
        let (_, diags) = nmpcc::lang::parse::parse_file(nmpcc::lang::source::FileId(0), code);
        assert!(
            diags.is_empty(),
            "example does not parse:\n{code}\n{diags:?}"
        );
        blocks += 1;
        rest = &body[end..];
    }
    assert!(blocks >= 10, "{blocks} examples");
}

/// Tables of a two-index parameter: nested rows, tuple keys, keyed rows
/// of positional columns, and the flat row-major list all give the same
/// values.
#[test]
fn two_index_tables_nest_key_by_tuples_or_list_row_major() {
    let text = "model t2d
set I = 1..2
set J = {A, B, C}
param a[I, J] = [[1, 2, 3], [4, 5, 6]]
param b[I, J] = [(1, A): 1, (1, B): 2, (1, C): 3, (2, A): 4, (2, B): 5, (2, C): 6]
param c[I, J] = [1: [A: 1, B: 2, C: 3], 2: [4, 5, 6]]
param d[I, J] = [1, 2, 3, 4, 5, 6]
var x in [0, 1] init 0.5
minimize f = x + sum{i in I, j in J} (a[i, j] + b[i, j] + c[i, j] + d[i, j])
";
    let c = common::compile_at("t2d.nmpc", text.into(), &Options::default());
    let Some(m) = c.model.as_ref() else {
        panic!("{}", common::rendered(&c));
    };
    for p in ["a", "b", "c", "d"] {
        let values: Vec<f64> = ["1,A", "1,B", "1,C", "2,A", "2,B", "2,C"]
            .iter()
            .map(|k| {
                let name = format!("{p}[{k}]");
                m.params
                    .iter()
                    .find(|q| q.name == name)
                    .unwrap_or_else(|| panic!("{name}"))
                    .value
            })
            .collect();
        assert_eq!(values, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0], "{p}");
    }
}

/// `compile --emit dae` prints a model in the language, and it reads back as
/// the same flat model (printed again, the same text): every library model,
/// and one with every kind of declaration and scenario setting.
#[test]
fn every_printed_model_reads_back_to_the_same_model() {
    let mut files = common::files_in("models", "nmpc");
    files.extend(common::files_in("models/nlp", "nmpc"));
    files.extend(common::files_in("models/external", "nmpc"));
    files.push("tests/data/solver_settings.nmpc".into());
    files.push("tests/data/every_function.nmpc".into());
    let every_setting = "model every_setting
param k = 2
param w[i in 1..2] = [1, 2]
state x in [0, 5] init 1 scale 2 unit \"mol/l\"
state y[i in 1..2] in [0, 3] soft 10 init 0.5
algebraic z guess 1
control u in [0, 3] init 1 scale 0.5
disturbance d init 1
der(x) = -k*x + u + d - z
der(y[i]) = -w[i]*y[i] + x for i in 1..2
z = x^2 scale 10
cost tracking = (x - ss(x))^2 + 0.1*(u - ss(u))^2
terminal cost psi = 5*(x - ss(x))^2
cost economic = -u*x
constraint band: 0.1 <= x*u <= 10 soft 3 scale 0.25
constraint top: y[i] <= 2.5 soft for i in 1..2
setpoint = steady({u = 1})
point start = steady({u = 2})
scenario all \"every setting\" {
  horizon = 5
  step = 0.5
  collocation = 2
  steps = 4
  seed = 3
  objective = tracking + 0.5*psi
  terminal = soft_endpoint
  penalty = 100
  initial = start
  reset at 2 = {x = 2}
  noise = normal(0, 0.01)
  disturbance at 1 = {d = 1.5}
  disturbance_noise = {d = uniform(-0.1, 0.1)}
  stage_cost = element_start
  guess = linear
  solver = {max_iter = 100, nlp_scaling_method = \"user-scaling\"}
}
scenario eco extends all { objective = economic; stabilizing = sc(tracking, delta = 0.9) }
scenario region extends all { terminal = qih(rho_x = 1, rho_u = 2, samples = 50, radius = 0.1, sigma = spectral_radius); setpoint at 3 = {x = 0.5, u = 1} }
";
    let mut texts: Vec<(String, String)> = files
        .iter()
        .map(|rel| {
            let text = std::fs::read_to_string(common::root().join(rel)).unwrap();
            (rel.clone(), text)
        })
        .collect();
    texts.push(("models/every_setting.nmpc".into(), every_setting.into()));
    for (rel, text) in texts {
        let first = common::compile_at(&rel, text, &Options::default());
        let Some(model) = first.model.as_ref() else {
            panic!("{rel}:\n{}", common::rendered(&first));
        };
        let printed = model.to_string();
        let again = common::compile_at(&rel, printed.clone(), &Options::default());
        let Some(reread) = again.model.as_ref() else {
            panic!(
                "{rel}: the printed model does not read back:\n{}\n{printed}",
                common::rendered(&again)
            );
        };
        assert_eq!(reread.to_string(), printed, "{rel}: printed twice differs");
        assert_eq!(reread.vars.len(), model.vars.len(), "{rel}");
        assert_eq!(reread.equations.len(), model.equations.len(), "{rel}");
    }
}

/// A defined expression (`let`) is inlined: the model with it is the model
/// with its text written out, in equations, costs and constraints, in a
/// block too; a named objective is usable in a constraint (HS104's f).
#[test]
fn a_defined_expression_is_its_inlined_text() {
    let with_let = "model tank \"a tank\"
block tank {
  param k = 0.5
  state h in [0, 10] init 1
  control qin in [0, 2] init 0.5
  let qout = k*sqrt(h)
  der(h) = qin - qout
  cost c = (qout - 0.4)^2
}
instance t = tank()
let level = t.h + 0
constraint high: level <= 9
cost total = t.c
scenario s { horizon = 3  step = 1  objective = total }
";
    let inlined = "model tank \"a tank\"
block tank {
  param k = 0.5
  state h in [0, 10] init 1
  control qin in [0, 2] init 0.5
  der(h) = qin - k*sqrt(h)
  cost c = (k*sqrt(h) - 0.4)^2
}
instance t = tank()
constraint high: t.h + 0 <= 9
cost total = t.c
scenario s { horizon = 3  step = 1  objective = total }
";
    let flat = |text: &str| {
        let c = common::compile_at("tank.nmpc", text.to_string(), &Options::default());
        let m = c
            .model
            .as_ref()
            .unwrap_or_else(|| panic!("{}", common::rendered(&c)));
        m.to_string()
    };
    assert_eq!(flat(with_let), flat(inlined));
    // A scenario's objective may name a file-scope `let`: it is then a
    // stage cost of that name, the same as written as a cost.
    let named = |decl: &str| {
        let text = format!(
            "{with_let}{decl} effort = t.qin^2\nscenario e {{ horizon = 3  step = 1  objective = total + effort }}\n"
        );
        let c = common::compile_at("tank.nmpc", text, &Options::default());
        c.model
            .as_ref()
            .unwrap_or_else(|| panic!("{}", common::rendered(&c)))
            .to_string()
    };
    assert_eq!(named("let"), named("cost"));
    let hs104 = common::model("models/nlp/hs104.nmpc");
    assert_eq!(
        hs104.constraints.last().map(|c| (c.lo, c.hi)),
        Some((0.1, 4.2))
    );
    assert_eq!(
        hs104.constraints.last().map(|c| c.expr.clone()),
        hs104.objective.map(|o| o.expr)
    );
}
