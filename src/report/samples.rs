//! The files of offline sampling (`nmpcc iss`, `nmpcc terminal`): a line
//! that names the sample set, a line of column names, then one line per
//! sample, written as each finishes (so in any order). A stopped run leaves
//! complete lines and perhaps one cut short: reading keeps the complete ones,
//! so that a run resumes from them and shards merge.

/// What identifies a sample set: the command (`iss`, `terminal`) and its
/// settings (model, scenario, seed, count, ...), in order. Samples are
/// resumed or merged only with samples of the same set.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SampleMeta {
    pub kind: String,
    pub fields: Vec<(String, String)>,
}

impl SampleMeta {
    pub fn new(kind: &str, fields: &[(&str, String)]) -> SampleMeta {
        SampleMeta {
            kind: kind.to_string(),
            fields: fields
                .iter()
                .map(|(k, v)| (k.to_string(), v.clone()))
                .collect(),
        }
    }

    /// The set's sample count.
    pub fn count(&self) -> Option<usize> {
        self.get("count")?.parse().ok()
    }

    pub fn get(&self, key: &str) -> Option<&str> {
        self.fields
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The file's first line.
    pub fn line(&self) -> String {
        let fields: Vec<String> = self
            .fields
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        format!("# nmpcc {} samples: {}", self.kind, fields.join(" "))
    }

    fn parse(line: &str) -> Option<SampleMeta> {
        let rest = line.strip_prefix("# nmpcc ")?;
        let (kind, fields) = rest.split_once(" samples: ")?;
        let fields = fields
            .split_whitespace()
            .map(|kv| {
                kv.split_once('=')
                    .map(|(k, v)| (k.to_string(), v.to_string()))
            })
            .collect::<Option<Vec<_>>>()?;
        Some(SampleMeta {
            kind: kind.to_string(),
            fields,
        })
    }
}

/// A samples file of command `kind`: its set and the samples of its
/// complete lines (`parse` reads one; a last line without its newline is
/// left out, any other line that does not parse is an error naming it).
pub fn read<T>(
    text: &str,
    path: &str,
    kind: &str,
    parse: impl Fn(&str) -> Option<T>,
) -> Result<(SampleMeta, Vec<T>), String> {
    let mut lines = text.lines();
    let meta = lines
        .next()
        .and_then(SampleMeta::parse)
        .filter(|m| m.kind == kind)
        .ok_or_else(|| {
            format!("{path}:1: not an nmpcc {kind} samples file (its first line starts `# nmpcc {kind} samples:`)")
        })?;
    let columns = lines.next().unwrap_or_default().split(',').count();
    let mut rows: Vec<&str> = lines.collect();
    // Every line written ends with a newline: a last one without was cut
    // short, even where what is left of it would parse.
    if !text.ends_with('\n') {
        rows.pop();
    }
    let mut samples = Vec::with_capacity(rows.len());
    for (n, line) in rows.iter().enumerate() {
        let whole = line.split(',').count() == columns;
        match parse(line).filter(|_| whole) {
            Some(s) => samples.push(s),
            None => return Err(format!("{path}:{}: not a sample line: `{line}`", n + 3)),
        }
    }
    Ok((meta, samples))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_cut_short_is_left_out_and_another_bad_one_is_an_error() {
        let meta = SampleMeta::new("iss", &[("seed", "3".into()), ("count", "10".into())]);
        let parse = |l: &str| l.split(',').next()?.parse::<usize>().ok();
        // "2,3" parses, but without its newline it was cut short ("2,3.5").
        let text = format!("{}\nindex,v\n0,1.5\n1,2.5\n2,3", meta.line());
        let (m, rows) = read(&text, "f.csv", "iss", parse).unwrap();
        assert_eq!((m, rows), (meta.clone(), vec![0, 1]));
        let bad = format!("{}\nindex,v\nx,1\n1,2\n", meta.line());
        assert!(read(&bad, "f.csv", "iss", parse)
            .unwrap_err()
            .contains("f.csv:3"));
        assert!(read(&text, "f.csv", "terminal", parse).is_err());
        assert_eq!(meta.count(), Some(10));
    }
}
