//! Other formats (E05xx): FLL (fuzzylite), FIS (MATLAB) and FCL (IEC 61131-7) files.

use super::Code;

pub const CODES: &[Code] = &[
    Code {
        code: "E0501",
        name: "fll-unsupported",
        summary: "an FLL construct bbfm does not import",
        doc: "The file uses a fuzzylite feature bbfm cannot represent; the message names it.\n\nExample: `term: cool Sinusoid 25.0` (a term class fuzzylite does not have; the help suggests the nearest one).",
    },
    Code {
        code: "E0502",
        name: "fll-syntax",
        summary: "FLL text that does not parse",
        doc: "A line of the FLL file does not follow fuzzylite's format; the message says what was expected.\n\nExample: `enabled true` without the colon.",
    },
    Code {
        code: "E0503",
        name: "fll-unknown-name",
        summary: "an FLL name fuzzylite does not know",
        doc: "A norm, defuzzifier, term class or activation that fuzzylite lacks; the help suggests the nearest.\n\nExample: `rule: if temperature is boiling then ...` where `temperature` has no term `boiling`.",
    },
    Code {
        code: "E0504",
        name: "fll-duplicate",
        summary: "an FLL variable or rule block declared twice",
        doc: "Two variables (inputs and outputs share one namespace) or two rule blocks of one name: a rule could not say which it means. Rename or remove one. (A term name a variable repeats is fuzzylite's: it means the last term.)\n\nExample: two `InputVariable: x` sections.",
    },
    Code {
        code: "E0511",
        name: "fis-unsupported",
        summary: "a FIS construct bbfm does not import",
        doc: "A custom MATLAB function or a method bbfm lacks; the message names it.\n\nExample: `'out1':'linear',[1 2]` in a Mamdani FIS.",
    },
    Code {
        code: "E0512",
        name: "fis-syntax",
        summary: "FIS text that does not parse",
        doc: "A line of the FIS file is not `key=value` in its section, or a value is malformed.\n\nExample: a `[Input1]` line `Range=[0 1` without the closing bracket.",
    },
    Code {
        code: "E0513",
        name: "fis-count",
        summary: "a FIS count that disagrees with what follows",
        doc: "A membership function's parameter vector, `NumInputs` or a rule's width does not match.\n\nExample: `NumMFs=3` with two `MF` lines.",
    },
    Code {
        code: "E0514",
        name: "fis-index",
        summary: "a FIS rule index out of range",
        doc: "A rule names an input or output term by a number beyond the variable's terms.\n\nExample: a rule `3 1, 1 (1) : 1` for an input of two terms.",
    },
    Code {
        code: "E0515",
        name: "fis-missing",
        summary: "a FIS key or section that is missing",
        doc: "A required key (`Range`, `NumMFs`, ...) or section is absent.\n\nExample: an `[Output1]` section without `Range`.",
    },
    Code {
        code: "E0516",
        name: "fis-duplicate",
        summary: "a FIS key given twice",
        doc: "A key appears twice in one section; keep one.\n\nExample: `Name='x'` twice in `[Input1]`.",
    },
    Code {
        code: "E0517",
        name: "fis-differs-from-matlab",
        summary: "a FIS method bbfm evaluates differently from MATLAB",
        doc: "bbfm reads the file, but a method (e.g. MATLAB's bisector) can give a different value; the message says how (a warning).\n\nExample: `DefuzzMethod='bisector'`.",
    },
    Code {
        code: "E0518",
        name: "fis-irregular",
        summary: "a FIS irregularity bbfm reads as MATLAB or fuzzylite does",
        doc: "The file is irregular in a way its tool accepts, and bbfm reads it the same way (a warning): a parameter vector padded with zeros to the longest one (MATLAB's readfis takes the first n values; the warning appears only where a dropped value is not zero), a `NumRules` that disagrees with the rules listed (MATLAB reads every rule line), or a membership function name given twice (the rules name MFs by number, so each means the one it numbers). Fix the file to silence it.\n\nExample: `MF1='low':'trimf',[0 1 2 5]`: MATLAB reads `[0 1 2]`, and the 5 is dropped.",
    },
    Code {
        code: "E0519",
        name: "formula-syntax",
        summary: "a fuzzylite `Function` formula its parser rejects",
        doc: "FLL, FIS and FCL carry fuzzylite's formulas as text, read as fuzzylite reads them: operators are spaced apart first, so a number with an exponent's minus (`1e-3`) or a minus before a number (`(-3)`) is no number; write `0.001` and `~3`. Brackets must match and each operator have its operands.\n\nExample: `term: f Function sin(x`.",
    },
    Code {
        code: "E0531",
        name: "fcl-unsupported",
        summary: "an FCL construct bbfm does not import",
        doc: "The message names the construct (e.g. jFuzzyLogic's COGF).\n\nExample: `METHOD : COGF;` (jFuzzyLogic's centre of gravity for singletons).",
    },
    Code {
        code: "E0532",
        name: "fcl-syntax",
        summary: "FCL text that does not parse",
        doc: "The message says what IEC 61131-7's grammar expected at the caret.\n\nExample: `VAR_INPUT x : REAL` without the closing `;`.",
    },
    Code {
        code: "E0533",
        name: "fcl-unknown-name",
        summary: "an FCL name that is no norm, defuzzifier or term",
        doc: "A method, ACCU, AND/OR/ACT name or a term name the file does not declare.\n\nExample: `ACCU : MAXX;`, or a rule naming a term the variable lacks.",
    },
    Code {
        code: "E0534",
        name: "fcl-duplicate",
        summary: "an FCL name declared twice",
        doc: "A variable, rule block or rule label (within its block) declared twice; keep one. (A term name a variable repeats is kept: a rule means the last term of the name, as pyfuzzylite and jFuzzyLogic read it.)\n\nExample: two `RULE 1 :` in one rule block.",
    },
    Code {
        code: "E0535",
        name: "fcl-conflicting-settings",
        summary: "two FCL settings of one output that disagree",
        doc: "Two rule blocks give one output different ACCU (or similar) settings; bbfm needs one.\n\nExample: `ACCU : MAX;` in one block and `ACCU : SUM;` in another for the same output.",
    },
    Code {
        code: "E0536",
        name: "fcl-mixed-and-or",
        summary: "an FCL rule mixing AND and OR without brackets",
        doc: "fuzzylite and jFuzzyLogic read such a rule differently; add brackets to say which is meant (a warning).\n\nExample: `IF a IS x AND b IS y OR c IS z THEN ...`: write `(a IS x AND b IS y) OR c IS z`.",
    },
];
