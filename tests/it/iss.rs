//! ISS bounds (thesis 3.4): the formulas on the thesis's own fits (the
//! spec's derived values), the scalar system's closed loop inside β and γ,
//! and the sampling: shards merged and a resumed run equal one run, bit for
//! bit; the fitted bounds hold for every sample.

use crate::common::{nmpcc, nmpcc_json};
use serde_json::Value;

const CSTR: &str = "models/cstr_abcd.nmpc";

/// The CSTR's γ of every row, by (σ, ε1).
fn gammas(v: &Value) -> Vec<(String, f64, Option<f64>)> {
    v["bounds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["sigma"].as_str().unwrap().to_string(),
                r["eps1"].as_f64().unwrap(),
                r["gamma"].as_f64(),
            )
        })
        .collect()
}

#[test]
fn the_cstrs_gamma_from_the_thesiss_fits_on_the_command_line() {
    let thesis = [
        "iss",
        CSTR,
        "--scenario",
        "iss_noise",
        "--params",
        "1.4,2.2,2.9,1.85",
        "--slope",
        "5.4,0.24",
        "--alpha3",
        "1,2",
        "--eps1",
        "0.7,0.9,0.999999",
    ];
    let v = nmpcc_json(&thesis);
    // w̄ from the scenario's noise: 0.1 |x_ss| (the noise box's half-widths).
    assert!((v["w_bar"].as_f64().unwrap() - 0.20060).abs() < 1e-4);
    let want = [(0.7, 1.0631), (0.9, 0.9727), (0.999999, 0.9371)];
    for (sigma, eps1, gamma) in gammas(&v) {
        if sigma == "approximate" {
            let (_, g) = want.iter().find(|(e, _)| *e == eps1).unwrap();
            assert!((gamma.unwrap() - g).abs() < 5e-4, "{eps1}: {gamma:?}");
        } else {
            // r* = 1.91 lies beyond the sampled box's corner (1.003).
            assert_eq!(gamma, None, "{eps1}");
        }
    }
    // The thesis's guaranteed 6.326 needs l_w w̄ = 1 and r up to 6.05.
    let mut wide = thesis[..thesis.len() - 2].to_vec();
    wide.extend([
        "--sigma",
        "guaranteed",
        "--w-bar",
        "1",
        "--r-max",
        "10",
        "--eps1",
        "0.999999",
    ]);
    let v = nmpcc_json(&wide);
    let g = v["bounds"][0]["gamma"].as_f64().unwrap();
    assert!((g - 6.3256).abs() < 1e-3, "{g}");
}

#[test]
fn the_scalar_systems_closed_loop_stays_within_beta_and_gamma() {
    let run = |scenario: &str, eps1: &str| {
        nmpcc_json(&[
            "iss",
            "models/scalar_lqr.nmpc",
            "--scenario",
            scenario,
            "--params",
            "2,2,2,2",
            "--alpha3",
            "1.11111111,2",
            "--slope",
            "4,0",
            "--eps1",
            eps1,
            "--eps2",
            "0.999999",
            "--sigma",
            "guaranteed",
            "--r-max",
            "100",
            "--closed-loop",
        ])
    };
    // Figure 3.1: uniform noise, γ = 6 and 4.5 (the spec's derived values).
    let v = run("lqr_noise", "0.6,0.8");
    let g: Vec<f64> = gammas(&v).iter().map(|r| r.2.unwrap()).collect();
    assert!(
        (g[0] - 6.0).abs() < 1e-4 && (g[1] - 4.5).abs() < 1e-4,
        "{g:?}"
    );
    assert_eq!(v["bounds"][0]["k0"], 5);
    assert_eq!(v["bounds"][1]["k0"], 14);
    assert_eq!(v["closed_loop"]["violations"], serde_json::json!([0, 0]));
    // Figure 3.2: w_k = 1, the loop settles at 3 against γ = 3.6.
    let v = run("lqr_worst", "0.999999");
    let g = v["bounds"][0]["gamma"].as_f64().unwrap();
    assert!((g - 3.6).abs() < 1e-4, "{g}");
    let d = v["closed_loop"]["distance"].as_array().unwrap();
    assert!((d.last().unwrap().as_f64().unwrap() - 3.0).abs() < 1e-3);
}

/// The data lines of a samples file, sorted (they are written as solved).
fn rows(path: &std::path::Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines: Vec<String> = text.lines().skip(2).map(str::to_string).collect();
    lines.sort_by_key(|l| l.split(',').next().unwrap().parse::<usize>().unwrap());
    lines
}

fn sample(out: &std::path::Path, extra: &[&str]) -> Value {
    let out = out.to_string_lossy().to_string();
    let mut args = vec![
        "iss",
        CSTR,
        "--scenario",
        "iss_noise",
        "--samples",
        "24",
        "--seed",
        "5",
        "--out",
        &out,
        "--quiet",
        "--sigma",
        "approximate",
        "--eps1",
        "0.7",
    ];
    args.extend(extra);
    let (code, stdout, err) = nmpcc(&[args.as_slice(), &["--json"]].concat());
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&stdout).unwrap_or(Value::Null)
}

#[test]
fn shards_merged_and_a_resumed_run_equal_one_run_bit_for_bit() {
    let dir = std::env::temp_dir().join(format!("nmpcc_iss_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let whole = dir.join("whole.csv");
    let one = sample(&whole, &["--threads", "2"]);
    // Three shards, one thread each, then fitted together.
    let shards: Vec<_> = (1..=3).map(|k| dir.join(format!("shard{k}.csv"))).collect();
    for (k, path) in shards.iter().enumerate() {
        let shard = format!("{}/3", k + 1);
        sample(path, &["--threads", "1", "--shard", &shard]);
    }
    let merged_rows: Vec<String> = {
        let mut all: Vec<String> = shards.iter().flat_map(|p| rows(p)).collect();
        all.sort_by_key(|l| l.split(',').next().unwrap().parse::<usize>().unwrap());
        all
    };
    assert_eq!(merged_rows, rows(&whole));
    let names: Vec<String> = shards
        .iter()
        .map(|p| p.to_string_lossy().to_string())
        .collect();
    let mut fit = vec!["--fit"];
    fit.extend(names.iter().map(String::as_str));
    let merged = sample(&dir.join("unused.csv"), &fit);
    assert_eq!(merged["fits"], one["fits"]);
    assert_eq!(merged["bounds"], one["bounds"]);
    // Stopped after 10 samples, in the middle of the 11th line: resumed.
    let text = std::fs::read_to_string(&whole).unwrap();
    let cut: Vec<&str> = text.lines().take(12).collect();
    let partial = dir.join("partial.csv");
    let last = text.lines().nth(12).unwrap();
    std::fs::write(
        &partial,
        format!("{}\n{}", cut.join("\n"), &last[..last.len() / 2]),
    )
    .unwrap();
    let resumed = sample(&partial, &[]);
    assert_eq!(rows(&partial), rows(&whole));
    assert_eq!(resumed["bounds"], one["bounds"]);
    // Another sample set in the same file is refused.
    let (code, _, err) = nmpcc(&[
        "iss",
        CSTR,
        "--scenario",
        "iss_noise",
        "--samples",
        "24",
        "--seed",
        "6",
        "--out",
        &partial.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("holds samples of another set"), "{err}");
    // The fitted lines hold every solved sample.
    let law = |k: &str| {
        let a = &one["fits"][k];
        (a["N"].as_f64().unwrap(), a["mu"].as_f64().unwrap())
    };
    let ((n1, mu1), (n2, mu2)) = (law("alpha1"), law("alpha2"));
    assert!(mu1 >= mu2 - 1e-9);
    let center: Vec<f64> = one["x_ss"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_f64().unwrap())
        .collect();
    for line in rows(&whole) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[1], "optimal", "{line}");
        let v: f64 = f[3].parse().unwrap();
        let x: Vec<f64> = f[5..].iter().map(|s| s.parse().unwrap()).collect();
        let r = x
            .iter()
            .zip(&center)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(n1 * r.powf(mu1) <= v * (1.0 + 1e-9), "{line}");
        assert!(v <= n2 * r.powf(mu2) * (1.0 + 1e-9), "{line}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_iss_settings_are_errors_that_say_what_to_give() {
    let (code, _, err) = nmpcc(&["iss", CSTR, "--scenario", "iss_noise", "--shard", "4/3"]);
    assert_eq!(code, 1);
    assert!(err.contains("--shard takes K/N"), "{err}");
    let (code, _, err) = nmpcc(&[
        "iss",
        "models/cstr_periodic.nmpc",
        "--scenario",
        "tracking",
        "--params",
        "1,2,1,2",
        "--alpha3",
        "1,2",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("has no `noise`: give the noise bound with --w-bar"),
        "{err}"
    );
}
