//! The files bbfm ships and runs by default: the paper's controller, the
//! controllers the default job runs, and the bundled worlds. A leaf of the
//! CLI, so that `bbfm sim`, `bbfm compare` and the default job all read the
//! same defaults without importing one another.

use super::USAGE;
use super::files::toml_files_in;
use std::path::{Path, PathBuf};

/// The paper's controller: the default of `bbfm sim`.
pub const DEFAULT_RULES: &str = "rules/bbfm.bbfm";
/// What the default job runs, by name (the report's folder) and rule file.
pub const DEFAULT_CONTROLLERS: [(&str, &str); 2] = [
    ("bbfm", DEFAULT_RULES),
    ("bbfm-plus", "rules/bbfm-plus.bbfm"),
];
pub const DEFAULT_SCENARIOS: &str = "scenarios";
pub const DEFAULT_REPORT: &str = "report";

/// Every `scenarios/*.toml`, sorted.
pub fn bundled_scenarios() -> Result<Vec<PathBuf>, u8> {
    toml_files_in(Path::new(DEFAULT_SCENARIOS)).map_err(|error| {
        fail!("cannot read `{DEFAULT_SCENARIOS}/`: {error}");
        USAGE
    })
}
