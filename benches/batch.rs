//! The batch path (`engine::batch`) that `bbfm eval --csv` and the Python
//! package's `decide_many` share, on 100,000 seeded situations of
//! `rules/bbfm.bbfm`: the decisions alone, and the whole CSV command (parse,
//! decide, write) in memory. Throughput is per decision.
//! `cargo bench --bench batch -- --warm-up-time 2 --measurement-time 10`

use bbfm::cli::table_input::Layout;
use bbfm::engine::Engine;
use bbfm::engine::batch::{self, Column, NanRows};
use bbfm::source::SourceFile;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::fmt::Write as _;

const ROWS: usize = 100_000;

fn engine() -> Engine {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/rules/bbfm.bbfm");
    let text = std::fs::read_to_string(path).expect("rules/bbfm.bbfm");
    let (_, tables) =
        bbfm::frontend::build(&SourceFile::new("rules/bbfm.bbfm", text)).expect("compiles");
    Engine::new(tables)
}

/// Row-major d_l, d_f, d_r, alpha, rho, e_d: distances up to 4.5 m, any
/// bearing, targets up to 20 m (the Python comparison's distribution).
fn table() -> Vec<f64> {
    let mut noise = bbfm::rng::Noise::new(16);
    let mut values = Vec::with_capacity(ROWS * 6);
    for _ in 0..ROWS {
        for _ in 0..3 {
            values.push(0.1 + 4.4 * noise.uniform());
        }
        values.push(3.3 * (2.0 * noise.uniform() - 1.0));
        values.push(20.0 * noise.uniform());
        values.push(0.3 * (2.0 * noise.uniform() - 1.0));
    }
    values
}

fn batch_decisions(c: &mut Criterion) {
    let values = table();
    let columns: Vec<Column> = (0..6).map(|i| Column::of_table(&values, 6, i)).collect();
    let mut out = vec![0.0; ROWS * 2];
    let fresh = engine();
    let mut group = c.benchmark_group("batch rules/bbfm.bbfm");
    group.throughput(Throughput::Elements(ROWS as u64));
    group.sample_size(10);
    group.bench_function("engine::batch::decide, 100,000 rows", |b| {
        b.iter(|| {
            let mut engine = fresh.clone();
            batch::decide(&mut engine, &columns, ROWS, NanRows::Refuse, &mut out).expect("decides");
            out[0]
        })
    });
    let mut text = String::from("d_l,d_f,d_r,alpha,rho,e_d\n");
    for row in values.chunks(6) {
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(text, "{}", cells.join(","));
    }
    let source = SourceFile::new("rows.csv", text);
    group.bench_function(
        "eval --csv in memory (parse, decide, write), 100,000 rows",
        |b| {
            b.iter(|| {
                let mut engine = fresh.clone();
                let mut sink = std::io::sink();
                bbfm::cli::eval::decide_table(&mut engine, &source, Layout::Csv, &mut sink)
                    .expect("decides");
            })
        },
    );
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = batch_decisions
}
criterion_main!(benches);
