//! Points of an input space grouped into linguistic cells: at each point,
//! every input's dominant term (the one of highest degree, the first among
//! equals), so a region reads `d_l is N, d_f is F, alpha is any`. Cells that
//! differ in one input only and together hold all of its terms merge into
//! one with `any` there, as the coverage lint's gaps do.

use crate::compile::Tables;

/// The dominant term of every input at `point` (values in input order).
pub fn dominant(tables: &Tables, point: &[f64]) -> Vec<usize> {
    tables
        .inputs
        .iter()
        .zip(point)
        .map(|(input, &x)| {
            let x = crate::engine::clamp(x, input.min, input.max);
            let terms = &tables.input_terms[input.first_term..][..input.term_names.len()];
            let mut best = (0, f64::NEG_INFINITY);
            for (t, shape) in terms.iter().enumerate() {
                let degree = shape.membership(x);
                if degree > best.1 {
                    best = (t, degree);
                }
            }
            best.0
        })
        .collect()
}

/// A cell: per input its dominant term, `None` for any; how many points fell
/// in it, and the first of them.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub terms: Vec<Option<usize>>,
    pub count: usize,
    pub witness: Vec<f64>,
}

/// Cells with more members than this are left unmerged (merging is quadratic).
const MERGE_AT_MOST: usize = 2_000;

/// How many distinct dominant terms each input has over `points`: on a
/// coarse grid a term may dominate nowhere, and cells merge into `any` when
/// they hold every term that does.
pub fn dominant_terms(tables: &Tables, points: &[Vec<f64>]) -> Vec<usize> {
    let mut seen: Vec<Vec<bool>> = tables
        .inputs
        .iter()
        .map(|i| vec![false; i.term_names.len()])
        .collect();
    for point in points {
        for (slot, t) in dominant(tables, point).into_iter().enumerate() {
            if let Some(flag) = seen[slot].get_mut(t) {
                *flag = true;
            }
        }
    }
    seen.iter()
        .map(|s| s.iter().filter(|f| **f).count())
        .collect()
}

/// Groups `points` into cells, merges them (`reachable`: per input the
/// number of terms that dominate somewhere, from `dominant_terms`), and
/// orders them by size (most points first, then by first appearance).
pub fn group(tables: &Tables, points: &[Vec<f64>], reachable: &[usize]) -> Vec<Cell> {
    let mut cells: Vec<Cell> = Vec::new();
    let mut seen = std::collections::HashMap::new();
    for point in points {
        let terms: Vec<Option<usize>> = dominant(tables, point).into_iter().map(Some).collect();
        match seen.get(&terms) {
            Some(&at) => {
                let cell: &mut Cell = &mut cells[at];
                cell.count += 1;
            }
            None => {
                seen.insert(terms.clone(), cells.len());
                cells.push(Cell {
                    terms,
                    count: 1,
                    witness: point.clone(),
                });
            }
        }
    }
    if cells.len() <= MERGE_AT_MOST {
        cells = merged(reachable, cells);
    }
    let mut ordered: Vec<(usize, Cell)> = cells.into_iter().enumerate().collect();
    ordered.sort_by(|(a, x), (b, y)| y.count.cmp(&x.count).then(a.cmp(b)));
    ordered.into_iter().map(|(_, c)| c).collect()
}

/// Merges, until nothing merges, the cells that differ in one input only and
/// together hold every term that dominates somewhere into one with `None` there.
fn merged(reachable: &[usize], mut cells: Vec<Cell>) -> Vec<Cell> {
    'again: loop {
        for (slot, &terms) in reachable.iter().enumerate() {
            if terms < 2 {
                continue;
            }
            let mut groups: Vec<(Vec<Option<usize>>, Vec<usize>)> = Vec::new();
            for (k, cell) in cells.iter().enumerate() {
                if cell.terms[slot].is_none() {
                    continue;
                }
                let mut key = cell.terms.clone();
                key[slot] = None;
                match groups.iter_mut().find(|(g, _)| *g == key) {
                    Some((_, members)) => members.push(k),
                    None => groups.push((key, vec![k])),
                }
            }
            if let Some((key, members)) = groups.into_iter().find(|(_, m)| m.len() == terms) {
                let count = members.iter().map(|&m| cells[m].count).sum();
                let witness = cells[members[0]].witness.clone();
                let at = members[0];
                let mut kept: Vec<Cell> = Vec::with_capacity(cells.len());
                for (k, cell) in cells.into_iter().enumerate() {
                    if k == at {
                        kept.push(Cell {
                            terms: key.clone(),
                            count,
                            witness: witness.clone(),
                        });
                    } else if !members.contains(&k) {
                        kept.push(cell);
                    }
                }
                cells = kept;
                continue 'again;
            }
        }
        return cells;
    }
}

/// `d_l is N, d_f is any, ...`; inputs that are `any` are left out when
/// some are not, so a cell names only what it depends on.
pub fn describe(tables: &Tables, cell: &Cell) -> String {
    let named: Vec<String> = tables
        .inputs
        .iter()
        .zip(&cell.terms)
        .filter_map(|(input, t)| t.map(|t| format!("{} is {}", input.name, input.term_names[t])))
        .collect();
    if named.is_empty() {
        "anywhere".into()
    } else {
        named.join(", ")
    }
}
