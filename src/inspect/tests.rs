//! Unit tests of `inspect` on a small controller written here.

use super::{cases, cells, diff, rules, space};
use crate::source::SourceFile;
use std::sync::Arc;

const SMALL: &str = "
input d in [0, 4] { N = sigmoid(-10, 0.7)  F = sigmoid(10, 1.4) }
input a in [-1, 1] { L = sigmoid(-8, -0.2)  Z = gaussian(0, 0.3)  R = sigmoid(8, 0.2) }
output w in [-2, 2] step 0.5 { No = gaussian(-1, 0.3)  Zo = gaussian(0, 0.3)  Po = gaussian(1, 0.3) }
behaviour avoid {
  threshold 0.3
  partial
  table (d, a) => (w) {
    1: N - => Po
  }
  rule x: if d is F and not (a is Z or a is L) then w is Zo with 0.5
}
behaviour goal {
  table (a) => (w) {
    L => No
    Z => Zo
    R => Po
  }
}
fusion lexicographic {
  priority avoid > goal
  tolerance 0
  tiebreak w smallest_magnitude
}
";

fn tables(text: &str) -> Arc<crate::compile::Tables> {
    let file = SourceFile::new("small.bbfm", text);
    let (_, tables) = crate::frontend::build(&file).unwrap_or_else(|d| {
        panic!("{}", crate::render::render(&file, &d));
    });
    Arc::new(tables)
}

#[test]
fn rules_read_as_sentences_with_their_conclusions() {
    let all = rules::all(&tables(SMALL));
    assert_eq!(all[0][0].sentence(), "if d is N then w is Po");
    assert_eq!(
        all[0][1].sentence(),
        "if d is F and not (a is Z or a is L) then w is Zo with 0.5"
    );
    assert_eq!(all[1][2].name(), "goal #3");
}

#[test]
fn a_changed_conclusion_is_the_one_rule_change() {
    let old = rules::all(&tables(SMALL));
    let new = rules::all(&tables(&SMALL.replace("1: N - => Po", "1: N - => No")));
    let changes = rules::changes(&old, &new);
    assert_eq!(changes.len(), 1);
    assert_eq!(changes[0].name(), "avoid 1");
    assert!(matches!(changes[0], rules::RuleChange::Changed { .. }));
    let renamed = rules::all(&tables(&SMALL.replace("rule x:", "rule y:")));
    let kinds: Vec<String> = rules::changes(&old, &renamed)
        .iter()
        .map(|c| c.name())
        .collect();
    assert_eq!(kinds, ["avoid x", "avoid y"]);
}

#[test]
fn differing_points_group_into_the_edited_rules_cell() {
    let old = tables(SMALL);
    let new = tables(&SMALL.replace("1: N - => Po", "1: N - => No"));
    let (points, sampling) = space::grid(&old, 9);
    assert_eq!(sampling, space::Sampling::Grid { per_input: 9 });
    let found = diff::compare(old.clone(), new, &points, 1e-9).expect("comparable");
    assert!(!found.equal());
    let w = &found.outputs[0];
    assert!(w.differing > 0);
    // Every differing point is near (d is N); the cell names d alone, a merged to any.
    assert_eq!(w.cells.len(), 1, "{:?}", w.cells);
    assert_eq!(cells::describe(&old, &w.cells[0]), "d is N");
    assert_eq!(w.cells[0].count, w.differing);
}

#[test]
fn a_controller_equals_itself_and_nan_equals_only_nan() {
    let old = tables(SMALL);
    let (points, _) = space::grid(&old, 5);
    let same = diff::compare(old.clone(), old, &points, 0.0).expect("comparable");
    assert!(same.equal());
    assert_eq!(diff::difference(f64::NAN, f64::NAN), 0.0);
    assert_eq!(diff::difference(f64::NAN, 1.0), f64::INFINITY);
    assert_eq!(diff::difference(0.25, 1.0), 0.75);
}

#[test]
fn a_grid_too_large_to_walk_is_drawn_with_a_fixed_seed() {
    let old = tables(SMALL);
    let (first, sampling) = space::grid(&old, 1000);
    assert_eq!(
        sampling,
        space::Sampling::Drawn {
            per_input: 1000,
            count: space::RANDOM_POINTS
        }
    );
    let (again, _) = space::grid(&old, 1000);
    assert_eq!(first, again);
}

#[test]
fn new_cases_put_each_rule_at_its_terms_peaks() {
    let t = tables(SMALL);
    let generated = cases::generate(&t);
    // avoid 1: d at N's peak (0), a mid-universe (0); avoid x: d at F's peak (4), a mid.
    assert_eq!(generated[0].name, "avoid 1");
    assert_eq!(generated[0].inputs, vec![0.0, 0.0]);
    assert_eq!(generated[1].inputs, vec![4.0, 0.0]);
    // Unlabelled rows are numbered: goal #2 (a is Z: 0, d mid-universe: 2).
    let names: Vec<&str> = generated.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        ["avoid 1", "avoid x", "goal #1", "goal #2", "goal #3"]
    );
    let mut engine = crate::engine::Engine::new(t.clone());
    let (decisions, changed) = cases::run(&mut engine, &generated, 0.0);
    assert!(
        changed.is_empty(),
        "cases without expectations never change"
    );
    let text = cases::write(&t, "about", &generated, &decisions);
    assert!(
        text.starts_with("# about\ncase,d,a,w\navoid 1,0,0,"),
        "{text}"
    );
}
