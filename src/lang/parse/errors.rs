//! Syntax errors: where pest stopped, what it expected in the language's words,
//! a hint for common slips, and where parsing resumes.

use super::*;

/// The start of the first unindented line after `pos` that begins with a keyword.
pub(super) fn resume_point(text: &str, start: usize, pos: usize) -> Option<usize> {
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

pub(super) fn syntax_error(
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
        | Rule::let_decl
        | Rule::constraint_decl
        | Rule::objective_decl
        | Rule::setpoint_decl
        | Rule::time_unit_decl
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
