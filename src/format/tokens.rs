//! One physical line as tokens: words, punctuation and a trailing comment.
//! The rule language's tokens are few enough that a line can be split
//! without the grammar: a word is a run of characters that are neither
//! white space nor punctuation (`gaussian`, `-pi/2`, `1e-9`, `30deg`,
//! `conflicting-rules`), so numbers stay exactly as written.

/// A token of a line's code part.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Token<'a> {
    Word(&'a str),
    Punct(&'a str),
}

impl<'a> Token<'a> {
    pub fn text(self) -> &'a str {
        match self {
            Token::Word(s) | Token::Punct(s) => s,
        }
    }

    pub fn is(self, punct: &str) -> bool {
        self == Token::Punct(punct)
    }

    pub fn is_word(self, word: &str) -> bool {
        self == Token::Word(word)
    }
}

/// A line split into code tokens (with whether white space preceded each)
/// and its comment (from `#`, without trailing white space).
#[derive(Debug, Clone, Default)]
pub struct Line<'a> {
    pub tokens: Vec<Token<'a>>,
    /// `spaced[i]`: the source had white space before `tokens[i]`.
    pub spaced: Vec<bool>,
    pub comment: Option<&'a str>,
}

impl Line<'_> {
    pub fn is_blank(&self) -> bool {
        self.tokens.is_empty() && self.comment.is_none()
    }
}

/// Two-character operators first, so `=>` is not read as `=` then `>`.
const OPERATORS: [&str; 5] = ["=>", ">=", "<=", "==", "!="];
const SINGLE: &str = "(){}[],:@=<>";

/// Splits one line (without its line end).
pub fn split(line: &str) -> Line<'_> {
    let mut out = Line::default();
    let bytes = line.as_bytes();
    let mut i = 0;
    let mut spaced = false;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b' ' || c == b'\t' || c == b'\r' {
            spaced = true;
            i += 1;
            continue;
        }
        if c == b'#' {
            out.comment = Some(line[i..].trim_end());
            break;
        }
        let len = if let Some(op) = OPERATORS.iter().find(|op| line[i..].starts_with(**op)) {
            op.len()
        } else if SINGLE.as_bytes().contains(&c) {
            1
        } else {
            0
        };
        let token = if len > 0 {
            Token::Punct(&line[i..i + len])
        } else {
            let start = i;
            while i < bytes.len() && !ends_word(bytes[i]) {
                i += 1;
            }
            // A word is at least one character: `ends_word` was false at `start`.
            out.tokens.push(Token::Word(&line[start..i]));
            out.spaced.push(spaced);
            spaced = false;
            continue;
        };
        out.tokens.push(token);
        out.spaced.push(spaced);
        spaced = false;
        i += len;
    }
    out
}

fn ends_word(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\r' | b'#') || SINGLE.as_bytes().contains(&c)
}

/// Operators written with one space on each side.
fn is_binary(token: Token) -> bool {
    matches!(
        token,
        Token::Punct("=" | "=>" | ">" | "<" | ">=" | "<=" | "==" | "!=")
    )
}

/// Whether one space goes between two neighbouring tokens; `spaced` is
/// whether the source had one (kept only where the layout has no rule).
pub fn space_between(left: Token, right: Token, spaced: bool) -> bool {
    if left.is("(") || left.is("[") || left.is("@") {
        return false;
    }
    if right.is(")") || right.is("]") || right.is(",") || right.is(":") {
        return false;
    }
    if is_binary(left) || is_binary(right) || left.is(",") || left.is(":") {
        return true;
    }
    if left.is("{") || right.is("{") || left.is("}") || right.is("}") {
        return true;
    }
    if right.is("(") || right.is("[") {
        // `gaussian(0, 1)` and `allow(x)` stay tight, `not (a is B)` spaced.
        return spaced;
    }
    true
}

/// A line's code with canonical spacing.
pub fn render(tokens: &[Token], spaced: &[bool]) -> String {
    let mut out = String::new();
    for (k, token) in tokens.iter().enumerate() {
        if k > 0 && space_between(tokens[k - 1], *token, spaced[k]) {
            out.push(' ');
        }
        out.push_str(token.text());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spaced(text: &str) -> String {
        let line = split(text);
        render(&line.tokens, &line.spaced)
    }

    #[test]
    fn numbers_keep_their_spelling_and_punctuation_gets_one_layout() {
        assert_eq!(
            spaced("  N=gaussian( -pi/2 ,1e-9 )   # c "),
            "N = gaussian(-pi/2, 1e-9)"
        );
        assert_eq!(split("x # c ").comment, Some("# c"));
        assert_eq!(spaced("priority a>b >  c"), "priority a > b > c");
        assert_eq!(
            spaced("rule r1:if a is N then u is S"),
            "rule r1: if a is N then u is S"
        );
        assert_eq!(spaced("if not (a is N)"), "if not (a is N)");
        assert_eq!(
            spaced("@allow(conflicting-rules)"),
            "@allow(conflicting-rules)"
        );
        assert_eq!(spaced("terms d {N = s(1, 2)}"), "terms d { N = s(1, 2) }");
        assert_eq!(spaced("2 * near_at"), "2 * near_at");
    }

    #[test]
    fn two_character_operators_are_one_token() {
        let line = split("a=>b>=c");
        assert_eq!(
            line.tokens,
            [
                Token::Word("a"),
                Token::Punct("=>"),
                Token::Word("b"),
                Token::Punct(">="),
                Token::Word("c")
            ]
        );
    }
}
