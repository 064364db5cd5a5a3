//! JSON-RPC over stdio with LSP's `Content-Length` framing. Written here
//! rather than taken from `lsp-server` because a malformed message must not
//! end the server: its reader thread stops at the first bad body, while this
//! one answers it with a parse error (JSON-RPC's -32700) and reads on.

use serde_json::Value;
use std::io::{BufRead, Write};

/// What one read gives.
pub enum Incoming {
    Message(Value),
    /// A body that is not JSON: answered with a parse error.
    Malformed(String),
    /// The client closed stdin.
    End,
}

/// Frames bigger than this are refused (and skipped), not buffered.
const MAX_BODY: usize = 64 << 20;

/// Reads one framed message.
pub fn read(input: &mut impl BufRead) -> Incoming {
    let mut length: Option<usize> = None;
    loop {
        let mut header = String::new();
        match input.read_line(&mut header) {
            Ok(0) | Err(_) => return Incoming::End,
            Ok(_) => {}
        }
        let header = header.trim_end();
        if header.is_empty() {
            if length.is_some() {
                break;
            }
            continue; // stray blank lines between messages
        }
        if let Some((name, value)) = header.split_once(':')
            && name.trim().eq_ignore_ascii_case("content-length")
        {
            length = value.trim().parse().ok();
            if length.is_none() {
                return Incoming::Malformed(format!("bad Content-Length `{}`", value.trim()));
            }
        }
    }
    let length = length.unwrap_or(0);
    if length > MAX_BODY {
        let mut skip = std::io::Read::take(&mut *input, length as u64);
        let _ = std::io::copy(&mut skip, &mut std::io::sink());
        return Incoming::Malformed(format!("a message of {length} bytes (at most {MAX_BODY})"));
    }
    let mut body = vec![0; length];
    if input.read_exact(&mut body).is_err() {
        return Incoming::End;
    }
    match serde_json::from_slice::<Value>(&body) {
        Ok(value) if value.is_object() => Incoming::Message(value),
        Ok(_) => Incoming::Malformed("a message that is not a JSON object".into()),
        Err(error) => Incoming::Malformed(format!("not JSON: {error}")),
    }
}

/// Writes one framed message (errors ignored: a closed client ends the
/// server at the next read).
pub fn write(output: &mut impl Write, message: &Value) {
    let body = message.to_string();
    let _ = write!(output, "Content-Length: {}\r\n\r\n{body}", body.len());
    let _ = output.flush();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_framed_and_garbage_is_reported_not_fatal() {
        let stream = "Content-Length: 2\r\n\r\n{}Content-Length: 3\r\n\r\n{x}\r\nContent-Length: 7\r\n\r\n[1,2,3]Content-Length: zz\r\n\r\n";
        let mut input = std::io::Cursor::new(stream.as_bytes());
        assert!(matches!(read(&mut input), Incoming::Message(_)));
        assert!(matches!(read(&mut input), Incoming::Malformed(m) if m.starts_with("not JSON")));
        assert!(
            matches!(read(&mut input), Incoming::Malformed(m) if m.contains("not a JSON object"))
        );
        assert!(matches!(read(&mut input), Incoming::Malformed(m) if m.contains("Content-Length")));
        assert!(matches!(read(&mut input), Incoming::End));
        let mut out = Vec::new();
        write(&mut out, &serde_json::json!({"a": 1}));
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "Content-Length: 7\r\n\r\n{\"a\":1}"
        );
    }
}
