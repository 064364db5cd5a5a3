//! "Did you mean ...?": the closest known name to a misspelt one.

/// The candidate closest to `wanted`: an exact case-insensitive match first
/// (`Lpo` -> `LPo`), otherwise the smallest edit distance, if it is small
/// enough for the suggestion to be plausible: at most a third of the length,
/// and at least one edit for a name of two letters or more (`Zz` -> `Z`).
pub fn closest<'a>(wanted: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    // Names longer than this are not typos worth a quadratic comparison.
    const LONGEST: usize = 64;
    let candidates: Vec<&str> = candidates
        .into_iter()
        .filter(|c| c.len() <= LONGEST)
        .collect();
    if wanted.len() > LONGEST {
        return None;
    }
    if let Some(same) = candidates
        .iter()
        .find(|c| c.eq_ignore_ascii_case(wanted) && **c != wanted)
    {
        return Some(same.to_string());
    }
    // A third of the length; a short name still one edit away (`Zz` for `Z`).
    let length = wanted.chars().count();
    let limit = if length >= 2 { (length / 3).max(1) } else { 0 };
    candidates
        .iter()
        .filter(|c| **c != wanted)
        .map(|c| (edit_distance(&wanted.to_lowercase(), &c.to_lowercase()), *c))
        .filter(|(distance, _)| *distance <= limit)
        .min_by_key(|(distance, _)| *distance)
        .map(|(_, c)| c.to_string())
}

/// Levenshtein distance in characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut current = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous[j] + usize::from(ca != *cb);
            current[j + 1] = substitution.min(previous[j + 1] + 1).min(current[j] + 1);
        }
        previous = current;
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_insensitive_match_wins() {
        assert_eq!(closest("Lpo", ["LNo", "LPo", "Po"]), Some("LPo".into()));
    }

    #[test]
    fn small_edit_distance_is_suggested() {
        assert_eq!(
            closest("gausian", ["gaussian", "sigmoid"]),
            Some("gaussian".into())
        );
        assert_eq!(
            closest("obstacle_avoidanse", ["obstacle_avoidance"]),
            Some("obstacle_avoidance".into())
        );
    }

    #[test]
    fn far_names_are_not_suggested() {
        assert_eq!(closest("N", ["S", "M", "L"]), None);
        assert_eq!(closest("n", ["S", "N"]), Some("N".into()));
        assert_eq!(closest("xyz", ["gaussian", "sigmoid"]), None);
    }

    #[test]
    fn distance_counts_edits() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("same", "same"), 0);
    }
}
