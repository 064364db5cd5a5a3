//! `bbfm compare` and the paper's claims as far as our reconstruction goes:
//! each claim is asserted as what actually happens, and the report says
//! where that differs from the paper.

use super::common::bbfm;

use super::common::build;

/// Rounds every number to 6 decimals: the snapshot pins the results, not the
/// last bits of floating-point sums, which move when an equivalent formula
/// (e.g. a rotation instead of a sine) is used.
fn round(value: &mut serde_json::Value) {
    match value {
        serde_json::Value::Number(n) => {
            if let Some(x) = n.as_f64().filter(|_| !n.is_i64() && !n.is_u64()) {
                *value = serde_json::json!((x * 1e6).round() / 1e6);
            }
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(round),
        serde_json::Value::Object(map) => map.values_mut().for_each(round),
        _ => {}
    }
}

#[test]
fn compare_json_for_fixed_seeds() {
    let dir = std::env::temp_dir().join(format!("bbfm-compare-{}", std::process::id()));
    let out = bbfm(&[
        "compare",
        "scenarios/scenario1.toml",
        "scenarios/scenario2.toml",
        "scenarios/scenario3.toml",
        "--runs",
        "2",
        "--json",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    round(&mut json);
    insta::assert_json_snapshot!(json);
    let report = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    assert!(report.contains("| Index | bbfm | bbfm (paper) | bbfm-no-lm | bbfm-no-lm (paper) |"));
    assert!(report.contains("![scenario3](scenario3-compare.svg)"));
    assert!(dir.join("scenario3-compare.png").is_file());
}

#[test]
fn the_local_minimum_claim_as_it_stands_in_our_scenario_3() {
    // The paper: without local-minimum avoidance BBFM is trapped in scenario 3
    // (Figure 12(a)), with it BBFM reaches the target (Figure 13(a)). In our
    // reconstruction obstacle avoidance alone already leads the robot round the
    // U, and local-minimum avoidance's straight runs cost it some runs. The
    // report states both; this test pins them.
    let out = bbfm(&[
        "compare",
        "scenarios/scenario3.toml",
        "--controllers",
        "bbfm,bbfm-no-lm",
        "--json",
        "--out",
        std::env::temp_dir()
            .join(format!("bbfm-claim-{}", std::process::id()))
            .to_str()
            .expect("utf-8"),
    ]);
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let rate = |k: usize| {
        json["scenarios"][0]["controllers"][k]["summary"]["success_rate"]
            .as_f64()
            .expect("rate")
    };
    let (with, without) = (rate(0), rate(1));
    assert!(
        with > 0.0 && with < 1.0,
        "with local-minimum avoidance: {with}"
    );
    assert_eq!(without, 1.0, "without local-minimum avoidance");
    let text = bbfm(&[
        "compare",
        "scenarios/scenario3.toml",
        "--controllers",
        "bbfm,bbfm-no-lm",
    ]);
    let text = String::from_utf8(text.stdout).expect("utf-8");
    assert!(
        text.contains("Does not agree with the paper:\n\n- bbfm-no-lm: the paper says failed"),
        "{text}"
    );
    // Reaching in some of the runs is not the paper's "reached": the report
    // files it as mixed and states the rule it applied.
    if with > 0.2 && with < 0.8 {
        assert!(
            text.contains(
                "Mixed (neither agrees nor disagrees):\n\n- bbfm: the paper says reached"
            ),
            "{text}"
        );
    }
    assert!(
        text.contains("when at least 80% of our runs reach the target"),
        "{text}"
    );
}

#[test]
fn a_disabled_behaviour_leaves_the_priority_and_the_decision() {
    let (mut controller, _) = build("rules/bbfm.bbfm");
    controller
        .disable_behaviour("local_minimum_avoidance")
        .expect("exists");
    let tables = bbfm::compile::compile(&controller);
    let names: Vec<&str> = tables
        .priority
        .iter()
        .map(|&b| tables.behaviours[b].name.as_str())
        .collect();
    assert_eq!(names, ["obstacle_avoidance", "goal_reaching"]);
    let error = controller
        .disable_behaviour("dance")
        .expect_err("unknown")
        .to_string();
    assert!(
        error.contains("obstacle_avoidance, goal_reaching, local_minimum_avoidance"),
        "{error}"
    );
}

#[test]
fn unknown_controllers_are_refused_with_the_known_names() {
    let out = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--controller",
        "fuzzylite",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("`fuzzylite` is neither a rule file nor a known controller"),
        "{stderr}"
    );
    assert!(stderr.contains("bbfm, bbfm-no-lm"), "{stderr}");
}
