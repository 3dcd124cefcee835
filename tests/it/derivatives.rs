//! Exact derivatives, checked three ways at 100 random points inside the bounds of
//! every model: native code = interpreter (to rounding), Jacobians = central
//! finite differences of the values (relative 1e-6), Hessians = central finite
//! differences of the gradient of the Lagrangian (relative 1e-5). Finite
//! differences use Richardson extrapolation. Entries outside the sparsity pattern
//! must be zero in the finite differences too (the patterns are complete).
//!
//! The finite-difference part checks a random subset of the columns at each point
//! (all of them for small models); native vs interpreter checks everything.

use crate::common;

use nmpcc::expr::kernel::{build, KernelSet, Slot};
use nmpcc::jit::evaluator::{Evaluator, Part};
use nmpcc::jit::{JitOptions, RegAlloc};
use nmpcc::lang::Options;
use nmpcc::model::{Model, VarKind};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

const POINTS: usize = 100;
const FD_COLUMNS: usize = 12;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}

/// Agreement with finite differences: relative `tol`, plus the rounding error of
/// the differences themselves.
fn close_fd(exact: f64, fd: f64, noise: f64, tol: f64) -> bool {
    (exact - fd).abs() <= tol * 1f64.max(exact.abs()).max(fd.abs()) + noise
}

/// As [`close_fd`], relative to the entry or to the largest entry of its
/// finite-difference column (`scale`), not to 1: second derivatives of size
/// 2e-5 are checked to 1e-5 of themselves, not to 1e-5 absolute.
fn close_fd_in(exact: f64, fd: f64, noise: f64, tol: f64, scale: f64) -> bool {
    (exact - fd).abs() <= tol * exact.abs().max(fd.abs()).max(scale) + noise
}

/// A random value inside a variable's bounds (away from them), or around its
/// initial value where a bound is infinite.
fn sample(lo: f64, hi: f64, init: f64, rng: &mut StdRng) -> f64 {
    let w = 1f64.max(init.abs());
    let (a, b) = match (lo.is_finite(), hi.is_finite()) {
        (true, true) => (lo, hi),
        (true, false) => (lo, lo + 2.0 * 1f64.max((init - lo).abs())),
        (false, true) => (hi - 2.0 * 1f64.max((hi - init).abs()), hi),
        (false, false) => (init - w, init + w),
    };
    let t: f64 = rng.gen_range(0.05..0.95);
    a + t * (b - a)
}

fn random_point(model: &Model, set: &KernelSet, rng: &mut StdRng) -> Vec<f64> {
    let layout = &set.layout;
    let mut x = layout.default_inputs(model);
    for s in 0..layout.n_slots() as u32 {
        x[s as usize] = match layout.slot(s) {
            Slot::Var(v) | Slot::Setpoint(v) | Slot::Previous(v) => {
                let var = model.var(v);
                sample(var.lo, var.hi, var.init.unwrap_or(0.0), rng)
            }
            Slot::Der(_) => rng.gen_range(-1.0..1.0),
            Slot::Param(p) => model.params[p].value,
        };
    }
    x
}

/// Central difference of `f` along slot `s`, Richardson-extrapolated (error
/// O(h^4)). The step is small against the value and against the distance to
/// singular points the samples may come near (the HS25 power at 0.03 from its
/// singularity), yet large enough that rounding stays below 1e-9 relative.
/// Returns each derivative and the rounding error that finite differences cannot
/// resolve, eps_machine * |f| / h, per output.
fn fd(f: &mut dyn FnMut(&[f64]) -> Vec<f64>, x: &[f64], s: usize) -> Vec<(f64, f64)> {
    let h = 1e-5 * x[s].abs().max(0.1);
    let mut at = |d: f64| {
        let mut y = x.to_vec();
        y[s] += d;
        f(&y)
    };
    let (p1, m1, p2, m2) = (at(h), at(-h), at(h / 2.0), at(-h / 2.0));
    (0..p1.len())
        .map(|i| {
            let d1 = (p1[i] - m1[i]) / (2.0 * h);
            let d2 = (p2[i] - m2[i]) / h;
            let size = p1[i]
                .abs()
                .max(m1[i].abs())
                .max(p2[i].abs())
                .max(m2[i].abs());
            ((4.0 * d2 - d1) / 3.0, 8.0 * f64::EPSILON * size / h)
        })
        .collect()
}

fn check_model(rel: &str) {
    let c = common::compile_repo_file(rel, &Options::default());
    let model = c.model.unwrap_or_else(|| panic!("{rel} does not compile"));
    check(&model, rel);
}

fn check(model: &Model, rel: &str) {
    check_with(model, rel, &JitOptions::default());
}

fn check_with(model: &Model, rel: &str, jit: &JitOptions) {
    let model = model.clone();
    let set = build(&model);
    let ev = Evaluator::new(&set, true, jit).expect("JIT");
    let mut rng = StdRng::seed_from_u64(7);
    let mut scratch = Vec::new();
    let mut valid = 0;
    for point in 0..POINTS {
        let x = random_point(&model, &set, &mut rng);
        for (k, kernel) in set.kernels.iter().enumerate() {
            let m = kernel.rows.len();
            let lambda: Vec<f64> = (0..m).map(|_| rng.gen_range(-1.0..1.0)).collect();
            let mut outs = Vec::new();
            for part in Part::ALL {
                let n = match part {
                    Part::Values => m,
                    Part::Jac => kernel.jac.nnz(),
                    Part::JacP => kernel.jac_p.nnz(),
                    Part::Hess => kernel.hess.nnz(),
                    Part::HessP => kernel.hess_p.nnz(),
                };
                let mut jit = vec![0.0; n];
                let mut int = vec![0.0; n];
                ev.eval(k, part, &x, &lambda, &mut jit, &mut scratch);
                ev.interpret(k, part, &x, &lambda, &mut int, &mut scratch);
                for (j, (a, b)) in jit.iter().zip(&int).enumerate() {
                    assert!(
                        close(*a, *b, 1e-12) || (a.is_nan() && b.is_nan()),
                        "{rel} {} {} entry {j}: native {a} vs interpreter {b}",
                        kernel.name,
                        part.name()
                    );
                }
                outs.push(int);
            }
            if outs.iter().flatten().any(|v| !v.is_finite()) {
                continue;
            }
            valid += 1;
            let mut values = |y: &[f64]| {
                let mut o = vec![0.0; m];
                ev.interpret(k, Part::Values, y, &lambda, &mut o, &mut Vec::new());
                o
            };
            // Columns to check by finite differences at this point.
            let ncols = kernel.columns.len();
            let cols: Vec<usize> = if ncols <= FD_COLUMNS {
                (0..ncols).collect()
            } else {
                (0..FD_COLUMNS).map(|_| rng.gen_range(0..ncols)).collect()
            };
            for &col in &cols {
                let slot = kernel.columns[col] as usize;
                let d = fd(&mut values, &x, slot);
                for (i, &(fdv, noise)) in d.iter().enumerate() {
                    let exact = kernel
                        .jac
                        .entries
                        .iter()
                        .position(|e| *e == (i as u32, col as u32))
                        .map_or(0.0, |p| outs[1][p]);
                    assert!(
                        close_fd(exact, fdv, noise, 1e-6),
                        "{rel} {} point {point}: d {}/d {}: exact {exact}, finite differences {fdv}",
                        kernel.name,
                        kernel.rows[i],
                        set.layout.name(&model, slot as u32)
                    );
                }
            }
            // Parameter columns (disturbances and parameters).
            let npc = kernel.param_columns.len();
            for _ in 0..npc.min(4) {
                let col = rng.gen_range(0..npc);
                let slot = kernel.param_columns[col] as usize;
                let d = fd(&mut values, &x, slot);
                for (i, &(fdv, noise)) in d.iter().enumerate() {
                    let exact = kernel
                        .jac_p
                        .entries
                        .iter()
                        .position(|e| *e == (i as u32, col as u32))
                        .map_or(0.0, |p| outs[2][p]);
                    assert!(
                        close_fd(exact, fdv, noise, 1e-6),
                        "{rel} {} point {point}: d {}/d {}: exact {exact}, finite differences {fdv}",
                        kernel.name,
                        kernel.rows[i],
                        set.layout.name(&model, slot as u32)
                    );
                }
            }
            // Hessian: finite differences of grad(lambda' f) from the exact Jacobian.
            let mut gradient = |y: &[f64]| {
                let mut jv = vec![0.0; kernel.jac.nnz()];
                ev.interpret(k, Part::Jac, y, &lambda, &mut jv, &mut Vec::new());
                let mut g = vec![0.0; ncols];
                for (p, &(i, c)) in kernel.jac.entries.iter().enumerate() {
                    g[c as usize] += lambda[i as usize] * jv[p];
                }
                g
            };
            // Mixed second derivatives: finite differences of the gradient along
            // parameter columns.
            for _ in 0..npc.min(3) {
                let pc = rng.gen_range(0..npc);
                let slot = kernel.param_columns[pc] as usize;
                let d = fd(&mut gradient, &x, slot);
                let scale = d.iter().fold(0.0f64, |m, e| m.max(e.0.abs()));
                for (r, &(fdv, noise)) in d.iter().enumerate() {
                    let exact = kernel
                        .hess_p
                        .entries
                        .iter()
                        .position(|e| *e == (r as u32, pc as u32))
                        .map_or(0.0, |p| outs[4][p]);
                    assert!(
                        close_fd_in(exact, fdv, noise, 1e-5, scale),
                        "{rel} {} point {point}: mixed Hessian ({}, {}): exact {exact}, finite differences {fdv}",
                        kernel.name,
                        set.layout.name(&model, kernel.columns[r]),
                        set.layout.name(&model, slot as u32)
                    );
                }
            }
            for &col in &cols {
                let slot = kernel.columns[col] as usize;
                let d = fd(&mut gradient, &x, slot);
                let scale = d.iter().fold(0.0f64, |m, e| m.max(e.0.abs()));
                for (r, &(fdv, noise)) in d.iter().enumerate() {
                    let (hr, hc) = if r >= col { (r, col) } else { (col, r) };
                    let exact = kernel
                        .hess
                        .entries
                        .iter()
                        .position(|e| *e == (hr as u32, hc as u32))
                        .map_or(0.0, |p| outs[3][p]);
                    assert!(
                        close_fd_in(exact, fdv, noise, 1e-5, scale),
                        "{rel} {} point {point}: Hessian ({}, {}): exact {exact}, finite differences {fdv}",
                        kernel.name,
                        set.layout.name(&model, kernel.columns[r]),
                        set.layout.name(&model, slot as u32)
                    );
                }
            }
        }
    }
    assert!(
        valid >= POINTS / 2,
        "{rel}: only {valid} kernel evaluations were finite"
    );
}

#[test]
fn derivatives_of_the_thesis_models() {
    for rel in common::files_in("models", "nmpc") {
        check_model(&rel);
    }
}

/// The `.nl` reader's files: Pyomo's HS071 (a defined variable) and every
/// smooth function the reader knows (asin, acos, asinh, acosh, atanh, abs).
#[test]
fn derivatives_of_the_nl_test_files() {
    for rel in common::files_in("tests/data/nl", "nl") {
        let p = nmpcc::nl::read(&rel).unwrap_or_else(|e| panic!("{e}"));
        check(&p.model, &rel);
    }
}

/// Every built-in function, `a^b^c` and a negative exponent, through native
/// code split into functions of 8 instructions and whole, with both register
/// allocators (IPOPT solves the same model in tests/external.rs).
#[test]
fn every_function_in_every_jit_layout() {
    let rel = "tests/data/every_function.nmpc";
    let c = common::compile_repo_file(rel, &Options::default());
    let model = c.model.unwrap_or_else(|| panic!("{rel} does not compile"));
    for segment in [8, 30000] {
        for regalloc in [RegAlloc::SinglePass, RegAlloc::Backtracking] {
            let jit = JitOptions {
                segment,
                regalloc,
                ..JitOptions::default()
            };
            check_with(
                &model,
                &format!("{rel} (segment {segment}, {regalloc:?})"),
                &jit,
            );
        }
    }
}

/// The controller's model of the train (explicit algebraics substituted),
/// which `simulate` builds its NLPs from.
#[test]
fn derivatives_of_the_trains_controller_model() {
    let rel = "models/distillation_train.nmpc";
    let c = common::compile_repo_file(rel, &Options::default());
    let model = c.model.unwrap_or_else(|| panic!("{rel} does not compile"));
    let controller = nmpcc::transcribe::controller_model(&model, false)
        .expect("the train has explicit algebraics to substitute");
    assert!(
        controller.vars.len() < model.vars.len()
            || controller.equations.len() < model.equations.len()
    );
    check(&controller, "the train's controller model");
}

#[test]
fn derivatives_of_the_nlp_test_set() {
    for rel in common::files_in("models/nlp", "nmpc") {
        check_model(&rel);
    }
}

#[test]
fn kernels_have_the_expected_shapes() {
    let c = common::compile_repo_file("models/cstr_periodic.nmpc", &Options::default());
    let model = c.model.unwrap();
    let set = build(&model);
    let dae = set.kernel("dae").unwrap();
    // Columns: der(cA), der(cB), cA, cB, q, previous(q).
    assert_eq!(dae.columns.len(), 6);
    assert_eq!(dae.rows, vec!["der(cA)", "der(cB)"]);
    // der(cA) - (q/V (cAf - cA) - k cA): depends on der(cA), cA, q.
    let row0: Vec<u32> = dae
        .jac
        .entries
        .iter()
        .filter(|e| e.0 == 0)
        .map(|e| e.1)
        .collect();
    assert_eq!(row0, vec![0, 2, 4]);
    assert!(dae.hess.entries.iter().all(|(r, c)| r >= c));
    assert_eq!(model.count(VarKind::State), 2);
}
