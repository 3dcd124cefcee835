//! `simulate`'s realtime flags: any scenario in any mode, over what the
//! scenario's `realtime`, `clock` and `period` say.

use nmpcc::model::{MultiStep, MultiStepVariant, Realtime, RealtimeMode, SolveClock};

#[derive(clap::Args, Debug, Clone, Default)]
pub struct RealtimeArgs {
    /// When moves reach the plant: ideal (no computational delay), delayed,
    /// asnmpc (advanced-step), amsnmpc (advanced-multi-step) or fast
    /// (FASt-NMPC: by the predicted solve time)
    #[arg(long, value_name = "MODE")]
    realtime: Option<String>,
    /// A solve's time: `wall` (measured), `fixed:SECONDS` or
    /// `iterations:PER_ITER[:PER_ELEMENT]` (deterministic)
    #[arg(long, value_name = "CLOCK")]
    clock: Option<String>,
    /// Wall seconds of one sampling step (default: the step length)
    #[arg(long, value_name = "SECONDS")]
    period: Option<f64>,
    /// fast: solves predicted to take at most this many seconds run
    /// delayed from the measurement; longer ones in the background
    #[arg(long, value_name = "SECONDS")]
    threshold: Option<f64>,
    /// fast: the longest a delayed move may wait (default: the threshold)
    #[arg(long, value_name = "SECONDS")]
    max_delay: Option<f64>,
    /// amsnmpc, fast: periods one background solve may span (serial) or
    /// solves in flight (parallel)
    #[arg(long, value_name = "N")]
    max_background: Option<usize>,
    /// amsnmpc, fast: serial (one background solve, stage corrections
    /// between) or parallel (one solve started every period)
    #[arg(long, value_name = "VARIANT")]
    variant: Option<String>,
}

impl RealtimeArgs {
    fn given(&self) -> bool {
        self.realtime.is_some()
            || self.clock.is_some()
            || self.period.is_some()
            || self.threshold.is_some()
            || self.max_delay.is_some()
            || self.max_background.is_some()
            || self.variant.is_some()
    }

    /// The scenario's settings with the flags over them (None: neither).
    pub fn apply(&self, scenario: Option<Realtime>) -> Result<Option<Realtime>, String> {
        if !self.given() {
            return Ok(scenario);
        }
        let mut rt = scenario.unwrap_or(Realtime {
            mode: RealtimeMode::Ideal,
            clock: SolveClock::Wall,
            period: None,
        });
        let (old_multi, old_threshold, old_delay) = match rt.mode {
            RealtimeMode::MultiStep(m) => (Some(m), None, None),
            RealtimeMode::Fast {
                threshold,
                max_delay,
                multi,
            } => (Some(multi), Some(threshold), Some(max_delay)),
            _ => (None, None, None),
        };
        let mut multi = old_multi.unwrap_or(MultiStep {
            variant: MultiStepVariant::Serial,
            max_background: 2,
        });
        if let Some(v) = &self.variant {
            multi.variant = match v.as_str() {
                "serial" => MultiStepVariant::Serial,
                "parallel" => MultiStepVariant::Parallel,
                _ => return Err(format!("--variant takes `serial` or `parallel`, not `{v}`")),
            };
        }
        if let Some(m) = self.max_background {
            if m == 0 {
                return Err("--max-background takes a whole number >= 1".into());
            }
            multi.max_background = m;
        }
        let seconds = |flag: &str, v: Option<f64>| match v {
            Some(s) if !(s >= 0.0 && s.is_finite()) => {
                Err(format!("{flag} takes seconds >= 0, not {s}"))
            }
            _ => Ok(v),
        };
        let threshold = seconds("--threshold", self.threshold)?
            .or(old_threshold)
            .unwrap_or(0.0);
        let max_delay = seconds("--max-delay", self.max_delay)?
            .or(old_delay.filter(|_| self.threshold.is_none()))
            .unwrap_or(threshold);
        if threshold > max_delay {
            return Err(format!(
                "--threshold ({threshold}) is above --max-delay ({max_delay}): a solve that may take the threshold delays its move that long"
            ));
        }
        let mode_word = self.realtime.clone().unwrap_or_else(|| match rt.mode {
            RealtimeMode::Ideal => "ideal".into(),
            RealtimeMode::Delayed => "delayed".into(),
            RealtimeMode::Advanced => "asnmpc".into(),
            RealtimeMode::MultiStep(_) => "amsnmpc".into(),
            RealtimeMode::Fast { .. } => "fast".into(),
        });
        rt.mode = match mode_word.as_str() {
            "ideal" => RealtimeMode::Ideal,
            "delayed" => RealtimeMode::Delayed,
            "asnmpc" => RealtimeMode::Advanced,
            "amsnmpc" => RealtimeMode::MultiStep(multi),
            "fast" => RealtimeMode::Fast {
                threshold,
                max_delay,
                multi,
            },
            other => {
                return Err(format!(
                    "--realtime takes ideal, delayed, asnmpc, amsnmpc or fast, not `{other}`"
                ))
            }
        };
        if let Some(c) = &self.clock {
            rt.clock = parse_clock(c)?;
        }
        if let Some(p) = self.period {
            if !(p > 0.0 && p.is_finite()) {
                return Err(format!("--period takes seconds > 0, not {p}"));
            }
            rt.period = Some(p);
        }
        Ok(Some(rt))
    }
}

/// `wall`, `fixed:SECONDS`, `iterations:PER_ITER[:PER_ELEMENT]`.
fn parse_clock(text: &str) -> Result<SolveClock, String> {
    let bad = || {
        format!(
            "--clock takes `wall`, `fixed:SECONDS` or `iterations:PER_ITER[:PER_ELEMENT]`, not `{text}`"
        )
    };
    let parts: Vec<&str> = text.split(':').collect();
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| *v >= 0.0 && v.is_finite())
            .ok_or_else(bad)
    };
    match parts.as_slice() {
        ["wall"] => Ok(SolveClock::Wall),
        ["fixed", s] => Ok(SolveClock::Fixed {
            seconds: number(s)?,
        }),
        ["iterations", i] => Ok(SolveClock::Iterations {
            per_iter: number(i)?,
            per_element: 0.0,
        }),
        ["iterations", i, e] => Ok(SolveClock::Iterations {
            per_iter: number(i)?,
            per_element: number(e)?,
        }),
        _ => Err(bad()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clocks_parse_and_bad_ones_say_what_they_take() {
        assert_eq!(
            parse_clock("fixed:2").ok(),
            Some(SolveClock::Fixed { seconds: 2.0 })
        );
        assert_eq!(
            parse_clock("iterations:0.1:0.01").ok(),
            Some(SolveClock::Iterations {
                per_iter: 0.1,
                per_element: 0.01
            })
        );
        assert!(parse_clock("fixed:-1").is_err_and(|e| e.contains("fixed:SECONDS")));
    }
}
