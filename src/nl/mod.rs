//! The `.nl` front end: AMPL's problem files, as AMPL and Pyomo write them
//! (text `g` and binary `b` format, David Gay, "Writing .nl Files", 2005), to
//! the same flat [`Model`] the language's front end makes: a static NLP of
//! `Decision` variables, constraints `lo <= body <= hi` and an objective, so
//! derivatives, native code and the solver are the ones every model uses.
//!
//! Invariants: the reader never panics and never hangs on any input; every
//! failure names the file and the line (text) or byte offset (binary) where
//! it was found; no count in the header is allocated for before it has been
//! checked against the file's size; reading is linear in the file's size.
//!
//! Defined variables (`V` segments, AMPL's common expressions) become
//! [`Expr::Shared`] expressions, lowered once however often they are used.
//! Linear parts (`J`, `G` and a `V` segment's terms) are added to the
//! nonlinear bodies. What nmpcc cannot solve (logical constraints,
//! complementarity, imported functions, non-smooth operators) is an error
//! naming it.

pub mod expr;
pub mod input;
mod segments;
pub mod sol;

use crate::model::{Expr, Model};
use crate::source::Sources;
use expr::Def;
use input::{Fail, Input, R};

/// Bounds at or beyond this magnitude mean no bound (IPOPT's
/// `nlp_lower_bound_inf` / `nlp_upper_bound_inf`).
pub(crate) const INFINITE_BOUND: f64 = 1e19;

/// What the ten header lines say (the sizes nmpcc uses, and what a `.sol`
/// file must echo).
#[derive(Debug, Clone, Default)]
pub struct Header {
    pub binary: bool,
    /// The AMPL options of the first line (echoed in the `.sol` file).
    pub options: Vec<i64>,
    /// `ampl_vbtol`, present when the second option is 3.
    pub vbtol: Option<f64>,
    /// The comment of the first line (Pyomo: `# problem NAME`).
    pub title: Option<String>,
    pub n_vars: usize,
    pub n_cons: usize,
    pub n_objs: usize,
    pub n_logical: usize,
    pub n_complementarity: usize,
    pub n_funcs: usize,
    pub flags: usize,
    /// Binary and integer variables (nmpcc solves the continuous relaxation).
    pub n_integer: usize,
    /// Defined variables (the five counts of the last line).
    pub n_defined: usize,
}

/// The `scaling_factor` suffix (IPOPT reads it as user scaling), 1 where
/// absent. Its variable and constraint factors are also the model's `scale`;
/// the objective's goes to the solver's `obj_scaling_factor`.
#[derive(Debug, Clone, Default)]
pub struct Scaling {
    pub vars: Vec<f64>,
    pub cons: Vec<f64>,
    pub objective: Option<f64>,
}

/// A problem read from an `.nl` file.
#[derive(Debug, Clone)]
pub struct NlProblem {
    pub model: Model,
    /// The file, for locations in reports (`file:line`, or `file: byte N`).
    pub sources: Sources,
    pub header: Header,
    /// Initial constraint multipliers (`d` segment), in AMPL's sign convention.
    pub duals: Option<Vec<f64>>,
    pub scaling: Option<Scaling>,
    /// Variables and constraints whose bounds must not be relaxed: the
    /// `nmpcc_exact` suffix nmpcc's own `.nl` writer puts on elastic slacks
    /// and the rows they absorb (see [`crate::solve::Problem::exact_bound`]).
    pub exact_vars: Vec<bool>,
    pub exact_rows: Vec<bool>,
    /// Things the solve ignores, for the user to know.
    pub warnings: Vec<String>,
}

/// Whether a file is read as `.nl`: by its name, or by a first line such as
/// `g3 1 1 0` or `b3 1 1 0`.
pub fn is_nl(path: &str, head: &[u8]) -> bool {
    path.ends_with(".nl")
        || (matches!(head.first(), Some(b'g' | b'b'))
            && head.get(1).is_some_and(|c| c.is_ascii_digit()))
}

/// Names from the `.row` and `.col` files beside an `.nl` file (AMPL's and
/// Pyomo's `symbolic_solver_labels`), if they exist.
fn names_beside(path: &str) -> (Option<String>, Option<String>) {
    let stem = path.strip_suffix(".nl").unwrap_or(path);
    let read = |ext: &str| std::fs::read_to_string(format!("{stem}.{ext}")).ok();
    (read("row"), read("col"))
}

/// Read an `.nl` file and the `.row`/`.col` names beside it.
pub fn read(path: &str) -> Result<NlProblem, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read `{path}`: {e}"))?;
    let (rows, cols) = names_beside(path);
    read_bytes(path, &bytes, rows.as_deref(), cols.as_deref())
}

/// `path:line:col` (text) or `path: byte N` (binary) of an offset.
fn locate(path: &str, bytes: &[u8], binary: bool, offset: usize) -> String {
    let offset = offset.min(bytes.len());
    if binary {
        return format!("{path}: byte {offset}");
    }
    let before = &bytes[..offset];
    let line = before.iter().filter(|&&c| c == b'\n').count() + 1;
    let col = offset
        - before
            .iter()
            .rposition(|&c| c == b'\n')
            .map_or(0, |k| k + 1)
        + 1;
    format!("{path}:{line}:{col}")
}

/// Read an `.nl` file's bytes; `rows` and `cols` are the texts of its `.row`
/// and `.col` files, if any. `path` names the file in messages.
pub fn read_bytes(
    path: &str,
    bytes: &[u8],
    rows: Option<&str>,
    cols: Option<&str>,
) -> Result<NlProblem, String> {
    if bytes.len() >= u32::MAX as usize {
        return Err(format!("`{path}` is larger than 4 GB: too large to read"));
    }
    let binary = bytes.first() == Some(&b'b');
    let fail = |f: Fail| format!("{}: {}", locate(path, bytes, binary, f.offset), f.message);
    let mut inp = Input::new(bytes, 0, false, false);
    let header = read_header(&mut inp).map_err(fail)?;
    let body_start = inp.pos();
    // Binary numbers follow the header in the byte order it names.
    let mut inp = Input::new(bytes, body_start, header.binary, header_big_endian(bytes));
    let mut r = Reader::new(header, &inp).map_err(fail)?;
    loop {
        inp.skip_blank();
        if inp.at_end() {
            break;
        }
        r.segment(&mut inp).map_err(fail)?;
    }
    let mut sources = Sources::new();
    let file = if binary {
        sources.add_binary(path)
    } else {
        // Non-ASCII bytes (only ever in comments) become `?`, so that byte
        // offsets stay offsets into the text.
        let text: String = bytes
            .iter()
            .map(|&c| if c.is_ascii() { c as char } else { '?' })
            .collect();
        sources.add(path, text)
    };
    let names = Names {
        rows: rows.map(lines).unwrap_or_default(),
        cols: cols.map(lines).unwrap_or_default(),
    };
    r.finish(path, file, &names, sources).map_err(fail)
}

/// The arithmetic kind of a binary file's header (line 6, third number):
/// 2 is big-endian IEEE. Read again here because [`read_header`] keeps only
/// what later stages need.
fn header_big_endian(bytes: &[u8]) -> bool {
    let text: Vec<&[u8]> = bytes.split(|&c| c == b'\n').take(6).collect();
    text.get(5)
        .and_then(|l| {
            let s = String::from_utf8_lossy(l);
            s.split('#')
                .next()
                .and_then(|t| t.split_whitespace().nth(2).map(|w| w == "2"))
        })
        .unwrap_or(false)
}

fn lines(text: &str) -> Vec<String> {
    text.lines().map(|l| l.trim_end().to_string()).collect()
}

struct Names {
    rows: Vec<String>,
    cols: Vec<String>,
}

/// The ten header lines (always text).
fn read_header(inp: &mut Input) -> R<Header> {
    let mut h = Header::default();
    match inp.char()? {
        b'g' => {}
        b'b' => h.binary = true,
        _ => {
            return inp.fail(
                "not an .nl file: it must start with `g` (text) or `b` (binary), as in `g3 1 1 0`",
            )
        }
    }
    let k = inp.optional_uint()?.unwrap_or(0);
    if k > 9 {
        return inp.fail(format!("{k} AMPL options: at most 9 are allowed"));
    }
    for _ in 0..k {
        match inp.optional_double()? {
            Some(v) if v.fract() == 0.0 && v.abs() < 1e15 => h.options.push(v as i64),
            _ => break,
        }
    }
    if h.options.get(1) == Some(&3) {
        h.vbtol = inp.optional_double()?;
    }
    h.title = header_comment(inp);
    inp.end_line()?;
    h.n_vars = inp.uint()?;
    h.n_cons = inp.uint()?;
    h.n_objs = inp.uint()?;
    let _ranges = inp.optional_uint()?;
    let _eqns = inp.optional_uint()?;
    h.n_logical = inp.optional_uint()?.unwrap_or(0);
    inp.end_line()?;
    let _nl_cons = inp.uint()?;
    let _nl_objs = inp.uint()?;
    for _ in 0..2 {
        h.n_complementarity += inp.optional_uint()?.unwrap_or(0);
    }
    inp.end_line()?;
    let _network = (inp.uint()?, inp.uint()?);
    inp.end_line()?;
    let _nl_vars = (inp.uint()?, inp.uint()?);
    let both = inp.optional_uint()?;
    inp.end_line()?;
    let _linear_network_vars = inp.uint()?;
    h.n_funcs = inp.uint()?;
    if inp.optional_uint()?.is_some() {
        h.flags = inp.optional_uint()?.unwrap_or(0);
    }
    inp.end_line()?;
    h.n_integer = inp.uint()? + inp.uint()?;
    if both.is_some() {
        for _ in 0..3 {
            h.n_integer += inp.uint()?;
        }
    }
    inp.end_line()?;
    let _nonzeros = (inp.uint()?, inp.uint()?);
    inp.end_line()?;
    let _name_lengths = (inp.uint()?, inp.uint()?);
    inp.end_line()?;
    for _ in 0..5 {
        h.n_defined += inp.uint()?;
    }
    inp.end_line()?;
    Ok(h)
}

/// The comment after the first line's numbers, if any.
fn header_comment(inp: &Input) -> Option<String> {
    let rest = inp.rest_of_line();
    let hash = rest.iter().position(|&c| c == b'#')?;
    let text = String::from_utf8_lossy(&rest[hash + 1..])
        .trim()
        .to_string();
    (!text.is_empty()).then_some(text)
}

/// Everything the segments say, indexed as the header declares.
struct Reader {
    h: Header,
    defs: Vec<Option<Def>>,
    con_body: Vec<Option<Expr>>,
    con_at: Vec<usize>,
    con_lin: Vec<Vec<(u32, f64)>>,
    con_lo: Vec<f64>,
    con_hi: Vec<f64>,
    obj_body: Vec<Option<Expr>>,
    obj_max: Vec<bool>,
    obj_at: Vec<usize>,
    obj_lin: Vec<Vec<(u32, f64)>>,
    var_lo: Vec<f64>,
    var_hi: Vec<f64>,
    var_at: Vec<usize>,
    x0: Vec<Option<f64>>,
    duals: Option<Vec<f64>>,
    scaling: Option<Scaling>,
    exact_vars: Vec<bool>,
    exact_rows: Vec<bool>,
    seen_b: bool,
    seen_r: bool,
    seen_j: Vec<bool>,
    seen_g: Vec<bool>,
    header_end: usize,
}

impl Reader {
    fn new(h: Header, inp: &Input) -> R<Reader> {
        // Each variable, constraint, objective and defined variable takes at
        // least one byte of the file: a header that declares more is wrong,
        // and nothing is allocated for it.
        let room = inp.remaining();
        for (count, what) in [
            (h.n_vars, "variables"),
            (h.n_cons, "constraints"),
            (h.n_objs, "objectives"),
            (h.n_defined, "defined variables"),
        ] {
            if count > room {
                return Err(Fail {
                    offset: 0,
                    message: format!(
                        "the header declares {count} {what}, more than the {room} bytes \
                         that follow it can hold: the file is truncated or the header wrong"
                    ),
                });
            }
        }
        if h.n_logical > 0 {
            return Err(Fail {
                offset: 0,
                message: format!(
                    "the problem has {} logical constraints (L segments): nmpcc solves \
                     smooth NLPs only",
                    h.n_logical
                ),
            });
        }
        if h.n_complementarity > 0 {
            return Err(Fail {
                offset: 0,
                message: format!(
                    "the problem has {} complementarity conditions: nmpcc does not solve \
                     MPECs; reformulate them (e.g. as smoothed or penalized conditions)",
                    h.n_complementarity
                ),
            });
        }
        let (n, m, o) = (h.n_vars, h.n_cons, h.n_objs);
        Ok(Reader {
            defs: vec![None; h.n_defined],
            con_body: vec![None; m],
            con_at: vec![usize::MAX; m],
            con_lin: vec![Vec::new(); m],
            con_lo: vec![f64::NEG_INFINITY; m],
            con_hi: vec![f64::INFINITY; m],
            obj_body: vec![None; o],
            obj_max: vec![false; o],
            obj_at: vec![usize::MAX; o],
            obj_lin: vec![Vec::new(); o],
            var_lo: vec![f64::NEG_INFINITY; n],
            var_hi: vec![f64::INFINITY; n],
            var_at: vec![usize::MAX; n],
            x0: vec![None; n],
            duals: None,
            scaling: None,
            exact_vars: vec![false; n],
            exact_rows: vec![false; m],
            seen_b: false,
            seen_r: false,
            seen_j: vec![false; m],
            seen_g: vec![false; o],
            header_end: inp.pos(),
            h,
        })
    }
}
