//! The example engines pyfuzzylite 8.0.6 ships (`fuzzylite/examples/**/*.fll`)
//! and their reference datasets (`.fld`: a header of variable names, then
//! inputs and outputs per row, `nan` when nothing fires), read from the
//! installed package, never copied here (licence). Shared by the tests that
//! check bbfm against fuzzylite's numbers.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Outputs within this of fuzzylite's agree.
pub const TOLERANCE: f64 = 1e-6;

/// The installed pyfuzzylite's examples folder, if there is one.
fn examples() -> Option<PathBuf> {
    let output = Command::new("python3")
        .args([
            "-c",
            "import fuzzylite, os; print(os.path.dirname(fuzzylite.__file__))",
        ])
        .output()
        .ok()?;
    let dir = PathBuf::from(String::from_utf8(output.stdout).ok()?.trim()).join("examples");
    (output.status.success() && dir.is_dir()).then_some(dir)
}

/// The examples folder and its `.fll` engines, sorted; `None` (after saying
/// so, or failing under `BBFM_REQUIRE_CONFORMANCE=1`) without pyfuzzylite.
pub fn engines(what: &str) -> Option<(PathBuf, Vec<PathBuf>)> {
    let Some(dir) = examples() else {
        assert!(
            std::env::var("BBFM_REQUIRE_CONFORMANCE").as_deref() != Ok("1"),
            "BBFM_REQUIRE_CONFORMANCE=1 but pyfuzzylite is not installed (pip install pyfuzzylite==8.0.6)"
        );
        // Straight to the process's stderr, not `eprintln!`: the test
        // harness captures the macros' output of a passing test, and a skip
        // must reach the person running `cargo test`.
        use std::io::Write as _;
        let _ = writeln!(
            std::io::stderr(),
            "\n*** SKIPPED: {what}: pyfuzzylite is not installed ***\n*** pip install pyfuzzylite==8.0.6 to run it ***\n"
        );
        return None;
    };
    let mut found = Vec::new();
    collect(&dir, &mut found);
    found.sort();
    Some((dir, found))
}

fn collect(dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(&path, found);
        } else if path.extension().is_some_and(|e| e == "fll") {
            found.push(path);
        }
    }
}

/// Engines whose shipped `.fld` disagrees with pyfuzzylite 8.0.6 itself (it
/// was made by another fuzzylite build): for these the reference is what the
/// installed pyfuzzylite computes for the same inputs, and the table says so.
/// `terms/discrete.fll`: row 3, obstacle 0.001955034, the .fld says
/// 0.666498470 and pyfuzzylite `Engine.process` gives 0.6665.
pub const STALE_REFERENCES: &[&str] = &["terms/discrete.fll"];

/// What the installed pyfuzzylite computes for `rows` of inputs of `fll`.
pub fn pyfuzzylite_outputs(fll: &Path, rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let script = "import sys, numpy, fuzzylite as fl\n\
        e = fl.FllImporter().from_file(sys.argv[1])\n\
        for line in sys.stdin:\n\
        \x20   for v, x in zip(e.input_variables, line.split()):\n\
        \x20       v.value = float(x)\n\
        \x20   e.process()\n\
        \x20   print(' '.join(repr(float(numpy.ravel(v.value)[0])) for v in e.output_variables))\n";
    let mut child = Command::new("python3")
        .args(["-c", script])
        .arg(fll)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("python3 runs");
    let input: String = rows
        .iter()
        .map(|r| r.iter().map(|x| format!("{x:?} ")).collect::<String>() + "\n")
        .collect();
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        stdin
            .write_all(input.as_bytes())
            .expect("python3 reads its input");
    });
    let output = child.wait_with_output().expect("python3 finishes");
    writer.join().expect("the input is written");
    assert!(
        output.status.success(),
        "pyfuzzylite failed on {}",
        fll.display()
    );
    String::from_utf8(output.stdout)
        .expect("utf-8")
        .lines()
        .map(|l| l.split_whitespace().map(parse).collect())
        .collect()
}

/// Whether the engine (named as `name` gives it) has a stale `.fld`.
pub fn is_stale(name: &str) -> bool {
    STALE_REFERENCES.contains(&name)
}

fn parse(word: &str) -> f64 {
    word.parse()
        .unwrap_or_else(|_| panic!("a number in the dataset: `{word}`"))
}

/// The rows of the engine's reference dataset (inputs, then outputs), each
/// with its line number; with `stale`, the outputs are pyfuzzylite's own
/// for the rows' first `inputs` values.
pub fn reference_rows(fll: &Path, stale: bool, inputs: usize) -> Vec<(usize, Vec<f64>)> {
    let data = std::fs::read_to_string(fll.with_extension("fld")).expect("a reference dataset");
    let mut rows: Vec<(usize, Vec<f64>)> = data
        .lines()
        .enumerate()
        .skip(1)
        .map(|(number, line)| (number + 1, line.split_whitespace().map(parse).collect()))
        .filter(|(_, values): &(usize, Vec<f64>)| !values.is_empty())
        .collect();
    if stale {
        let asked: Vec<Vec<f64>> = rows.iter().map(|(_, v)| v[..inputs].to_vec()).collect();
        for ((_, values), computed) in rows.iter_mut().zip(pyfuzzylite_outputs(fll, &asked)) {
            values.truncate(inputs);
            values.extend(computed);
        }
    }
    rows
}

/// Whether every output agrees with fuzzylite's within the tolerance (a NaN matches a NaN).
pub fn agrees(decided: &[f64], expected: &[f64]) -> bool {
    decided.len() == expected.len()
        && decided
            .iter()
            .zip(expected)
            .all(|(a, b)| (a.is_nan() && b.is_nan()) || a == b || (a - b).abs() <= TOLERANCE)
}

/// The engine's name relative to the examples folder.
pub fn name(dir: &Path, fll: &Path) -> String {
    fll.strip_prefix(dir).unwrap_or(fll).display().to_string()
}
