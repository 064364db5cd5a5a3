//! The one place the CLI prints an error that is not a diagnostic of a file
//! (those are rendered by `render`): `error: MESSAGE`, where a message that
//! has a help line carries it as `\n  = help: HELP`, as rendered diagnostics
//! write theirs. Reached through `fail!`.

use std::fmt::Display;
use std::io::Write as _;

/// Prints `error: {message}` to stderr; never panics (a closed stderr is ignored).
pub fn report(message: impl Display) {
    let _ = writeln!(std::io::stderr().lock(), "error: {message}");
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_cli_words_errors_in_one_place() {
        // Every `error:` the CLI prints goes through `fail!`: no command
        // writes the prefix by hand.
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/cli");
        let mut stack = vec![std::path::PathBuf::from(dir)];
        while let Some(path) = stack.pop() {
            if path.is_dir() {
                for entry in std::fs::read_dir(&path).expect("readable") {
                    stack.push(entry.expect("entry").path());
                }
            } else if path.extension().is_some_and(|e| e == "rs") && !path.ends_with("errors.rs") {
                let text = std::fs::read_to_string(&path).expect("readable");
                assert!(
                    !text.contains("\"error: "),
                    "{} writes `error: ` by hand; use fail!",
                    path.display()
                );
            }
        }
    }
}
