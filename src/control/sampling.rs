//! Offline sampling that scales: the one engine behind the terminal
//! region's one-step simulations and the ISS bounds' open-loop NLPs.
//!
//! Invariants: sample i is drawn from its own stream of the seed
//! ([`SampleSet::rng`]), so a sample's value depends on the seed and its
//! index alone — not on the thread that ran it, the shard it fell in, or
//! whether the run was resumed. A shard is a contiguous range of indices;
//! the union of the N shards is every index exactly once. Results come back
//! in index order.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// `count` samples of the stream `seed`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SampleSet {
    pub seed: u64,
    pub count: usize,
}

impl SampleSet {
    /// Sample i's own random stream.
    pub fn rng(&self, i: usize) -> ChaCha8Rng {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(i as u64);
        rng
    }
}

/// The k-th (0-based) of n disjoint parts of a sample set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Default for Shard {
    fn default() -> Shard {
        Shard { k: 0, n: 1 }
    }
}

impl Shard {
    /// `K/N` with 1 ≤ K ≤ N, as a job array numbers its tasks (the task's
    /// index + 1 for Slurm's 0-based `SLURM_ARRAY_TASK_ID`).
    pub fn parse(text: &str) -> Result<Shard, String> {
        let bad = || {
            format!("--shard takes K/N with 1 <= K <= N (the K-th of N parts), e.g. 3/100, not `{text}`")
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k: k - 1, n })
    }

    /// The indices of this part of `count` samples.
    pub fn range(&self, count: usize) -> std::ops::Range<usize> {
        let at = |k: usize| (k as u128 * count as u128 / self.n as u128) as usize;
        at(self.k)..at(self.k + 1)
    }

    pub fn is_whole(&self) -> bool {
        self.n == 1
    }
}

/// The machine's cores (1 if unknown).
pub fn all_cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// `job` on every index of `indices`, on `threads` threads that each own a
/// worker made by `init` (its own compiled code, NLP and buffers). Threads
/// take the next index as they finish one, so uneven samples balance.
/// `done(i, &result)` is called as each sample finishes (progress bars,
/// writing a resumable file), from the thread that ran it. The results in
/// index order; the first worker that cannot be made is the error.
pub fn run<W, R>(
    indices: &[usize],
    threads: usize,
    init: &(dyn Fn() -> Result<W, String> + Sync),
    job: &(dyn Fn(&mut W, usize) -> R + Sync),
    done: &(dyn Fn(usize, &R) + Sync),
) -> Result<Vec<(usize, R)>, String>
where
    R: Send,
{
    let threads = threads.max(1).min(indices.len().max(1));
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::with_capacity(indices.len()));
    let work = || -> Result<(), String> {
        let mut worker = init()?;
        let mut mine = Vec::new();
        loop {
            let at = next.fetch_add(1, Ordering::Relaxed);
            let Some(&i) = indices.get(at) else {
                break;
            };
            let r = job(&mut worker, i);
            done(i, &r);
            mine.push((i, r));
        }
        results
            .lock()
            .map_err(|_| "a sampling thread panicked".to_string())?
            .extend(mine);
        Ok(())
    };
    let outcomes: Vec<Result<(), String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads).map(|_| scope.spawn(work)).collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err("a sampling thread panicked".into()))
            })
            .collect()
    });
    for o in outcomes {
        o?;
    }
    let mut all = results
        .into_inner()
        .map_err(|_| "a sampling thread panicked".to_string())?;
    all.sort_by_key(|(i, _)| *i);
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn shards_partition_the_indices() {
        for (count, n) in [(10, 3), (7, 7), (3, 5), (100_000, 100)] {
            let mut all: Vec<usize> = (1..=n)
                .flat_map(|k| Shard::parse(&format!("{k}/{n}")).unwrap().range(count))
                .collect();
            all.sort();
            assert_eq!(all, (0..count).collect::<Vec<_>>(), "{count} in {n}");
        }
        assert!(Shard::parse("0/4").is_err() && Shard::parse("5/4").is_err());
        assert!(Shard::parse("2").is_err());
    }

    #[test]
    fn a_sample_depends_on_its_index_alone() {
        let set = SampleSet { seed: 7, count: 50 };
        let draw = |_: &mut (), i: usize| set.rng(i).gen::<f64>();
        let indices: Vec<usize> = (0..50).collect();
        let one = run(&indices, 1, &|| Ok(()), &draw, &|_, _| {}).unwrap();
        let three = run(&indices, 3, &|| Ok(()), &draw, &|_, _| {}).unwrap();
        assert_eq!(one, three);
        let part = run(&indices[20..30], 2, &|| Ok(()), &draw, &|_, _| {}).unwrap();
        assert_eq!(part, one[20..30].to_vec());
    }

    #[test]
    fn a_worker_that_cannot_start_is_the_error() {
        let r = run::<(), ()>(
            &[0, 1],
            2,
            &|| Err("no code".into()),
            &|_, _| (),
            &|_, _| {},
        );
        assert_eq!(r.unwrap_err(), "no code");
    }
}
