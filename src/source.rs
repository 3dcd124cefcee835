//! Source files and spans.
//!
//! Invariant: a [`Span`] is a byte range into exactly one file of [`Sources`]; line
//! and column numbers are computed from it on demand (1-based, columns in chars).

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct FileId(pub u32);

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Span {
    pub file: FileId,
    pub lo: u32,
    pub hi: u32,
}

impl Span {
    pub fn new(file: FileId, lo: usize, hi: usize) -> Span {
        Span {
            file,
            lo: lo as u32,
            hi: hi as u32,
        }
    }

    /// The smallest span covering both (same file assumed; else `self`).
    pub fn to(self, other: Span) -> Span {
        if self.file != other.file {
            return self;
        }
        Span {
            file: self.file,
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }
}

#[derive(Debug, Clone)]
pub struct SourceFile {
    /// The path as the user gave it (or `stdlib/NAME` for the embedded library).
    pub path: String,
    pub text: String,
    line_starts: Vec<usize>,
    /// A binary file (a binary `.nl`): no text is kept, and locations are
    /// byte offsets.
    pub binary: bool,
}

impl SourceFile {
    fn new(path: String, text: String) -> SourceFile {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        SourceFile {
            path,
            text,
            line_starts,
            binary: false,
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub(crate) fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = self.line_starts[line];
        let col = self.text[start..offset].chars().count() + 1;
        (line + 1, col)
    }
}

/// All files a compilation read, in the order they were read.
#[derive(Debug, Default, Clone)]
pub struct Sources {
    files: Vec<SourceFile>,
}

impl Sources {
    pub fn new() -> Sources {
        Sources::default()
    }

    pub(crate) fn add(&mut self, path: impl Into<String>, text: impl Into<String>) -> FileId {
        self.files.push(SourceFile::new(path.into(), text.into()));
        FileId(self.files.len() as u32 - 1)
    }

    /// A binary file: spans into it are byte offsets, shown as such.
    pub(crate) fn add_binary(&mut self, path: impl Into<String>) -> FileId {
        let mut f = SourceFile::new(path.into(), String::new());
        f.binary = true;
        self.files.push(f);
        FileId(self.files.len() as u32 - 1)
    }

    pub fn file(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    pub fn files(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files
            .iter()
            .enumerate()
            .map(|(i, f)| (FileId(i as u32), f))
    }

    /// `path:line:col` of the start of a span.
    pub fn location(&self, span: Span) -> String {
        let f = self.file(span.file);
        if f.binary {
            return format!("{}: byte {}", f.path, span.lo);
        }
        let (line, col) = f.line_col(span.lo as usize);
        format!("{}:{}:{}", f.path, line, col)
    }

    /// The source text of a span.
    pub fn snippet(&self, span: Span) -> &str {
        let f = self.file(span.file);
        let lo = (span.lo as usize).min(f.text.len());
        let hi = (span.hi as usize).clamp(lo, f.text.len());
        &f.text[lo..hi]
    }
}
