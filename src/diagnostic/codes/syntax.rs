//! Syntax and text (E00xx): the file could not be read as the rule language.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0001",
        name: "syntax-error",
        summary: "the text does not follow the grammar",
        doc: "The parser expected one thing and found another. The caret shows where; the message lists what may come there. Every block recovers on its own, so one run lists every syntax error of the file.\n\nExample: `rule 1: if d_f is N u is S` lacks `then`; write `rule 1: if d_f is N then u is S`.",
    },
    Code {
        code: "E0002",
        name: "not-utf8",
        summary: "the file is not UTF-8 text",
        doc: "Rule files are plain UTF-8 text. A byte that is not valid UTF-8 usually means a binary or a file saved in another encoding; re-save it as UTF-8.\n\nExample: a rule file saved as UTF-16 by an editor.",
    },
    Code {
        code: "E0003",
        name: "nesting-too-deep",
        summary: "brackets or `not`s nested more than 64 deep",
        doc: "Expressions nested deeper than 64 levels are refused rather than risking the stack. Split the condition into simpler rules, or remove redundant brackets.\n\nExample: `not not not ... x is N` 65 times.",
    },
    Code {
        code: "E0004",
        name: "hedge-chain-too-long",
        summary: "more than 64 hedges on one term",
        doc: "Every hedge nests the condition (or conclusion) one level deeper, so a chain of more than 64 hedges on one term is refused rather than risking the stack, in the rule language and in every imported format (FLL, FCL). No sensible rule needs so many: `very very very` is already rare.\n\nExample: `x is very very ... very A` with 65 `very`s.",
    },
];
