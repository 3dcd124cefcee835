//! The solver's settings, with IPOPT's defaults and by IPOPT's names, so that
//! an `ipopt.opt` file, `--option tol=1e-10` or a scenario's `solver = { ... }`
//! block means here what it means to IPOPT.

use super::IterLog;
use crate::solve::linsys::{FactorLayout, LinearSolver};

/// How the NLP is scaled before it is solved (IPOPT `nlp_scaling_method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ScalingMethod {
    /// The problem's own scale factors (`scale` in a model, AMPL's
    /// `scaling_factor` suffix), then IPOPT's gradient-based scaling of the
    /// objective and rows on top (IPOPT's default method, extended by the
    /// user's factors where given).
    #[default]
    GradientBased,
    /// The problem's own scale factors only.
    UserScaling,
    /// No scaling at all.
    None,
}

/// Settings, with IPOPT's defaults.
/// What [`Options::on_iteration`] calls: shared, so options stay cheap to
/// clone, and `Send + Sync`, so a solve may run on another thread.
#[derive(Clone)]
pub struct OnIteration(pub std::sync::Arc<dyn Fn(&IterLog) + Send + Sync>);

impl OnIteration {
    pub fn new(f: impl Fn(&IterLog) + Send + Sync + 'static) -> OnIteration {
        OnIteration(std::sync::Arc::new(f))
    }
}

impl std::fmt::Debug for OnIteration {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("OnIteration(..)")
    }
}

#[derive(Debug, Clone)]
pub struct Options {
    /// Tolerance of the scaled optimality error (IPOPT `tol`).
    pub tol: f64,
    pub acceptable_tol: f64,
    /// Consecutive acceptable iterations that end the solve as `Acceptable`.
    pub acceptable_iter: usize,
    /// An acceptable iterate also violates no constraint by more than this,
    /// unscaled (IPOPT `acceptable_constr_viol_tol`).
    pub acceptable_constr_viol_tol: f64,
    pub max_iter: usize,
    pub max_seconds: f64,
    pub mu_init: f64,
    /// Absolute tolerances on the unscaled problem (IPOPT's defaults).
    pub constr_viol_tol: f64,
    pub dual_inf_tol: f64,
    pub compl_inf_tol: f64,
    /// Bounds are relaxed by this relative amount (IPOPT `bound_relax_factor`).
    pub bound_relax: f64,
    /// Bound push of a warm start (IPOPT `warm_start_bound_push`): how far the
    /// given point is moved inside its bounds.
    pub warm_start_bound_push: f64,
    /// The barrier parameter a solve from a warm start (one with multipliers)
    /// begins with, in place of `mu_init`: small, as the start is near the
    /// solution (IPOPT users set `mu_init` so for a warm start).
    pub warm_start_mu_init: f64,
    /// A warm start's bound pairs below the central path of its barrier
    /// parameter (s z < μ) are moved onto it (`start::recentre`), so that a
    /// warm start may begin at a small `warm_start_mu_init` with a small push
    /// (`warm_start_recentre yes`).
    pub warm_start_recentre: bool,
    /// A closed loop's warm start begins at the barrier parameter its
    /// previous solve ended at where that is below `warm_start_mu_init`
    /// (the ceiling, for solves that end at a larger μ): the shifted
    /// plan is that solve's point, and the μ it was found at is the scale
    /// on which it lies near the central path (a fixed 1e-6 is large for an
    /// objective of 1e-5, whose barrier solutions at 1e-6 and 1e-9 lie far
    /// apart). The solver itself reads only `warm_start_mu_init`; the loop
    /// sets it (`warm_start_mu_previous yes`).
    pub warm_start_mu_previous: bool,
    /// A closed loop's first warm try stops after this many iterations and
    /// the step goes on with its second, cautious try (μ and push 1e-3)
    /// from the same shifted plan; 0: no budget, and the loop chooses one
    /// from its own recent steps (`control::closed_loop`). A small μ is
    /// right for a shifted plan near the next optimum and a trap for one
    /// far from it (a setpoint change: hundreds of iterations of short
    /// steps), and which of the two a step is shows only in how it goes
    /// (`warm_start_max_iter`).
    pub warm_start_max_iter: usize,
    pub scaling: ScalingMethod,
    /// Gradient-based scaling scales a row or the objective whose largest
    /// gradient entry at the start exceeds this down to it
    /// (`nlp_scaling_max_gradient`).
    pub scaling_max_gradient: f64,
    /// No gradient-based factor is smaller than this (`nlp_scaling_min_value`).
    pub scaling_min_value: f64,
    /// Count the elastic slacks' penalties in the objective's largest
    /// gradient, as IPOPT counts every variable (`nlp_scaling_elastic`). Off
    /// by default: a penalty of 1e8 (the periodic CSTR's) would scale the
    /// objective the model is about below the tolerance. On, a penalty of
    /// 1e4 scales the objective by 1e-2, which makes the barrier's first μ
    /// large against it and keeps the least-squares multipliers; the train's
    /// economic NLPs take fewer iterations so (docs/performance.md).
    pub scaling_elastic: bool,
    /// A factor on the objective before any other scaling (`obj_scaling_factor`;
    /// negative maximizes).
    pub obj_scaling_factor: f64,
    /// After a successful solve, compute the sensitivity of the solution to every
    /// parameter of the problem (one more factorization, one solve per parameter).
    pub sensitivity: bool,
    /// After a successful solve, keep the KKT matrix at the solution factored
    /// in [`super::Solution::parametric`], for sensitivity steps in a
    /// direction known only later (adaptive horizons, thesis 6.9: Δp is the
    /// plant's next state). One more factorization, not counted in the
    /// solve's seconds.
    pub keep_factorization: bool,
    /// Use the feasibility restoration phase when the line search fails (off
    /// inside the restoration phase itself, which must not recurse).
    pub restoration: bool,
    /// Called with each iteration's log line as soon as it is made: a solve
    /// of the train can take many minutes, and `-v` shows it as it goes.
    /// A closure, so that a front end can send the lines where it likes (a
    /// file, a progress bar, a Python callback).
    pub on_iteration: Option<OnIteration>,
    /// IPOPT's `print_level`: the library prints nothing; a front end shows
    /// the iteration log from 5 on.
    pub print_level: u8,
    /// The factorization of the KKT systems.
    pub linear_solver: LinearSolver,
    /// The pivot threshold u the factorization starts with (IPOPT's
    /// `mumps_pivtol`); raised, up to 0.1, when a solve is inaccurate.
    pub pivot_threshold: f64,
    /// How far it may be raised (IPOPT's `mumps_pivtolmax`).
    pub pivot_threshold_max: f64,
    /// Iterative refinement steps every KKT solve takes, even when its first
    /// residual ratio is below 1e-10 already (IPOPT's `min_refinement_steps`,
    /// its default 1). 0 saves a triangular solve and a product per system
    /// and changes the iterates by round-off, which the nonconvex stabilized
    /// NLPs of the periodic CSTR turn into other local optima: the default
    /// stays IPOPT's (docs/performance.md).
    pub min_refinement_steps: usize,
    /// A constraint regularization δc = this · μ^¼ on every Newton step, not
    /// only where the KKT matrix is singular (IPOPT: 0). It made the KKT
    /// matrix quasi-definite for the factorization without pivoting, which a
    /// rank-deficient Jacobian otherwise factored with a wrong "right"
    /// inertia; with pivoting it is not needed.
    pub always_delta_c: f64,
    /// Compare every factorization's inertia with a dense eigendecomposition
    /// (KKT matrices up to 3000 rows; O(n³) each): the counts come back in
    /// [`super::Solution::inertia_checks`].
    pub check_inertia: bool,
    /// Write every KKT matrix factored into this folder as Matrix Market
    /// (`kkt_dump_dir`: for making test matrices of real solves).
    pub kkt_dump_dir: Option<std::path::PathBuf>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            tol: 1e-8,
            acceptable_tol: 1e-6,
            acceptable_iter: 15,
            acceptable_constr_viol_tol: 1e-2,
            max_iter: 3000,
            max_seconds: f64::INFINITY,
            mu_init: 0.1,
            constr_viol_tol: 1e-4,
            dual_inf_tol: 1.0,
            compl_inf_tol: 1e-4,
            bound_relax: 1e-8,
            warm_start_bound_push: 1e-9,
            warm_start_recentre: false,
            warm_start_mu_init: 1e-6,
            warm_start_mu_previous: false,
            warm_start_max_iter: 0,
            scaling: ScalingMethod::default(),
            scaling_max_gradient: 100.0,
            scaling_elastic: false,
            scaling_min_value: 1e-8,
            obj_scaling_factor: 1.0,
            sensitivity: false,
            keep_factorization: false,
            restoration: true,
            on_iteration: None,
            print_level: 0,
            linear_solver: LinearSolver::default(),
            always_delta_c: 0.0,
            pivot_threshold: crate::solve::linsys::DEFAULT_THRESHOLD,
            pivot_threshold_max: crate::solve::linsys::front_max_threshold(),
            min_refinement_steps: crate::solve::linsys::MIN_REFINEMENT_STEPS,
            check_inertia: false,
            kkt_dump_dir: None,
        }
    }
}

/// What setting an option has to say besides doing it (an IPOPT value that
/// nmpcc maps onto its own).
pub type OptionNote = Option<String>;

/// The options `set` knows, for "did you mean" and for the documentation.
pub const NAMES: &[(&str, &str)] = &[
    ("tol", "scaled optimality tolerance"),
    (
        "acceptable_tol",
        "scaled tolerance of an acceptable iterate",
    ),
    (
        "acceptable_iter",
        "acceptable iterations in a row that end the solve",
    ),
    (
        "acceptable_constr_viol_tol",
        "unscaled violation an acceptable iterate may have",
    ),
    ("max_iter", "iteration limit"),
    ("max_wall_time", "time limit, seconds"),
    ("max_cpu_time", "time limit, seconds (wall time here)"),
    ("mu_init", "initial barrier parameter"),
    (
        "constr_viol_tol",
        "unscaled constraint violation at an optimum",
    ),
    ("dual_inf_tol", "unscaled dual infeasibility at an optimum"),
    ("compl_inf_tol", "unscaled complementarity at an optimum"),
    ("bound_relax_factor", "relative relaxation of the bounds"),
    (
        "warm_start_bound_push",
        "how far a warm start is pushed inside its bounds",
    ),
    (
        "warm_start_mu_init",
        "initial barrier parameter of a warm-started solve",
    ),
    (
        "warm_start_recentre",
        "yes: a warm start's pairs below warm_start_mu_init's central path moved onto it",
    ),
    (
        "warm_start_mu_previous",
        "yes: a closed loop's warm start begins at the step before's final barrier parameter, at most warm_start_mu_init",
    ),
    (
        "warm_start_max_iter",
        "iterations of a closed loop's first warm try before its cautious second (0: chosen by the loop)",
    ),
    ("nlp_scaling_method", "gradient-based, user-scaling or none"),
    (
        "nlp_scaling_max_gradient",
        "largest gradient entry after scaling",
    ),
    (
        "nlp_scaling_min_value",
        "smallest gradient-based scale factor",
    ),
    (
        "nlp_scaling_elastic",
        "yes: the elastic slacks' penalties count in the objective's gradient scaling (as IPOPT counts every variable)",
    ),
    ("obj_scaling_factor", "factor on the objective"),
    ("print_level", "0 quiet, 5 the iteration log"),
    (
        "linear_solver",
        "multifrontal (threshold pivoting) or unpivoted",
    ),
    ("mu_strategy", "monotone (the only one)"),
    (
        "pivtol",
        "threshold of the pivot test, raised when the inertia needs it",
    ),
    ("pivtolmax", "the largest threshold pivtol may be raised to"),
    (
        "min_refinement_steps",
        "iterative refinement steps every KKT solve takes",
    ),
    (
        "always_delta_c",
        "regularization of the constraint block in every factorization",
    ),
    (
        "check_inertia",
        "yes: compare every inertia with the eigenvalues",
    ),
    (
        "kkt_dump_dir",
        "write every KKT matrix into this folder (Matrix Market)",
    ),
];

fn number(name: &str, value: &str) -> Result<f64, String> {
    value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|v| !v.is_nan())
        .ok_or_else(|| format!("option {name}: `{value}` is not a number"))
}

fn positive(name: &str, value: &str) -> Result<f64, String> {
    let v = number(name, value)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("option {name}: must be positive, not {value}"))
    }
}

fn nonnegative(name: &str, value: &str) -> Result<f64, String> {
    let v = number(name, value)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("option {name}: must not be negative, not {value}"))
    }
}

fn count(name: &str, value: &str) -> Result<usize, String> {
    let v = number(name, value)?;
    if v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f64 {
        Ok(v as usize)
    } else {
        Err(format!("option {name}: `{value}` is not a whole number"))
    }
}

fn yes_no(name: &str, value: &str) -> Result<bool, String> {
    match value.trim() {
        "yes" | "true" | "1" => Ok(true),
        "no" | "false" | "0" => Ok(false),
        _ => Err(format!("option {name}: `{value}` is not yes or no")),
    }
}

impl Options {
    /// For a start the user gives (`solve --start`, Python's `start=`): a
    /// point read back from a solution, pushed only 1e-6 inside its bounds
    /// (IPOPT's practice for a start near the solution); the barrier begins
    /// at `warm_start_mu_init`.
    pub fn for_given_start(&mut self) {
        self.warm_start_bound_push = 1e-6;
    }
    /// Set an option by its IPOPT name. An unknown name or a bad value is an
    /// error that says what would do; a value nmpcc maps onto one of its own
    /// comes back as a note.
    pub fn set(&mut self, name: &str, value: &str) -> Result<OptionNote, String> {
        let name = name.trim();
        match name {
            "tol" => self.tol = positive(name, value)?,
            "acceptable_tol" => self.acceptable_tol = positive(name, value)?,
            "acceptable_iter" => self.acceptable_iter = count(name, value)?,
            "acceptable_constr_viol_tol" => {
                self.acceptable_constr_viol_tol = positive(name, value)?
            }
            "max_iter" => self.max_iter = count(name, value)?,
            "min_refinement_steps" => self.min_refinement_steps = count(name, value)?,
            "max_wall_time" | "max_cpu_time" => self.max_seconds = positive(name, value)?,
            "mu_init" => self.mu_init = positive(name, value)?,
            "constr_viol_tol" => self.constr_viol_tol = positive(name, value)?,
            "dual_inf_tol" => self.dual_inf_tol = positive(name, value)?,
            "compl_inf_tol" => self.compl_inf_tol = positive(name, value)?,
            "bound_relax_factor" => self.bound_relax = nonnegative(name, value)?,
            "warm_start_bound_push" => self.warm_start_bound_push = positive(name, value)?,
            "warm_start_mu_init" => self.warm_start_mu_init = positive(name, value)?,
            "warm_start_recentre" => self.warm_start_recentre = yes_no(name, value)?,
            "warm_start_mu_previous" => self.warm_start_mu_previous = yes_no(name, value)?,
            "warm_start_max_iter" => self.warm_start_max_iter = count(name, value)?,
            "nlp_scaling_method" => {
                self.scaling = match value.trim() {
                    "gradient-based" => ScalingMethod::GradientBased,
                    "user-scaling" => ScalingMethod::UserScaling,
                    "none" => ScalingMethod::None,
                    other => {
                        return Err(format!(
                            "option nlp_scaling_method: `{other}` is not one of \
                             gradient-based, user-scaling, none"
                        ))
                    }
                }
            }
            "nlp_scaling_max_gradient" => self.scaling_max_gradient = positive(name, value)?,
            "nlp_scaling_min_value" => self.scaling_min_value = nonnegative(name, value)?,
            "nlp_scaling_elastic" => self.scaling_elastic = yes_no(name, value)?,
            "obj_scaling_factor" => {
                let v = number(name, value)?;
                if v == 0.0 || !v.is_finite() {
                    return Err(format!("option {name}: must be finite and nonzero"));
                }
                self.obj_scaling_factor = v;
            }
            "print_level" => {
                let v = count(name, value)?;
                self.print_level = v.min(12) as u8;
            }
            "check_inertia" => self.check_inertia = yes_no(name, value)?,
            "always_delta_c" => self.always_delta_c = nonnegative(name, value)?,
            "pivtol" | "mumps_pivtol" | "ma57_pivtol" | "ma27_pivtol" => {
                let v = nonnegative(name, value)?;
                if v > crate::solve::linsys::front_max_threshold() {
                    return Err(format!(
                        "option {name}: at most {}",
                        crate::solve::linsys::front_max_threshold()
                    ));
                }
                self.pivot_threshold = v;
            }
            "pivtolmax" | "mumps_pivtolmax" | "ma57_pivtolmax" | "ma27_pivtolmax" => {
                let v = nonnegative(name, value)?;
                if v > crate::solve::linsys::front_max_threshold() {
                    return Err(format!(
                        "option {name}: at most {}",
                        crate::solve::linsys::front_max_threshold()
                    ));
                }
                self.pivot_threshold_max = v;
            }
            "kkt_dump_dir" => self.kkt_dump_dir = Some(value.trim().into()),
            "mu_strategy" => {
                if value.trim() != "monotone" {
                    return Err(format!(
                        "option mu_strategy: only `monotone` is implemented, not `{}`",
                        value.trim()
                    ));
                }
            }
            "linear_solver" => return self.set_linear_solver(value.trim()),
            _ => {
                let hint = crate::text::closest(name, NAMES.iter().map(|(n, _)| *n))
                    .map(|c| format!("; did you mean `{c}`?"))
                    .unwrap_or_default();
                return Err(format!(
                    "unknown option `{name}`{hint} (nmpcc knows: {})",
                    NAMES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                ));
            }
        }
        Ok(None)
    }

    fn set_linear_solver(&mut self, value: &str) -> Result<OptionNote, String> {
        self.linear_solver = match value {
            "multifrontal" => LinearSolver::Multifrontal,
            "unpivoted" => LinearSolver::Unpivoted(FactorLayout::Auto),
            "unpivoted-simplicial" => LinearSolver::Unpivoted(FactorLayout::Simplicial),
            "unpivoted-supernodal" => LinearSolver::Unpivoted(FactorLayout::Supernodal),
            "ma27" | "ma57" | "ma77" | "ma86" | "ma97" | "mumps" | "pardiso" | "spral" => {
                self.linear_solver = LinearSolver::Multifrontal;
                return Ok(Some(format!(
                    "linear_solver {value}: nmpcc uses its own multifrontal LDLT with \
                     threshold pivoting (as MA57 and MUMPS factor)"
                )));
            }
            other => {
                return Err(format!(
                    "option linear_solver: `{other}` is not one of multifrontal, unpivoted, \
                     unpivoted-simplicial, unpivoted-supernodal"
                ))
            }
        };
        Ok(None)
    }

    /// Set every `name value` line of an IPOPT options file (`ipopt.opt`:
    /// one option a line, `#` comments). Errors name the line.
    pub fn read_file(&mut self, path: &str, text: &str) -> Result<Vec<String>, String> {
        let mut notes = Vec::new();
        for (k, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let mut parts = line.split_whitespace();
            let (Some(name), Some(value), None) = (parts.next(), parts.next(), parts.next()) else {
                return Err(format!(
                    "{path}:{}: expected `name value`, as IPOPT's options files have it",
                    k + 1
                ));
            };
            match self.set(name, value) {
                Ok(Some(note)) => notes.push(format!("{path}:{}: {note}", k + 1)),
                Ok(None) => {}
                Err(e) => return Err(format!("{path}:{}: {e}", k + 1)),
            }
        }
        Ok(notes)
    }

    /// Set a `name=value` pair, as `--option` gives it.
    pub fn set_pair(&mut self, pair: &str) -> Result<OptionNote, String> {
        let Some((name, value)) = pair.split_once('=') else {
            return Err(format!(
                "--option {pair}: expected NAME=VALUE, e.g. --option tol=1e-10"
            ));
        };
        self.set(name, value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_are_set_by_ipopt_names_and_bad_ones_say_what_would_do() {
        let mut o = Options::default();
        assert_eq!(o.set("tol", "1e-10"), Ok(None));
        assert_eq!(o.tol, 1e-10);
        o.set_pair("bound_relax_factor=0").unwrap();
        assert_eq!(o.bound_relax, 0.0);
        o.set("max_iter", "200").unwrap();
        assert_eq!(o.max_iter, 200);
        assert!(o.set("linear_solver", "ma57").unwrap().is_some());
        assert_eq!(o.linear_solver, LinearSolver::Multifrontal);
        let e = o.set("tol_", "1").unwrap_err();
        assert!(e.contains("did you mean `tol`"), "{e}");
        let e = o.set("max_iter", "2.5").unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        let e = o.set("tol", "-1").unwrap_err();
        assert!(e.contains("positive"), "{e}");
        let e = o.set("mu_strategy", "adaptive").unwrap_err();
        assert!(e.contains("monotone"), "{e}");
        let notes = o
            .read_file(
                "ipopt.opt",
                "# a comment\ntol 1e-9\n\nlinear_solver mumps\n",
            )
            .unwrap();
        assert_eq!(o.tol, 1e-9);
        assert_eq!(notes.len(), 1);
        let e = o.read_file("ipopt.opt", "tol\n").unwrap_err();
        assert!(e.starts_with("ipopt.opt:1:"), "{e}");
    }
}
