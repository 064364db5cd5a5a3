//! The blend fusions of `rules/bbfm.bbfm` (CDB and both fusions of the
//! paper's Figure 4): the engine equals the plain evaluator under every
//! combine mode and defuzzifier, and the paper's argument against
//! defuzzification holds on the bundled behaviours.

use super::common::bbfm;
use bbfm::fuzzy::{Combine, Defuzzifier};

use super::common::{SplitMix, build};
use bbfm::engine::Engine;
use bbfm::ir::{Controller, Fusion};

const NAMED: [&str; 3] = ["cdb", "defuzzify_then_combine", "combine_then_defuzzify"];

fn selected(name: &str) -> Controller {
    let (mut controller, _) = build("rules/bbfm.bbfm");
    controller.select_fusion(name).expect("a named fusion");
    controller
}

fn random_inputs(rng: &mut SplitMix, controller: &Controller) -> Vec<f64> {
    controller
        .inputs
        .iter()
        .map(|v| {
            let span = v.max - v.min;
            // Distances mostly near (where the behaviours disagree), e_d small.
            match v.name.as_str() {
                "d_l" | "d_f" | "d_r" => rng.uniform(0.0, 2.0),
                "e_d" => rng.uniform(-0.15, 0.15),
                _ => rng.uniform(v.min - 0.1 * span, v.max + 0.1 * span),
            }
        })
        .collect()
}

fn assert_engine_equals_reference(controller: &Controller, situations: usize, seed: u64) {
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    let mut rng = SplitMix(seed);
    for _ in 0..situations {
        let inputs = random_inputs(&mut rng, controller);
        let compiled = engine.decide(&inputs).expect("valid").to_vec();
        let plain = bbfm::reference::decide(controller, &inputs).expect("valid");
        assert_eq!(compiled, plain, "{:?} at {inputs:?}", controller.selected);
        let traced = engine.decide_traced(&inputs).expect("valid");
        let values: Vec<f64> = traced.outputs.iter().map(|o| o.value).collect();
        assert_eq!(values, plain, "the trace decides alike at {inputs:?}");
    }
}

#[test]
fn the_named_blend_fusions_equal_the_plain_evaluator() {
    for (k, name) in NAMED.iter().enumerate() {
        assert_engine_equals_reference(&selected(name), 1000, 11 + k as u64);
    }
}

#[test]
fn every_combine_mode_and_defuzzifier_equals_the_plain_evaluator() {
    for (k, combine) in Combine::ALL.into_iter().enumerate() {
        for (j, defuzzifier) in Defuzzifier::ALL.into_iter().enumerate() {
            // CDB's contexts, with this combination on both outputs.
            let mut controller = selected("cdb");
            let Fusion::Blend {
                combine: c,
                defuzzifiers,
                ..
            } = &mut controller.fusion
            else {
                panic!("cdb is a blend")
            };
            *c = combine;
            defuzzifiers.fill(defuzzifier);
            assert_engine_equals_reference(&controller, 300, 100 + 10 * k as u64 + j as u64);
        }
    }
}

#[test]
fn a_disabled_behaviour_takes_no_part_in_a_blend() {
    let mut controller = selected("combine_then_defuzzify");
    controller
        .disable_behaviour("local_minimum_avoidance")
        .expect("a behaviour");
    assert_eq!(controller.fusion.participants(), &[0, 1]);
    assert_engine_equals_reference(&controller, 300, 5);
}

/// The paper's introduction: an obstacle straight ahead (0.4 m), free space
/// on the left, the right side at 1.05 m; the target far away to the right.
/// Obstacle avoidance turns left (Table 1 rule 9, F N M => M Po), goal
/// reaching turns right (Table 2 rule 12, F N => L No).
const OBSTACLE_AHEAD_TARGET_RIGHT: [f64; 6] = [4.0, 0.4, 1.05, -0.8, 8.0, -0.05];

fn decide(controller: &Controller) -> (f64, f64) {
    let mut engine = Engine::new(bbfm::compile::compile(controller));
    let decision = engine.decide(&OBSTACLE_AHEAD_TARGET_RIGHT).expect("valid");
    (decision[0], decision[1])
}

#[test]
fn combining_then_defuzzifying_drives_into_the_obstacle_between_two_turns() {
    // The union of a Po bump (obstacle avoidance, 0.95) and a No bump (goal
    // reaching, 1.0): its centroid is between them, 0.013 rad/s, while the
    // union of M and L puts u at 0.77 m/s: straight on, fast, at 0.4 m.
    let (u, omega) = decide(&selected("combine_then_defuzzify"));
    assert!(omega.abs() < 0.1 && u > 0.7, "u {u}, omega {omega}");
    // Defuzzifying first averages +1.56 and -1.12: a slight left at 0.22 rad/s.
    let (u, omega) = decide(&selected("defuzzify_then_combine"));
    assert!(omega.abs() < 0.3 && u > 0.6, "u {u}, omega {omega}");
    // The paper's lexicographic fusion keeps obstacle avoidance's turn.
    let (u, omega) = decide(&build("rules/bbfm.bbfm").0);
    assert!(omega > 1.3 && u < 0.4, "u {u}, omega {omega}");
    // CDB's context (an obstacle is near: 0.95) weighs goal reaching at 0.05,
    // so the blend turns left too, slowly.
    let (u, omega) = decide(&selected("cdb"));
    assert!(omega > 1.0 && u < 0.4, "u {u}, omega {omega}");
}

#[test]
fn selecting_an_unknown_fusion_names_the_known_ones() {
    let (mut controller, _) = build("rules/bbfm.bbfm");
    let error = controller
        .select_fusion("cbd")
        .expect_err("unknown")
        .to_string();
    assert!(
        error.contains("`cbd`")
            && error.contains("cdb, defuzzify_then_combine, combine_then_defuzzify"),
        "{error}"
    );
}

const SITUATION: [&str; 12] = [
    "--set",
    "d_l=4",
    "--set",
    "d_f=0.4",
    "--set",
    "d_r=1.05",
    "--set",
    "alpha=-0.8",
    "--set",
    "rho=8",
    "--set",
    "e_d=-0.05",
];

#[test]
fn eval_fusion_selects_a_named_fusion_and_traces_it() {
    let args = [
        &["eval", "rules/bbfm.bbfm", "--fusion", "cdb", "--trace"][..],
        &SITUATION,
    ]
    .concat();
    let out = bbfm(&args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains("obstacle_avoidance: context 1, weight 1")
            && stdout.contains(
                "max-min of the weighted sets (height 0.9525741268), then centroid: 1.5635569355"
            )
            && stdout.contains("omega = 1.5635569355"),
        "{stdout}"
    );
    let unknown = bbfm(
        &[
            &["eval", "rules/bbfm.bbfm", "--fusion", "cbd"][..],
            &SITUATION,
        ]
        .concat(),
    );
    let stderr = String::from_utf8_lossy(&unknown.stderr);
    assert_eq!(unknown.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("no fusion `cbd` to select; the named fusions are cdb, defuzzify_then_combine, combine_then_defuzzify"),
        "{stderr}"
    );
}

#[test]
fn the_named_controllers_run_in_the_simulator() {
    for name in ["cdb", "defuzzify-then-combine", "combine-then-defuzzify"] {
        let out = bbfm(&[
            "sim",
            "scenarios/scenario1.toml",
            "--controller",
            name,
            "--runs",
            "1",
            "--json",
        ]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{name}: {stderr}");
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        assert!(json.to_string().contains("obstacle_avoidance"), "{name}");
    }
}
