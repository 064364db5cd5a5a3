//! `bbfm sim` as a user runs it: the files `--out` writes, `--trace`, `--watch`.

use super::common::bbfm;

use crate::common::root;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bbfm-sim-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Width and height from a PNG's IHDR chunk, after checking the signature.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let word = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().expect("4 bytes"));
    (word(16), word(20))
}

#[test]
fn out_writes_plots_traces_and_reports() {
    let dir = scratch_dir("out");
    let out = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "scenarios/office1.toml",
        "--runs",
        "2",
        "--out",
        dir.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for scenario in ["scenario1", "office1"] {
        for figure in [
            format!("{scenario}-paths"),
            format!("{scenario}-seed1-velocities"),
        ] {
            let svg = std::fs::read_to_string(dir.join(format!("{figure}.svg"))).expect("svg");
            assert!(
                svg.starts_with("<svg") && svg.contains("</svg>"),
                "{figure}.svg"
            );
            let png = std::fs::read(dir.join(format!("{figure}.png"))).expect("png");
            let (w, h) = png_size(&png);
            assert_eq!(w, 800, "{figure}.png");
            assert!((200..=1600).contains(&h), "{figure}.png height {h}");
            // The picture is not blank: a decoded-size check would pass on a white image,
            // so compare with the size of a flat white PNG of the same dimensions.
            assert!(
                png.len() > 10_000,
                "{figure}.png is only {} bytes",
                png.len()
            );
        }
        let trace = std::fs::read_to_string(dir.join(format!("{scenario}-seed1-trace.csv")))
            .expect("trace");
        let mut lines = trace.lines();
        assert_eq!(
            lines.next(),
            Some("t,x,y,theta,u,omega,d_l,d_f,d_r,rho,alpha,clearance,narrowed")
        );
        assert!(lines.count() > 10);
        // Without --trace only the first run's trace is written.
        assert!(!dir.join(format!("{scenario}-seed2-trace.csv")).exists());
    }
    let report = std::fs::read_to_string(dir.join("report.md")).expect("report.md");
    assert!(
        report.contains("## scenario1")
            && report.contains("![scenario1-paths](scenario1-paths.svg)")
    );
    assert!(report.contains("- goal_reaching: "), "{report}");
    let summary = std::fs::read_to_string(dir.join("summary.md")).expect("summary.md");
    assert_eq!(summary.lines().filter(|l| l.starts_with("| ")).count(), 3);
}

#[test]
fn trace_prints_every_step_of_every_run() {
    let out = bbfm(&["sim", "scenarios/scenario1.toml", "--runs", "2", "--trace"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("scenario,seed,t,x,y,theta,u,omega,d_l,d_f,d_r,rho,alpha,clearance,narrowed")
    );
    let rows: Vec<&str> = lines.collect();
    let seeds: std::collections::BTreeSet<&str> =
        rows.iter().filter_map(|r| r.split(',').nth(1)).collect();
    assert_eq!(seeds.into_iter().collect::<Vec<_>>(), ["1", "2"]);
    assert!(
        rows.iter()
            .all(|r| r.starts_with("scenario1,") && r.split(',').count() == 15)
    );
    // The first step starts at the scenario's start pose.
    assert!(rows[0].starts_with("scenario1,1,0,-2,-1.8,"), "{}", rows[0]);
    // Goal reaching decides in open space: it is named in some step.
    assert!(rows.iter().any(|r| r.ends_with("goal_reaching")));
}

/// Lines from a child's stream, with a deadline per wait.
struct Lines(mpsc::Receiver<String>);

impl Lines {
    fn of(stream: impl std::io::Read + Send + 'static) -> Lines {
        let (send, receive) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stream).lines().map_while(Result::ok) {
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Lines(receive)
    }

    /// Everything up to and including the first line that contains `needle`.
    fn until(&self, needle: &str) -> String {
        let deadline = Instant::now() + Duration::from_secs(60);
        let mut seen = String::new();
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            match self.0.recv_timeout(left) {
                Ok(line) => {
                    seen.push_str(&line);
                    seen.push('\n');
                    if line.contains(needle) {
                        return seen;
                    }
                }
                Err(_) => break,
            }
        }
        panic!("no line with `{needle}` within 60 s; saw:\n{seen}");
    }
}

#[test]
fn watch_reruns_on_change_and_keeps_the_last_good_controller() {
    let dir = scratch_dir("watch");
    let rules = dir.join("rules.bbfm");
    let good = std::fs::read_to_string(root().join("rules/bbfm.bbfm")).expect("rules");
    std::fs::write(&rules, &good).expect("write rules");
    let mut child = Command::new(env!("CARGO_BIN_EXE_bbfm"))
        .args([
            "sim",
            "scenarios/scenario1.toml",
            "--runs",
            "1",
            "--watch",
            "--controller",
        ])
        .arg(&rules)
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bbfm starts");
    let stdout = Lines::of(child.stdout.take().expect("stdout"));
    let stderr = Lines::of(child.stderr.take().expect("stderr"));
    let first = stdout.until("| scenario1 | 1 |");
    stderr.until("[watch] watching");
    // A broken edit: diagnostics, and the last good controller is kept.
    // The edits name text of rules/bbfm.bbfm; each must really change it.
    let edit = |from: &str, to: &str| {
        assert!(
            good.contains(from),
            "rules/bbfm.bbfm no longer has `{from}`"
        );
        good.replace(from, to)
    };
    std::fs::write(
        &rules,
        edit(
            "threshold avoid_threshold",
            "threshold avoid_threshold oops",
        ),
    )
    .expect("write");
    let complaint = stderr.until("keeping the last good controller");
    assert!(complaint.contains("rules.bbfm:"), "{complaint}");
    assert!(complaint.contains("error"), "{complaint}");
    // A good edit that changes the behaviour: a slower top speed shows in the table.
    std::fs::write(
        &rules,
        edit("L = gaussian(1.3, u_fast_width)", "L = gaussian(0.5, 0.1)"),
    )
    .expect("write");
    let second = stdout.until("| scenario1 | 1 |");
    // The round says when and what changed, lints the new version and
    // compares each scenario with the last good round.
    let round = stderr.until("since the last good round");
    assert!(round.contains("UTC: "), "{round}");
    assert!(round.contains("rules.bbfm changed, reloading"), "{round}");
    assert!(round.contains("[watch] lint: "), "{round}");
    let compared = stderr.until("scenario1: success");
    assert!(compared.contains("scenario1: success"), "{compared}");
    let _ = child.kill();
    let _ = child.wait();
    assert_ne!(first, second, "the rerun used the edited controller");
    assert!(child_is_gone(&mut child));
}

fn child_is_gone(child: &mut std::process::Child) -> bool {
    matches!(child.try_wait(), Ok(Some(_)))
}

#[test]
fn watch_refuses_what_it_cannot_find_instead_of_polling_forever() {
    let typo = bbfm(&[
        "sim",
        "scenarios/scenario1.toml",
        "--watch",
        "--controller",
        "bbfm-no-lmm",
    ]);
    assert_eq!(typo.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&typo.stderr)
            .contains("neither a rule file nor a known controller")
    );
    let missing = bbfm(&["sim", "scenarios/nowhere.toml", "--watch"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&missing.stderr).contains("cannot watch `scenarios/nowhere.toml`")
    );
}
