//! The `.nl` reader: Pyomo's files (text, names, defined variables), the same
//! files in binary, nmpcc's own `.nl` exports read back, located errors, and
//! the command line (`solve FILE.nl`, `nmpcc STUB -AMPL`, `nmpcc -v`).

use crate::common;

use common::nlbin::to_binary;
use nmpcc::model::Expr;
use nmpcc::solve::{Options, Solution, Status};
use std::process::Command;

fn data(name: &str) -> String {
    format!("tests/data/nl/{name}")
}

fn solve(m: &nmpcc::model::Model) -> Solution {
    let code = common::code(m);
    let mut nlp = nmpcc::transcribe::StaticNlp::new(&code);
    nmpcc::solve::solve(&mut nlp, &Options::default(), None)
}

/// Two `solve --json` outputs of the same NLP: the same iterations and
/// objective (1e-9).
fn same_solve(direct: &str, read: &str) {
    let json = |out: &str| -> serde_json::Value { serde_json::from_str(out).expect("json") };
    let (a, b) = (json(direct), json(read));
    assert_eq!(a["iterations"], b["iterations"]);
    let (fa, fb) = (
        a["objective"].as_f64().unwrap_or(f64::NAN),
        b["objective"].as_f64().unwrap_or(0.0),
    );
    assert!((fa - fb).abs() <= 1e-9 * fa.abs().max(1.0), "{fa} vs {fb}");
}

use crate::common::nmpcc;

#[test]
fn pyomo_hs071_reads_with_its_names_and_solves_to_the_published_optimum() {
    let p = nmpcc::nl::read(&data("hs071.nl")).expect("readable");
    let m = &p.model;
    let names: Vec<&str> = m.vars.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["x[1]", "x[2]", "x[3]", "x[4]"]);
    let rows: Vec<&str> = m.constraints.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(rows, ["c1", "c2", "c3", "c4"]);
    assert_eq!(m.objective.as_ref().map(|o| o.name.as_str()), Some("obj"));
    assert_eq!(
        (m.vars[1].lo, m.vars[1].hi, m.vars[1].init),
        (1.0, 5.0, Some(5.0))
    );
    assert_eq!(
        (m.constraints[0].lo, m.constraints[0].hi),
        (25.0, f64::INFINITY)
    );
    assert_eq!((m.constraints[1].lo, m.constraints[1].hi), (40.0, 40.0));
    assert_eq!((m.constraints[3].lo, m.constraints[3].hi), (-10.0, 10.0));
    // The named Expression is a V segment: one shared expression in c3.
    let mut shared = 0;
    m.constraints[2]
        .expr
        .visit(&mut |e| shared += matches!(e, Expr::Shared(_)) as usize);
    assert_eq!(shared, 1);
    // Spans point at the file's lines: the C1 segment is on line 19.
    let loc = p.sources.location(m.constraints[1].span);
    assert!(loc.starts_with("tests/data/nl/hs071.nl:19:"), "{loc}");
    let sol = solve(m);
    assert_eq!(sol.status, Status::Optimal);
    assert!(
        (sol.objective - 17.0140173).abs() < 1e-6,
        "{}",
        sol.objective
    );
}

#[test]
fn every_smooth_function_and_maximize_match_ipopt() {
    // IPOPT 3.14 (CasADi) on the same problem: objective -0.0402964722.
    let p = nmpcc::nl::read(&data("funcs.nl")).expect("readable");
    let m = &p.model;
    assert_eq!(m.vars[6].name, "x[6]");
    assert_eq!(m.constraints[2].name, "c[2]");
    assert_eq!(
        m.objective.as_ref().map(|o| o.sense),
        Some(nmpcc::model::Sense::Maximize)
    );
    let sol = solve(m);
    assert_eq!(sol.status, Status::Optimal);
    // The solver minimizes the negated objective.
    assert!(
        (-sol.objective - -0.0402964722).abs() < 1e-8,
        "{}",
        sol.objective
    );
    let ipopt_x = [
        0.26269799, 0.53951587, 0.12030869, 0.19739557, 0.38941834, 0.52524085, 1.87615384,
        0.1052208,
    ];
    for (a, b) in sol.x.iter().zip(ipopt_x) {
        assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    }
}

#[test]
fn suffixes_initial_duals_and_integers_are_kept_or_named() {
    let text = std::fs::read_to_string(data("suffixes.nl")).expect("file");
    for bytes in [text.clone().into_bytes(), to_binary(&text, false)] {
        let p = nmpcc::nl::read_bytes("suffixes.nl", &bytes, None, None).expect("readable");
        let s = p.scaling.as_ref().expect("scaling_factor kept");
        assert_eq!(s.vars, [2.0, 1.0]);
        assert_eq!(s.cons, [0.5]);
        assert_eq!(s.objective, Some(10.0));
        assert_eq!(p.duals.as_deref(), Some(&[0.25][..]));
        assert!(
            p.warnings
                .iter()
                .any(|w| w.contains("1 variables are integer")),
            "{:?}",
            p.warnings
        );
        assert_eq!(solve(&p.model).status, Status::Optimal);
    }
}

#[test]
fn binary_files_read_as_their_text_and_solve_the_same() {
    for name in ["hs071", "funcs", "suffixes"] {
        let text = std::fs::read_to_string(data(&format!("{name}.nl"))).expect("file");
        let t = nmpcc::nl::read_bytes(name, text.as_bytes(), None, None).expect("text");
        let a = solve(&t.model);
        for big in [false, true] {
            let bin = to_binary(&text, big);
            let b = nmpcc::nl::read_bytes(name, &bin, None, None).expect("binary");
            assert!(b.header.binary);
            assert_eq!(b.model.vars.len(), t.model.vars.len());
            let s = solve(&b.model);
            assert_eq!((s.status, s.iterations), (a.status, a.iterations), "{name}");
            assert_eq!(s.objective, a.objective, "{name}, big-endian {big}");
        }
    }
}

#[test]
fn asl_power_and_logistic_codes_evaluate_as_their_definitions() {
    // f(x) = (x - 1)^2 [o82] + logistic(x) [o79] + 2^x [o83] + x^3 [o81]
    let text =
        "g3 1 1 0\n 1 0 1 0 0\n 0 1\n 0 0\n 0 1 0\n 0 0 0 1\n 0 0 0 0 0\n 0 1\n 0 0\n 0 0 0 0 0\n\
                O0 0\no54\n4\no82\no0\nv0\nn-1\no79\nv0\no83\nn2\nv0\no81\nv0\nn3\n\
                x1\n0 0.5\nb\n3\nG0 1\n0 0\n";
    let p = nmpcc::nl::read_bytes("pow.nl", text.as_bytes(), None, None).expect("readable");
    let code = common::code(&p.model);
    let mut nlp = nmpcc::transcribe::StaticNlp::new(&code);
    let x: f64 = 0.5;
    let want = (x - 1.0).powi(2) + 1.0 / (1.0 + (-x).exp()) + 2f64.powf(x) + x.powi(3);
    let got = nmpcc::solve::Problem::objective(&mut nlp, &[x]);
    assert!((got - want).abs() < 1e-14, "{got} vs {want}");
    let mut g = [0.0];
    nmpcc::solve::Problem::gradient(&mut nlp, &[x], &mut g);
    let s = 1.0 / (1.0 + (-x).exp());
    let dwant = 2.0 * (x - 1.0) + s * (1.0 - s) + 2f64.powf(x) * 2f64.ln() + 3.0 * x * x;
    assert!((g[0] - dwant).abs() < 1e-12, "{} vs {dwant}", g[0]);
    let e = error_of(text.replace("o81\n", "o80\n").as_bytes());
    assert!(e.contains("o80 (signpow) is not supported"), "{e}");
}

/// The message of reading `text` as `bad.nl`.
fn error_of(text: &[u8]) -> String {
    match nmpcc::nl::read_bytes("bad.nl", text, None, None) {
        Ok(_) => panic!("read without error: {}", String::from_utf8_lossy(text)),
        Err(e) => e,
    }
}

#[test]
fn malformed_files_are_errors_at_their_line_or_byte() {
    let good = std::fs::read_to_string(data("hs071.nl")).expect("file");
    let with = |from: &str, to: &str| good.replacen(from, to, 1);
    let e = error_of(with("o2\t#*\n", "o99\n").as_bytes());
    assert!(
        e.starts_with("bad.nl:12:") && e.contains("unknown opcode o99"),
        "{e}"
    );
    let e = error_of(with("o2\t#*\n", "o35\n").as_bytes());
    assert!(e.contains("o35 (if-then-else) is not supported"), "{e}");
    let e = error_of(with("v3\t#x[4]", "v9").as_bytes());
    assert!(
        e.starts_with("bad.nl:18:") && e.contains("out of range"),
        "{e}"
    );
    let e = error_of(&good.as_bytes()[..good.len() / 2]);
    assert!(e.contains("bad.nl:"), "{e}");
    let e = error_of(with(" 4 4 1 1 1", " 400000000 4 1 1 1").as_bytes());
    assert!(e.contains("declares 400000000 variables"), "{e}");
    let e = error_of(with("2 25\t#c1", "5 1 2").as_bytes());
    assert!(e.contains("complementarity"), "{e}");
    let e = error_of(b"x3 1 1 0\n");
    assert!(
        e.starts_with("bad.nl:1:1:") && e.contains("not an .nl file"),
        "{e}"
    );
    let e = error_of(with("C0\t#c1\n", "F0 0 -1 myfunc\nC0\n").as_bytes());
    assert!(e.contains("imports the function `myfunc`"), "{e}");
    // Binary: byte offsets.
    let mut bin = to_binary(&good, false);
    let at = bin.len() - 30;
    bin.truncate(at);
    let e = error_of(&bin);
    assert!(e.starts_with("bad.nl: byte "), "{e}");
}

#[test]
fn nmpcc_reads_its_own_exports_back_to_the_same_solve() {
    let dir = std::env::temp_dir().join(format!("nmpcc-nl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let nl = dir.join("qih.nl").to_string_lossy().into_owned();
    let model = "models/hicks_reactor.nmpc";
    let (code, _, err) = nmpcc(&[
        "compile",
        model,
        "--scenario",
        "qih",
        "--emit",
        "nl",
        "-o",
        &nl,
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, direct, err) = nmpcc(&["solve", model, "--scenario", "qih", "--json"]);
    assert_eq!(code, 0, "{err}");
    let (code, read, err) = nmpcc(&["solve", &nl, "--json"]);
    assert_eq!(code, 0, "{err}");
    same_solve(&direct, &read);
    // A static one: the steady-state NLP.
    let snl = dir.join("steady.nl").to_string_lossy().into_owned();
    let (code, direct, err) = nmpcc(&[
        "steady",
        "models/cstr_abcd.nmpc",
        "--objective",
        "economic",
        "--json",
        "--nl",
        &snl,
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, read, err) = nmpcc(&["solve", &snl, "--json"]);
    assert_eq!(code, 0, "{err}");
    same_solve(&direct, &read);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn solve_an_nl_file_prints_json_with_its_names() {
    let (code, out, err) = nmpcc(&["solve", &data("hs071.nl"), "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["status"], "optimal");
    assert!((v["objective"].as_f64().unwrap_or(0.0) - 17.0140173).abs() < 1e-6);
    assert!(v["variables"]["x[4]"].is_number(), "{out}");
    assert!(v["multipliers"]["c2"].is_number(), "{out}");
    let (code, out, err) = nmpcc(&["check", &data("hs071.nl"), &data("funcs.nl")]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("hs071.nl: .nl problem: 4 variables, 4 constraints"),
        "{out}"
    );
    let (code, _, err) = nmpcc(&["solve", &data("hs071.nl"), "--scenario", "x"]);
    assert_eq!(code, 1);
    assert!(err.contains("no scenarios"), "{err}");
}

#[test]
fn a_malformed_nl_file_exits_1_with_its_location() {
    let dir = std::env::temp_dir().join(format!("nmpcc-nlbad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("bad.nl");
    std::fs::write(&path, "g3 1 1 0\n 2 1 1\n").expect("write");
    let p = path.to_string_lossy().into_owned();
    let (code, _, err) = nmpcc(&["solve", &p]);
    assert_eq!(code, 1);
    assert!(err.contains("bad.nl:3:"), "{err}");
    let (code, _, err) = nmpcc(&["check", &p]);
    assert_eq!(code, 1);
    assert!(err.contains("bad.nl:3:"), "{err}");
    let (code, _, err) = nmpcc(&[&p, "-AMPL"]);
    assert_eq!(code, 1, "{err}");
    assert!(!dir.join("bad.sol").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_ampl_protocol_writes_a_sol_file_with_duals_in_amples_sign() {
    let dir = std::env::temp_dir().join(format!("nmpcc-ampl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::copy(data("hs071.nl"), dir.join("p.nl")).expect("copy");
    let stub = dir.join("p").to_string_lossy().into_owned();
    let out = Command::new(env!("CARGO_BIN_EXE_nmpcc"))
        .args([&stub, "-AMPL", "max_iter=100", "no_such_option=1"])
        .env("nmpcc_options", "tol=1e-9 print_level=5")
        .output()
        .expect("run");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stdout.contains("Optimal Solution Found"), "{stdout}");
    assert!(
        stdout.contains("inf_pr"),
        "the iteration log at print_level 5: {stdout}"
    );
    assert!(
        stderr.contains("unknown option `no_such_option`"),
        "{stderr}"
    );
    let sol = std::fs::read_to_string(dir.join("p.sol")).expect("p.sol written");
    let lines: Vec<&str> = sol.lines().collect();
    let o = lines
        .iter()
        .position(|l| *l == "Options")
        .expect("Options block");
    assert_eq!(&lines[o + 1..o + 8], ["3", "1", "1", "0", "4", "4", "4"]);
    assert_eq!(lines[o + 8], "4");
    let nums: Vec<f64> = lines[o + 9..o + 17]
        .iter()
        .map(|l| l.parse().expect("a number"))
        .collect();
    // AMPL's duals: -lambda when minimizing (c1 >= 25 active: positive).
    assert!((nums[0] - 0.55229366).abs() < 1e-6, "{sol}");
    assert!((nums[1] + 0.16146856).abs() < 1e-6, "{sol}");
    assert!((nums[5] - 4.74299964).abs() < 1e-6, "{sol}");
    assert_eq!(lines[o + 17], "objno 0 0");
    // An infeasible problem still gets its .sol file (and exit code 0).
    let infeasible =
        "g3 1 1 0\n 1 1 1 0 0\n 1 1\n 0 0\n 1 1 1\n 0 0 0 1\n 0 0 0 0 0\n 1 1\n 0 0\n 0 0 0 0 0\n\
                      C0\no5\nv0\nn2\nO0 0\nv0\nr\n2 4\nb\n0 0 1\nJ0 1\n0 0\nG0 1\n0 0\n";
    std::fs::write(dir.join("inf.nl"), infeasible).expect("write");
    let stub = dir.join("inf.nl").to_string_lossy().into_owned();
    let (code, out, err) = nmpcc(&[&stub, "-AMPL"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("infeasible"), "{out}");
    let sol = std::fs::read_to_string(dir.join("inf.sol")).expect("inf.sol written");
    assert!(sol.trim_end().ends_with("objno 0 200"), "{sol}");
    let (code, out, _) = nmpcc(&["-v"]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with(&format!("nmpcc {}", env!("CARGO_PKG_VERSION"))),
        "{out}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A model's `scale` factors travel in its `.nl` export as AMPL's
/// `scaling_factor` suffix, and reading the file back solves the same NLP
/// the same way.
#[test]
fn scale_factors_round_trip_through_the_nl_suffix() {
    let dir = std::env::temp_dir().join(format!("nmpcc-nl-scale-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let text = std::fs::read_to_string("models/external/vdv_cstr_kj.nmpc").expect("model");
    let scaled = text
        .replace(
            "control QK in [-8500, 0] init -1113.5 unit \"kJ/h\"",
            "control QK in [-8500, 0] init -1113.5 unit \"kJ/h\" scale 1e-3",
        )
        .replace(
            "der(TK) = (QK + kw*AR*(T - TK))/(mK*CpK)",
            "der(TK) = (QK + kw*AR*(T - TK))/(mK*CpK) scale 0.5",
        );
    assert_ne!(scaled, text);
    let model = dir.join("vdv_scaled.nmpc");
    std::fs::write(&model, scaled).expect("write");
    let model = model.to_string_lossy().into_owned();
    let nl = dir.join("vdv_scaled.nl").to_string_lossy().into_owned();
    let (code, _, err) = nmpcc(&[
        "compile",
        &model,
        "--scenario",
        "tracking",
        "--emit",
        "nl",
        "-o",
        &nl,
    ]);
    assert_eq!(code, 0, "{err}");
    let p = nmpcc::nl::read(&nl).expect("readable");
    let s = p.scaling.as_ref().expect("scaling_factor written");
    // N = 20 controls, one per interval; the TK equation at 3 points of 20
    // elements.
    assert_eq!(s.vars.iter().filter(|&&d| d == 1e-3).count(), 20);
    assert_eq!(s.cons.iter().filter(|&&d| d == 0.5).count(), 60);
    assert!(s
        .vars
        .iter()
        .chain(&s.cons)
        .all(|&d| d == 1.0 || d == 1e-3 || d == 0.5));
    let json = |out: &str| -> serde_json::Value { serde_json::from_str(out).expect("json") };
    let (code, direct, err) = nmpcc(&["solve", &model, "--scenario", "tracking", "--json"]);
    assert_eq!(code, 0, "{err}");
    let (code, read, err) = nmpcc(&["solve", &nl, "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&direct)["status"], "optimal");
    same_solve(&direct, &read);
    let _ = std::fs::remove_dir_all(&dir);
}
