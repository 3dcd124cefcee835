//! docs/tutorial.md stays true: its model blocks make docs/tutorial/cstr.nmpc,
//! and every command runs, on the file as the tutorial has it at that
//! point, and prints the lines shown after it.

use crate::common;

/// A printed line is the one the tutorial shows: the same text, numbers
/// within 1e-9 of each other relatively (a sum's last digits follow the
/// solver's round-off, which no reader compares).
fn same_line(printed: &str, shown: &str) -> bool {
    let (p, s) = (printed.trim_end(), shown.trim_end());
    if p == s {
        return true;
    }
    let split = |t: &str| -> Vec<String> {
        t.split(|c: char| c.is_whitespace() || c == ',' || c == ':')
            .filter(|w| !w.is_empty())
            .map(String::from)
            .collect()
    };
    let (pw, sw) = (split(p), split(s));
    pw.len() == sw.len()
        && pw.iter().zip(&sw).all(|(a, b)| {
            a == b
                || match (a.parse::<f64>(), b.parse::<f64>()) {
                    (Ok(x), Ok(y)) => (x - y).abs() <= 1e-9 * x.abs().max(y.abs()),
                    _ => false,
                }
        })
}

/// The fenced blocks of a markdown text: (language, body), in order.
fn blocks(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        let Some(lang) = line.strip_prefix("```") else {
            continue;
        };
        let mut body = String::new();
        for l in lines.by_ref() {
            if l.starts_with("```") {
                break;
            }
            body.push_str(l);
            body.push('\n');
        }
        out.push((lang.trim().to_string(), body));
    }
    out
}

#[test]
fn the_tutorials_commands_run_and_print_what_it_shows() {
    let doc = std::fs::read_to_string(common::root().join("docs/tutorial.md")).unwrap();
    let dir = std::env::temp_dir().join(format!("nmpcc_tutorial_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("cstr.nmpc");
    let mut model = String::new();
    let mut last_output: Option<String> = None;
    let mut commands = 0;
    for (lang, body) in blocks(&doc) {
        match lang.as_str() {
            "nmpc" => {
                model.push_str(&body);
                last_output = None;
            }
            "sh" => {
                std::fs::write(&file, &model).unwrap();
                let line = body.trim();
                let args: Vec<&str> = line
                    .strip_prefix("nmpcc ")
                    .unwrap_or_else(|| panic!("not an nmpcc command: {line}"))
                    .split_whitespace()
                    .collect();
                let out = std::process::Command::new(env!("CARGO_BIN_EXE_nmpcc"))
                    .args(&args)
                    .current_dir(&dir)
                    .output()
                    .expect("run nmpcc");
                let printed = format!(
                    "{}{}",
                    String::from_utf8_lossy(&out.stdout),
                    String::from_utf8_lossy(&out.stderr)
                );
                assert!(out.status.success(), "`{line}` failed:\n{printed}");
                last_output = Some(printed);
                commands += 1;
            }
            "text" => {
                if let Some(printed) = last_output.take() {
                    for shown in body.lines().filter(|l| !l.trim().is_empty()) {
                        assert!(
                            printed.lines().any(|p| same_line(p, shown)),
                            "the tutorial shows `{shown}`, the command printed:\n{printed}"
                        );
                    }
                }
            }
            _ => {}
        }
    }
    assert!(commands >= 6, "{commands} commands");
    let finished = std::fs::read_to_string(common::root().join("docs/tutorial/cstr.nmpc")).unwrap();
    assert_eq!(
        model, finished,
        "docs/tutorial/cstr.nmpc is the tutorial's blocks joined"
    );
    for out in ["track.csv", "track.svg", "fouled.svg"] {
        assert!(dir.join(out).exists(), "{out} written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
