//! How `bbfm lint` grows with the rule base: generated behaviours of 100,
//! 1,000, 10,000 and 100,000 table rows over 6 inputs of 5 terms, each cell
//! a random term or a don't care (seeded), one output of 5 terms. The pair
//! lints (L001-L004, L016) dominate; the findings are capped per lint.
//! Each sample is what `bbfm lint FILE` does after reading the file: parse,
//! check, compile for the linter, lint.
//! Run with `cargo bench --bench lint_scale -- --warm-up-time 1 --measurement-time 5`;
//! medians go in BENCHMARKS.md.

use bbfm::source::SourceFile;
use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

/// A rule base of `rules` random rows: 6 inputs `a` ... `f` with triangles
/// T0 ... T4 over [0, 1], one output `u` with O0 ... O4.
pub fn rule_base(rules: usize, seed: u64) -> String {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move |n: usize| {
        // xorshift64*
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) as usize % n
    };
    let terms = |prefix: &str| {
        (0..5)
            .map(|k| {
                let (a, b, c) = (k as f64 - 1.0, k as f64, k as f64 + 1.0);
                format!(
                    "{prefix}{k} = triangle({}, {}, {})",
                    a * 0.25,
                    b * 0.25,
                    c * 0.25
                )
            })
            .collect::<Vec<_>>()
            .join("  ")
    };
    let mut text = String::new();
    for input in ["a", "b", "c", "d", "e", "f"] {
        text.push_str(&format!("input {input} in [0, 1] {{ {} }}\n", terms("T")));
    }
    text.push_str(&format!(
        "output u in [0, 1] step 0.01 {{ {} }}\n",
        terms("O")
    ));
    text.push_str("behaviour b {\n  table (a, b, c, d, e, f) => (u) {\n");
    for r in 0..rules {
        let cells: Vec<String> = (0..6)
            .map(|_| match next(6) {
                5 => "-".to_string(),
                t => format!("T{t}"),
            })
            .collect();
        text.push_str(&format!("    r{r}: {} => O{}\n", cells.join(" "), next(5)));
    }
    text.push_str("  }\n}\nfusion lexicographic {\n  priority b\n  tiebreak u smallest\n}\n");
    text
}

fn lint_file(file: &SourceFile, options: &bbfm::lint::Options) -> usize {
    let analysis = bbfm::frontend::analyse(file);
    let tables = bbfm::frontend::compile_for_lint(&analysis).expect("compiles");
    bbfm::lint::lint(&analysis.controller, &tables, options).len()
}

fn lint_scale(c: &mut Criterion) {
    let options = bbfm::lint::Options::default();
    let mut group = c.benchmark_group("lint generated rules (6 inputs x 5 terms)");
    group.sampling_mode(SamplingMode::Flat);
    for rules in [100usize, 1_000, 10_000, 100_000] {
        let file = SourceFile::new("generated.bbfm", rule_base(rules, 1));
        if rules >= 100_000 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(20));
        } else if rules >= 10_000 {
            group.sample_size(10);
        }
        group.bench_with_input(BenchmarkId::from_parameter(rules), &file, |b, file| {
            b.iter(|| lint_file(black_box(file), &options))
        });
    }
    group.finish();
}

// No HTML plots, as in benches/bbfm.rs.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = lint_scale
}
criterion_main!(benches);
