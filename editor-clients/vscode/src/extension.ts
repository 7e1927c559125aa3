// The RCL extension: starts rcl-lsp for .rcl files and adds the RCL commands.
import * as path from 'path';
import * as vscode from 'vscode';
import {
  DynamicFeature,
  LanguageClient,
  LanguageClientOptions,
  ServerOptions,
  State,
  StaticFeature,
  TransportKind,
} from 'vscode-languageclient/node';
import { findServer, ServerSearch } from './server';
import { showVerifyPicture } from './picture';

// rcl-lsp both publishes diagnostics and answers pull requests (textDocument/diagnostic).
// vscode-languageclient would use both, into two collections, and Problems would list every
// diagnostic twice. The pushed ones are the complete set (runtime diagnostics arrive only that
// way after a verification), so the pull feature is left out.
class RclLanguageClient extends LanguageClient {
  public registerFeature(feature: StaticFeature | DynamicFeature<any>): void {
    if ((feature as DynamicFeature<any>).registrationType?.method === 'textDocument/diagnostic') {
      return;
    }
    super.registerFeature(feature);
  }
}

let client: LanguageClient | undefined;
let output: vscode.OutputChannel;

// What the last RCL: Verify against world returned (the end-to-end test reads it).
export interface VerifyResult {
  status?: string;
  verified?: unknown;
  explore?: unknown;
  suspendedAt?: unknown;
  diagnostics?: Array<{ line?: number; code?: string; message?: string }>;
  robot?: unknown;
  svg?: string;
}

export async function activate(context: vscode.ExtensionContext) {
  output = vscode.window.createOutputChannel('RCL Language Server');
  context.subscriptions.push(output);

  // The ids are rcl.editor.*: vscode-languageclient registers the server's own commands
  // (rcl.runtimeVerify, rcl.showCfg, ...) under their names, and an id can be registered once.
  const command = (name: string, fn: (...args: any[]) => unknown) =>
    context.subscriptions.push(vscode.commands.registerCommand(name, fn));
  command('rcl.editor.verify', () => verify(context));
  command('rcl.editor.copyFeedback', copyFeedback);
  command('rcl.editor.showPython', () => showServerText('rcl.generatePython', 'python', ['python', 'text', 'code']));
  command('rcl.editor.showCfg', () => showServerText('rcl.showCfg', 'dot', ['dot', 'text']));
  command('rcl.editor.restartServer', async () => {
    await stopClient();
    await startClient(context);
  });

  context.subscriptions.push(
    vscode.workspace.onDidChangeConfiguration(async (e) => {
      if (e.affectsConfiguration('rcl.server.path')) {
        await stopClient();
        await startClient(context);
      }
    }),
  );

  await startClient(context);
  return { verifyResults: () => lastVerify };
}

export async function deactivate() {
  await stopClient();
}

async function stopClient() {
  if (client) {
    const c = client;
    client = undefined;
    if (c.state !== State.Stopped) {
      await c.stop().catch(() => undefined);
    }
  }
}

async function startClient(context: vscode.ExtensionContext) {
  const search: ServerSearch = findServer(context.extensionPath);
  if (!search.path) {
    output.appendLine(search.message);
    // Not awaited: activation must not wait for the user to answer.
    void vscode.window.showErrorMessage(search.message, 'Open Settings', 'Show Install Steps').then((choice) => {
      if (choice === 'Open Settings') {
        vscode.commands.executeCommand('workbench.action.openSettings', 'rcl.server.path');
      } else if (choice === 'Show Install Steps') {
        vscode.commands.executeCommand('markdown.showPreview', vscode.Uri.file(path.join(context.extensionPath, 'README.md')));
      }
    });
    return;
  }
  output.appendLine(`rcl: starting ${search.path} (${search.source})`);
  const serverOptions: ServerOptions = {
    run: { command: search.path, transport: TransportKind.stdio },
    debug: { command: search.path, transport: TransportKind.stdio },
  };
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: 'file', language: 'rcl' },
      { scheme: 'untitled', language: 'rcl' },
    ],
    outputChannel: output,
    initializationOptions: { world: worldSetting() },
    synchronize: { configurationSection: 'rcl' },
    diagnosticCollectionName: 'rcl',
  };
  client = new RclLanguageClient('rcl', 'RCL Language Server', serverOptions, clientOptions);
  // rcl.trace.server is read by vscode-languageclient itself (the client id is 'rcl').
  try {
    await client.start();
  } catch (err) {
    const message = `rcl: ${search.path} did not start: ${err instanceof Error ? err.message : String(err)}`;
    output.appendLine(message);
    vscode.window.showErrorMessage(message);
  }
}

function worldSetting(resource?: vscode.Uri): string | undefined {
  const world = vscode.workspace.getConfiguration('rcl', resource).get<string>('world', '');
  if (!world) {
    return undefined;
  }
  if (path.isAbsolute(world)) {
    return world;
  }
  const folder = resource ? vscode.workspace.getWorkspaceFolder(resource) : vscode.workspace.workspaceFolders?.[0];
  return folder ? path.join(folder.uri.fsPath, world) : world;
}

// The RCL editor the command is for, or undefined with a message.
function rclEditor(): vscode.TextEditor | undefined {
  const editor = vscode.window.activeTextEditor;
  if (!editor || editor.document.languageId !== 'rcl') {
    vscode.window.showWarningMessage('RCL: open an .rcl file first.');
    return undefined;
  }
  return editor;
}

function readyClient(): LanguageClient | undefined {
  if (!client || client.state !== State.Running) {
    vscode.window.showErrorMessage('RCL: the language server is not running (see the "RCL Language Server" output).');
    return undefined;
  }
  return client;
}

// The arguments of every rcl.* server command: the document's URI, then the command's own
// string arguments (rcl.runtimeVerify: the world file; rcl.showCfg: 'dot' or 'json').
function commandArguments(document: vscode.TextDocument, extra: string[] = []) {
  return [document.uri.toString(), ...extra];
}

async function runServerCommand(command: string, document: vscode.TextDocument, extra: string[] = []) {
  const c = readyClient();
  if (!c) {
    return undefined;
  }
  const offered = c.initializeResult?.capabilities.executeCommandProvider?.commands ?? [];
  if (!offered.includes(command)) {
    throw new Error(
      `this rcl-lsp does not offer ${command}` +
        (command === 'rcl.runtimeVerify' ? ' (it was built without the runtime verifier)' : ''),
    );
  }
  return c.sendRequest('workspace/executeCommand', { command, arguments: commandArguments(document, extra) });
}

function resultText(result: unknown, keys: string[]): string {
  if (typeof result === 'string') {
    return result;
  }
  if (result && typeof result === 'object') {
    for (const key of keys) {
      const value = (result as Record<string, unknown>)[key];
      if (typeof value === 'string') {
        return value;
      }
    }
  }
  return JSON.stringify(result, null, 2);
}

let lastVerify: VerifyResult | undefined;

async function verify(context: vscode.ExtensionContext) {
  const editor = rclEditor();
  if (!editor) {
    return undefined;
  }
  const document = editor.document;
  const world = worldSetting(document.uri);
  const extra = world ? [world] : [];
  try {
    const result = (await vscode.window.withProgress(
      { location: vscode.ProgressLocation.Notification, title: 'RCL: verifying against the world…', cancellable: false },
      () => runServerCommand('rcl.runtimeVerify', document, extra),
    )) as VerifyResult | undefined;
    if (!result) {
      return undefined;
    }
    lastVerify = result;
    const count = result.diagnostics?.length ?? 0;
    const summary = `RCL: verification ${result.status ?? 'done'}` + (count ? `, ${count} runtime diagnostic(s) in Problems` : '');
    if (result.status === 'error' || count > 0) {
      vscode.window.showWarningMessage(summary);
    } else {
      vscode.window.showInformationMessage(summary);
    }
    if (typeof result.svg === 'string' && result.svg.length > 0) {
      showVerifyPicture(context, document, result);
    }
    return result;
  } catch (err) {
    vscode.window.showErrorMessage(`RCL: verification failed: ${err instanceof Error ? err.message : String(err)}`);
    return undefined;
  }
}

async function copyFeedback() {
  const editor = rclEditor();
  if (!editor) {
    return;
  }
  try {
    const text = resultText(await runServerCommand('rcl.llmFeedback', editor.document), ['feedback', 'text']);
    await vscode.env.clipboard.writeText(text);
    vscode.window.showInformationMessage('RCL: LLM feedback copied to the clipboard.');
  } catch (err) {
    vscode.window.showErrorMessage(`RCL: feedback failed: ${err instanceof Error ? err.message : String(err)}`);
  }
}

async function showServerText(command: string, language: string, keys: string[]) {
  const editor = rclEditor();
  if (!editor) {
    return;
  }
  try {
    const text = resultText(await runServerCommand(command, editor.document), keys);
    const doc = await vscode.workspace.openTextDocument({ content: text, language });
    await vscode.window.showTextDocument(doc, { viewColumn: vscode.ViewColumn.Beside, preview: true });
  } catch (err) {
    vscode.window.showErrorMessage(`RCL: ${command} failed: ${err instanceof Error ? err.message : String(err)}`);
  }
}
