//! `bbfm lsp` end to end: the server runs as a process and is spoken to in
//! JSON-RPC over its stdin and stdout, as an editor does.

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

struct Client {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
    next_id: i64,
}

impl Client {
    fn start() -> Client {
        let mut child = Command::new(env!("CARGO_BIN_EXE_bbfm"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("bbfm lsp starts");
        let input = child.stdin.take().expect("stdin");
        let output = BufReader::new(child.stdout.take().expect("stdout"));
        Client {
            child,
            input,
            output,
            next_id: 1,
        }
    }

    fn send_raw(&mut self, body: &str) {
        write!(self.input, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write");
        self.input.flush().expect("flush");
    }

    fn notify(&mut self, method: &str, params: Value) {
        self.send_raw(&json!({"jsonrpc": "2.0", "method": method, "params": params}).to_string());
    }

    fn read(&mut self) -> Value {
        let mut length = 0;
        loop {
            let mut header = String::new();
            self.output.read_line(&mut header).expect("header");
            let header = header.trim_end();
            if header.is_empty() {
                break;
            }
            if let Some(value) = header.strip_prefix("Content-Length: ") {
                length = value.parse().expect("length");
            }
        }
        let mut body = vec![0; length];
        self.output.read_exact(&mut body).expect("body");
        serde_json::from_slice(&body).expect("json")
    }

    /// Sends a request and returns its response (notifications before it are skipped).
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        self.send_raw(
            &json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params}).to_string(),
        );
        loop {
            let message = self.read();
            if message.get("id") == Some(&json!(id)) {
                return message;
            }
        }
    }

    /// The next diagnostics published.
    fn diagnostics(&mut self) -> Value {
        loop {
            let message = self.read();
            if message["method"] == "textDocument/publishDiagnostics" {
                return message["params"].clone();
            }
        }
    }
}

const URI: &str = "file:///tmp/robot.bbfm";

const BROKEN: &str = "terms distance {\n  NEAR = sigmoid(-8, 0.6)\n  FAR  = sigmoid(8, 1.4)\n}\ninput d in [0, 4] uses distance\noutput u in [0, 1] step 0.1 {\n  S = gaussian(0, 0.2)\n  L = gaussian(1, 0.2)\n}\nbehaviour go {\n  table (d) => (u) {\n    1: NEAR => S\n    2: FAT  => L\n  }\n}\nfusion lexicographic {\n  priority go\n  tiebreak u largest\n}\n";

/// The markdown a hover at `position` answers.
fn hover_text(client: &mut Client, position: Value) -> String {
    let hover = client.request("textDocument/hover", position);
    hover["result"]["contents"]["value"]
        .as_str()
        .expect("markdown")
        .to_string()
}

/// The labels a completion at `position` offers, in order.
fn completion_labels(client: &mut Client, position: Value) -> Vec<String> {
    let completion = client.request("textDocument/completion", position);
    completion["result"]
        .as_array()
        .expect("list")
        .iter()
        .filter_map(|i| i["label"].as_str().map(str::to_string))
        .collect()
}

fn at(line: u32, character: u32) -> Value {
    json!({"textDocument": {"uri": URI}, "position": {"line": line, "character": character}})
}

#[test]
fn an_editor_session_gets_diagnostics_hover_definition_completion_fixes_and_formatting() {
    let mut client = Client::start();
    let init = client.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    let caps = &init["result"]["capabilities"];
    assert_eq!(caps["hoverProvider"], true);
    assert_eq!(caps["documentFormattingProvider"], true);
    client.notify("initialized", json!({}));

    // A broken file: the unknown term is underlined where it is.
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": URI, "languageId": "bbfm", "version": 1, "text": BROKEN}}),
    );
    let published = client.diagnostics();
    let errors: Vec<&Value> = published["diagnostics"]
        .as_array()
        .expect("list")
        .iter()
        .filter(|d| d["severity"] == 1)
        .collect();
    assert_eq!(errors.len(), 1, "{published:#}");
    assert_eq!(errors[0]["code"], "E0102");
    assert_eq!(
        errors[0]["range"]["start"],
        json!({"line": 12, "character": 7})
    );
    assert_eq!(
        errors[0]["range"]["end"],
        json!({"line": 12, "character": 10})
    );

    // The did-you-mean is a quick fix.
    let actions = client.request(
        "textDocument/codeAction",
        json!({"textDocument": {"uri": URI}, "range": errors[0]["range"], "context": {"diagnostics": []}}),
    );
    let action = &actions["result"][0];
    assert_eq!(action["title"], "replace with `FAR`", "{actions:#}");
    assert_eq!(
        action["edit"]["documentChanges"][0]["edits"][0]["newText"],
        "FAR"
    );

    // Fixed: the diagnostics are cleared (no errors; lint warnings may stay).
    let fixed = BROKEN.replace("FAT", "FAR");
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": URI, "version": 2}, "contentChanges": [{"text": fixed}]}),
    );
    let published = client.diagnostics();
    assert!(
        published["diagnostics"]
            .as_array()
            .expect("list")
            .iter()
            .all(|d| d["severity"] != 1),
        "{published:#}"
    );

    // Hover over the cell `NEAR` (line 11): the term's shape and where it crosses FAR.
    let text = hover_text(&mut client, at(11, 7));
    assert!(
        text.contains("sigmoid(slope -8, inflection 0.6)") && text.contains("crosses `FAR` at 1.0"),
        "{text}"
    );

    // Hover over a row's label: the rule in words.
    let text = hover_text(&mut client, at(11, 4));
    assert!(
        text.contains("rule `1` of `go`**: if d is NEAR then u is S"),
        "{text}"
    );

    // Definition of the cell `NEAR`: the term set's line 1.
    let definition = client.request("textDocument/definition", at(11, 7));
    assert_eq!(
        definition["result"]["range"]["start"],
        json!({"line": 1, "character": 2})
    );

    // References of `distance`: its definition and its use.
    let references = client.request(
        "textDocument/references",
        json!({"textDocument": {"uri": URI}, "position": {"line": 0, "character": 8}, "context": {"includeDeclaration": true}}),
    );
    assert_eq!(
        references["result"].as_array().expect("list").len(),
        2,
        "{references:#}"
    );

    // Completion in a table cell: the column variable's terms.
    assert_eq!(completion_labels(&mut client, at(12, 7)), ["NEAR", "FAR"]);
    assert_eq!(completion_labels(&mut client, at(12, 15)), ["S", "L"]);

    // Formatting: one edit with `bbfm fmt`'s text.
    let messy = fixed.replace("  NEAR = sigmoid(-8, 0.6)", "NEAR=sigmoid(-8,0.6)");
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": URI, "version": 3}, "contentChanges": [{"text": messy}]}),
    );
    let formatting = client.request(
        "textDocument/formatting",
        json!({"textDocument": {"uri": URI}, "options": {"tabSize": 2, "insertSpaces": true}}),
    );
    assert_eq!(formatting["result"][0]["newText"], json!(fixed));

    let shutdown = client.request("shutdown", Value::Null);
    assert_eq!(shutdown["result"], Value::Null);
    client.notify("exit", Value::Null);
    let status = client.child.wait().expect("exits");
    assert!(status.success());
}

#[test]
fn malformed_messages_and_unknown_methods_get_errors_and_the_server_goes_on() {
    let mut client = Client::start();
    client.send_raw("{not json");
    assert_eq!(client.read()["error"]["code"], -32700);
    client.send_raw("[1, 2]");
    assert_eq!(client.read()["error"]["code"], -32700);
    let unknown = client.request("textDocument/unknownThing", json!({}));
    assert_eq!(unknown["error"]["code"], -32601);
    let bad = client.request("textDocument/hover", json!({"nonsense": true}));
    assert_eq!(bad["error"]["code"], -32602);
    // A file of garbage and an FLL engine: diagnostics, no crash.
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": "file:///tmp/x.bbfm", "languageId": "bbfm", "version": 1, "text": "}}}{{ é ( input"}}),
    );
    assert!(
        !client.diagnostics()["diagnostics"]
            .as_array()
            .expect("list")
            .is_empty()
    );
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": "file:///tmp/e.fll", "languageId": "fll", "version": 1, "text": "Engine: e\nInputVariable: x\n  range: nan 1\n"}}),
    );
    assert!(
        !client.diagnostics()["diagnostics"]
            .as_array()
            .expect("list")
            .is_empty()
    );
    let hover = client.request("textDocument/hover", json!({"textDocument": {"uri": "file:///tmp/x.bbfm"}, "position": {"line": 99, "character": 99}}));
    assert!(hover.get("result").is_some(), "{hover:#}");
    let init = client.request("initialize", json!({"capabilities": {}}));
    assert!(init["result"]["capabilities"].is_object());
    let shutdown = client.request("shutdown", Value::Null);
    assert!(shutdown.get("result").is_some());
    client.notify("exit", Value::Null);
    assert!(client.child.wait().expect("exits").success());
}
