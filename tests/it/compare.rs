//! `compare`: the cases of a comparison table, nominal and under one noise
//! realization, and the table's averages.

use crate::common;
use nmpcc::compare::{self, Job};
use nmpcc::control::closed_loop::LoopSettings;
use nmpcc::model::Terminal;
use nmpcc::pipeline::Prepare;

#[test]
fn every_uncertain_case_sees_the_same_noise_and_groups_average() {
    let compiled = common::compiled("models/cstr_periodic.nmpc");
    let groups = compare::parse_cases("tracking_colloc; reg_100, economic").unwrap();
    let noise = compiled.scenario("noise").unwrap().clone();
    let mut jobs = Vec::new();
    for name in groups.iter().flatten() {
        let sc = compiled.scenario(name).unwrap();
        let uncertain = compare::with_uncertainty(sc, &noise);
        assert_eq!(uncertain.seed, noise.seed);
        assert_eq!(uncertain.terminal, Some(Terminal::SoftEndpoint), "softened");
        for (scenario, uncertain) in [(sc.clone(), false), (uncertain, true)] {
            jobs.push(Job {
                case: name.clone(),
                scenario,
                uncertain,
                settings: LoopSettings {
                    steps: Some(3),
                    ..Default::default()
                },
            });
        }
    }
    let runs = compare::run_jobs(&compiled, &jobs, &Prepare::default(), 2, &|_, _| {}).unwrap();
    let noisy: Vec<_> = compare::runs_of(&jobs, &runs, true);
    assert_eq!(noisy.len(), 3);
    for (case, run) in &noisy {
        for (k, r) in run.records.iter().enumerate() {
            assert_eq!(r.noise.len(), 2, "{case}: two states");
            assert_eq!(r.noise, noisy[0].1.records[k].noise, "{case} at step {k}");
        }
    }
    // The controllers differ, so the trajectories do.
    assert_ne!(noisy[0].1.records[2].x, noisy[2].1.records[2].x);
    assert!(compare::runs_of(&jobs, &runs, false)
        .iter()
        .all(|(_, r)| r.records.iter().all(|s| s.noise.is_empty())));
    let table = compare::table(compiled.model(), &groups, &jobs, &runs, Some("noise"));
    assert_eq!(table.metric, "economic_cost_sum");
    let value = |row: &compare::CaseRow, uncertain: bool| {
        let s = if uncertain {
            &row.uncertain
        } else {
            &row.nominal
        };
        table.value(s.as_ref().unwrap()).unwrap()
    };
    let pair = &table.groups[1];
    let text = nmpcc::report::compare::markdown(&table);
    for uncertain in [false, true] {
        let mean = (value(&pair[0], uncertain) + value(&pair[1], uncertain)) / 2.0;
        assert!(text.contains(&format!("{mean:.4}")), "{mean:.4} in\n{text}");
    }
    assert_eq!(text.matches("| average |").count(), 1, "{text}");
    assert!(compare::parse_cases(" ; ,").is_err());
}
