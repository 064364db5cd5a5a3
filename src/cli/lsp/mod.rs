//! `bbfm lsp`: a language server over stdio on the same front end as the
//! command line: diagnostics (check and lint) on open and change, hover,
//! go to definition, find references, completion, quick fixes for every
//! did-you-mean, and formatting through `bbfm fmt`. `.fll`, `.fis` and
//! `.fcl` files get their import diagnostics. A malformed message, an
//! unknown method or a broken file gets an error answer; the server goes on.

mod document;
mod features;
mod symbols;
mod transport;

use document::Document;
use lsp_types::{
    CodeActionParams, CompletionParams, DidChangeTextDocumentParams, DidCloseTextDocumentParams,
    DidOpenTextDocumentParams, DocumentFormattingParams, GotoDefinitionParams, HoverParams,
    PublishDiagnosticsParams, ReferenceParams, ServerCapabilities, TextDocumentSyncKind, Uri,
};
use serde_json::{Value, json};
use std::collections::HashMap;
use std::io::Write;

const PARSE_ERROR: i64 = -32700;
const INVALID_PARAMS: i64 = -32602;
const METHOD_NOT_FOUND: i64 = -32601;
const INTERNAL_ERROR: i64 = -32603;

#[derive(Default)]
struct Server {
    documents: HashMap<String, Document>,
    shut_down: bool,
}

/// Runs the server until the client sends `exit` or closes stdin.
pub fn run() -> u8 {
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let mut output = std::io::stdout();
    let mut server = Server::default();
    loop {
        let message = match transport::read(&mut input) {
            transport::Incoming::End => return if server.shut_down { 0 } else { 1 },
            transport::Incoming::Malformed(what) => {
                let error = json!({"code": PARSE_ERROR, "message": format!("bbfm lsp: {what}")});
                transport::write(
                    &mut output,
                    &json!({"jsonrpc": "2.0", "id": null, "error": error}),
                );
                continue;
            }
            transport::Incoming::Message(message) => message,
        };
        let method = message
            .get("method")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string();
        if method == "exit" {
            return if server.shut_down { 0 } else { 1 };
        }
        let id = message.get("id").cloned();
        let params = message.get("params").cloned().unwrap_or(Value::Null);
        let handled = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            server.handle(&method, params, &mut output)
        }));
        let answer = match handled {
            Ok(answer) => answer,
            Err(_) => Err((
                INTERNAL_ERROR,
                format!("bbfm lsp failed on `{method}` (please report this)"),
            )),
        };
        // A message without a method is a response from the client: nothing to answer.
        if let Some(id) = id.filter(|_| !method.is_empty()) {
            let reply = match answer {
                Ok(result) => json!({"jsonrpc": "2.0", "id": id, "result": result}),
                Err((code, message)) => {
                    json!({"jsonrpc": "2.0", "id": id, "error": {"code": code, "message": message}})
                }
            };
            transport::write(&mut output, &reply);
        }
    }
}

fn parse<T: serde::de::DeserializeOwned>(params: Value) -> Result<T, (i64, String)> {
    serde_json::from_value(params).map_err(|e| (INVALID_PARAMS, format!("invalid params: {e}")))
}

fn to_value(value: impl serde::Serialize) -> Result<Value, (i64, String)> {
    serde_json::to_value(value).map_err(|e| (INTERNAL_ERROR, e.to_string()))
}

fn file_name(uri: &Uri) -> String {
    let path = uri.path().as_str();
    path.rsplit('/')
        .next()
        .filter(|s| !s.is_empty())
        .unwrap_or("untitled.bbfm")
        .to_string()
}

impl Server {
    fn handle(
        &mut self,
        method: &str,
        params: Value,
        out: &mut impl Write,
    ) -> Result<Value, (i64, String)> {
        match method {
            "initialize" => Ok(json!({
                "capabilities": capabilities(),
                "serverInfo": {"name": "bbfm", "version": env!("CARGO_PKG_VERSION")}
            })),
            "shutdown" => {
                self.shut_down = true;
                Ok(Value::Null)
            }
            "textDocument/didOpen" => {
                let p: DidOpenTextDocumentParams = parse(params)?;
                self.update(p.text_document.uri, p.text_document.text, out);
                Ok(Value::Null)
            }
            "textDocument/didChange" => {
                let p: DidChangeTextDocumentParams = parse(params)?;
                if let Some(change) = p.content_changes.into_iter().last() {
                    self.update(p.text_document.uri, change.text, out);
                }
                Ok(Value::Null)
            }
            "textDocument/didClose" => {
                let p: DidCloseTextDocumentParams = parse(params)?;
                self.documents.remove(p.text_document.uri.as_str());
                publish(out, &p.text_document.uri, Vec::new());
                Ok(Value::Null)
            }
            "textDocument/hover" => {
                let p: HoverParams = parse(params)?;
                let at = p.text_document_position_params;
                to_value(
                    self.document(&at.text_document.uri)?
                        .and_then(|d| features::hover(d, at.position)),
                )
            }
            "textDocument/definition" => {
                let p: GotoDefinitionParams = parse(params)?;
                let at = p.text_document_position_params;
                let uri = at.text_document.uri;
                to_value(
                    self.document(&uri)?
                        .and_then(|d| features::definition(d, &uri, at.position)),
                )
            }
            "textDocument/references" => {
                let p: ReferenceParams = parse(params)?;
                let uri = p.text_document_position.text_document.uri;
                let at = p.text_document_position.position;
                to_value(
                    self.document(&uri)?
                        .map(|d| features::references(d, &uri, at, p.context.include_declaration))
                        .unwrap_or_default(),
                )
            }
            "textDocument/completion" => {
                let p: CompletionParams = parse(params)?;
                let at = p.text_document_position;
                to_value(
                    self.document(&at.text_document.uri)?
                        .map(|d| features::completion(d, at.position))
                        .unwrap_or_default(),
                )
            }
            "textDocument/codeAction" => {
                let p: CodeActionParams = parse(params)?;
                let uri = p.text_document.uri;
                to_value(
                    self.document(&uri)?
                        .map(|d| features::code_actions(d, &uri, p.range))
                        .unwrap_or_default(),
                )
            }
            "textDocument/formatting" => {
                let p: DocumentFormattingParams = parse(params)?;
                to_value(
                    self.document(&p.text_document.uri)?
                        .and_then(features::formatting),
                )
            }
            // Notifications the server does not need.
            "initialized"
            | "$/cancelRequest"
            | "$/setTrace"
            | "workspace/didChangeConfiguration" => Ok(Value::Null),
            _ => Err((
                METHOD_NOT_FOUND,
                format!("bbfm lsp does not serve `{method}`"),
            )),
        }
    }

    /// The open document, if the client opened it.
    fn document(&self, uri: &Uri) -> Result<Option<&Document>, (i64, String)> {
        Ok(self.documents.get(uri.as_str()))
    }

    fn update(&mut self, uri: Uri, text: String, out: &mut impl Write) {
        let document = Document::new(&file_name(&uri), text);
        publish(out, &uri, features::diagnostics(&document));
        self.documents.insert(uri.as_str().to_string(), document);
    }
}

fn publish(out: &mut impl Write, uri: &Uri, diagnostics: Vec<lsp_types::Diagnostic>) {
    let params = PublishDiagnosticsParams::new(uri.clone(), diagnostics, None);
    transport::write(
        out,
        &json!({"jsonrpc": "2.0", "method": "textDocument/publishDiagnostics", "params": params}),
    );
}

fn capabilities() -> ServerCapabilities {
    ServerCapabilities {
        text_document_sync: Some(TextDocumentSyncKind::FULL.into()),
        hover_provider: Some(true.into()),
        definition_provider: Some(lsp_types::OneOf::Left(true)),
        references_provider: Some(lsp_types::OneOf::Left(true)),
        completion_provider: Some(lsp_types::CompletionOptions {
            trigger_characters: Some(vec![" ".into(), "(".into()]),
            ..lsp_types::CompletionOptions::default()
        }),
        code_action_provider: Some(true.into()),
        document_formatting_provider: Some(lsp_types::OneOf::Left(true)),
        ..ServerCapabilities::default()
    }
}
