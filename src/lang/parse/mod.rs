//! Text to [`ast::File`], with pest and its Pratt parser for operator precedence.
//!
//! Invariant: parsing never panics and never stops at the first syntax error when
//! the rest of the file can still be read: after an error it resumes at the next
//! line that starts, unindented, with a declaration keyword, so a user sees several
//! independent mistakes at once.

use crate::lang::ast::*;
use crate::lang::diag::Diagnostic;
use crate::lang::source::{FileId, Span};
use pest::iterators::{Pair, Pairs};
use pest::pratt_parser::{Assoc, Op, PrattParser};
use pest::Parser;
use std::cell::{Cell, RefCell};
use std::sync::OnceLock;

mod build;
mod errors;
use build::Builder;
use errors::{resume_point, syntax_error};

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/nmpc.pest"]
struct NmpcParser;

/// Syntax errors reported for one file before giving up.
const MAX_SYNTAX_ERRORS: usize = 10;
/// Longest operator chain in one expression (`a + b + ...`) and deepest nesting of
/// parentheses, calls and sums: later stages recurse over expressions.
pub(crate) const MAX_EXPR_OPERATORS: usize = 10_000;
pub(crate) const MAX_EXPR_NESTING: usize = 500;

fn pratt() -> &'static PrattParser<Rule> {
    static PRATT: OnceLock<PrattParser<Rule>> = OnceLock::new();
    PRATT.get_or_init(|| {
        PrattParser::new()
            .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
            .op(Op::infix(Rule::mul, Assoc::Left) | Op::infix(Rule::div, Assoc::Left))
            .op(Op::prefix(Rule::neg))
            .op(Op::infix(Rule::pow, Assoc::Right))
    })
}

const RESUME_KEYWORDS: &[&str] = &[
    "model",
    "use",
    "set",
    "param",
    "state",
    "algebraic",
    "control",
    "disturbance",
    "var",
    "input",
    "function",
    "block",
    "instance",
    "cost",
    "terminal",
    "constraint",
    "subject",
    "minimize",
    "maximize",
    "setpoint",
    "point",
    "scenario",
    "der",
];

/// Parse one file: its items, or (if any part fails) the syntax errors of every
/// part, in which case the items are incomplete and must not be resolved.
pub fn parse_file(file: FileId, text: &str) -> (File, Vec<Diagnostic>) {
    // Track expected literal tokens (`)`, `,` ...) for error messages.
    static DETAIL: OnceLock<()> = OnceLock::new();
    DETAIL.get_or_init(|| pest::set_error_detail(true));
    let mut items = Vec::new();
    let mut diags = Vec::new();
    let mut start = 0usize;
    while start <= text.len() {
        let part = &text[start..];
        match NmpcParser::parse(Rule::file, part) {
            Ok(mut pairs) => {
                let b = Builder {
                    file,
                    offset: start,
                    text,
                    depth: Cell::new(0),
                    errors: RefCell::new(Vec::new()),
                };
                if let Some(file_pair) = pairs.next() {
                    for p in file_pair.into_inner() {
                        if p.as_rule() != Rule::EOI {
                            items.push(b.item(p));
                        }
                    }
                }
                diags.extend(b.errors.into_inner());
                break;
            }
            Err(err) => {
                let (pos, diag) = syntax_error(file, start, text, &err);
                diags.push(diag);
                if diags.len() >= MAX_SYNTAX_ERRORS {
                    break;
                }
                match resume_point(text, start, pos) {
                    Some(next) => start = next,
                    None => break,
                }
            }
        }
    }
    (File { items }, diags)
}
