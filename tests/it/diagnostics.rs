//! The corpus of bad inputs in tests/bad: each one's diagnostics, as a user sees
//! them, are a snapshot. Files named `warn_*` must compile with warnings only;
//! every other file must fail, and every diagnostic names file, line and column.

use crate::common;

use nmpcc::lang::Options;

fn options_for(name: &str) -> Options {
    if name.starts_with("override_") {
        Options {
            overrides: vec![("NT".to_string(), 3.0)],
        }
    } else {
        Options::default()
    }
}

#[test]
fn bad_inputs() {
    let files = common::files_in("tests/bad", "nmpc");
    assert!(files.len() >= 25, "the corpus has {} files", files.len());
    for rel in files {
        let name = rel
            .trim_start_matches("tests/bad/")
            .trim_end_matches(".nmpc")
            .to_string();
        let compiled = common::compile_repo_file(&rel, &options_for(&name));
        let text = common::rendered(&compiled);
        let errors = compiled.diags.iter().filter(|d| d.is_error()).count();
        if name.starts_with("warn_") {
            assert_eq!(errors, 0, "{rel} should only warn:\n{text}");
            assert!(compiled.model.is_some());
            assert!(!compiled.diags.is_empty(), "{rel} should warn");
        } else {
            assert!(errors > 0, "{rel} should fail but compiled");
            assert!(compiled.model.is_none());
        }
        for d in &compiled.diags {
            let loc = compiled.sources.location(d.span);
            assert!(
                text.contains(&loc),
                "{rel}: the rendering does not name {loc}:\n{text}"
            );
        }
        insta::assert_snapshot!(name, text);
    }
}
