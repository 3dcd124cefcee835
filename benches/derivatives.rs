//! Derivative kernels of the model library: symbolic differentiation time, JIT
//! compile time (both register allocators), and the time to evaluate residual +
//! Jacobian + Hessian at one point, native code vs interpreter.
//! Run with `cargo bench --bench derivatives` (release build).

use nmpcc::expr::kernel::build;
use nmpcc::jit::evaluator::{Evaluator, Part};
use nmpcc::jit::{JitOptions, RegAlloc};
use nmpcc::lang::{compile_text_here, Options};
use std::time::Instant;

fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("VmHWM:")).and_then(|l| {
                l.split_whitespace()
                    .nth(1)
                    .and_then(|k| k.parse::<f64>().ok())
            })
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let models = [
        "models/cstr_periodic.nmpc",
        "models/quad_tank.nmpc",
        "models/cstr_abcd.nmpc",
        "models/distillation_train.nmpc",
    ];
    println!(
        "{:<32} {:>8} {:>9} {:>10} {:>10} {:>10} {:>12} {:>12} {:>7}",
        "model",
        "nodes",
        "instrs",
        "diff ms",
        "jit1 ms",
        "jit2 ms",
        "native us",
        "interp us",
        "ratio"
    );
    for path in models {
        let text = std::fs::read_to_string(path).expect("model");
        let model = compile_text_here(path, text, &Options::default())
            .model
            .expect("compiles");
        let t = Instant::now();
        let set = build(&model);
        let diff_ms = t.elapsed().as_secs_f64() * 1e3;
        let single = JitOptions {
            regalloc: RegAlloc::SinglePass,
            ..JitOptions::default()
        };
        let back = JitOptions {
            regalloc: RegAlloc::Backtracking,
            ..JitOptions::default()
        };
        let t = Instant::now();
        let ev = Evaluator::new(&set, true, &single).expect("jit");
        let jit1_ms = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        let ev2 = Evaluator::new(&set, true, &back).expect("jit");
        let jit2_ms = t.elapsed().as_secs_f64() * 1e3;
        let instrs: usize = ev
            .programs
            .iter()
            .flat_map(|p| p.iter())
            .map(|p| p.len())
            .sum();
        let x = set.layout.default_inputs(&model);
        let lambda = vec![0.5; set.kernels.iter().map(|k| k.rows.len()).max().unwrap_or(1)];
        let mut outs: Vec<Vec<f64>> = Vec::new();
        for k in &set.kernels {
            outs.push(vec![
                0.0;
                k.rows
                    .len()
                    .max(k.jac.nnz())
                    .max(k.jac_p.nnz())
                    .max(k.hess.nnz())
            ]);
        }
        let mut scratch = Vec::new();
        // One evaluation = values, Jacobian and Hessian of every kernel.
        let mut run = |ev: &Evaluator, native: bool| {
            for (k, out) in outs.iter_mut().enumerate() {
                for part in [Part::Values, Part::Jac, Part::Hess] {
                    if native {
                        ev.eval(k, part, &x, &lambda, out, &mut scratch);
                    } else {
                        ev.interpret(k, part, &x, &lambda, out, &mut scratch);
                    }
                }
            }
        };
        let reps = 200;
        let time = |f: &mut dyn FnMut()| {
            let mut samples = Vec::new();
            for _ in 0..15 {
                let t = Instant::now();
                for _ in 0..reps {
                    f();
                }
                samples.push(t.elapsed().as_secs_f64() * 1e6 / reps as f64);
            }
            median(samples)
        };
        let native_us = time(&mut || run(&ev2, true));
        let interp_us = time(&mut || run(&ev, false));
        println!(
            "{:<32} {:>8} {:>9} {:>10.1} {:>10.1} {:>10.1} {:>12.2} {:>12.2} {:>7.1}",
            path,
            set.graph.len(),
            instrs,
            diff_ms,
            jit1_ms,
            jit2_ms,
            native_us,
            interp_us,
            interp_us / native_us
        );
    }
    println!("jit1: single-pass register allocation; jit2: backtracking (the default); native code timed with jit2");
    println!(
        "peak memory (VmHWM) of the whole run: {:.1} MB",
        peak_rss_mb()
    );
}
