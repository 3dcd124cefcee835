//! Thousands of mutated `.nl` files (cut, bytes flipped, digits changed or
//! grown, lines deleted, duplicated or swapped; text and binary) must never
//! panic or hang the reader, every failure must name the file and a line or
//! byte offset, and every file it accepts must build its derivative kernels
//! without a panic. In-process, through the library, to stay fast.
//! `NMPCC_MUTATION_CASES` and `NMPCC_MUTATION_SEED` hunt further.

use crate::common;

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc;
use std::time::{Duration, Instant};

const CASES: usize = 6000;
/// No case may take this long (a hang or a quadratic loop, not a benchmark).
const STALL: Duration = Duration::from_secs(20);

fn cases() -> usize {
    std::env::var("NMPCC_MUTATION_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES)
}

fn line_starts(b: &[u8]) -> Vec<usize> {
    let mut v = vec![0];
    v.extend(
        b.iter()
            .enumerate()
            .filter(|(_, &c)| c == b'\n')
            .map(|(i, _)| i + 1),
    );
    v
}

fn mutate(b: &[u8], rng: &mut StdRng) -> Vec<u8> {
    let n = b.len().max(1);
    let at = rng.gen_range(0..n).min(b.len());
    let lines = line_starts(b);
    let line = |rng: &mut StdRng| {
        let k = rng.gen_range(0..lines.len());
        let end = lines.get(k + 1).copied().unwrap_or(b.len());
        (lines[k].min(b.len()), end)
    };
    let mut out = b.to_vec();
    match rng.gen_range(0..8) {
        0 => out.truncate(at),
        1 => {
            if at < out.len() {
                out[at] = rng.gen();
            }
        }
        2 => {
            if at < out.len() {
                out[at] ^= 1 << rng.gen_range(0..8);
            }
        }
        // A digit changed, or a number grown huge.
        3 => {
            if let Some(k) = (at..b.len()).find(|&k| b[k].is_ascii_digit()) {
                if rng.gen_bool(0.5) {
                    out[k] = b'0' + rng.gen_range(0..10);
                } else {
                    let digits = ["9", "99999", "2147483647", "4294967296", "999999999999"];
                    let d = digits[rng.gen_range(0..digits.len())];
                    out.splice(k..k, d.bytes());
                }
            }
        }
        4 => {
            let (s, e) = line(rng);
            out.drain(s..e);
        }
        5 => {
            let (s, e) = line(rng);
            let copy = b[s..e].to_vec();
            out.splice(e..e, copy);
        }
        6 => {
            let (s1, e1) = line(rng);
            let (s2, e2) = line(rng);
            if e1 <= s2 {
                let mut v = b[..s1].to_vec();
                v.extend(&b[s2..e2]);
                v.extend(&b[e1..s2]);
                v.extend(&b[s1..e1]);
                v.extend(&b[e2..]);
                out = v;
            }
        }
        _ => {
            let words: [&[u8]; 8] = [
                b"o54\n",
                b"o5\n",
                b"n1e308\n",
                b"v0\n",
                b"-1",
                b"\n",
                b"o16\n",
                b"#",
            ];
            let w = words[rng.gen_range(0..words.len())];
            out.splice(at..at, w.iter().copied());
        }
    }
    out
}

fn located(msg: &str) -> bool {
    let Some(rest) = msg.strip_prefix("mutant.nl:") else {
        return false;
    };
    rest.starts_with(" byte ") || rest.starts_with(|c: char| c.is_ascii_digit())
}

#[test]
fn mutated_nl_files_never_panic_or_hang_and_errors_are_located() {
    let mut texts: Vec<String> = ["hs071", "funcs"]
        .iter()
        .map(|name| std::fs::read_to_string(format!("tests/data/nl/{name}.nl")).expect("file"))
        .collect();
    // nmpcc's own export of a collocated NLP: long sums, suffixes, 83 variables.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nmpcc"))
        .args([
            "compile",
            "models/hicks_reactor.nmpc",
            "--scenario",
            "qih",
            "--emit",
            "nl",
        ])
        .output()
        .expect("nmpcc runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    texts.push(String::from_utf8_lossy(&out.stdout).into_owned());
    let mut originals: Vec<Vec<u8>> = Vec::new();
    for text in texts {
        originals.push(common::nlbin::to_binary(&text, false));
        originals.push(text.into_bytes());
    }
    let (tx, rx) = mpsc::channel::<Result<usize, String>>();
    let total = cases();
    // A large stack, as the command line gives the reader: dropping an
    // accepted tree recurses (the reader bounds its depth).
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || {
            let seed = std::env::var("NMPCC_MUTATION_SEED")
                .ok()
                .and_then(|v| v.parse().ok())
                .unwrap_or(20261218);
            let mut rng = StdRng::seed_from_u64(seed);
            let mut failures = 0usize;
            for case in 0..total {
                let original = &originals[case % originals.len()];
                let mut bytes = original.clone();
                for _ in 0..rng.gen_range(1..4) {
                    bytes = mutate(&bytes, &mut rng);
                }
                let started = Instant::now();
                let outcome = catch_unwind(AssertUnwindSafe(|| {
                    match nmpcc::nl::read_bytes("mutant.nl", &bytes, None, None) {
                        Ok(p) => {
                            let set = nmpcc::expr::kernel::build(&p.model);
                            Ok(set.kernels.len())
                        }
                        Err(e) => Err(e),
                    }
                }));
                let show = || String::from_utf8_lossy(&bytes).into_owned();
                match outcome {
                    Err(_) => {
                        let _ = tx.send(Err(format!("case {case}: a panic on:\n{}", show())));
                        return;
                    }
                    Ok(Err(msg)) => {
                        failures += 1;
                        if !located(&msg) {
                            let _ = tx.send(Err(format!(
                                "case {case}: error without a location: {msg}\n{}",
                                show()
                            )));
                            return;
                        }
                    }
                    Ok(Ok(_)) => {}
                }
                if started.elapsed() > Duration::from_secs(5) {
                    let _ = tx.send(Err(format!(
                        "case {case}: took {:?}:\n{}",
                        started.elapsed(),
                        show()
                    )));
                    return;
                }
                let _ = tx.send(Ok(case));
            }
            let _ = tx.send(Ok(usize::MAX - failures));
        })
        .expect("a thread");
    loop {
        match rx.recv_timeout(STALL) {
            Ok(Ok(v)) if v > total => {
                let failures = usize::MAX - v;
                assert!(
                    failures > total / 3,
                    "only {failures} of {total} mutants were refused: the mutations prove little"
                );
                break;
            }
            Ok(Ok(_)) => {}
            Ok(Err(msg)) => panic!("{msg}"),
            Err(_) => panic!("a mutant hung the reader for {STALL:?}"),
        }
    }
    let _ = worker.join();
}

#[test]
fn huge_counts_and_deep_nesting_are_refused_cheaply() {
    // A header declaring two billion variables in a tiny file.
    let e = nmpcc::nl::read_bytes(
        "mutant.nl",
        b"g3 1 1 0\n 2000000000 0 1 0 0\n 0 1\n 0 0\n 0 1 0\n 0 0 0 1\n 0 0 0 0 0\n 0 0\n 0 0\n 0 0 0 0 0\nb\n3\n",
        None,
        None,
    )
    .expect_err("refused");
    assert!(e.contains("declares 2000000000 variables"), "{e}");
    // An objective nested a million negations deep.
    let mut text = b"g3 1 1 0\n 1 0 1 0 0\n 0 1\n 0 0\n 0 1 0\n 0 0 0 1\n 0 0 0 0 0\n 0 1\n 0 0\n 0 0 0 0 0\nO0 0\n".to_vec();
    for _ in 0..1_000_000 {
        text.extend(b"o16\n");
    }
    text.extend(b"v0\nb\n3\n");
    let started = Instant::now();
    let e = nmpcc::nl::read_bytes("mutant.nl", &text, None, None).expect_err("refused");
    assert!(e.contains("nested deeper"), "{e}");
    assert!(located(&e), "{e}");
    assert!(started.elapsed() < Duration::from_secs(5));
}
