//! No allocation inside an iteration of the interior-point method: the
//! solver's buffers are sized by a solve's first iteration, the KKT
//! factorization's by the first solve of the NLP (a closed loop's NLP is
//! solved at every step; its front buffers grow where delayed pivots make a
//! front larger than any before, and are kept). A test binary of its own,
//! because it replaces the global allocator with one that counts the
//! allocations of each thread (the solves here run on the test's thread:
//! their KKT matrices are too small for the parallel factorization).

use nmpcc::pipeline::{Prepare, ScenarioProblem};
use nmpcc::solve::{self, OnIteration, Problem, Status};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::{Arc, Mutex};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the allocator also runs while a thread's locals are torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// The thread's allocation count at each iteration's log line, and the
/// iterations' step tags, over one solve.
fn counted<P: Problem>(
    nlp: &mut P,
    start: Option<&solve::WarmStart>,
) -> (solve::Solution, Vec<(usize, char)>) {
    let seen: Arc<Mutex<Vec<(usize, char)>>> = Arc::new(Mutex::new(Vec::with_capacity(4096)));
    let record = seen.clone();
    let opts = solve::Options {
        on_iteration: Some(OnIteration::new(move |line| {
            let now = allocations();
            if let Ok(mut v) = record.lock() {
                v.push((now, line.tag));
            }
        })),
        ..Default::default()
    };
    let sol = solve::solve(nlp, &opts, start);
    let counts = seen.lock().map(|v| v.clone()).unwrap_or_default();
    (sol, counts)
}

/// Allocations between consecutive iterations: (iteration, count).
fn inside_iterations(counts: &[(usize, char)]) -> Vec<(usize, usize)> {
    counts
        .windows(2)
        .enumerate()
        .map(|(k, w)| (k + 1, w[1].0 - w[0].0))
        .filter(|&(_, n)| n > 0)
        .collect()
}

#[test]
fn an_iteration_on_a_collocated_nlp_allocates_nothing() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/cstr_periodic.nmpc");
    let text = std::fs::read_to_string(path).expect("model file");
    let compiled =
        nmpcc::lang::compile_text("models/cstr_periodic.nmpc", text, &Default::default());
    let model = compiled.model.clone().expect("compiles");
    let compiled = nmpcc::pipeline::CompiledModel::new(model, compiled.sources, true).expect("jit");
    let problem = ScenarioProblem::prepare(&compiled, "tracking", &Prepare::default()).unwrap();
    let mut nlp = problem.nlp().unwrap();
    // The first solve sizes the factorization's buffers (and analyses the
    // pattern); the second, the same solve, reuses them.
    let (first, _) = counted(&mut nlp, None);
    assert_eq!(first.status, Status::Optimal);
    let (sol, counts) = counted(&mut nlp, None);
    assert_eq!(sol.status, Status::Optimal);
    assert_eq!(sol.iterations, first.iterations);
    assert!(counts.len() > 5, "{} iterations", counts.len());
    assert_eq!(
        inside_iterations(&counts),
        vec![],
        "(iteration, allocations)"
    );
}
