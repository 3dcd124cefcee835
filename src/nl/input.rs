//! Tokens of an `.nl` file after its header: text (one item per line, the
//! rest of a line a comment) or binary (4-byte integers, 8-byte doubles, in
//! the byte order the header names).
//!
//! Invariant: every read checks the bytes left first, so no input makes a
//! read go past the end; every failure is a [`Fail`] at a byte offset.

/// A read failure at a byte offset of the file.
#[derive(Debug, Clone)]
pub struct Fail {
    pub offset: usize,
    pub message: String,
}

pub type R<T> = Result<T, Fail>;

pub struct Input<'a> {
    bytes: &'a [u8],
    pos: usize,
    /// Start of the current token (where a failure is reported).
    token: usize,
    binary: bool,
    /// Binary numbers are big-endian (the header's arithmetic kind 2).
    big_endian: bool,
}

impl<'a> Input<'a> {
    pub fn new(bytes: &'a [u8], pos: usize, binary: bool, big_endian: bool) -> Input<'a> {
        Input {
            bytes,
            pos,
            token: pos,
            binary,
            big_endian,
        }
    }

    pub fn binary(&self) -> bool {
        self.binary
    }

    pub fn pos(&self) -> usize {
        self.pos
    }

    /// Bytes not read yet: no count in the file can ask for more items than
    /// this (each item takes at least one byte), which is checked before
    /// anything is allocated for them.
    pub(crate) fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    pub fn fail<T>(&self, message: impl Into<String>) -> R<T> {
        Err(Fail {
            offset: self.token,
            message: message.into(),
        })
    }

    pub(crate) fn at_end(&self) -> bool {
        self.pos >= self.bytes.len()
    }

    /// Text: skips blank lines and spaces before a segment letter.
    pub(crate) fn skip_blank(&mut self) {
        if self.binary {
            return;
        }
        while let Some(&c) = self.bytes.get(self.pos) {
            if c == b' ' || c == b'\t' || c == b'\r' || c == b'\n' {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    /// One byte: a segment letter, an expression code, a bound type.
    pub fn char(&mut self) -> R<u8> {
        self.token = self.pos;
        match self.bytes.get(self.pos) {
            Some(&c) => {
                self.pos += 1;
                Ok(c)
            }
            None => self.fail("unexpected end of file"),
        }
    }

    fn skip_space(&mut self) {
        while let Some(&c) = self.bytes.get(self.pos) {
            if c == b' ' || c == b'\t' || c == b'\r' {
                self.pos += 1;
            } else {
                break;
            }
        }
        self.token = self.pos;
    }

    /// The next space-separated word of a text line.
    fn word(&mut self) -> &'a [u8] {
        self.skip_space();
        let start = self.pos;
        while let Some(&c) = self.bytes.get(self.pos) {
            if c.is_ascii_whitespace() || c == b'#' {
                break;
            }
            self.pos += 1;
        }
        &self.bytes[start..self.pos]
    }

    fn take<const N: usize>(&mut self) -> R<[u8; N]> {
        self.token = self.pos;
        let Some(slice) = self.bytes.get(self.pos..self.pos + N) else {
            return self.fail("unexpected end of file");
        };
        let mut b = [0u8; N];
        b.copy_from_slice(slice);
        if self.big_endian {
            b.reverse();
        }
        self.pos += N;
        Ok(b)
    }

    /// A signed integer (binary: 4 bytes).
    pub fn int(&mut self) -> R<i64> {
        if self.binary {
            return Ok(i64::from(i32::from_le_bytes(self.take::<4>()?)));
        }
        let w = self.word();
        let text = std::str::from_utf8(w).unwrap_or("");
        match text.parse::<i64>() {
            Ok(v) if v.unsigned_abs() <= i32::MAX as u64 => Ok(v),
            Ok(_) => self.fail(format!("integer `{text}` is too large")),
            Err(_) if w.is_empty() => self.fail("expected an integer, found the end of the line"),
            Err(_) => self.fail(format!("expected an integer, found `{}`", show(w))),
        }
    }

    /// A nonnegative integer.
    pub(crate) fn uint(&mut self) -> R<usize> {
        let v = self.int()?;
        if v < 0 {
            return self.fail(format!("expected a nonnegative integer, found {v}"));
        }
        Ok(v as usize)
    }

    /// A nonnegative integer below `bound`, naming what it indexes.
    pub fn index(&mut self, bound: usize, what: &str) -> R<usize> {
        let v = self.uint()?;
        if v >= bound {
            return self.fail(format!(
                "{what} index {v} is out of range (the header declares {bound})"
            ));
        }
        Ok(v)
    }

    /// A text number that may be absent at the end of a header line.
    pub(crate) fn optional_uint(&mut self) -> R<Option<usize>> {
        self.skip_space();
        match self.bytes.get(self.pos) {
            Some(c) if c.is_ascii_digit() => self.uint().map(Some),
            _ => Ok(None),
        }
    }

    /// A text number that may be absent (header option values).
    pub(crate) fn optional_double(&mut self) -> R<Option<f64>> {
        self.skip_space();
        match self.bytes.get(self.pos) {
            Some(c) if c.is_ascii_digit() || matches!(c, b'-' | b'+' | b'.') => {
                self.double().map(Some)
            }
            _ => Ok(None),
        }
    }

    /// A double (binary: 8 bytes).
    pub fn double(&mut self) -> R<f64> {
        if self.binary {
            return Ok(f64::from_le_bytes(self.take::<8>()?));
        }
        let w = self.word();
        let text = std::str::from_utf8(w).unwrap_or("");
        match text.parse::<f64>() {
            Ok(v) => Ok(v),
            Err(_) if w.is_empty() => self.fail("expected a number, found the end of the line"),
            Err(_) => self.fail(format!("expected a number, found `{}`", show(w))),
        }
    }

    /// An `s` constant (binary: a 2-byte integer).
    pub fn short(&mut self) -> R<f64> {
        if self.binary {
            return Ok(f64::from(i16::from_le_bytes(self.take::<2>()?)));
        }
        self.double()
    }

    /// An `l` constant (binary: a 4-byte integer, as ASL writes it).
    pub fn long(&mut self) -> R<f64> {
        if self.binary {
            return Ok(f64::from(i32::from_le_bytes(self.take::<4>()?)));
        }
        self.double()
    }

    /// A suffix or function name (binary: a length, then the bytes).
    pub fn name(&mut self) -> R<String> {
        if self.binary {
            let n = self.uint()?;
            if n > self.remaining() {
                return self.fail(format!("a name of {n} bytes runs past the end of the file"));
            }
            let s = String::from_utf8_lossy(&self.bytes[self.pos..self.pos + n]).into_owned();
            self.pos += n;
            return Ok(s);
        }
        let w = self.word();
        if w.is_empty() {
            return self.fail("expected a name");
        }
        Ok(String::from_utf8_lossy(w).into_owned())
    }

    /// The rest of the current line, not consumed (for header comments).
    pub(crate) fn rest_of_line(&self) -> &'a [u8] {
        let start = self.pos.min(self.bytes.len());
        let rest = &self.bytes[start..];
        let end = rest.iter().position(|&c| c == b'\n').unwrap_or(rest.len());
        &rest[..end]
    }

    /// Text: the rest of the line (a comment) and its newline. Binary: nothing.
    pub(crate) fn end_line(&mut self) -> R<()> {
        if self.binary {
            return Ok(());
        }
        match self.bytes[self.pos.min(self.bytes.len())..]
            .iter()
            .position(|&c| c == b'\n')
        {
            Some(k) => {
                self.pos += k + 1;
                Ok(())
            }
            // A last line without a newline is accepted.
            None => {
                self.pos = self.bytes.len();
                Ok(())
            }
        }
    }
}

/// Bytes of the file as they may be shown in a message.
pub fn show(w: &[u8]) -> String {
    let s: String = w
        .iter()
        .take(40)
        .map(|&c| {
            if c.is_ascii_graphic() || c == b' ' {
                c as char
            } else {
                '?'
            }
        })
        .collect();
    if w.len() > 40 {
        format!("{s}...")
    } else {
        s
    }
}
