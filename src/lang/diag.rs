//! Diagnostics: what went wrong, where, and what to do about it.
//!
//! Invariant: every diagnostic has a primary span, so every message a user sees
//! names a file, a line and a column. Diagnostics travel with results; nothing in
//! the library prints them. [`render`] turns them into text for the CLI and tests.

use crate::lang::source::{Sources, Span};
use codespan_reporting::diagnostic::{Diagnostic as CsDiagnostic, Label};
use codespan_reporting::files::{Error as FilesError, Files};
use codespan_reporting::term::{self, termcolor};
use serde::Serialize;
use std::ops::Range;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    Error,
    Warning,
}

#[derive(Debug, Clone)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
    pub span: Span,
    /// Text under the underlined primary span.
    pub label: String,
    /// Other places that explain the problem (e.g. the first of two declarations).
    pub notes: Vec<(Span, String)>,
    /// What to do about it.
    pub hints: Vec<String>,
}

impl Diagnostic {
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            message: message.into(),
            span,
            label: String::new(),
            notes: Vec::new(),
            hints: Vec::new(),
        }
    }

    pub fn warning(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(span, message)
        }
    }

    pub(crate) fn with_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = label.into();
        self
    }

    pub(crate) fn with_note(mut self, span: Span, note: impl Into<String>) -> Diagnostic {
        self.notes.push((span, note.into()));
        self
    }

    pub(crate) fn with_hint(mut self, hint: impl Into<String>) -> Diagnostic {
        self.hints.push(hint.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

pub(crate) fn has_errors(diags: &[Diagnostic]) -> bool {
    diags.iter().any(Diagnostic::is_error)
}

/// Adapter so codespan-reporting can read our sources.
struct FilesAdapter<'a>(&'a Sources);

impl<'a> Files<'a> for FilesAdapter<'a> {
    type FileId = u32;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: u32) -> Result<&'a str, FilesError> {
        Ok(self.0.file(crate::lang::source::FileId(id)).path.as_str())
    }

    fn source(&'a self, id: u32) -> Result<&'a str, FilesError> {
        Ok(self.0.file(crate::lang::source::FileId(id)).text.as_str())
    }

    fn line_index(&'a self, id: u32, byte_index: usize) -> Result<usize, FilesError> {
        let f = self.0.file(crate::lang::source::FileId(id));
        Ok(f.line_col(byte_index).0 - 1)
    }

    fn line_range(&'a self, id: u32, line_index: usize) -> Result<Range<usize>, FilesError> {
        let text = &self.0.file(crate::lang::source::FileId(id)).text;
        let mut start = 0;
        for (i, line) in text.split_inclusive('\n').enumerate() {
            if i == line_index {
                return Ok(start..start + line.len());
            }
            start += line.len();
        }
        if line_index == text.split_inclusive('\n').count() {
            return Ok(text.len()..text.len());
        }
        Err(FilesError::LineTooLarge {
            given: line_index,
            max: text.lines().count(),
        })
    }
}

fn clamp(sources: &Sources, span: Span) -> Range<usize> {
    let len = sources.file(span.file).text.len();
    let lo = (span.lo as usize).min(len);
    let hi = (span.hi as usize).clamp(lo, len);
    lo..hi
}

fn to_codespan(sources: &Sources, d: &Diagnostic) -> CsDiagnostic<u32> {
    let head = match d.severity {
        Severity::Error => CsDiagnostic::error(),
        Severity::Warning => CsDiagnostic::warning(),
    };
    let mut labels =
        vec![Label::primary(d.span.file.0, clamp(sources, d.span)).with_message(d.label.clone())];
    for (span, note) in &d.notes {
        labels
            .push(Label::secondary(span.file.0, clamp(sources, *span)).with_message(note.clone()));
    }
    head.with_message(d.message.clone())
        .with_labels(labels)
        .with_notes(d.hints.iter().map(|h| format!("hint: {h}")).collect())
}

/// Render diagnostics as text: `file:line:col`, the source line with the span
/// underlined, the message and the hints. `color` is for terminals.
pub fn render(sources: &Sources, diags: &[Diagnostic], color: bool) -> String {
    let mut buffer = if color {
        termcolor::Buffer::ansi()
    } else {
        termcolor::Buffer::no_color()
    };
    let config = term::Config::default();
    let files = FilesAdapter(sources);
    for d in diags {
        // Rendering only fails on spans outside their file, which clamp() prevents.
        if term::emit(&mut buffer, &config, &files, &to_codespan(sources, d)).is_err() {
            buffer_fallback(&mut buffer, sources, d);
        }
    }
    String::from_utf8_lossy(buffer.as_slice()).into_owned()
}

fn buffer_fallback(buffer: &mut termcolor::Buffer, sources: &Sources, d: &Diagnostic) {
    use std::io::Write;
    let _ = writeln!(
        buffer,
        "{}: {}: {}",
        sources.location(d.span),
        match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        },
        d.message
    );
}

/// A diagnostic as plain data, for `--json` output.
#[derive(Debug, Clone, Serialize)]
pub struct DiagnosticJson {
    pub severity: Severity,
    pub message: String,
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub hints: Vec<String>,
}

pub fn to_json(sources: &Sources, d: &Diagnostic) -> DiagnosticJson {
    let f = sources.file(d.span.file);
    let (line, column) = f.line_col(d.span.lo as usize);
    DiagnosticJson {
        severity: d.severity,
        message: d.message.clone(),
        file: f.path.clone(),
        line,
        column,
        hints: d.hints.clone(),
    }
}

pub use crate::text::closest;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_finds_typos_only() {
        assert_eq!(closest("Kbff", ["Kbf", "Kuf", "NT"]), Some("Kbf"));
        assert_eq!(closest("zzz", ["Kbf", "Kuf"]), None);
    }
}
