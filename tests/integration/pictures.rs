//! `bbfm plot`, `bbfm surface` and the sim and compare figures: the
//! structure of the SVG they write (the text a reader sees and how many marks
//! of each kind), not its pixels.

use super::common::bbfm;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-pictures-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

/// Every text of an SVG in order, and the count of each element kind.
pub fn structure(svg: &str) -> String {
    let mut texts = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let after = &rest[start..];
        let open_end = after.find('>').map_or(after.len(), |e| e + 1);
        let close = after.find("</text>").unwrap_or(after.len());
        let text = after[open_end..close.max(open_end)].trim();
        // The text as a reader sees it: XML's escapes undone.
        let text = text
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&apos;", "'")
            .replace("&quot;", "\"")
            .replace("&amp;", "&");
        texts.push(text);
        rest = &after[close.max(open_end)..];
    }
    let mut kinds: std::collections::BTreeMap<String, usize> = Default::default();
    for piece in svg.split('<').skip(1) {
        let name: String = piece
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric())
            .collect();
        if !name.is_empty() {
            *kinds.entry(name).or_default() += 1;
        }
    }
    let counts: Vec<String> = kinds.iter().map(|(k, n)| format!("{k}: {n}")).collect();
    format!(
        "elements: {}\ntexts:\n{}\n",
        counts.join(", "),
        texts.join("\n")
    )
}

fn run_ok(args: &[&str]) -> String {
    let output = bbfm(args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn an_input_plot_labels_its_terms_marks_crossings_and_the_set_value() {
    let dir = scratch("input");
    let out = dir.to_string_lossy().into_owned();
    run_ok(&[
        "plot",
        "rules/bbfm.bbfm",
        "d_f",
        "--set",
        "d_f=0.9",
        "--out",
        &out,
    ]);
    let svg = std::fs::read_to_string(dir.join("d_f.svg")).expect("written");
    let shape = structure(&svg);
    assert!(
        shape.contains("at 0.9: N 0.119, M 0.882, F 0.007"),
        "{shape}"
    );
    // Three crossings (N/M, M/F, N/F) and three degrees on the set line.
    assert!(shape.contains("circle: 6"), "{shape}");
    insta::assert_snapshot!("plot_d_f", shape);
}

#[test]
fn an_output_plot_shows_its_grid_and_crossings_on_grid_points() {
    let dir = scratch("output");
    let out = dir.to_string_lossy().into_owned();
    run_ok(&["plot", "rules/bbfm.bbfm", "omega", "--out", &out]);
    let svg = std::fs::read_to_string(dir.join("omega.svg")).expect("written");
    let shape = structure(&svg);
    assert!(shape.contains("861 grid points, step 0.01"), "{shape}");
    // LNo/No and Po/LPo cross exactly on a grid point (symmetric Gaussians).
    assert!(shape.contains("0.325"), "{shape}");
    insta::assert_snapshot!("plot_omega", shape);
}

#[test]
fn every_variable_is_plotted_when_none_is_named_and_png_works() {
    let dir = scratch("all");
    let out = dir.to_string_lossy().into_owned();
    let printed = run_ok(&[
        "plot",
        "tests/data/fis/tipper.fis",
        "--out",
        &out,
        "--format",
        "png",
    ]);
    for name in ["service", "food", "tip"] {
        let bytes = std::fs::read(dir.join(format!("{name}.png"))).expect("written");
        assert!(bytes.starts_with(b"\x89PNG"), "{name}");
        assert!(printed.contains(&format!("{name}.png")));
    }
}

#[test]
fn an_unknown_variable_is_a_usage_error_with_a_suggestion() {
    let output = bbfm(&["plot", "rules/bbfm.bbfm", "d_ff", "--out", "target"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&output.stderr).contains("did you mean `d_f`?"));
}

#[test]
fn a_surface_keeps_the_lexicographic_jumps() {
    let csv = run_ok(&[
        "surface",
        "rules/bbfm.bbfm",
        "--x",
        "d_f",
        "--y",
        "alpha",
        "--output",
        "omega",
        "--set",
        "d_l=4",
        "--set",
        "d_r=4",
        "--set",
        "rho=5",
        "--grid",
        "41",
        "--csv",
    ]);
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 41 * 41);
    // Along d_f at a fixed alpha the turn jumps where obstacle avoidance
    // wakes: a step between neighbours far above the grid's smooth change.
    let largest_step = rows
        .windows(2)
        .filter(|w| w[0][1] == w[1][1])
        .map(|w| (w[0][2] - w[1][2]).abs())
        .fold(0.0, f64::max);
    assert!(largest_step > 1.0, "largest step {largest_step}");
}

#[test]
fn a_surface_picture_has_a_cell_per_point_and_a_colour_bar() {
    let dir = scratch("surface");
    let path = dir.join("surface.svg").to_string_lossy().into_owned();
    let printed = run_ok(&[
        "surface",
        "rules/bbfm.bbfm",
        "--x",
        "d_f",
        "--y",
        "alpha",
        "--output",
        "omega",
        "--grid",
        "21",
        "--out",
        &path,
    ]);
    assert!(printed.contains("omega from"), "{printed}");
    let shape = structure(&std::fs::read_to_string(&path).expect("written"));
    insta::assert_snapshot!("surface_omega", shape);
}

#[test]
fn a_surface_refuses_a_set_axis_and_a_picture_without_a_known_extension() {
    let axis = bbfm(&[
        "surface",
        "rules/bbfm.bbfm",
        "--x",
        "d_f",
        "--y",
        "alpha",
        "--output",
        "omega",
        "--set",
        "d_f=1",
        "--csv",
    ]);
    assert_eq!(axis.status.code(), Some(2));
    let extension = bbfm(&[
        "surface",
        "rules/bbfm.bbfm",
        "--x",
        "d_f",
        "--y",
        "alpha",
        "--output",
        "omega",
        "--out",
        "target/surface.jpg",
    ]);
    assert_eq!(extension.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&extension.stderr).contains(".svg or .png"));
}

const SITUATION: [&str; 12] = [
    "--set",
    "d_l=4",
    "--set",
    "d_f=0.6",
    "--set",
    "d_r=1.2",
    "--set",
    "alpha=0.3",
    "--set",
    "rho=5",
    "--set",
    "e_d=-0.1",
];

#[test]
fn the_fusion_viewer_shows_every_behaviour_stage_and_the_choice() {
    let dir = scratch("fusion");
    let path = dir.join("fusion.svg").to_string_lossy().into_owned();
    let mut args = vec!["eval", "rules/bbfm.bbfm", "--plot", path.as_str()];
    args.extend(SITUATION);
    let printed = run_ok(&args);
    assert!(printed.contains("omega = 1.15"), "{printed}");
    let shape = structure(&std::fs::read_to_string(&path).expect("written"));
    for expected in [
        "1. local_minimum_avoidance: inactive (strongest rule 0.007 < threshold 0.45); takes no part: 861 points left",
        "2. obstacle_avoidance: active (strongest rule 0.731); keeps its maxima 0.731: 79 points left",
        "3. goal_reaching: active (strongest rule 0.78); keeps its maxima 0.78: 71 points left",
        "omega* = 1.15",
        "9 (omega is Po) at 0.731",
    ] {
        assert!(shape.contains(expected), "{expected}:\n{shape}");
    }
    insta::assert_snapshot!("fusion_lexicographic", shape);
}

#[test]
fn the_fusion_viewer_shows_a_blend_by_its_weights() {
    let dir = scratch("fusion-blend");
    let path = dir.join("cdb.png").to_string_lossy().into_owned();
    let mut args = vec![
        "eval",
        "rules/bbfm.bbfm",
        "--fusion",
        "cdb",
        "--plot",
        path.as_str(),
    ];
    args.extend(SITUATION);
    run_ok(&args);
    assert!(
        std::fs::read(&path)
            .expect("written")
            .starts_with(b"\x89PNG")
    );
    let svg = dir.join("cdb.svg").to_string_lossy().into_owned();
    let mut args = vec![
        "eval",
        "rules/bbfm.bbfm",
        "--fusion",
        "cdb",
        "--plot",
        svg.as_str(),
    ];
    args.extend(SITUATION);
    run_ok(&args);
    let shape = structure(&std::fs::read_to_string(&svg).expect("written"));
    assert!(
        shape.contains("1. obstacle_avoidance: active (strongest rule 0.731); weight 0.882"),
        "{shape}"
    );
    assert!(shape.contains("then centroid"), "{shape}");
}

#[test]
fn eval_names_a_clamped_input_on_stderr_and_traces_in_the_language_words() {
    let out = bbfm(&[
        "eval",
        "tests/data/fis/tipper.fis",
        "--set",
        "service=11",
        "--set",
        "food=2",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr
            .contains("note: clamped to the universe: service = 11 is outside [0, 10], used as 10"),
        "{stderr}"
    );
    let traced = bbfm(&[
        "eval",
        "tests/data/fis/tipper.fis",
        "--set",
        "service=1",
        "--set",
        "food=2",
        "--trace",
    ]);
    let stdout = String::from_utf8_lossy(&traced.stdout);
    assert!(
        stdout.contains("defuzzified (centroid): 5.5585859298"),
        "{stdout}"
    );
    assert!(!stdout.contains("Largest"), "{stdout}");
    let mut args = vec!["eval", "rules/bbfm.bbfm", "--trace"];
    args.extend(SITUATION);
    let paper = bbfm(&args);
    let stdout = String::from_utf8_lossy(&paper.stdout);
    assert!(
        stdout.contains("tie-break smallest_magnitude: 1.15"),
        "{stdout}"
    );
}

#[test]
fn diff_draws_the_difference_around_its_largest_one() {
    let dir = scratch("diff-plot");
    let text =
        std::fs::read_to_string(super::common::root().join("rules/bbfm.bbfm")).expect("readable");
    let edited = dir.join("edited.bbfm");
    std::fs::write(
        &edited,
        text.replace("     6: N N M -  => M No\n", "     6: N N M -  => M Po\n"),
    )
    .expect("written");
    let path = dir.join("diff.svg").to_string_lossy().into_owned();
    let out = bbfm(&[
        "diff",
        "rules/bbfm.bbfm",
        &edited.to_string_lossy(),
        "--grid",
        "5",
        "--plot",
        &path,
    ]);
    assert_eq!(out.status.code(), Some(1));
    let shape = structure(&std::fs::read_to_string(&path).expect("written"));
    assert!(
        shape.contains("omega in NEW - in OLD over d_l and d_f"),
        "{shape}"
    );
}

/// The texts of an SVG file, as a reader sees them.
fn texts(path: &std::path::Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let shape = structure(&svg);
    shape
        .split_once("texts:\n")
        .map_or(Vec::new(), |(_, t)| t.lines().map(str::to_string).collect())
}

#[test]
fn sim_figures_have_a_legend_of_runs_and_outcomes_and_one_axis_per_command() {
    let dir = scratch("sim");
    let out = dir.to_string_lossy().into_owned();
    run_ok(&[
        "sim",
        "scenarios/scenario1.toml",
        "--controller",
        "rules/bbfm.bbfm",
        "--runs",
        "2",
        "--out",
        &out,
    ]);
    let paths = texts(&dir.join("scenario1-paths.svg"));
    assert!(paths[0].starts_with("scenario1: 2 runs: "), "{paths:?}");
    for run in ["run 1: ", "run 2: "] {
        assert!(
            paths.iter().any(|t| t.starts_with(run)),
            "no `{run}` in {paths:?}"
        );
    }
    for key in [
        "start",
        "target",
        "end: reached",
        "end: collision",
        "end: stuck",
        "end: timeout",
        "sonar cones (run 1)",
    ] {
        assert!(paths.iter().any(|t| t == key), "no `{key}` in {paths:?}");
    }
    let velocities = texts(&dir.join("scenario1-seed1-velocities.svg"));
    for label in ["u (m/s)", "omega (rad/s)", "t (s)"] {
        assert_eq!(
            velocities.iter().filter(|t| *t == label).count(),
            1,
            "{label} in {velocities:?}"
        );
    }
}

#[test]
fn the_compare_figure_has_one_panel_per_controller() {
    let dir = scratch("compare");
    let out = dir.to_string_lossy().into_owned();
    run_ok(&[
        "compare",
        "scenarios/scenario1.toml",
        "--controllers",
        "bbfm,potential-field",
        "--runs",
        "1",
        "--out",
        &out,
    ]);
    let figure = texts(&dir.join("scenario1-compare.svg"));
    assert_eq!(
        figure[0], "scenario1: one panel per controller",
        "{figure:?}"
    );
    let panels: Vec<&String> = figure.iter().filter(|t| t.contains(": 1 runs: ")).collect();
    assert_eq!(panels.len(), 2, "{figure:?}");
    assert!(panels[0].starts_with("bbfm: ") && panels[1].starts_with("potential-field: "));
    // Each panel has its own axes and its own key of outcomes.
    assert_eq!(figure.iter().filter(|t| *t == "x (m)").count(), 2);
    assert_eq!(figure.iter().filter(|t| *t == "end: stuck").count(), 2);
}
