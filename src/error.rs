//! The library's error: a message and where it applies — in the model text (a
//! span: the scenario, setting or declaration) and in a run or a horizon (the
//! sampling step, a variable, an element, a time) — so that a front end can
//! point there without parsing the message.

use crate::source::{Sources, Span};

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Error {
    pub message: String,
    /// The model text the error is about.
    pub span: Option<Span>,
    /// The closed loop's sampling step.
    pub step: Option<usize>,
    /// The variable, by its flat name.
    pub variable: Option<String>,
    /// The horizon's element.
    pub element: Option<usize>,
    /// Time from the start of the horizon or run, in the scenario's unit.
    pub time: Option<f64>,
}

impl Error {
    pub fn new(message: impl Into<String>) -> Error {
        Error {
            message: message.into(),
            ..Default::default()
        }
    }

    /// Located at `span`, unless it already points somewhere more precise.
    pub fn at(mut self, span: Span) -> Error {
        self.span.get_or_insert(span);
        self
    }

    /// At the closed loop's step `k`.
    pub(crate) fn at_step(mut self, k: usize) -> Error {
        self.step.get_or_insert(k);
        self
    }

    /// `what: message`, the place kept.
    pub(crate) fn context(mut self, what: impl std::fmt::Display) -> Error {
        self.message = format!("{what}: {}", self.message);
        self
    }

    /// The message after the model location it points at (`file:line:col: `),
    /// when it has one.
    pub fn render(&self, sources: &Sources) -> String {
        match self.span {
            Some(span) => format!("{}: {self}", sources.location(span)),
            None => self.to_string(),
        }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl From<String> for Error {
    fn from(message: String) -> Error {
        Error::new(message)
    }
}

impl From<&str> for Error {
    fn from(message: &str) -> Error {
        Error::new(message)
    }
}

impl From<Error> for String {
    fn from(e: Error) -> String {
        e.message
    }
}
