//! FCL text into tokens and statements. Comments (`(* *)`, `/* */`, `//`,
//! and fuzzylite's `#`) are dropped; a statement ends at `;`, or at the end
//! of a line when the next line starts another statement (fuzzylite writes
//! rules without `;`), so a jFuzzyLogic rule may still run over several lines.

use crate::source::Span;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A name or keyword: letters, digits and `_`, not starting with a digit.
    Word,
    /// A number as written (sign included), or `nan`/`inf` where a number goes.
    Number,
    /// `:=`, `:`, `;`, `(`, `)`, `,`, `..`, `|`.
    Symbol,
    /// Anything else: a character FCL has no use for.
    Other,
}

#[derive(Debug, Clone, Copy)]
pub struct Token<'a> {
    pub text: &'a str,
    pub kind: Kind,
    pub span: Span,
}

impl Token<'_> {
    /// Whether this is the keyword `word` (FCL keywords ignore case).
    pub fn is(&self, word: &str) -> bool {
        self.kind == Kind::Word && self.text.eq_ignore_ascii_case(word)
    }

    pub fn is_symbol(&self, symbol: &str) -> bool {
        self.kind == Kind::Symbol && self.text == symbol
    }

    /// The token as a diagnostic's "found" text.
    pub fn found(&self) -> String {
        format!("`{}`", self.text)
    }
}

/// A comment that never ends: where it starts.
#[derive(Debug, PartialEq)]
pub struct UnclosedComment(pub Span);

/// One statement: its tokens, without the closing `;`.
pub struct Statement<'a> {
    pub tokens: Vec<Token<'a>>,
}

impl<'a> Statement<'a> {
    pub fn span(&self) -> Span {
        match (self.tokens.first(), self.tokens.last()) {
            (Some(first), Some(last)) => Span::new(first.span.start, last.span.end),
            _ => Span::default(),
        }
    }

    pub fn head(&self) -> Token<'a> {
        self.tokens[0]
    }
}

/// Besides the block keywords (`HEADERS`), the words that start a statement
/// wherever they stand first on a line.
const SETTING_KEYWORDS: &[&str] = &[
    "TERM", "RANGE", "METHOD", "DEFAULT", "LOCK", "ENABLED", "ACCU", "ACT", "RULE",
];

/// Whether `token` is a keyword that starts a statement.
fn is_statement_keyword(token: &Token) -> bool {
    one_of(token, HEADERS) || one_of(token, SETTING_KEYWORDS)
}

/// The block keywords, which take at most one name and end their statement.
const HEADERS: &[&str] = &[
    "FUNCTION_BLOCK",
    "END_FUNCTION_BLOCK",
    "VAR_INPUT",
    "VAR_OUTPUT",
    "END_VAR",
    "FUZZIFY",
    "END_FUZZIFY",
    "DEFUZZIFY",
    "END_DEFUZZIFY",
    "RULEBLOCK",
    "END_RULEBLOCK",
];

/// The block keywords that are followed by a name.
const NAMED_HEADERS: &[&str] = &["FUNCTION_BLOCK", "FUZZIFY", "DEFUZZIFY", "RULEBLOCK"];

fn one_of(token: &Token, words: &[&str]) -> bool {
    words.iter().any(|w| token.is(w))
}

/// The tokens of `text`, each followed by whether a line break came after it.
pub fn tokenize(text: &str) -> (Vec<(Token<'_>, bool)>, Vec<UnclosedComment>) {
    let bytes = text.as_bytes();
    let mut tokens: Vec<(Token, bool)> = Vec::new();
    let mut unclosed = Vec::new();
    let mut at = 0;
    let mark_break = |tokens: &mut Vec<(Token, bool)>| {
        if let Some(last) = tokens.last_mut() {
            last.1 = true;
        }
    };
    while at < bytes.len() {
        let rest = &text[at..];
        let c = rest.chars().next().expect("not at the end");
        if c == '\n' {
            mark_break(&mut tokens);
            at += 1;
            continue;
        }
        if c.is_whitespace() {
            at += c.len_utf8();
            continue;
        }
        let block_comment = [("(*", "*)"), ("/*", "*/")]
            .into_iter()
            .find(|(open, _)| rest.starts_with(open));
        if let Some((open, close)) = block_comment {
            match rest[open.len()..].find(close) {
                Some(end) => {
                    if rest[..open.len() + end].contains('\n') {
                        mark_break(&mut tokens);
                    }
                    at += open.len() + end + close.len();
                }
                None => {
                    unclosed.push(UnclosedComment(Span::new(at, at + open.len())));
                    at = text.len();
                }
            }
            continue;
        }
        if rest.starts_with("//") || c == '#' {
            at += rest.find('\n').unwrap_or(rest.len());
            continue;
        }
        let (len, kind) = if let Some(len) = number_len(rest) {
            (len, Kind::Number)
        } else if c.is_ascii_alphabetic() || c == '_' {
            let len = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            (len, Kind::Word)
        } else if rest.starts_with(":=") || rest.starts_with("..") {
            (2, Kind::Symbol)
        } else if ":;(),|".contains(c) {
            (1, Kind::Symbol)
        } else {
            (c.len_utf8(), Kind::Other)
        };
        tokens.push((
            Token {
                text: &rest[..len],
                kind,
                span: Span::new(at, at + len),
            },
            false,
        ));
        at += len;
    }
    (tokens, unclosed)
}

/// The length of a number at the start of `text`: `[+-]digits[.digits][e[+-]digits]`
/// (a `..` after the digits is a range, not a fraction).
fn number_len(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut at = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
    let digits = |at: &mut usize| {
        let start = *at;
        while bytes.get(*at).is_some_and(u8::is_ascii_digit) {
            *at += 1;
        }
        *at > start
    };
    let whole = digits(&mut at);
    let mut fraction = false;
    if bytes.get(at) == Some(&b'.') && bytes.get(at + 1) != Some(&b'.') {
        let mut after = at + 1;
        if digits(&mut after) || whole {
            fraction = after > at + 1;
            at = after;
        }
    }
    if !whole && !fraction {
        // `nan`, `inf` and `-inf`, as fuzzylite writes them.
        let word = &text[at..];
        let len = word
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(word.len());
        let word = word[..len].to_ascii_lowercase();
        let special = word == "inf" || (word == "nan" && at == 0);
        return special.then_some(at + len);
    }
    if matches!(bytes.get(at), Some(b'e' | b'E')) {
        let mut after = at + 1;
        if matches!(bytes.get(after), Some(b'+' | b'-')) {
            after += 1;
        }
        if digits(&mut after) {
            at = after;
        }
    }
    // `1abc` is not a number followed by a word.
    let next = text[at..].chars().next();
    if next.is_some_and(|c| c.is_ascii_alphabetic() || c == '_') {
        return None;
    }
    Some(at)
}

/// Splits the tokens into statements.
pub fn statements<'a>(tokens: &[(Token<'a>, bool)]) -> Vec<Statement<'a>> {
    let mut statements = Vec::new();
    let mut current: Vec<Token<'a>> = Vec::new();
    let mut line_break_before = true;
    let mut i = 0;
    while i < tokens.len() {
        let (token, line_break_after) = tokens[i];
        let next = tokens.get(i + 1).map(|t| t.0);
        let starts = line_break_before && starts_statement(token, next);
        if starts && !current.is_empty() {
            statements.push(Statement {
                tokens: std::mem::take(&mut current),
            });
        }
        line_break_before = line_break_after;
        i += 1;
        if token.is_symbol(";") {
            if !current.is_empty() {
                statements.push(Statement {
                    tokens: std::mem::take(&mut current),
                });
            }
            continue;
        }
        let header = current.is_empty() && one_of(&token, HEADERS);
        current.push(token);
        if header {
            // A block keyword takes its name (if it has one on the same line) and ends.
            if one_of(&token, NAMED_HEADERS)
                && !line_break_after
                && let Some(&(name, name_break)) = tokens.get(i)
                && name.kind == Kind::Word
                && !is_statement_keyword(&name)
            {
                current.push(name);
                line_break_before = name_break;
                i += 1;
            }
            statements.push(Statement {
                tokens: std::mem::take(&mut current),
            });
            // A `;` after the header belongs to it.
            if tokens.get(i).is_some_and(|t| t.0.is_symbol(";")) {
                line_break_before = tokens[i].1;
                i += 1;
            }
        }
    }
    if !current.is_empty() {
        statements.push(Statement { tokens: current });
    }
    statements
}

/// Whether `token`, first on its line, starts a statement: a statement
/// keyword, `AND :`/`OR :`, or a declaration `name :`.
fn starts_statement(token: Token, next: Option<Token>) -> bool {
    let colon = next.is_some_and(|n| n.is_symbol(":"));
    is_statement_keyword(&token) || (token.kind == Kind::Word && colon)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(text: &str) -> Vec<Vec<String>> {
        let (tokens, _) = tokenize(text);
        statements(&tokens)
            .iter()
            .map(|s| s.tokens.iter().map(|t| t.text.to_string()).collect())
            .collect()
    }

    #[test]
    fn numbers_ranges_and_comments() {
        assert_eq!(
            texts("RANGE := (0 .. 1.5); (* c *) // d\nTERM a := (-1, 0) (2e1, 1.);"),
            vec![
                vec!["RANGE", ":=", "(", "0", "..", "1.5", ")"],
                vec![
                    "TERM", "a", ":=", "(", "-1", ",", "0", ")", "(", "2e1", ",", "1.", ")"
                ],
            ]
        );
        assert_eq!(texts("RANGE := (0..1);")[0][3..6], ["0", "..", "1"]);
        assert_eq!(texts("DEFAULT := nan")[0][2], "nan");
        assert_eq!(texts("DEFAULT := -inf")[0][2], "-inf");
    }

    #[test]
    fn statements_end_at_semicolons_or_at_a_new_statement_on_the_next_line() {
        let text = "RULEBLOCK\n  AND : MIN;\n  RULE 1 : if a is b\n    and c is d then e is f\n  RULE 2 : IF a IS b THEN e IS f;\nEND_RULEBLOCK";
        let got = texts(text);
        assert_eq!(got[0], vec!["RULEBLOCK"]);
        assert_eq!(got[1], vec!["AND", ":", "MIN"]);
        assert_eq!(got[2].len(), 15);
        assert_eq!(got[3][0], "RULE");
        assert_eq!(got[4], vec!["END_RULEBLOCK"]);
        let one_line = texts("FUZZIFY x TERM a := 1; END_FUZZIFY");
        assert_eq!(
            one_line,
            vec![
                vec!["FUZZIFY", "x"],
                vec!["TERM", "a", ":=", "1"],
                vec!["END_FUZZIFY"]
            ]
        );
    }

    #[test]
    fn an_unclosed_comment_is_reported() {
        let (_, unclosed) = tokenize("TERM a := 1; (* open");
        assert_eq!(unclosed, vec![UnclosedComment(Span::new(13, 15))]);
    }
}
