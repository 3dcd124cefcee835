//! The collocated NLP: its gradient, Jacobian and Hessian (scattered from the
//! per-point kernels) against finite differences of its own values.

mod common;

use nmpcc::expr::kernel::build;
use nmpcc::jit::kernels::Evaluator;
use nmpcc::jit::JitOptions;
use nmpcc::lang::Options;
use nmpcc::solve::Problem;
use nmpcc::transcribe::{scenario::ocp_spec, CollocatedNlp};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

fn check(rel: &str, scenario: &str, horizon: usize) {
    let model = common::compile_repo_file(rel, &Options::default())
        .model
        .unwrap();
    let set = build(&model);
    let ev = Evaluator::new(&set, true, &JitOptions::default()).unwrap();
    let sc = model.scenarios.iter().find(|s| s.name == scenario).unwrap();
    let mut spec = ocp_spec(&model, &set, &ev, sc).unwrap();
    spec.horizon = horizon;
    // A small penalty keeps the objective's magnitude, and the rounding error of
    // its finite differences, small.
    spec.penalty = 1.0;
    let mut nlp = CollocatedNlp::new(&model, &set, &ev, spec).unwrap();
    let (n, m) = (nlp.n(), nlp.m());
    let mut rng = StdRng::seed_from_u64(3);
    let x0 = nlp.initial_point();
    let x: Vec<f64> = x0
        .iter()
        .map(|v| v * (1.0 + rng.gen_range(-0.05..0.05)) + rng.gen_range(-0.01..0.01))
        .collect();
    let lambda: Vec<f64> = (0..m).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let sigma = 0.7;
    let js = nlp.jacobian_structure();
    let hs = nlp.hessian_structure();
    let mut jv = vec![0.0; js.len()];
    nlp.jacobian(&x, &mut jv);
    let mut g = vec![0.0; n];
    nlp.gradient(&x, &mut g);
    let mut hv = vec![0.0; hs.len()];
    nlp.hessian(&x, sigma, &lambda, &mut hv);
    assert!(hs.iter().all(|(r, c)| r >= c));
    // Dense versions.
    let mut jd = vec![vec![0.0; n]; m];
    for (k, &(i, j)) in js.iter().enumerate() {
        jd[i][j] += jv[k];
    }
    let mut hd = vec![vec![0.0; n]; n];
    for (k, &(r, c)) in hs.iter().enumerate() {
        hd[r][c] += hv[k];
        if r != c {
            hd[c][r] += hv[k];
        }
    }
    let tol = |a: f64, b: f64| (a - b).abs() <= 1e-5 * 1f64.max(a.abs()).max(b.abs());
    for j in 0..n {
        let h = 1e-6 * 1f64.max(x[j].abs());
        let mut xp = x.clone();
        let mut xm = x.clone();
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (nlp.objective(&xp), nlp.objective(&xm));
        assert!(
            tol(g[j], (fp - fm) / (2.0 * h)),
            "{rel}: gradient {}: {} vs {}",
            nlp.variable_name(j),
            g[j],
            (fp - fm) / (2.0 * h)
        );
        let (mut cp, mut cm) = (vec![0.0; m], vec![0.0; m]);
        nlp.constraints(&xp, &mut cp);
        nlp.constraints(&xm, &mut cm);
        for i in 0..m {
            let fd = (cp[i] - cm[i]) / (2.0 * h);
            assert!(
                tol(jd[i][j], fd),
                "{rel}: d {}/d {}: {} vs {fd}",
                nlp.constraint_name(i),
                nlp.variable_name(j),
                jd[i][j]
            );
        }
        // Hessian column j from the gradient of the Lagrangian.
        let lag_grad = |nlp: &mut CollocatedNlp, y: &[f64]| {
            let mut gg = vec![0.0; n];
            nlp.gradient(y, &mut gg);
            let mut jj = vec![0.0; js.len()];
            nlp.jacobian(y, &mut jj);
            let mut out: Vec<f64> = gg.iter().map(|v| sigma * v).collect();
            for (k, &(i, c)) in js.iter().enumerate() {
                out[c] += lambda[i] * jj[k];
            }
            out
        };
        let (gp, gm) = (lag_grad(&mut nlp, &xp), lag_grad(&mut nlp, &xm));
        for r in 0..n {
            let fd = (gp[r] - gm[r]) / (2.0 * h);
            assert!(
                tol(hd[r][j], fd),
                "{rel}: Hessian ({}, {}): {} vs {fd}",
                nlp.variable_name(r),
                nlp.variable_name(j),
                hd[r][j]
            );
        }
    }
}

#[test]
fn collocated_derivatives_match_finite_differences() {
    check("models/cstr_periodic.nmpc", "tracking", 3);
    check("models/cstr_abcd.nmpc", "iss_noise", 2);
}
