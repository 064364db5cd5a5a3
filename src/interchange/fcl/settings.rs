//! The FCL settings statements: `KEY : VALUE`, `KEY := VALUE`, `RANGE := (a .. b)`,
//! `DEFAULT := v [| NC]`, `LOCK : PREVIOUS | RANGE`, each checked token by
//! token so an error points at the offending word.

// A statement fails at most once, so a large error costs nothing worth boxing.
#![allow(clippy::result_large_err)]

use super::lex::{Kind, Statement, Token};
use crate::diagnostic::{Diagnostic, Problem};
use crate::source::Span;

pub fn syntax(expected: &str, found: &str, span: Span) -> Diagnostic {
    Problem::FclSyntax {
        expected: expected.into(),
        found: found.into(),
    }
    .at(span)
}

/// What follows the statement's `at`-th token: a diagnostic for the end.
fn missing(expected: &str, statement: &Statement) -> Diagnostic {
    let end = statement.span().end;
    syntax(expected, "the end of the statement", Span::new(end, end))
}

/// The token `at` of the statement, or an error expecting `expected` there.
pub fn token<'a>(
    statement: &Statement<'a>,
    at: usize,
    expected: &str,
) -> Result<Token<'a>, Diagnostic> {
    statement
        .tokens
        .get(at)
        .copied()
        .ok_or_else(|| missing(expected, statement))
}

/// Checks that token `at` is `symbol`.
pub fn symbol(statement: &Statement, at: usize, symbol: &str) -> Result<(), Diagnostic> {
    let found = token(statement, at, &format!("`{symbol}`"))?;
    if found.is_symbol(symbol) {
        Ok(())
    } else {
        Err(syntax(&format!("`{symbol}`"), &found.found(), found.span))
    }
}

/// Checks that nothing follows token `at - 1`.
pub fn end(statement: &Statement, at: usize) -> Result<(), Diagnostic> {
    match statement.tokens.get(at) {
        None => Ok(()),
        Some(extra) => Err(syntax("`;`", &extra.found(), extra.span)),
    }
}

/// `KEY : WORD`: the word.
pub fn keyed_word<'a>(statement: &Statement<'a>, expected: &str) -> Result<Token<'a>, Diagnostic> {
    symbol(statement, 1, ":")?;
    let word = token(statement, 2, expected)?;
    if word.kind != Kind::Word {
        return Err(syntax(expected, &word.found(), word.span));
    }
    end(statement, 3)?;
    Ok(word)
}

pub fn number(token: Token) -> Result<f64, Diagnostic> {
    match token.kind {
        Kind::Number => token.text.parse().ok(),
        _ => None,
    }
    .ok_or_else(|| syntax("a number", &token.found(), token.span))
}

/// `RANGE := (min .. max)` (the brackets optional, as fuzzylite reads it).
pub fn range(statement: &Statement) -> Result<(f64, f64), Diagnostic> {
    symbol(statement, 1, ":=")?;
    let bracketed = statement.tokens.get(2).is_some_and(|t| t.is_symbol("("));
    let at = 2 + usize::from(bracketed);
    let finite = |at| {
        let token = token(statement, at, "a number")?;
        crate::interchange::build::finite(number(token)?, token.span, false)
    };
    let min = finite(at)?;
    symbol(statement, at + 1, "..")?;
    let max = finite(at + 2)?;
    if bracketed {
        symbol(statement, at + 3, ")")?;
    }
    end(statement, at + 3 + usize::from(bracketed))?;
    Ok((min, max))
}

/// `DEFAULT := value [| NC]` or `DEFAULT := NC`: the value (NaN for none)
/// and whether the output keeps its previous value when nothing fires.
pub fn default(statement: &Statement) -> Result<(f64, bool), Diagnostic> {
    symbol(statement, 1, ":=")?;
    let first = token(statement, 2, "a number or `NC`")?;
    if first.is("NC") {
        end(statement, 3)?;
        return Ok((f64::NAN, true));
    }
    let value = number(first)?;
    if statement.tokens.len() == 3 {
        return Ok((value, false));
    }
    symbol(statement, 3, "|")?;
    let nc = token(statement, 4, "`NC`")?;
    if !nc.is("NC") {
        return Err(syntax("`NC`", &nc.found(), nc.span));
    }
    end(statement, 5)?;
    Ok((value, true))
}

/// `LOCK : PREVIOUS`, `LOCK : RANGE` or both joined by `|`: (previous, range).
pub fn lock(statement: &Statement) -> Result<(bool, bool), Diagnostic> {
    symbol(statement, 1, ":")?;
    let (mut previous, mut range) = (false, false);
    let mut at = 2;
    loop {
        let flag = token(statement, at, "`PREVIOUS` or `RANGE`")?;
        if flag.is("PREVIOUS") {
            previous = true;
        } else if flag.is("RANGE") {
            range = true;
        } else {
            return Err(syntax("`PREVIOUS` or `RANGE`", &flag.found(), flag.span));
        }
        at += 1;
        if statement.tokens.get(at).is_some_and(|t| t.is_symbol("|")) {
            at += 1;
            continue;
        }
        end(statement, at)?;
        return Ok((previous, range));
    }
}

/// `ENABLED : TRUE | FALSE`.
pub fn enabled(statement: &Statement) -> Result<bool, Diagnostic> {
    let word = keyed_word(statement, "`TRUE` or `FALSE`")?;
    if word.is("TRUE") {
        Ok(true)
    } else if word.is("FALSE") {
        Ok(false)
    } else {
        Err(syntax("`TRUE` or `FALSE`", &word.found(), word.span))
    }
}
