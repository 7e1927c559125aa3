// Drives the built rcl-lsp over stdio with the real VS Code LSP client libraries and checks it
// the way an editor would use it:
// - a document typed character by character: after every change the published diagnostics
//   (with that version) equal `rclc check --format json` on the same text, positions
//   converted from rclc's code-point columns to LSP UTF-16 columns here, in JavaScript;
// - hover and completion;
// - a quick fix applied makes its error disappear;
// - rcl.llmFeedback returns exactly what `rclc feedback` prints;
// - rcl.runtimeVerify equals `rclc verify`, runs in the background (a hover is answered
//   meanwhile) and is cancelled by $/cancelRequest with RequestCancelled.
// Usage: node client_test.js RCL_LSP RCLC
'use strict';
const assert = require('assert');
const cp = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const rpc = require('vscode-jsonrpc/node');
const lsp = require('vscode-languageserver-protocol');

const [lspPath, rclcPath, worldPath] = process.argv.slice(2);
if (!lspPath || !rclcPath) {
  console.error('usage: node client_test.js RCL_LSP RCLC');
  process.exit(2);
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'rcl-lsp-client-'));
const file = path.join(tmp, 'typed.rcl');
const uri = 'file://' + file;

// What is typed: errors come and go on the way (missing ';', unknown command prefixes,
// undeclared names), with an astral character so UTF-16 columns differ from code points.
const program = [
  'slam;',
  'objs = get_objects;',
  'say "looking 😀 for bottle";',
  'if "bottle" in objs:',
  '    approach "bottle";',
  '    grasp "bottle";',
  '    goto 1.5, 2, 90;',
  '    place "table";',
  'else:',
  '    turnleft 400;',
  '',
].join('\n');

/// rclc's 1-based line and code-point column as an LSP position (UTF-16). A column past the
/// line break (only the end of a text that ends in one) is the start of the next line.
function lspPosition(lines, line, column) {
  const points = Array.from(lines[line - 1] ?? '');
  if (column - 1 > points.length) {
    return {line, character: 0};
  }
  return {line: line - 1, character: points.slice(0, column - 1).join('').length};
}

function rclc(args, text) {
  fs.writeFileSync(file, text);
  const run = cp.spawnSync(rclcPath, [...args, file], {encoding: 'utf8'});
  if (run.status !== 0 && run.status !== 1) {
    throw new Error(`rclc ${args.join(' ')} failed (${run.status}): ${run.stderr}`);
  }
  return run.stdout;
}

/// rclc check's diagnostics in the form the server publishes them.
function expectedDiagnostics(text) {
  const lines = text.split('\n');
  const json = JSON.parse(rclc(['check', '--format', 'json'], text));
  assert.strictEqual(json.omitted, undefined);
  const severity = {error: 1, warning: 2, info: 3};
  return json.diagnostics.map((d) => ({
    code: d.code,
    severity: severity[d.severity],
    message: d.message + (d.hint !== undefined ? '\nhint: ' + d.hint : ''),
    range: {
      start: lspPosition(lines, d.line, d.column),
      end: lspPosition(lines, d.endLine, d.endColumn),
    },
  }));
}

function published(d) {
  return {code: d.code, severity: d.severity, message: d.message, range: d.range};
}

/// The LSP position (UTF-16) of string offset `offset` in `text` (JS strings are UTF-16).
function positionAt(text, offset) {
  const before = text.slice(0, offset);
  const line = before.split('\n').length - 1;
  return {line, character: offset - (before.lastIndexOf('\n') + 1)};
}

async function main() {
  const server = cp.spawn(lspPath, ['--stdio'], {stdio: ['pipe', 'pipe', 'pipe']});
  let stderr = '';
  server.stderr.on('data', (chunk) => (stderr += chunk));
  const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
  const connection = lsp.createProtocolConnection(
      new rpc.StreamMessageReader(server.stdout), new rpc.StreamMessageWriter(server.stdin));

  // version -> published diagnostics; waiters keyed by version.
  const diagnostics = new Map();
  const waiters = new Map();
  connection.onNotification(lsp.PublishDiagnosticsNotification.type, (params) => {
    if (params.uri !== uri || params.version === undefined) {
      return;
    }
    diagnostics.set(params.version, params.diagnostics);
    const waiter = waiters.get(params.version);
    if (waiter) {
      waiters.delete(params.version);
      waiter(params.diagnostics);
    }
  });
  const diagnosticsOf = (version) =>
      diagnostics.has(version) ? Promise.resolve(diagnostics.get(version))
                               : new Promise((resolve, reject) => {
                                   const timer = setTimeout(
                                       () => reject(new Error(`no diagnostics for version ${version}`)),
                                       10000);
                                   waiters.set(version, (d) => {
                                     clearTimeout(timer);
                                     resolve(d);
                                   });
                                 });
  connection.listen();

  const init = await connection.sendRequest(lsp.InitializeRequest.type, {
    processId: process.pid,
    rootUri: 'file://' + tmp,
    capabilities: {
      general: {positionEncodings: ['utf-16']},
      textDocument: {
        completion: {completionItem: {snippetSupport: true, documentationFormat: ['markdown']}},
        hover: {contentFormat: ['markdown']},
        publishDiagnostics: {versionSupport: true, relatedInformation: true},
      },
    },
  });
  assert.strictEqual(init.capabilities.positionEncoding, 'utf-16');
  connection.sendNotification(lsp.InitializedNotification.type, {});

  // --- typing, change by change --------------------------------------------------------------
  let text = '';
  let version = 1;
  connection.sendNotification(lsp.DidOpenTextDocumentNotification.type,
                              {textDocument: {uri, languageId: 'rcl', version, text}});
  assert.deepStrictEqual((await diagnosticsOf(version)).map(published), expectedDiagnostics(text));
  let checked = 1;
  // Characters as the editor inserts them: one code point at a time (an astral character is
  // one keystroke but two UTF-16 units).
  for (const ch of Array.from(program)) {
    const at = positionAt(text, text.length);
    text += ch;
    version += 1;
    connection.sendNotification(lsp.DidChangeTextDocumentNotification.type, {
      textDocument: {uri, version},
      contentChanges: [{range: {start: at, end: at}, text: ch}],
    });
    const got = (await diagnosticsOf(version)).map(published);
    assert.deepStrictEqual(got, expectedDiagnostics(text),
                           `after typing ${JSON.stringify(text.slice(-20))} (version ${version})`);
    checked += 1;
  }
  const finalDiagnostics = diagnostics.get(version);
  assert(finalDiagnostics.some((d) => d.code === 'M004'), 'turnleft 400 is out of range');

  // --- hover and completion --------------------------------------------------------------------
  const gotoOffset = text.indexOf('goto');
  const hover = await connection.sendRequest(lsp.HoverRequest.type, {
    textDocument: {uri}, position: positionAt(text, gotoOffset + 1)});
  assert.strictEqual(hover.contents.kind, 'markdown');
  assert(hover.contents.value.includes('goto x, y, yaw'), hover.contents.value);
  assert(hover.contents.value.includes('Needs `slam` earlier on every path to it.'), hover.contents.value);
  const objsHover = await connection.sendRequest(lsp.HoverRequest.type, {
    textDocument: {uri}, position: positionAt(text, text.indexOf('objs:') + 1)});
  assert(objsHover.contents.value.includes('objs: list'), objsHover.contents.value);

  const completion = await connection.sendRequest(lsp.CompletionRequest.type, {
    textDocument: {uri}, position: positionAt(text, text.indexOf('    goto') + 4)});
  const labels = completion.items.map((i) => i.label);
  for (const expected of ['goto', 'grasp', 'while', 'objs']) {
    assert(labels.includes(expected), `completion lacks ${expected}: ${labels}`);
  }
  const gotoItem = completion.items.find((i) => i.label === 'goto');
  assert.strictEqual(gotoItem.insertTextFormat, lsp.InsertTextFormat.Snippet);

  // --- a quick fix applied makes the error disappear --------------------------------------------
  const clamp = finalDiagnostics.find((d) => d.code === 'M004');
  const actions = await connection.sendRequest(lsp.CodeActionRequest.type, {
    textDocument: {uri}, range: clamp.range, context: {diagnostics: [clamp]}});
  const fix = actions.find((a) => a.kind === 'quickfix' && a.diagnostics[0].code === 'M004');
  assert(fix, `no quick fix for M004: ${JSON.stringify(actions)}`);
  const edits = fix.edit.changes[uri];
  assert.strictEqual(edits.length, 1);
  version += 1;
  connection.sendNotification(lsp.DidChangeTextDocumentNotification.type, {
    textDocument: {uri, version}, contentChanges: [{range: edits[0].range, text: edits[0].newText}]});
  text = applyEdit(text, edits[0]);
  // A turn past a full turn becomes the same turn within one (sema/commands.cpp: M004's fix).
  assert(text.includes('turnleft 40;'), text);
  const afterFix = await diagnosticsOf(version);
  assert(!afterFix.some((d) => d.code === 'M004'), JSON.stringify(afterFix));
  assert.deepStrictEqual(afterFix.map(published), expectedDiagnostics(text));

  // A missing ';': the fix inserts it and the syntax error is gone.
  version += 1;
  const broken = text.replace('grasp "bottle";', 'grasp "bottle"');
  connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
                              {textDocument: {uri, version}, contentChanges: [{text: broken}]});
  text = broken;
  const missing = (await diagnosticsOf(version)).find((d) => d.code === 'S002');
  assert(missing, 'the missing ; is reported');
  const insert = (await connection.sendRequest(lsp.CodeActionRequest.type, {
    textDocument: {uri}, range: missing.range, context: {diagnostics: [missing]}}))
      .find((a) => a.title === "Insert ';'");
  assert(insert);
  version += 1;
  const edit = insert.edit.changes[uri][0];
  connection.sendNotification(lsp.DidChangeTextDocumentNotification.type, {
    textDocument: {uri, version}, contentChanges: [{range: edit.range, text: edit.newText}]});
  text = applyEdit(text, edit);
  assert(!(await diagnosticsOf(version)).some((d) => d.code === 'S002'));

  // --- rcl.llmFeedback is exactly rclc feedback ---------------------------------------------------
  for (const sample of [text, 'forward 1\ngraps "cup";\nx = y;\n']) {
    if (sample !== text) {
      version += 1;
      connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
                                  {textDocument: {uri, version}, contentChanges: [{text: sample}]});
      await diagnosticsOf(version);
    }
    const feedback = await connection.sendRequest(lsp.ExecuteCommandRequest.type,
                                                  {command: 'rcl.llmFeedback', arguments: [uri]});
    assert.strictEqual(feedback, rclc(['feedback'], sample));
  }

  // --- rcl.runtimeVerify is rclc verify; its runtime diagnostics are published and fixable --
  if (worldPath) {
    const wall = 'slam;\nturnright 90;\nforward 3;\n'; // the south wall is 1.85 m away
    version += 1;
    connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
                                {textDocument: {uri, version}, contentChanges: [{text: wall}]});
    await diagnosticsOf(version);
    const progress = [];
    connection.onProgress(lsp.WorkDoneProgress.type, 'verify-1', (value) => progress.push(value));
    const published = new Promise((resolve) => waiters.set(version, resolve));
    diagnostics.delete(version);
    const result = await connection.sendRequest(lsp.ExecuteCommandRequest.type, {
      command: 'rcl.runtimeVerify', arguments: [uri, worldPath], workDoneToken: 'verify-1'});
    const expected = JSON.parse(rclc(['verify', '--world', worldPath, '--format', 'json'], wall));
    assert.strictEqual(result.status, 'error');
    assert.deepStrictEqual(result.diagnostics, expected.diagnostics);
    assert.deepStrictEqual(result.verified, expected.verified);
    assert.deepStrictEqual(result.robot, expected.robot);
    assert.ok(result.svg.includes('<svg'), 'the picture is in the reply');
    const runtime = (await published).filter((d) => d.code === 'R001');
    assert.strictEqual(runtime.length, 1, 'R001 is published beside the compile diagnostics');
    assert.strictEqual(runtime[0].range.start.line, 2);
    assert.deepStrictEqual(progress.map((p) => p.kind), ['begin', 'end'],
                           'work-done progress begins and ends');
    const fixes = await connection.sendRequest(lsp.CodeActionRequest.type, {
      textDocument: {uri}, range: runtime[0].range, context: {diagnostics: [runtime[0]]}});
    const safe = fixes.find((a) => a.title.startsWith('Drive'));
    assert.ok(safe, 'the safe distance is a quick fix');
    const repaired = applyEdit(wall, safe.edit.changes[uri][0]);
    version += 1;
    connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
                                {textDocument: {uri, version}, contentChanges: [{text: repaired}]});
    assert.ok(!(await diagnosticsOf(version)).some((d) => d.code === 'R001'),
              'a change clears the runtime diagnostics');
    const again = await connection.sendRequest(lsp.ExecuteCommandRequest.type, {
      command: 'rcl.runtimeVerify', arguments: [uri, worldPath]});
    assert.strictEqual(again.status, 'complete', 'the quick fix verifies');

    // --- a long rcl.runtimeVerify runs in the background: a hover is answered while it runs,
    // and cancelling it ($/cancelRequest, from the client's CancellationToken) ends it with
    // RequestCancelled. 10 000 planned gotos: seconds of work, unless cancelled. -------------
    const endless = 'slam;\nwhile True:\n    goto 2.5, 1.2, 0;\n    goto 3, 2, 90;\n';
    version += 1;
    connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
                                {textDocument: {uri, version}, contentChanges: [{text: endless}]});
    await diagnosticsOf(version);
    const began = new Promise((resolve) => connection.onProgress(
        lsp.WorkDoneProgress.type, 'verify-long', (value) => value.kind === 'begin' && resolve()));
    const cancellation = new rpc.CancellationTokenSource();
    let settled = false;
    const verifying = connection.sendRequest(lsp.ExecuteCommandRequest.type, {
      command: 'rcl.runtimeVerify', arguments: [uri, worldPath], workDoneToken: 'verify-long'},
                                             cancellation.token)
        .then((result) => ({result}), (error) => ({error}))
        .finally(() => { settled = true; });
    await began;
    const during = await connection.sendRequest(lsp.HoverRequest.type, {
      textDocument: {uri}, position: {line: 2, character: 5}});
    assert.ok(during && during.contents, 'the hover is answered');
    assert.ok(!settled, 'the hover was answered while the verification was still running');
    cancellation.cancel();
    const outcome = await verifying;
    assert.ok(outcome.error, `a cancelled verification has no result: ${JSON.stringify(outcome)}`);
    assert.strictEqual(outcome.error.code, lsp.LSPErrorCodes.RequestCancelled);
  }

  await connection.sendRequest(lsp.ShutdownRequest.type);
  connection.sendNotification(lsp.ExitNotification.type);
  const code = await exited;
  assert.strictEqual(code, 0, `exit status ${code}; stderr:\n${stderr}`);
  connection.dispose();
  fs.rmSync(tmp, {recursive: true, force: true});
  console.log(`lsp_client: ${checked} versions typed, each matching rclc check; hover, ` +
              `completion, two quick fixes, rcl.llmFeedback` +
              (worldPath ? ', rcl.runtimeVerify and its cancellation checked' : ' checked'));
}

function applyEdit(text, edit) {
  const offset = (p) => {
    const lines = text.split('\n');
    let o = 0;
    for (let i = 0; i < p.line; ++i) {
      o += lines[i].length + 1;
    }
    return o + p.character;
  };
  return text.slice(0, offset(edit.range.start)) + edit.newText + text.slice(offset(edit.range.end));
}

main().catch((error) => {
  console.error(error && error.stack ? error.stack : error);
  process.exit(1);
});
