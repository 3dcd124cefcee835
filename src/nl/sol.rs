//! The AMPL solver protocol's other half: solver options (`nmpcc_options`
//! and `key=value` arguments) and the text `.sol` file ASL's `write_sol`
//! writes, which AMPL and Pyomo read back.

use super::Header;
use crate::model::Sense;
use crate::solve::{Options, Solution, Status, OPTION_NAMES};
use std::fmt::Write;

/// The options only the AMPL interface takes; every other key is one of the
/// solver's, by IPOPT's name ([`OPTION_NAMES`]).
pub(crate) const AMPL_OPTIONS: [(&str, &str); 3] = [
    ("outlev", "the same as print_level"),
    (
        "wantsol",
        "accepted and ignored (nmpcc always writes the .sol file)",
    ),
    (
        "jit",
        "1 native code (default), 0 the interpreter (no compile time)",
    ),
];

/// Solver options as AMPL gives them, and how much to print.
#[derive(Debug, Clone)]
pub struct AmplOptions {
    pub solve: Options,
    /// Native code for the functions (else the interpreter: for large
    /// problems, compiling can take longer than the solve).
    pub jit: bool,
    /// Unknown keys and notes, for a warning each.
    pub warnings: Vec<String>,
}

/// Parse `key=value` words (from `nmpcc_options`, then the command line,
/// later ones winning). Unknown keys are warnings, as AMPL solvers have
/// them; a bad value is an error.
pub fn parse_options<'a>(words: impl IntoIterator<Item = &'a str>) -> Result<AmplOptions, String> {
    let mut o = AmplOptions {
        solve: Options {
            print_level: 1,
            ..Options::default()
        },
        jit: true,
        warnings: Vec::new(),
    };
    for w in words {
        let w = w.trim();
        if w.is_empty() {
            continue;
        }
        let (key, value) = match w.split_once('=') {
            Some((k, v)) => (k.trim(), v.trim().trim_matches('"')),
            None => (w, ""),
        };
        match key {
            "wantsol" => {}
            "jit" => o.jit = value != "0",
            "outlev" => {
                o.solve.set("print_level", value)?;
            }
            _ if OPTION_NAMES.iter().any(|(k, _)| *k == key) => {
                if let Some(note) = o.solve.set(key, value)? {
                    o.warnings.push(note);
                }
            }
            _ => {
                let known: Vec<&str> = OPTION_NAMES
                    .iter()
                    .chain(AMPL_OPTIONS.iter())
                    .map(|(k, _)| *k)
                    .collect();
                let hint = crate::text::closest(key, known.iter().copied())
                    .map(|c| format!(" (did you mean `{c}`?)"))
                    .unwrap_or_default();
                o.warnings.push(format!(
                    "unknown option `{key}` ignored{hint}; nmpcc knows: {}",
                    known.join(", ")
                ));
            }
        }
    }
    Ok(o)
}

/// ASL's `solve_result_num` of a status (the ranges AMPL and Pyomo read:
/// 0-99 solved, 100-199 solved?, 200-299 infeasible, 400-499 limit, 500-599
/// failure), with IPOPT's numbers where IPOPT has the same outcome.
pub(crate) fn solve_result_num(status: Status) -> i32 {
    match status {
        Status::Optimal => 0,
        Status::Acceptable => 1,
        Status::LocallyInfeasible => 200,
        Status::MaxIterations => 400,
        Status::MaxTime => 401,
        Status::LineSearchFailed => 500,
        Status::RestorationFailed => 501,
        Status::EvaluationError => 502,
        Status::SingularKkt => 503,
        Status::Stopped => 504,
    }
}

/// The message line of a status, as a solver prints it.
pub fn status_message(status: Status) -> &'static str {
    match status {
        Status::Optimal => "Optimal Solution Found",
        Status::Acceptable => "Solved To Acceptable Level",
        Status::LocallyInfeasible => {
            "Converged to a locally infeasible point. Problem may be infeasible"
        }
        Status::MaxIterations => "Maximum Number of Iterations Exceeded",
        Status::MaxTime => "Maximum Time Exceeded",
        Status::LineSearchFailed => "Line search failed: no acceptable step",
        Status::RestorationFailed => "Restoration Phase Failed",
        Status::EvaluationError => "Invalid number in a function or derivative",
        Status::SingularKkt => "The KKT matrix could not be corrected",
        Status::Stopped => "Stopped",
    }
}

/// A number as `%.17g` would write it, shortest round trip: what AMPL and
/// Python read back exactly.
fn num(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{v:e}")
    } else if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else {
        format!("{v}")
    }
}

/// The `.sol` file of a solve: message lines, a blank line, the `Options`
/// block with the counts, the constraint multipliers (AMPL's sign: the
/// derivative of the optimal objective with respect to the constraint's
/// bound, i.e. IPOPT's -lambda when minimizing, lambda when maximizing), the
/// primal values, and `objno 0 <solve_result_num>`.
pub fn write(header: &Header, sense: Sense, message: &str, sol: &Solution) -> String {
    let mut out = String::new();
    for line in message.lines() {
        let _ = writeln!(out, "{}", if line.is_empty() { " " } else { line });
    }
    out.push('\n');
    // AMPL's defaults (Pyomo writes them too) when the header has none.
    let mut opts: Vec<i64> = if header.options.is_empty() {
        vec![1, 1, 0]
    } else {
        header.options.clone()
    };
    let vbtol = (opts.get(1) == Some(&3)).then_some(header.vbtol.unwrap_or(0.0));
    if vbtol.is_none() {
        opts.truncate(9);
    }
    out.push_str("Options\n");
    // With vbtol, ASL writes the option count plus 2 and appends vbtol.
    let _ = writeln!(out, "{}", opts.len() + if vbtol.is_some() { 2 } else { 0 });
    for v in &opts {
        let _ = writeln!(out, "{v}");
    }
    let (m, n) = (sol.lambda.len(), sol.x.len());
    let _ = writeln!(out, "{m}\n{m}\n{n}\n{n}");
    if let Some(t) = vbtol {
        let _ = writeln!(out, "{}", num(t));
    }
    let sign = if sense == Sense::Maximize { 1.0 } else { -1.0 };
    for l in &sol.lambda {
        let _ = writeln!(out, "{}", num(sign * l));
    }
    for x in &sol.x {
        let _ = writeln!(out, "{}", num(*x));
    }
    let _ = writeln!(out, "objno 0 {}", solve_result_num(sol.status));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_parse_and_unknown_keys_warn() {
        let o = parse_options("tol=1e-10 max_iter=200 print_level=5 frobnicate=3".split(' '))
            .expect("valid options");
        assert_eq!(o.solve.tol, 1e-10);
        assert_eq!(o.solve.max_iter, 200);
        assert_eq!(o.solve.print_level, 5);
        assert_eq!(o.warnings.len(), 1);
        assert!(o.warnings[0].contains("frobnicate"), "{:?}", o.warnings);
        assert!(parse_options(["tol=abc"]).is_err());
        assert!(parse_options(["max_iter=-1"]).is_err());
        let o = parse_options(["max_cpu_time=2.5", "mu_init=0.01", "bound_relax_factor=0"])
            .expect("valid options");
        assert_eq!(o.solve.max_seconds, 2.5);
        assert_eq!(o.solve.mu_init, 0.01);
        assert_eq!(o.solve.bound_relax, 0.0);
    }

    #[test]
    fn numbers_round_trip() {
        for v in [0.0, 1.0, -2.5, 1e-300, 3.0e20, 0.1, 123456.789, -1e-7] {
            assert_eq!(num(v).parse::<f64>().ok(), Some(v), "{v}");
        }
    }
}
