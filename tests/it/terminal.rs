//! LQR, the one-step map's Jacobians, the nonlinearity bound and eq. 4.16.

use crate::common;

use nalgebra::DMatrix;
use nmpcc::control::plant::{Plant, PlantOptions};
use nmpcc::control::terminal::{self, c_f, dare, fit_bound, lqr_gain};
use nmpcc::lang::Options;
use nmpcc::model::{VarId, VarKind};
use nmpcc::transcribe::scenario::ocp_spec;

fn scalar(v: f64) -> DMatrix<f64> {
    DMatrix::from_element(1, 1, v)
}

#[test]
fn dare_solves_the_scalar_example_of_thesis_3_5_1() {
    // x+ = 0.75 x + 0.25 u, l = x^2 + u^2: J = 2 and N3 = Q + K'RK = 1.11.
    let (a, b, q, r) = (scalar(0.75), scalar(0.25), scalar(1.0), scalar(1.0));
    let p = dare(&a, &b, &q, &r).unwrap();
    assert!((p[(0, 0)] - 2.0).abs() < 1e-12, "J = {}", p[(0, 0)]);
    let k = lqr_gain(&a, &b, &r, &p).unwrap();
    // The thesis prints N3 rounded; it is 10/9.
    let n3 = 1.0 + k[(0, 0)] * k[(0, 0)];
    assert!((n3 - 10.0 / 9.0).abs() < 1e-12, "N3 = {n3}");
    assert!((n3 - 1.11).abs() < 0.005);
}

#[test]
fn dare_satisfies_the_riccati_equation_on_a_coupled_system() {
    let a = DMatrix::from_row_slice(3, 3, &[1.1, 0.2, 0.0, 0.0, 0.9, 0.3, 0.1, 0.0, 1.05]);
    let b = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 0.5, 0.2, 1.0]);
    let q = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 2.0, 0.5]));
    let r = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![0.3, 1.0]));
    let p = dare(&a, &b, &q, &r).unwrap();
    let bt_p = b.transpose() * &p;
    let gain = (&r + &bt_p * &b).try_inverse().unwrap() * &bt_p * &a;
    let residual = a.transpose() * &p * &a - &p - a.transpose() * &p * &b * &gain + &q;
    assert!(residual.norm() < 1e-10 * p.norm(), "{residual}");
    let closed = &a - &b * lqr_gain(&a, &b, &r, &p).unwrap();
    let spectral = closed
        .complex_eigenvalues()
        .iter()
        .map(|e| e.norm())
        .fold(0.0, f64::max);
    assert!(spectral < 1.0, "closed loop not stable: {spectral}");
}

#[test]
fn the_plant_linearization_is_the_exact_discrete_map_and_matches_differences() {
    // scalar_lqr is written so that its exact one-step map is x+ = 0.75 x + 0.25 u.
    let m = common::compile_repo_file("models/scalar_lqr.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&m);
    let mut plant = Plant::new(&code).unwrap();
    let (_, a, b) = plant
        .linearize(&[3.0], &[], 1.0, &PlantOptions::default())
        .unwrap();
    assert!((a[(0, 0)] - 0.75).abs() < 1e-9, "A = {a}");
    assert!((b[(0, 0)] - 0.25).abs() < 1e-9, "B = {b}");

    // A nonlinear DAE: the quad tank at an arbitrary point, against central
    // differences of the integrator.
    let m = common::compile_repo_file("models/quad_tank.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&m);
    let mut plant = Plant::new(&code).unwrap();
    let controls: Vec<VarId> = m.vars_of(VarKind::Control).map(|(v, _)| v).collect();
    let u = [3.1, 2.7];
    for (c, v) in controls.iter().enumerate() {
        plant.set_input(*v, u[c]);
    }
    let x = [12.0, 13.5, 4.0, 6.0];
    let opts = PlantOptions {
        tol: 1e-12,
        ..Default::default()
    };
    let (_, a, b) = plant.linearize(&x, &[], 10.0, &opts).unwrap();
    let h = 1e-5;
    for j in 0..4 {
        let (mut xp, mut xm) = (x, x);
        xp[j] += h;
        xm[j] -= h;
        let fp = plant.integrate(&xp, &[], 10.0, &opts).unwrap().x;
        let fm = plant.integrate(&xm, &[], 10.0, &opts).unwrap().x;
        for i in 0..4 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            assert!(
                (a[(i, j)] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                "A[{i},{j}] {} vs {fd}",
                a[(i, j)]
            );
        }
    }
    for c in 0..2 {
        let mut fx = Vec::new();
        for sign in [1.0, -1.0] {
            plant.set_input(controls[c], u[c] + sign * h);
            fx.push(plant.integrate(&x, &[], 10.0, &opts).unwrap().x);
        }
        plant.set_input(controls[c], u[c]);
        for i in 0..4 {
            let fd = (fx[0][i] - fx[1][i]) / (2.0 * h);
            assert!(
                (b[(i, c)] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                "B[{i},{c}] {} vs {fd}",
                b[(i, c)]
            );
        }
    }
}

#[test]
fn the_fitted_bound_holds_at_every_sample() {
    // Points on and above ln|phi| = ln 2 + 2 ln|x|, with scatter below.
    let mut points = Vec::new();
    for i in 0..200 {
        let l = -6.0 + 5.0 * (i as f64) / 199.0;
        let wiggle = ((i * 7919) % 101) as f64 / 101.0;
        points.push((l, 2f64.ln() + 2.0 * l - 3.0 * wiggle));
    }
    let (ln_m, q) = fit_bound(&points).unwrap();
    for &(l, y) in &points {
        assert!(
            ln_m + q * l >= y - 1e-12,
            "bound below the sample ({l}, {y})"
        );
    }
    assert!(q >= terminal::Q_MIN);
    // The tightest valid line through the upper envelope is ln 2 + 2 ln|x|.
    assert!(
        (q - 2.0).abs() < 1e-3 && (ln_m - 2f64.ln()).abs() < 1e-2,
        "{ln_m} {q}"
    );
}

#[test]
fn c_f_follows_eq_4_16() {
    let (sigma, lmax, lmin, m, q) = (0.9f64, 12.0f64, 1.1f64, 0.6f64, 2.2f64);
    let lp = lmax / (1.0 - sigma * sigma);
    let want = ((-sigma * lp + ((sigma * lp).powi(2) + lmin * lp).sqrt()) / (lp * m))
        .powf(1.0 / (q - 1.0));
    assert_eq!(c_f(sigma, lmax, lmin, m, q), want);
    // At c_f the stability condition (4.15) holds with equality.
    let r = want;
    let lhs = -lmin + 2.0 * sigma * lp * m * r.powf(q - 1.0) + lp * m * m * r.powf(2.0 * (q - 1.0));
    assert!(lhs.abs() < 1e-9, "{lhs}");
}

#[test]
fn the_hicks_reactor_region_is_reproducible_and_consistent() {
    let m = common::compile_repo_file("models/hicks_reactor.nmpc", &Options::default())
        .model
        .unwrap();
    let code = common::code(&m);
    let sc = m.scenario_by_name("qih").unwrap();
    let spec = ocp_spec(&code, sc).unwrap();
    let region = |threads| {
        terminal::for_scenario(&code, &spec, 1, Some(2000), threads, &|| {})
            .unwrap()
            .unwrap()
    };
    let (one, two) = (region(1), region(2));
    assert_eq!(
        (one.m, one.q, one.c_f),
        (two.m, two.q, two.c_f),
        "threads change the result"
    );
    assert_eq!(one.failed_samples, 0);
    for &(l, y) in &one.points {
        assert!(one.m.ln() + one.q * l >= y - 1e-12);
    }
    assert!(one.radius == one.c_f.min(one.c_u));
    assert!(one.sigma_max_ak < 1.0);
    // Thesis Table 4.3 (rho_x = 50, rho_u = 35): c_f = 0.00204, which the
    // scenario's 10,000 samples give to three digits (docs/results.md); these
    // 2,000 give 0.00208, 2% off.
    assert!((one.c_f / 0.00204 - 1.0).abs() < 0.03, "c_f = {}", one.c_f);
}

/// `sigma = spectral_radius` puts A_K's spectral radius into eq. 4.16, and the
/// regions along a setpoint schedule keep the first fit's M and q (4.28).
#[test]
fn the_sigma_rule_and_the_setpoint_schedule_reach_c_f() {
    let path = "models/hicks_reactor.nmpc";
    let text = std::fs::read_to_string(common::root().join(path))
        .unwrap()
        .replace(
            "samples = 10000)",
            "samples = 300, sigma = spectral_radius)",
        )
        .replace(
            "  seed = 1\n",
            "  seed = 1\n  setpoint at 5 = steady({u1 = u1ss + 0.05, u2 = u2ss})\n",
        );
    let m = common::compile_at(path, text, &Options::default())
        .model
        .unwrap();
    let code = common::code(&m);
    let sc = m.scenario_by_name("qih").unwrap();
    let spec = ocp_spec(&code, sc).unwrap();
    let first = terminal::for_scenario(&code, &spec, 1, None, 2, &|| {})
        .unwrap()
        .unwrap();
    assert_eq!(first.samples, 300);
    assert_eq!(first.sigma_rule, "spectral_radius");
    assert!(first.spectral_radius_ak < first.sigma_max_ak);
    let want = c_f(
        first.spectral_radius_ak,
        first.lambda_max_w,
        first.lambda_min_w,
        first.m,
        first.q,
    );
    assert_eq!(first.c_f, want);
    let later = terminal::along_schedule(&code, sc, &spec, &first).unwrap();
    assert_eq!(later.len(), 1);
    let (at, r) = &later[0];
    assert_eq!(*at, 5);
    assert_eq!((r.m, r.q), (first.m, first.q));
    // A different setpoint: a different linearization, so a different region.
    assert!((r.lambda_max_w - first.lambda_max_w).abs() > 1e-6);
    assert_eq!(
        r.c_f,
        c_f(
            r.spectral_radius_ak,
            r.lambda_max_w,
            r.lambda_min_w,
            r.m,
            r.q
        )
    );
}

/// The LQR weights are L's Hessian: a terminal cost in the objective is not
/// part of the stage cost (with it, Q was Q + Psi).
#[test]
fn the_lqr_weights_leave_terminal_costs_out() {
    let model = common::compile_repo_file("tests/data/terminal_cost.nmpc", &Options::default())
        .model
        .expect("compiles");
    let code = common::code(&model);
    for name in ["both", "stage"] {
        let sc = model
            .scenarios
            .iter()
            .find(|s| s.name == name)
            .expect("scenario");
        let spec = ocp_spec(&code, sc).expect("spec");
        let w = terminal::weights(&code, &spec.objective, &spec.setpoint).expect("weights");
        assert_eq!(
            w.q,
            DMatrix::from_row_slice(2, 2, &[3.0, 0.0, 0.0, 0.5]),
            "{name}"
        );
        assert_eq!(w.r, DMatrix::from_row_slice(1, 1, &[0.2]), "{name}");
    }
}

/// `terminal --shard K/N --out` then `--fit`: the region of one run, bit for
/// bit; and a resumed file gives it too.
#[test]
fn terminal_shards_merged_and_resumed_equal_one_run() {
    let dir = std::env::temp_dir().join(format!("nmpcc_terminal_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = |name: &str| dir.join(name).to_string_lossy().to_string();
    let base = [
        "terminal",
        "models/chen_allgower.nmpc",
        "--scenario",
        "qih",
        "--samples",
        "60",
        "-q",
    ];
    let run = |extra: &[&str]| {
        let (code, out, err) = crate::common::nmpcc(&[&base[..], extra, &["--json"]].concat());
        assert_eq!(code, 0, "{err}");
        out
    };
    let whole = run(&["--out", &path("whole.csv")]);
    let shards: Vec<String> = (1..=3).map(|k| path(&format!("s{k}.csv"))).collect();
    for (k, p) in shards.iter().enumerate() {
        let shard = format!("{}/3", k + 1);
        let (code, _, err) = crate::common::nmpcc(
            &[
                &base[..],
                &["--threads", "1", "--shard", &shard, "--out", p],
            ]
            .concat(),
        );
        assert_eq!(code, 0, "{err}");
    }
    let mut fit = vec!["--fit"];
    fit.extend(shards.iter().map(String::as_str));
    assert_eq!(run(&fit), whole);
    // Stopped after 30 samples: resumed.
    let text = std::fs::read_to_string(path("whole.csv")).unwrap();
    let kept: Vec<&str> = text.lines().take(32).collect();
    std::fs::write(path("part.csv"), kept.join("\n") + "\n").unwrap();
    assert_eq!(run(&["--out", &path("part.csv")]), whole);
    std::fs::remove_dir_all(&dir).ok();
}
