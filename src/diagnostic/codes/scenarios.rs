//! Scenarios (E04xx): scenario, map and controller list files of the simulator.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0401",
        name: "scenario-syntax",
        summary: "a scenario file that is not valid TOML",
        doc: "The scenario files are TOML; the message names the line and what the TOML parser expected.\n\nExample: `name = ` with no value, or an unknown key `speed = 3`.",
    },
    Code {
        code: "E0402",
        name: "scenario-invalid",
        summary: "a scenario with a missing or impossible setting",
        doc: "Unknown keys, a start or goal inside an obstacle, a non-positive period or time limit and the like; the help says which value to change.\n\nExample: `control_period_s = -1`, or `map = \"missing.yaml\"` that does not exist.",
    },
    Code {
        code: "E0403",
        name: "map-invalid",
        summary: "a map_server map that cannot be read",
        doc: "The map's YAML (image, resolution, origin, thresholds) or its PGM image is missing or malformed.\n\nExample: a map YAML with `resolution: -1`.",
    },
    Code {
        code: "E0404",
        name: "controllers-invalid",
        summary: "an invalid `rules/controllers.toml`",
        doc: "The named controllers file names a rule file or settings that do not exist.\n\nExample: `[x]` with `rules = 5` instead of a file name.",
    },
];
