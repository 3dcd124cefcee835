//! Front-end compile time: parse, resolve and check of each model in `models/`.
//! Run with `cargo bench --bench front_end` (release build). Prints the median of
//! repeated compiles per model, in milliseconds.

use nmpcc::lang::{compile_text_here, Options};
use std::time::Instant;

fn main() {
    let mut files: Vec<_> = std::fs::read_dir("models")
        .expect("run from the repository root")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "nmpc"))
        .collect();
    files.sort();
    println!("{:<40} {:>10} {:>8}", "model", "median ms", "runs");
    for path in files {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(&path).expect("readable model");
        let runs = 30;
        let mut times = Vec::with_capacity(runs);
        for _ in 0..runs {
            let t = Instant::now();
            let c = compile_text_here(&shown, text.clone(), &Options::default());
            times.push(t.elapsed().as_secs_f64() * 1e3);
            assert!(c.model.is_some(), "{shown} does not compile");
        }
        times.sort_by(f64::total_cmp);
        println!("{:<40} {:>10.3} {:>8}", shown, times[runs / 2], runs);
    }
}
