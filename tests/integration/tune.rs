//! `bbfm tune` and the tuner: a deliberately detuned controller
//! (`tests/data/tune/detuned.bbfm`, obstacle avoidance waking too late) on
//! three small worlds (`tests/data/tune/worlds/`).

use super::common::{bbfm, root, source};
use bbfm::sim::scenario::{Scenario, load};
use bbfm::tune::{Training, Tuner};
use std::path::Path;

const DETUNED: &str = "tests/data/tune/detuned.bbfm";

fn worlds(folder: &str) -> Vec<Scenario> {
    let mut paths: Vec<_> = std::fs::read_dir(root().join(folder))
        .expect("a folder")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| {
            let text = std::fs::read_to_string(p).expect("readable");
            let file = bbfm::source::SourceFile::new(p.display().to_string(), text);
            let read = |p: &Path| std::fs::read(p).map_err(|e| e.to_string());
            load(&file, p.parent().expect("a folder"), &read)
                .unwrap_or_else(|f| panic!("{}", bbfm::render::render(&f.file, &f.diagnostics)))
        })
        .collect()
}

/// Tunes the detuned file for `generations` generations of 6.
fn tune(
    generations: usize,
    seed: u64,
) -> (f64, bbfm::tune::Evaluated, Vec<bbfm::tune::Generation>) {
    let file = source(DETUNED);
    let (controller, _) = bbfm::frontend::build(&file).expect("the fixture checks");
    let worlds = worlds("tests/data/tune/worlds");
    let training = Training {
        worlds: &worlds,
        runs: None,
    };
    let mut tuner = Tuner::new(&file, &controller, training, 6, seed, &|| {}).expect("tunable");
    for _ in 0..generations {
        tuner.generation(&|| {});
    }
    (
        tuner.original.score,
        tuner.best.clone(),
        tuner.history.clone(),
    )
}

#[test]
fn the_tuner_turns_collisions_into_arrivals() {
    let (original, best, history) = tune(4, 1);
    let collisions =
        |tallies: &[bbfm::tune::score::Tally]| bbfm::tune::score::Tally::sum(tallies).collision;
    assert!(original > 100.0, "the detuned file collides: {original}");
    assert!(best.score < 2.0, "every run arrives: {}", best.score);
    assert_eq!(collisions(&best.tallies), 0);
    assert_eq!(history.len(), 4);
    // The best so far never gets worse.
    assert!(
        history
            .windows(2)
            .all(|w| w[1].best_so_far <= w[0].best_so_far)
    );
    // near_at moved towards the paper's 0.7, inside its range.
    assert!((0.4..=1.0).contains(&best.values[0]), "{:?}", best.values);
}

#[test]
fn a_seed_gives_the_same_search_whatever_the_threads() {
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
            .install(|| tune(2, 9))
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(one.1.text, two.1.text);
    assert_eq!(one.2, two.2);
    assert_ne!(tune(2, 10).2, one.2, "another seed searches elsewhere");
}

#[test]
fn the_tuned_file_keeps_every_comment_and_byte_but_the_values() {
    let (_, best, _) = tune(2, 1);
    let original = source(DETUNED).text;
    let comments = |text: &str| -> Vec<String> {
        text.lines()
            .filter_map(|l| l.find('#').map(|at| l[at..].to_string()))
            .collect()
    };
    assert_eq!(comments(&best.text), comments(&original));
    let changed: Vec<(&str, &str)> = original
        .lines()
        .zip(best.text.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert!(!changed.is_empty());
    assert!(
        changed.iter().all(|(a, _)| a.starts_with("param ")),
        "{changed:#?}"
    );
    assert_eq!(original.lines().count(), best.text.lines().count());
    // The IR is the original's but for the parameters' values.
    let lower = |text: &str| {
        let (c, _) =
            bbfm::frontend::build(&bbfm::source::SourceFile::new("t", text)).expect("checks");
        c
    };
    let (mut before, mut after) = (lower(&original), lower(&best.text));
    let values: Vec<f64> = after.tuning.parameters.iter().map(|p| p.value).collect();
    assert_eq!(values, best.values);
    for (p, q) in after
        .tuning
        .parameters
        .iter()
        .zip(&before.tuning.parameters)
    {
        assert!((q.min..=q.max).contains(&p.value));
    }
    // Put the original's values into the tuned IR: the rest must equal.
    let near_at = after.tuning.parameters[0].value;
    let mirrored = after.tuning.parameters[1].value;
    for variable in after.inputs.iter_mut() {
        for term in variable.terms.iter_mut() {
            match &mut term.shape {
                bbfm::membership::Shape::Sigmoid { inflection, .. } if *inflection == near_at => {
                    *inflection = 0.3
                }
                bbfm::membership::Shape::Gaussian { center, .. } if center.abs() == mirrored => {
                    *center = 0.8f64.copysign(*center)
                }
                _ => {}
            }
        }
    }
    before
        .tuning
        .parameters
        .iter_mut()
        .for_each(|p| p.value = 0.0);
    after
        .tuning
        .parameters
        .iter_mut()
        .for_each(|p| p.value = 0.0);
    let json = |c: &bbfm::ir::Controller| serde_json::to_value(c).expect("serialisable");
    assert_eq!(json(&after), json(&before));
}

#[test]
fn the_command_writes_the_tuned_file_and_the_report() {
    let dir = std::env::temp_dir().join(format!("bbfm-tune-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let output = dir.join("tuned.bbfm");
    let out = bbfm(&[
        "tune",
        DETUNED,
        "--worlds",
        "tests/data/tune/worlds",
        "--validate",
        "tests/data/tune/validate",
        "--budget",
        "12",
        "--population",
        "6",
        "--seed",
        "1",
        "-o",
        output.to_str().expect("UTF-8"),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("generation 2/2"), "{stderr}");
    let tuned = std::fs::read_to_string(&output).expect("the tuned file");
    assert!(bbfm::frontend::build(&bbfm::source::SourceFile::new("t", tuned)).is_ok());
    let report = dir.join("tuned-report");
    let md = std::fs::read_to_string(report.join("report.md")).expect("report.md");
    for needle in [
        "| `near_at` | [0.25, 1] | 0.3 |",
        "| training | before |",
        "| validation | after |",
    ] {
        assert!(md.contains(needle), "{needle}\n{md}");
    }
    assert!(
        std::fs::read_to_string(report.join("scores.svg"))
            .expect("svg")
            .starts_with("<svg")
    );
    assert!(
        std::fs::read(report.join("scores.png"))
            .expect("png")
            .starts_with(b"\x89PNG")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_and_untunable_files_are_clear_errors() {
    let base = [
        "tune",
        DETUNED,
        "--worlds",
        "tests/data/tune/worlds",
        "-o",
        "/tmp/never.bbfm",
    ];
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = base.to_vec();
        args.extend_from_slice(extra);
        let out = bbfm(&args);
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, stderr) = run(&[]);
    assert_eq!(code, Some(2), "--budget is required: {stderr}");
    assert!(stderr.contains("--budget"), "{stderr}");
    let (code, stderr) = run(&["--budget", "4", "--population", "6"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("at least one generation"), "{stderr}");
    let (code, stderr) = run(&["--budget", "6", "--population", "1"]);
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("--population must be between 2"),
        "{stderr}"
    );
    let (code, stderr) = run(&[
        "--budget",
        "6",
        "--population",
        "6",
        "--worlds",
        "tests/data/tune",
    ]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("no `*.toml` scenario"), "{stderr}");
    let (code, stderr) = run(&[
        "--budget",
        "6",
        "--population",
        "6",
        "--worlds",
        "tests/data/no-such-folder",
    ]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("cannot read the world folder"), "{stderr}");
    let never = std::env::temp_dir().join(format!("bbfm-never-{}.bbfm", std::process::id()));
    let plain = bbfm(&[
        "tune",
        "tests/data/tune/no-parameters.bbfm",
        "--worlds",
        "tests/data/tune/worlds",
        "--budget",
        "6",
        "--population",
        "6",
        "-o",
        never.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(plain.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&plain.stderr).contains("declares no parameters to tune"),
        "{}",
        String::from_utf8_lossy(&plain.stderr)
    );
    assert!(!never.exists());
}
