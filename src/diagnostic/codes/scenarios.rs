//! Scenarios (E04xx): scenario, map and controller list files of the simulator.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0401",
        name: "scenario-syntax",
        summary: "a scenario file that is not valid TOML",
        doc: "The scenario files are TOML; the message names the line and what the TOML parser expected.",
    },
    Code {
        code: "E0402",
        name: "scenario-invalid",
        summary: "a scenario with a missing or impossible setting",
        doc: "Unknown keys, a start or goal inside an obstacle, a non-positive period or time limit and the like; the help says which value to change.",
    },
    Code {
        code: "E0403",
        name: "map-invalid",
        summary: "a map_server map that cannot be read",
        doc: "The map's YAML (image, resolution, origin, thresholds) or its PGM image is missing or malformed.",
    },
    Code {
        code: "E0404",
        name: "controllers-invalid",
        summary: "an invalid `rules/controllers.toml`",
        doc: "The named controllers file names a rule file or settings that do not exist.",
    },
];
