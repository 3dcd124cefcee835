//! The plant simulator: exact solutions, order of accuracy, consistent
//! algebraic variables, and the open-loop prediction replayed on the plant.

use crate::common;

use nmpcc::control::plant::{ControlProfile, Plant, PlantOptions};
use nmpcc::transcribe::{scenario::ocp_spec, CollocatedNlp};

use crate::common::model;

/// Replays an open-loop plan on the plant element by element (`apply` sets
/// an element's controls) and returns the largest deviation of the plant's
/// states from the predicted ones at element ends (relative to 1 + |x| with
/// `relative`).
fn replay_deviation(
    plant: &mut Plant,
    states: &nmpcc::transcribe::StatePath,
    controls: &[Vec<f64>],
    h: f64,
    relative: bool,
    mut apply: impl FnMut(&mut Plant, &[f64]),
) -> f64 {
    let mut x = states[0].1.clone();
    let mut worst = 0.0f64;
    for (e, u) in controls.iter().enumerate() {
        apply(plant, u);
        x = plant
            .integrate(&x, &[], h, &PlantOptions::default())
            .unwrap()
            .x;
        for (a, b) in x.iter().zip(&states[e + 1].1) {
            let scale = if relative { 1.0 + b.abs() } else { 1.0 };
            worst = worst.max((a - b).abs() / scale);
        }
    }
    worst
}

#[test]
fn the_scalar_system_matches_its_exact_discrete_map() {
    let m = model("models/scalar_lqr.nmpc");
    let code = common::code(&m);
    let mut plant = Plant::new(&code).unwrap();
    let u = m.var_by_name("u").unwrap();
    for (x0, uv) in [(10.0, 0.0), (10.0, 2.0), (-3.0, 5.0)] {
        plant.set_input(u, uv);
        let step = plant
            .integrate(&[x0], &[], 1.0, &PlantOptions::default())
            .unwrap();
        let exact = 0.75 * x0 + 0.25 * uv;
        assert!(
            (step.x[0] - exact).abs() < 1e-9 * exact.abs().max(1.0),
            "{} vs {exact}",
            step.x[0]
        );
    }
}

#[test]
fn fixed_step_radau_has_order_2k_minus_1() {
    let m = model("models/scalar_lqr.nmpc");
    let code = common::code(&m);
    for k in 1..=3 {
        let mut plant = Plant::new(&code).unwrap();
        // x' = ln(0.75) x from 10 over 4: exact 10 * 0.75^4.
        let exact = 10.0 * 0.75f64.powi(4);
        let err = |h: f64, plant: &mut Plant| {
            let opts = PlantOptions {
                fixed_step: Some(h),
                collocation: k,
                ..Default::default()
            };
            (plant.integrate(&[10.0], &[], 4.0, &opts).unwrap().x[0] - exact).abs()
        };
        let (e1, e2) = (err(1.0, &mut plant), err(0.5, &mut plant));
        let order = (e1 / e2).log2();
        let want = (2 * k - 1) as f64;
        assert!(
            (order - want).abs() < 0.3,
            "K = {k}: measured order {order}, expected {want} (errors {e1:e}, {e2:e})"
        );
    }
}

#[test]
fn algebraic_variables_come_out_consistent() {
    let m = model("models/cstr_abcd.nmpc");
    let code = common::code(&m);
    let mut plant = Plant::new(&code).unwrap();
    let x0: Vec<f64> = m
        .vars_of(nmpcc::model::VarKind::State)
        .map(|(_, v)| v.init.unwrap())
        .collect();
    // A poor guess of F_T: the step must make it consistent.
    let step = plant
        .integrate(&x0, &[1.0], 1.0, &PlantOptions::default())
        .unwrap();
    let ft = step.z[0];
    assert!((ft - (14.65 + 9.305 + 0.0)).abs() < 1e-9, "F_T = {ft}");
    assert!(step.x.iter().all(|v| v.is_finite()));
}

#[test]
fn the_open_loop_prediction_replays_on_the_plant() {
    let m = model("models/cstr_periodic.nmpc");
    let code = common::code(&m);
    let sc = m.scenario_by_name("tracking").unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    // Five Radau points (order 9): the prediction is then accurate enough to be
    // checked to 1e-6. With three points on these 1-minute elements the largest
    // deviation is 8.4e-4, with two 1.5e-2: the collocation's own error.
    spec.collocation = 5;
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    assert!(sol.status.is_success(), "{:?}: {}", sol.status, sol.message);
    let (states, controls) = nlp.trajectory(&sol.x);
    let mut plant = Plant::new(&code).unwrap();
    let q = m.var_by_name("q").unwrap();
    let worst = replay_deviation(&mut plant, &states, &controls, 1.0, false, |p, u| {
        p.set_input(q, u[0])
    });
    assert!(
        worst < 1e-6,
        "largest deviation of the plant from the prediction: {worst:e}"
    );
}

/// The test: the quad tank's open-loop optimum (QIH scenario `nmpc`),
/// applied to the plant, reproduces the predicted states. Five Radau points, as
/// above, so that the collocation's own error is below the tolerance. The start
/// is not Table 6.2's first reset: from tanks at 1e-6 cm the outflow √(2 g x)
/// is not smooth, and the collocation polynomial itself is off by 3.4e-4 in
/// the first element (measured); from levels away from zero the prediction
/// is exact to the integrator's tolerance.
#[test]
fn the_quad_tank_open_loop_prediction_replays_on_the_plant() {
    let m = model("models/quad_tank.nmpc");
    let code = common::code(&m);
    let sc = m.scenario_by_name("nmpc").unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    let region = nmpcc::control::terminal::for_scenario(&code, &spec, 1, Some(500), 1, &|| {})
        .unwrap()
        .unwrap();
    spec.set_region(region.spec());
    spec.collocation = 5;
    spec.x0 = vec![20.0, 18.0, 10.0, 12.0];
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    assert!(sol.status.is_success(), "{:?}: {}", sol.status, sol.message);
    let (states, controls) = nlp.trajectory(&sol.x);
    let mut plant = Plant::new(&code).unwrap();
    let inputs: Vec<_> = m
        .vars_of(nmpcc::model::VarKind::Control)
        .map(|(v, _)| v)
        .collect();
    let worst = replay_deviation(&mut plant, &states, &controls, 10.0, true, |p, u| {
        for (v, value) in inputs.iter().zip(u) {
            p.set_input(*v, *value);
        }
    });
    assert!(
        worst < 1e-6,
        "largest relative deviation of the plant from the prediction: {worst:e}"
    );
}

/// With `controls = points` the plant follows the polynomial through an
/// element's control values, which is what the collocation equations
/// discretize: the open-loop prediction replays as with held controls.
#[test]
fn control_values_at_points_replay_on_the_plant_as_their_polynomial() {
    let m = model("models/cstr_periodic.nmpc");
    let code = common::code(&m);
    let sc = m.scenario_by_name("tracking").unwrap();
    let mut spec = ocp_spec(&code, sc).unwrap();
    spec.collocation = 5;
    spec.controls = nmpcc::model::ControlHold::Points;
    spec.sampling = nmpcc::model::CostSampling::Quadrature;
    let mut nlp = CollocatedNlp::new(&code, spec).unwrap();
    let sol = nmpcc::solve::solve(&mut nlp, &nmpcc::solve::Options::default(), None);
    assert!(sol.status.is_success(), "{:?}: {}", sol.status, sol.message);
    let (states, controls) = nlp.trajectory(&sol.x);
    assert!(controls.iter().all(|u| u.len() == 5));
    let mut plant = Plant::new(&code).unwrap();
    let tau = nlp.radau().tau.clone();
    let worst = replay_deviation(&mut plant, &states, &controls, 1.0, false, |p, u| {
        p.set_control_profile(Some(ControlProfile {
            tau: tau.clone(),
            values: u.iter().map(|v| vec![*v]).collect(),
            length: 1.0,
        }))
    });
    assert!(
        worst < 1e-6,
        "largest deviation of the plant from the prediction: {worst:e}"
    );
}
