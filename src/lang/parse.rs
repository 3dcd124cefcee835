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

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/nmpc.pest"]
struct NmpcParser;

/// Syntax errors reported for one file before giving up.
const MAX_SYNTAX_ERRORS: usize = 10;
/// Longest operator chain in one expression (`a + b + ...`) and deepest nesting of
/// parentheses, calls and sums: later stages recurse over expressions.
pub const MAX_EXPR_OPERATORS: usize = 10_000;
pub const MAX_EXPR_NESTING: usize = 500;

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

/// The start of the first unindented line after `pos` that begins with a keyword.
fn resume_point(text: &str, start: usize, pos: usize) -> Option<usize> {
    let this_line = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    // An error at the first token of a line means the statement before it is
    // broken and this line may be fine: resume here (always past `start`).
    let mut line_start = if this_line > start && text[this_line..pos].trim().is_empty() {
        this_line
    } else {
        text[pos..].find('\n').map(|i| pos + i + 1)?
    };
    while line_start < text.len() {
        let line = &text[line_start..];
        let word: String = line
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if RESUME_KEYWORDS.contains(&word.as_str()) {
            return Some(line_start);
        }
        line_start = match line.find('\n') {
            Some(i) => line_start + i + 1,
            None => return None,
        };
    }
    None
}

fn syntax_error(
    file: FileId,
    offset: usize,
    text: &str,
    err: &pest::error::Error<Rule>,
) -> (usize, Diagnostic) {
    use pest::error::{ErrorVariant, InputLocation};
    let pos = offset
        + match err.location {
            InputLocation::Pos(p) => p,
            InputLocation::Span((s, _)) => s,
        };
    let pos = pos.min(text.len());
    let end = next_token_end(text, pos);
    let span = Span::new(file, pos, end);
    let found = if pos >= text.len() {
        "the end of the file".to_string()
    } else {
        format!("`{}`", &text[pos..end])
    };
    let tokens: Vec<String> = err
        .parse_attempts()
        .map(|a| {
            a.expected_tokens()
                .into_iter()
                .map(|t| t.to_string())
                .filter(|t| PUNCTUATION.contains(&t.as_str()))
                .map(|t| format!("`{t}`"))
                .collect()
        })
        .unwrap_or_default();
    let expected = match &err.variant {
        ErrorVariant::ParsingError { positives, .. } => describe_expected(positives, tokens),
        ErrorVariant::CustomError { message } => message.clone(),
    };
    let mut diag = Diagnostic::error(
        span,
        format!("syntax error: expected {expected}, found {found}"),
    )
    .with_label(format!("expected {expected}"));
    if let Some(hint) = syntax_hint(text, pos) {
        diag = diag.with_hint(hint);
    }
    (pos, diag)
}

fn next_token_end(text: &str, pos: usize) -> usize {
    let rest = &text[pos.min(text.len())..];
    let mut chars = rest.char_indices();
    match chars.next() {
        None => pos,
        Some((_, c)) if c.is_ascii_alphanumeric() || c == '_' || c == '.' => {
            let len = rest
                .char_indices()
                .find(|(_, c)| !(c.is_ascii_alphanumeric() || *c == '_' || *c == '.'))
                .map_or(rest.len(), |(i, _)| i);
            pos + len
        }
        Some((_, c)) => pos + c.len_utf8(),
    }
}

fn syntax_hint(text: &str, pos: usize) -> Option<String> {
    let rest = &text[pos.min(text.len())..];
    let before = text[..pos.min(text.len())].trim_end();
    if rest.starts_with("**") || (rest.starts_with('*') && before.ends_with('*')) {
        return Some("powers are written `a^b`".into());
    }
    if rest.starts_with('=') && before.ends_with('=') {
        return Some("an equation is written with one `=`; `==` compares in conditions".into());
    }
    if rest.starts_with('=') && before.ends_with(['<', '>', '!']) {
        return Some("comparison operators are `==`, `!=`, `<=`, `>=`, `<`, `>`".into());
    }
    if rest.starts_with("==") {
        return Some(
            "an equation is written with a single `=`; `==` compares indices in conditions".into(),
        );
    }
    if rest.is_empty() {
        return Some("the file ends early: is a `}`, `)` or `]` missing?".into());
    }
    let word: String = rest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let reserved = [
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
        "der",
        "cost",
        "terminal",
        "constraint",
        "subject",
        "minimize",
        "maximize",
        "scenario",
        "setpoint",
        "point",
        "extends",
        "for",
        "in",
        "sum",
        "if",
        "then",
        "else",
        "and",
        "or",
        "not",
        "diff",
        "union",
        "inter",
        "inf",
        "soft",
        "init",
        "guess",
        "unit",
        "at",
    ];
    let line_start = text[..pos.min(text.len())].rfind('\n').map_or(0, |i| i + 1);
    let starts_line = text[line_start..pos.min(text.len())].trim().is_empty();
    if reserved.contains(&word.as_str()) && starts_line {
        return Some("the statement before this line is incomplete".into());
    }
    if reserved.contains(&word.as_str()) {
        return Some(format!(
            "`{word}` is a keyword; if it is meant as a name, choose another name"
        ));
    }
    None
}

/// Literal tokens worth naming in "expected ..." messages.
const PUNCTUATION: &[&str] = &[",", ")", "]", "}", "=", ":", "..", "(", "[", "{"];

fn describe_expected(rules: &[Rule], tokens: Vec<String>) -> String {
    let mut names: Vec<String> = rules
        .iter()
        .filter_map(|r| describe_rule(*r))
        .map(String::from)
        .collect();
    names.sort_unstable();
    names.dedup();
    if names.iter().any(|n| n == "an expression") {
        names.retain(|n| n != "a name" && n != "a number");
    }
    // Missing closing brackets and commas first: they are the usual culprits. An
    // opening bracket is just the start of an expression.
    let has_expr = names.iter().any(|n| n == "an expression");
    let mut all: Vec<String> = tokens
        .into_iter()
        .filter(|t| !(has_expr && matches!(t.as_str(), "`(`" | "`[`" | "`{`")))
        .collect();
    all.dedup();
    all.extend(names);
    match all.len() {
        0 => "something else".to_string(),
        1 => all.remove(0),
        _ => {
            let last = all.pop().unwrap_or_default();
            format!("{} or {}", all.join(", "), last)
        }
    }
}

fn describe_rule(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::EOI => "a declaration",
        Rule::ident | Rule::word | Rule::set_name | Rule::label => "a name",
        Rule::string => "a string in double quotes",
        Rule::number | Rule::integer => "a number",
        Rule::expr
        | Rule::term
        | Rule::reference
        | Rule::call
        | Rule::der_call
        | Rule::if_expr
        | Rule::sum_expr
        | Rule::inf
        | Rule::neg
        | Rule::value
        | Rule::table => "an expression",
        Rule::add | Rule::sub | Rule::mul | Rule::div | Rule::pow => "an operator",
        Rule::set_expr | Rule::set_range | Rule::set_list | Rule::set_op | Rule::anon_set => {
            "a set"
        }
        Rule::set_elem => "a set element",
        Rule::domain | Rule::binding | Rule::for_clause => "an index domain",
        Rule::cond | Rule::comparison | Rule::cond_and | Rule::cond_not | Rule::not_kw => {
            "a condition"
        }
        Rule::rel_op => "a comparison (`<=`, `>=`, `==`, ...)",
        Rule::bounds => "bounds `in [lo, hi]`",
        Rule::init_attr => "`init`",
        Rule::soft_attr => "`soft`",
        Rule::unit_attr => "`unit`",
        Rule::scale_attr => "`scale`",
        Rule::var_kind => "a declaration",
        Rule::index => "an index `[...]`",
        Rule::setting => "a scenario setting `key = value`",
        Rule::svalue | Rule::smap | Rule::slist => "a value",
        Rule::smap_entry => "an entry `name = value`",
        Rule::inst_arg => "an argument `name = value`",
        Rule::call_arg => "an argument",
        Rule::table_entry | Rule::table_key | Rule::key_tuple | Rule::key_atom => "a table entry",
        Rule::model_decl
        | Rule::use_decl
        | Rule::set_decl
        | Rule::param_decl
        | Rule::var_decl
        | Rule::input_decl
        | Rule::function_decl
        | Rule::block_decl
        | Rule::instance_decl
        | Rule::equation
        | Rule::cost_decl
        | Rule::constraint_decl
        | Rule::objective_decl
        | Rule::setpoint_decl
        | Rule::point_decl
        | Rule::scenario_decl => "a declaration",
        Rule::kw_in => "`in`",
        Rule::kw_then => "`then`",
        Rule::kw_else => "`else`",
        Rule::kw_to => "`to`",
        Rule::kw_cost => "`cost`",
        Rule::kw_at => "`at`",
        _ => return None,
    })
}

/// Builds AST nodes from pest pairs of one parsed part of a file.
struct Builder<'t> {
    file: FileId,
    offset: usize,
    /// The whole file, for trimming spans.
    text: &'t str,
    /// Current nesting of expressions.
    depth: Cell<usize>,
    /// Limits exceeded while building (the grammar cannot express them).
    errors: RefCell<Vec<Diagnostic>>,
}

fn is_keyword(rule: Rule) -> bool {
    matches!(
        rule,
        Rule::kw_and
            | Rule::kw_at
            | Rule::kw_block
            | Rule::kw_constraint
            | Rule::kw_cost
            | Rule::kw_der
            | Rule::kw_else
            | Rule::kw_for
            | Rule::kw_function
            | Rule::kw_if
            | Rule::kw_in
            | Rule::kw_inf
            | Rule::kw_input
            | Rule::kw_instance
            | Rule::kw_model
            | Rule::kw_not
            | Rule::kw_or
            | Rule::kw_param
            | Rule::kw_scenario
            | Rule::kw_set
            | Rule::kw_setpoint
            | Rule::kw_scale
            | Rule::kw_soft
            | Rule::kw_subject
            | Rule::kw_sum
            | Rule::kw_terminal
            | Rule::kw_then
            | Rule::kw_to
            | Rule::kw_unit
            | Rule::kw_use
            | Rule::kw_init
            | Rule::kw_point
            | Rule::kw_extends
    )
}

/// The meaningful children of a pair (keyword tokens dropped).
fn kids(pair: Pair<'_, Rule>) -> Vec<Pair<'_, Rule>> {
    pair.into_inner()
        .filter(|p| !is_keyword(p.as_rule()))
        .collect()
}

impl Builder<'_> {
    /// The span of a pair without the whitespace and comments that pest's implicit
    /// skipping leaves at its end.
    fn span(&self, pair: &Pair<'_, Rule>) -> Span {
        let s = pair.as_span();
        let lo = self.offset + s.start();
        let hi = trim_end(self.text, lo, self.offset + s.end());
        Span::new(self.file, lo, hi)
    }

    fn ident(&self, pair: Pair<'_, Rule>) -> Ident {
        let text = pair.as_str();
        let name = text
            .strip_prefix('\'')
            .and_then(|t| t.strip_suffix('\''))
            .unwrap_or(text);
        Ident {
            name: name.to_string(),
            span: self.span(&pair),
        }
    }

    fn string(&self, pair: Pair<'_, Rule>) -> String {
        pair.into_inner()
            .next()
            .map(|p| p.as_str().to_string())
            .unwrap_or_default()
    }

    fn item(&self, pair: Pair<'_, Rule>) -> Item {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::model_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: model name"));
                let description = k.next().map(|p| self.string(p));
                Item::Model(ModelDecl {
                    name,
                    description,
                    span,
                })
            }
            Rule::use_decl => {
                let path = kids(pair)
                    .into_iter()
                    .next()
                    .map(|p| self.string(p))
                    .unwrap_or_default();
                Item::Use(UseDecl { path, span })
            }
            Rule::set_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: set name"));
                let value = self.set_expr(k.next().expect("grammar: set value"));
                Item::Set(SetDecl { name, value, span })
            }
            Rule::param_decl => {
                let mut name = None;
                let mut domain = None;
                let mut value = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::domain => domain = Some(self.domain(p)),
                        Rule::value => value = Some(self.value(p)),
                        _ => {}
                    }
                }
                Item::Param(ParamDecl {
                    name: name.expect("grammar: param name"),
                    domain,
                    value: value.expect("grammar: param value"),
                    span,
                })
            }
            Rule::var_decl => Item::Var(self.var_decl(pair, span)),
            Rule::input_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: input name"));
                let domain = k.next().map(|p| self.domain(p));
                Item::Input(InputDecl { name, domain, span })
            }
            Rule::function_decl => {
                let mut k = kids(pair);
                let body = self.expr(k.pop().expect("grammar: function body"));
                let mut names = k.into_iter().map(|p| self.ident(p));
                let name = names.next().expect("grammar: function name");
                Item::Function(FunctionDecl {
                    name,
                    params: names.collect(),
                    body,
                    span,
                })
            }
            Rule::block_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: block name"));
                let items = k.map(|p| self.item(p)).collect();
                Item::Block(BlockDecl { name, items, span })
            }
            Rule::instance_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: instance name"));
                let block = self.ident(k.next().expect("grammar: block name"));
                let args = k.map(|p| self.inst_arg(p)).collect();
                Item::Instance(InstanceDecl {
                    name,
                    block,
                    args,
                    span,
                })
            }
            Rule::equation => {
                let mut label = None;
                let mut exprs = Vec::new();
                let mut scale = None;
                let mut domain = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::label => label = Some(self.label(p)),
                        Rule::expr => exprs.push(self.expr(p)),
                        Rule::scale_attr => scale = Some(self.scale(p)),
                        Rule::for_clause => domain = Some(self.for_clause(p)),
                        _ => {}
                    }
                }
                let rhs = exprs.pop().expect("grammar: equation rhs");
                let lhs = exprs.pop().expect("grammar: equation lhs");
                Item::Equation(EquationDecl {
                    label,
                    lhs,
                    rhs,
                    scale,
                    domain,
                    span,
                })
            }
            Rule::cost_decl => {
                let mut terminal = false;
                let mut name = None;
                let mut expr = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::terminal_kw => terminal = true,
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::expr => expr = Some(self.expr(p)),
                        _ => {}
                    }
                }
                Item::Cost(CostDecl {
                    name: name.expect("grammar: cost name"),
                    terminal,
                    expr: expr.expect("grammar: cost expression"),
                    span,
                })
            }
            Rule::constraint_decl => {
                let mut label = None;
                let mut parts = Vec::new();
                let mut ops = Vec::new();
                let mut soft = None;
                let mut scale = None;
                let mut domain = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::label => label = Some(self.label(p)),
                        Rule::expr => parts.push(self.expr(p)),
                        Rule::rel_op => ops.push((rel_op(p.as_str()), self.span(&p))),
                        Rule::soft_attr => soft = Some(self.soft(p)),
                        Rule::scale_attr => scale = Some(self.scale(p)),
                        Rule::for_clause => domain = Some(self.for_clause(p)),
                        _ => {}
                    }
                }
                Item::Constraint(ConstraintDecl {
                    label,
                    parts,
                    ops,
                    soft,
                    scale,
                    domain,
                    span,
                })
            }
            Rule::objective_decl => {
                let mut sense = Sense::Minimize;
                let mut name = None;
                let mut expr = None;
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::objective_sense if p.as_str().starts_with("max") => {
                            sense = Sense::Maximize
                        }
                        Rule::ident => name = Some(self.ident(p)),
                        Rule::expr => expr = Some(self.expr(p)),
                        _ => {}
                    }
                }
                Item::Objective(ObjectiveDecl {
                    sense,
                    name,
                    expr: expr.expect("grammar: objective expression"),
                    span,
                })
            }
            Rule::setpoint_decl => {
                let value = self.svalue(kids(pair).into_iter().next().expect("grammar: setpoint"));
                Item::Setpoint(SetpointDecl { value, span })
            }
            Rule::point_decl => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: point name"));
                let value = self.svalue(k.next().expect("grammar: point value"));
                Item::Point(PointDecl { name, value, span })
            }
            Rule::scenario_decl => {
                let mut name = None;
                let mut extends = None;
                let mut description = None;
                let mut settings = Vec::new();
                for p in kids(pair) {
                    match p.as_rule() {
                        Rule::ident if name.is_none() => name = Some(self.ident(p)),
                        Rule::ident => extends = Some(self.ident(p)),
                        Rule::string => description = Some(self.string(p)),
                        Rule::setting => settings.push(self.setting(p)),
                        _ => {}
                    }
                }
                Item::Scenario(ScenarioDecl {
                    name: name.expect("grammar: scenario name"),
                    extends,
                    description,
                    settings,
                    span,
                })
            }
            r => unreachable!("grammar: unexpected item {r:?}"),
        }
    }

    fn label(&self, pair: Pair<'_, Rule>) -> Ident {
        self.ident(kids(pair).into_iter().next().expect("grammar: label name"))
    }

    fn var_decl(&self, pair: Pair<'_, Rule>, span: Span) -> VarDecl {
        let mut kind = VarKind::State;
        let mut name = None;
        let mut domain = None;
        let mut bounds = None;
        let mut init = None;
        let mut soft = None;
        let mut unit = None;
        let mut scale = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::var_kind => {
                    kind = match p.as_str().trim() {
                        "state" => VarKind::State,
                        "algebraic" => VarKind::Algebraic,
                        "control" => VarKind::Control,
                        "disturbance" => VarKind::Disturbance,
                        _ => VarKind::Decision,
                    }
                }
                Rule::ident => name = Some(self.ident(p)),
                Rule::domain => domain = Some(self.domain(p)),
                Rule::bounds => {
                    let bspan = self.span(&p);
                    let mut k = kids(p).into_iter();
                    let lo = self.expr(k.next().expect("grammar: lower bound"));
                    let hi = self.expr(k.next().expect("grammar: upper bound"));
                    bounds = Some(Bounds {
                        lo,
                        hi,
                        span: bspan,
                    });
                }
                Rule::init_attr => {
                    init = kids(p).into_iter().next().map(|v| self.value(v));
                }
                Rule::soft_attr => soft = Some(self.soft(p)),
                Rule::unit_attr => {
                    unit = kids(p).into_iter().next().map(|s| self.string(s));
                }
                Rule::scale_attr => scale = Some(self.scale(p)),
                _ => {}
            }
        }
        VarDecl {
            kind,
            name: name.expect("grammar: variable name"),
            domain,
            bounds,
            init,
            soft,
            unit,
            scale,
            span,
        }
    }

    fn scale(&self, pair: Pair<'_, Rule>) -> Expr {
        let inner = kids(pair)
            .into_iter()
            .next()
            .expect("grammar: scale factor");
        self.expr(inner)
    }

    fn soft(&self, pair: Pair<'_, Rule>) -> Soft {
        let span = self.span(&pair);
        let penalty = kids(pair).into_iter().next().map(|p| self.expr(p));
        Soft { penalty, span }
    }

    fn inst_arg(&self, pair: Pair<'_, Rule>) -> InstArg {
        let span = self.span(&pair);
        let mut k = kids(pair);
        let value = self.expr(k.pop().expect("grammar: argument value"));
        let mut names = k.into_iter().map(|p| self.ident(p));
        let name = names.next().expect("grammar: argument name");
        InstArg {
            name,
            indices: names.collect(),
            value,
            span,
        }
    }

    fn setting(&self, pair: Pair<'_, Rule>) -> Setting {
        let span = self.span(&pair);
        let mut key = None;
        let mut at = None;
        let mut value = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::word => key = Some(self.ident(p)),
                Rule::expr => at = Some(self.expr(p)),
                Rule::svalue => value = Some(self.svalue(p)),
                _ => {}
            }
        }
        Setting {
            key: key.expect("grammar: setting key"),
            at,
            value: value.expect("grammar: setting value"),
            span,
        }
    }

    fn svalue(&self, pair: Pair<'_, Rule>) -> SValue {
        let inner = kids(pair).into_iter().next().expect("grammar: value");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::smap => SValue::Map(self.smap_entries(inner), span),
            Rule::slist => SValue::List(
                kids(inner).into_iter().map(|p| self.svalue(p)).collect(),
                span,
            ),
            Rule::string => SValue::Text(self.string(inner), span),
            _ => SValue::Expr(self.expr(inner)),
        }
    }

    fn smap_entries(&self, pair: Pair<'_, Rule>) -> Vec<(Expr, SValue)> {
        kids(pair)
            .into_iter()
            .map(|entry| {
                let mut k = kids(entry).into_iter();
                let key = self.expr(k.next().expect("grammar: map key"));
                let value = self.svalue(k.next().expect("grammar: map value"));
                (key, value)
            })
            .collect()
    }

    fn value(&self, pair: Pair<'_, Rule>) -> Value {
        let inner = kids(pair).into_iter().next().expect("grammar: value");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::table => Value::Table(self.table_entries(inner), span),
            _ => Value::Expr(self.expr(inner)),
        }
    }

    fn table_entries(&self, table: Pair<'_, Rule>) -> Vec<TableEntry> {
        kids(table)
            .into_iter()
            .map(|entry| {
                let mut key = Vec::new();
                let mut value = None;
                for p in kids(entry) {
                    match p.as_rule() {
                        Rule::table_key => {
                            let first = kids(p.clone()).into_iter().next();
                            match first {
                                Some(t) if t.as_rule() == Rule::key_tuple => {
                                    key = kids(t).into_iter().map(|a| self.set_elem(a)).collect();
                                }
                                _ => key = vec![self.set_elem(p)],
                            }
                        }
                        Rule::table => {
                            let span = self.span(&p);
                            value = Some(TableValue::Table(self.table_entries(p), span));
                        }
                        _ => value = Some(TableValue::Expr(self.expr(p))),
                    }
                }
                TableEntry {
                    key,
                    value: value.expect("grammar: table value"),
                }
            })
            .collect()
    }

    fn set_elem(&self, pair: Pair<'_, Rule>) -> SetElemLit {
        let inner = kids(pair).into_iter().next().expect("grammar: set element");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::integer => match inner.as_str().parse::<i64>() {
                Ok(v) => SetElemLit::Int(v, span),
                // Too long for i64: keep it as a symbol so resolution reports it.
                Err(_) => SetElemLit::Sym(self.ident(inner)),
            },
            _ => SetElemLit::Sym(self.ident(inner)),
        }
    }

    fn set_expr(&self, pair: Pair<'_, Rule>) -> SetExpr {
        let span = self.span(&pair);
        let mut k = kids(pair).into_iter();
        let mut acc = self.set_term(k.next().expect("grammar: set term"));
        while let Some(op) = k.next() {
            let op = match op.as_str().trim() {
                "diff" => SetOp::Diff,
                "union" => SetOp::Union,
                _ => SetOp::Inter,
            };
            let rhs = self.set_term(k.next().expect("grammar: set operand"));
            acc = SetExpr::Op(Box::new(acc), op, Box::new(rhs), span);
        }
        acc
    }

    fn set_term(&self, pair: Pair<'_, Rule>) -> SetExpr {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::set_range => {
                let mut k = kids(pair).into_iter();
                let lo = self.expr(k.next().expect("grammar: range start"));
                let hi = self.expr(k.next().expect("grammar: range end"));
                SetExpr::Range(Box::new(lo), Box::new(hi), span)
            }
            Rule::set_list => SetExpr::List(
                kids(pair).into_iter().map(|p| self.set_elem(p)).collect(),
                span,
            ),
            Rule::set_name => {
                SetExpr::Name(self.ident(kids(pair).into_iter().next().expect("grammar: set name")))
            }
            Rule::set_expr => self.set_expr(pair),
            r => unreachable!("grammar: unexpected set term {r:?}"),
        }
    }

    fn domain(&self, pair: Pair<'_, Rule>) -> Domain {
        let span = self.span(&pair);
        Domain {
            items: kids(pair)
                .into_iter()
                .map(|p| self.domain_item(p))
                .collect(),
            span,
        }
    }

    fn for_clause(&self, pair: Pair<'_, Rule>) -> Domain {
        self.domain(pair)
    }

    fn domain_item(&self, pair: Pair<'_, Rule>) -> DomainItem {
        match pair.as_rule() {
            Rule::binding => {
                let inner = kids(pair);
                match inner.as_slice() {
                    [only] if only.as_rule() == Rule::anon_set => {
                        let set_pair = kids(only.clone())
                            .into_iter()
                            .next()
                            .expect("grammar: anonymous set");
                        DomainItem::Bind {
                            name: None,
                            set: self.set_expr(set_pair),
                        }
                    }
                    _ => {
                        let mut k = inner.into_iter();
                        let name = self.ident(k.next().expect("grammar: index name"));
                        let set = self.set_expr(k.next().expect("grammar: index set"));
                        DomainItem::Bind {
                            name: Some(name),
                            set,
                        }
                    }
                }
            }
            _ => DomainItem::Cond(self.cond(pair)),
        }
    }

    fn cond(&self, pair: Pair<'_, Rule>) -> Cond {
        let span = self.span(&pair);
        match pair.as_rule() {
            Rule::cond => {
                let mut parts: Vec<Cond> = kids(pair).into_iter().map(|p| self.cond(p)).collect();
                if parts.len() == 1 {
                    parts.remove(0)
                } else {
                    Cond::Or(parts)
                }
            }
            Rule::cond_and => {
                let mut parts: Vec<Cond> = kids(pair).into_iter().map(|p| self.cond(p)).collect();
                if parts.len() == 1 {
                    parts.remove(0)
                } else {
                    Cond::And(parts)
                }
            }
            Rule::cond_not => {
                let k = kids(pair);
                let nots = k.iter().filter(|p| p.as_rule() == Rule::not_kw).count();
                let atom = k
                    .into_iter()
                    .find(|p| p.as_rule() != Rule::not_kw)
                    .expect("grammar: condition");
                let mut c = self.cond(atom);
                for _ in 0..nots {
                    c = Cond::Not(Box::new(c));
                }
                c
            }
            Rule::comparison => {
                let mut k = kids(pair).into_iter();
                let a = self.expr(k.next().expect("grammar: comparison lhs"));
                let op = rel_op(k.next().expect("grammar: comparison op").as_str());
                let b = self.expr(k.next().expect("grammar: comparison rhs"));
                Cond::Cmp(Box::new(a), op, Box::new(b), span)
            }
            r => unreachable!("grammar: unexpected condition {r:?}"),
        }
    }

    fn expr(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let inner: Pairs<'_, Rule> = pair.into_inner();
        let operators = inner
            .clone()
            .filter(|p| {
                matches!(
                    p.as_rule(),
                    Rule::add | Rule::sub | Rule::mul | Rule::div | Rule::pow | Rule::neg
                )
            })
            .count();
        let depth = self.depth.get() + 1;
        if operators > MAX_EXPR_OPERATORS || depth > MAX_EXPR_NESTING {
            if self.errors.borrow().is_empty() {
                let what = if operators > MAX_EXPR_OPERATORS {
                    format!("this expression has {operators} operators, more than the {MAX_EXPR_OPERATORS} allowed")
                } else {
                    format!("expressions nest more than {MAX_EXPR_NESTING} levels deep here")
                };
                self.errors.borrow_mut().push(
                    Diagnostic::error(span, what)
                        .with_label("too large")
                        .with_hint("write long sums with `sum{i in SET} ...` and split deep nesting with parameters or functions"),
                );
            }
            return Expr {
                kind: ExprKind::Number(0.0),
                span,
            };
        }
        self.depth.set(depth);
        let e = self.pratt_expr(inner);
        self.depth.set(depth - 1);
        e
    }

    fn pratt_expr(&self, inner: Pairs<'_, Rule>) -> Expr {
        pratt()
            .map_primary(|p| self.primary(p))
            .map_prefix(|op, rhs| {
                let span = self.span(&op).to(rhs.span);
                Expr {
                    kind: ExprKind::Neg(Box::new(rhs)),
                    span,
                }
            })
            .map_infix(|lhs, op, rhs| {
                let bop = match op.as_rule() {
                    Rule::add => BinOp::Add,
                    Rule::sub => BinOp::Sub,
                    Rule::mul => BinOp::Mul,
                    Rule::div => BinOp::Div,
                    _ => BinOp::Pow,
                };
                let span = lhs.span.to(rhs.span);
                Expr {
                    kind: ExprKind::Binary(bop, Box::new(lhs), Box::new(rhs)),
                    span,
                }
            })
            .parse(inner.filter(|p| !is_keyword(p.as_rule())))
    }

    fn primary(&self, pair: Pair<'_, Rule>) -> Expr {
        let span = self.span(&pair);
        let kind = match pair.as_rule() {
            Rule::number => ExprKind::Number(pair.as_str().parse::<f64>().unwrap_or(f64::NAN)),
            Rule::inf => ExprKind::Inf,
            Rule::expr | Rule::term => return self.expr(pair),
            Rule::reference => ExprKind::Ref(self.reference(pair)),
            Rule::der_call => ExprKind::Der(
                self.reference(
                    kids(pair)
                        .into_iter()
                        .next()
                        .expect("grammar: der argument"),
                ),
            ),
            Rule::call => {
                let mut k = kids(pair).into_iter();
                let name = self.ident(k.next().expect("grammar: function name"));
                let args = k.map(|a| self.call_arg(a)).collect();
                ExprKind::Call { name, args }
            }
            Rule::if_expr => {
                let mut k = kids(pair).into_iter();
                let cond = self.cond(k.next().expect("grammar: if condition"));
                let then = self.expr(k.next().expect("grammar: then branch"));
                let otherwise = self.expr(k.next().expect("grammar: else branch"));
                ExprKind::If {
                    cond: Box::new(cond),
                    then: Box::new(then),
                    otherwise: Box::new(otherwise),
                }
            }
            Rule::sum_expr => {
                let dspan = span;
                let mut k = kids(pair);
                let body = self.expr(k.pop().expect("grammar: sum body"));
                let items = k.into_iter().map(|p| self.domain_item(p)).collect();
                ExprKind::Sum {
                    domain: Domain { items, span: dspan },
                    body: Box::new(body),
                }
            }
            r => unreachable!("grammar: unexpected primary {r:?}"),
        };
        Expr { kind, span }
    }

    fn call_arg(&self, pair: Pair<'_, Rule>) -> CallArg {
        let mut name = None;
        let mut value = None;
        for p in kids(pair) {
            match p.as_rule() {
                Rule::word => name = Some(self.ident(p)),
                Rule::smap => {
                    let span = self.span(&p);
                    value = Some(CallValue::Map(self.smap_entries(p), span));
                }
                _ => value = Some(CallValue::Expr(self.expr(p))),
            }
        }
        CallArg {
            name,
            value: value.expect("grammar: argument value"),
        }
    }

    fn reference(&self, pair: Pair<'_, Rule>) -> Reference {
        let mut segments: Vec<Segment> = Vec::new();
        for p in kids(pair) {
            match p.as_rule() {
                Rule::ident => segments.push(Segment {
                    name: self.ident(p),
                    index: None,
                }),
                Rule::index => {
                    let idx = kids(p).into_iter().map(|e| self.expr(e)).collect();
                    if let Some(last) = segments.last_mut() {
                        last.index = Some(idx);
                    }
                }
                _ => {}
            }
        }
        Reference { segments }
    }
}

/// The end of `text[lo..hi]` without trailing whitespace and `#` comments.
fn trim_end(text: &str, lo: usize, hi: usize) -> usize {
    let mut hi = hi.min(text.len());
    loop {
        let trimmed = lo + text[lo..hi].trim_end().len();
        let line_start = text[lo..trimmed].rfind('\n').map_or(lo, |i| lo + i + 1);
        match comment_start(&text[line_start..trimmed]) {
            Some(c) if line_start + c > lo => hi = line_start + c,
            _ => return trimmed,
        }
    }
}

/// Where a `#` comment starts in one line, outside strings.
fn comment_start(line: &str) -> Option<usize> {
    let mut in_string = false;
    for (i, c) in line.char_indices() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => return Some(i),
            _ => {}
        }
    }
    None
}

fn rel_op(s: &str) -> RelOp {
    match s {
        "==" | "=" => RelOp::Eq,
        "!=" => RelOp::Ne,
        "<=" => RelOp::Le,
        ">=" => RelOp::Ge,
        "<" => RelOp::Lt,
        _ => RelOp::Gt,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_ok(text: &str) -> File {
        let (file, diags) = parse_file(FileId(0), text);
        assert!(diags.is_empty(), "unexpected errors: {diags:?}");
        file
    }

    #[test]
    fn precedence_of_power_and_negation() {
        let f = parse_ok("x = -a^2*b + c");
        let Item::Equation(eq) = &f.items[0] else {
            panic!("not an equation")
        };
        // -(a^2)*b + c
        let ExprKind::Binary(BinOp::Add, lhs, _) = &eq.rhs.kind else {
            panic!("top is not +: {:?}", eq.rhs.kind)
        };
        let ExprKind::Binary(BinOp::Mul, neg, _) = &lhs.kind else {
            panic!("not *")
        };
        let ExprKind::Neg(inner) = &neg.kind else {
            panic!("not -")
        };
        assert!(matches!(inner.kind, ExprKind::Binary(BinOp::Pow, _, _)));
    }

    #[test]
    fn statements_need_no_terminator() {
        let f = parse_ok("param a = 1\nparam b = a + 2\nstate x init 1\nder(x) = -a*x\n");
        assert_eq!(f.items.len(), 4);
    }

    #[test]
    fn keyword_prefixes_are_names() {
        let f = parse_ok("param settle = 1\nparam models = settle");
        assert_eq!(f.items.len(), 2);
    }

    #[test]
    fn ranges_are_not_decimals() {
        let f = parse_ok("set S = 1..10");
        assert!(matches!(
            &f.items[0],
            Item::Set(SetDecl {
                value: SetExpr::Range(..),
                ..
            })
        ));
    }

    #[test]
    fn several_errors_are_reported() {
        let (_, diags) = parse_file(
            FileId(0),
            "param a = \nparam b = 2\nparam c = * 3\nparam d = 4\n",
        );
        assert_eq!(diags.len(), 2, "{diags:?}");
        assert!(
            diags[0].message.contains("expected an expression"),
            "{}",
            diags[0].message
        );
    }
}
