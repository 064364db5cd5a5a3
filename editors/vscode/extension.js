// Starts `bbfm lsp` for .bbfm, .fll, .fis and .fcl files. Plain JavaScript,
// no build step: `npm install` here, then copy or symlink this folder into
// ~/.vscode/extensions/ (or `npx @vscode/vsce package` for a .vsix).
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("bbfm").get("path") || "bbfm";
  const server = { command, args: ["lsp"] };
  client = new LanguageClient(
    "bbfm",
    "bbfm",
    { run: server, debug: server },
    {
      documentSelector: ["bbfm", "fll", "fis", "fcl"].map((language) => ({ scheme: "file", language })),
    }
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
