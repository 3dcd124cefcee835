//! Thousands of randomly mutated model files (characters and tokens deleted,
//! duplicated, swapped, replaced; files truncated) must never panic or hang the
//! front end, and every failure must name a line and a column.

use crate::common;

use nmpcc::lang::Options;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc;
use std::time::Duration;

/// Cases in a normal run; `NMPCC_MUTATION_CASES` asks for more (for hunting).
const CASES: usize = 5000;

fn cases() -> usize {
    std::env::var("NMPCC_MUTATION_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES)
}
/// No single case may go this long without finishing (a hang, not a benchmark).
const STALL: Duration = Duration::from_secs(60);

/// Byte ranges of the tokens of a text: words, numbers and single punctuation.
fn tokens(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if c.is_ascii_alphanumeric() || c == b'_' || c == b'.' {
            let s = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_' || b[i] == b'.') {
                i += 1;
            }
            out.push((s, i));
        } else {
            let len = text[i..].chars().next().map_or(1, char::len_utf8);
            out.push((i, i + len));
            i += len;
        }
    }
    out
}

fn char_boundary(text: &str, mut i: usize) -> usize {
    i = i.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn mutate(text: &str, rng: &mut StdRng) -> String {
    let toks = tokens(text);
    let n = text.len().max(1);
    match rng.gen_range(0..9) {
        // Delete a run of characters.
        0 => {
            let a = char_boundary(text, rng.gen_range(0..n));
            let b = char_boundary(text, a + rng.gen_range(1..20));
            format!("{}{}", &text[..a], &text[b..])
        }
        // Duplicate a run of characters.
        1 => {
            let a = char_boundary(text, rng.gen_range(0..n));
            let b = char_boundary(text, a + rng.gen_range(1..40));
            format!("{}{}{}", &text[..b], &text[a..b], &text[b..])
        }
        // Swap two adjacent characters.
        2 => {
            let a = char_boundary(text, rng.gen_range(0..n));
            let mut chars = text[a..].chars();
            match (chars.next(), chars.next()) {
                (Some(x), Some(y)) => {
                    let rest = &text[a + x.len_utf8() + y.len_utf8()..];
                    format!("{}{y}{x}{rest}", &text[..a])
                }
                _ => text.to_string(),
            }
        }
        // Truncate.
        3 => text[..char_boundary(text, rng.gen_range(0..n))].to_string(),
        // Delete a token.
        4 if !toks.is_empty() => {
            let (a, b) = toks[rng.gen_range(0..toks.len())];
            format!("{}{}", &text[..a], &text[b..])
        }
        // Replace a token by another token of the file.
        5 if !toks.is_empty() => {
            let (a, b) = toks[rng.gen_range(0..toks.len())];
            let (c, d) = toks[rng.gen_range(0..toks.len())];
            format!("{}{}{}", &text[..a], &text[c..d], &text[b..])
        }
        // Swap two tokens.
        6 if toks.len() > 1 => {
            let i = rng.gen_range(0..toks.len() - 1);
            let j = rng.gen_range(i + 1..toks.len());
            let ((a, b), (c, d)) = (toks[i], toks[j]);
            format!(
                "{}{}{}{}{}",
                &text[..a],
                &text[c..d],
                &text[b..c],
                &text[a..b],
                &text[d..]
            )
        }
        // Duplicate a token.
        7 if !toks.is_empty() => {
            let (a, b) = toks[rng.gen_range(0..toks.len())];
            format!("{}{} {}", &text[..b], &text[a..b], &text[b..])
        }
        // Insert a character that often breaks things.
        _ => {
            let a = char_boundary(text, rng.gen_range(0..n));
            let c = [
                "(", ")", "[", "]", "{", "}", ",", "=", "-", "^", "*", "\"", "#", "..", "9", "é",
            ][rng.gen_range(0..16)];
            format!("{}{c}{}", &text[..a], &text[a..])
        }
    }
}

#[test]
fn mutated_models_never_panic_and_always_locate_errors() {
    let mut files = common::files_in("models", "nmpc");
    files.extend(common::files_in("models/nlp", "nmpc"));
    let originals: Vec<(String, String)> = files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(common::root().join(&f)).unwrap();
            (f, text)
        })
        .collect();
    let (tx, rx) = mpsc::channel::<Result<usize, String>>();
    let total = cases();
    let worker = std::thread::spawn(move || {
        let seed = std::env::var("NMPCC_MUTATION_SEED")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(20261213);
        let mut rng = StdRng::seed_from_u64(seed);
        let mut failures = 0usize;
        for case in 0..total {
            let (path, original) = &originals[case % originals.len()];
            let mut text = original.clone();
            for _ in 0..rng.gen_range(1..4) {
                text = mutate(&text, &mut rng);
            }
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                common::compile_at(path, text.clone(), &Options::default())
            }));
            let compiled = match outcome {
                Ok(c) => c,
                Err(_) => {
                    let _ = tx.send(Err(format!(
                        "case {case}: panic on a mutation of {path}:\n{text}"
                    )));
                    return;
                }
            };
            if compiled.model.is_none() {
                failures += 1;
                let rendered = common::rendered(&compiled);
                if !compiled.diags.iter().any(|d| d.is_error()) {
                    let _ = tx.send(Err(format!(
                        "case {case}: {path} failed without an error:\n{text}"
                    )));
                    return;
                }
                for d in &compiled.diags {
                    let loc = compiled.sources.location(d.span);
                    if !rendered.contains(&loc) {
                        let _ = tx.send(Err(format!(
                            "case {case}: a diagnostic of {path} does not show {loc}:\n{rendered}\n---\n{text}"
                        )));
                        return;
                    }
                }
            }
            let _ = tx.send(Ok(case));
        }
        let _ = tx.send(Ok(usize::MAX - failures));
    });
    let mut done = 0;
    loop {
        match rx.recv_timeout(STALL) {
            Ok(Ok(v)) if v > total => {
                let failures = usize::MAX - v;
                // Most mutations must break the file, or the test would prove little.
                assert!(
                    failures > total / 3,
                    "only {failures} of {total} mutations failed to compile"
                );
                break;
            }
            Ok(Ok(_)) => done += 1,
            Ok(Err(msg)) => panic!("{msg}"),
            Err(_) => panic!("no progress for {STALL:?} after {done} cases: a hang"),
        }
    }
    worker.join().expect("worker");
}
