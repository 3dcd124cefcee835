//! What `iss` and `terminal` share about their samples files: resuming one
//! (`--out`), merging shards (`--fit`).

use super::{read, write};
use nmpcc::report::samples::SampleMeta;
use std::io::Write;
use std::sync::Mutex;

/// How a command reads its samples file: (path's text, path) to its set
/// and samples.
pub type Reader<'a, T> = &'a dyn Fn(&str, &str) -> Result<(SampleMeta, Vec<T>), String>;

/// The samples of a file of this set (an error if it holds another set).
pub fn read_set<T>(path: &str, meta: &SampleMeta, reader: Reader<'_, T>) -> Result<Vec<T>, String> {
    let (theirs, samples) = reader(&read(path)?, path)?;
    if &theirs != meta {
        return Err(format!(
            "{path} holds samples of another set (`{}`); this run's is `{}`: give another --out, or the same seed, sample count and region",
            theirs.line(),
            meta.line()
        ));
    }
    Ok(samples)
}

/// A samples file open to append, one line per sample as it finishes.
pub struct Out(Mutex<std::io::BufWriter<std::fs::File>>);

impl Out {
    /// Write `header` and the `kept` rows (dropping a line a stopped run cut
    /// short), then open the file to append.
    pub fn create(
        path: &str,
        header: &str,
        kept: impl Iterator<Item = String>,
    ) -> Result<Out, String> {
        let mut text = header.to_string();
        text.extend(kept);
        write(path, text)?;
        let f = std::fs::OpenOptions::new()
            .append(true)
            .open(path)
            .map_err(|e| format!("cannot write `{path}`: {e}"))?;
        Ok(Out(Mutex::new(std::io::BufWriter::new(f))))
    }

    /// One finished sample's line, flushed (a full disk loses the file's
    /// rest, not the run).
    pub fn row(&self, line: &str) {
        if let Ok(mut f) = self.0.lock() {
            let _ = f.write_all(line.as_bytes()).and_then(|_| f.flush());
        }
    }
}

/// Shard files of one set merged by sample index (a sample in two files
/// must be the same); a note if they do not hold the whole set.
pub fn merged<T: PartialEq>(
    paths: &[String],
    meta: &SampleMeta,
    reader: Reader<'_, T>,
    index: impl Fn(&T) -> usize,
) -> Result<Vec<T>, String> {
    let mut by_index = std::collections::BTreeMap::new();
    for p in paths {
        for s in read_set(p, meta, reader)? {
            let i = index(&s);
            if by_index.get(&i).is_some_and(|before| before != &s) {
                return Err(format!(
                    "{p}: sample {i} differs from the same sample in an earlier file"
                ));
            }
            by_index.insert(i, s);
        }
    }
    if let Some(count) = meta.count().filter(|c| by_index.len() < *c) {
        eprintln!(
            "note: the files hold {} of the set's {count} samples: the fit uses those",
            by_index.len()
        );
    }
    Ok(by_index.into_values().collect())
}
