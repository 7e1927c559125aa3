#!/usr/bin/env node
// End-to-end test of the RCL extension in a real VS Code: the .vsix installed into code-server
// 4.100.3, driven by Debian's headless Chromium through playwright-core.
//
//   node code-server.test.js
// Environment: CODE_SERVER (its bin), RCL_VSIX, RCLC (the same build's rclc), RCL_SOURCE_DIR,
// RCL_NODE_MODULES (the staged extension's node_modules, for playwright-core), RCL_ARTIFACTS
// (where the screenshots go), CHROMIUM (default /usr/bin/chromium).
'use strict';
const { spawn, spawnSync } = require('child_process');
const fs = require('fs');
const http = require('http');
const net = require('net');
const os = require('os');
const path = require('path');

const env = (name, fallback) => {
  const v = process.env[name] || fallback;
  if (!v) throw new Error(`code-server test: $${name} is not set`);
  return v;
};
const CODE_SERVER = env('CODE_SERVER');
const VSIX = env('RCL_VSIX');
const RCLC = env('RCLC');
const SRC = env('RCL_SOURCE_DIR');
const ARTIFACTS = env('RCL_ARTIFACTS');
const CHROMIUM = env('CHROMIUM', '/usr/bin/chromium');
const { chromium } = require(path.join(env('RCL_NODE_MODULES'), 'playwright-core'));
const WORLD = path.join(SRC, 'examples/world/rcl-world.yaml');
const TIMEOUT = 30000;

let passed = 0;
let failed = 0;
const started = Date.now();
const stamp = () => `[${((Date.now() - started) / 1000).toFixed(1)} s]`;
function check(name, cond, detail) {
  if (cond) {
    passed++;
    console.log(`${stamp()} ok - ${name}`);
  } else {
    failed++;
    console.log(`${stamp()} not ok - ${name}`);
    if (detail !== undefined) console.log('  ' + String(detail).replace(/\n/g, '\n  '));
  }
  return cond;
}

function rclcCheck(file) {
  const r = spawnSync(RCLC, ['check', '--format', 'json', file], { encoding: 'utf8' });
  if (r.status !== 0 && r.status !== 1) throw new Error(`rclc check failed: ${r.stderr}`);
  return JSON.parse(r.stdout).diagnostics;
}

function freePort() {
  return new Promise((resolve, reject) => {
    const srv = net.createServer();
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
    srv.on('error', reject);
  });
}

function waitForHttp(url, ms) {
  const deadline = Date.now() + ms;
  return new Promise((resolve, reject) => {
    const attempt = () => {
      http
        .get(url, (res) => {
          res.resume();
          resolve();
        })
        .on('error', () => {
          if (Date.now() > deadline) reject(new Error(`${url} did not answer`));
          else setTimeout(attempt, 100);
        });
    };
    attempt();
  });
}

// Runs a command from the command palette by its title.
async function runCommand(page, title) {
  await page.keyboard.press('F1');
  const input = page.locator('.quick-input-widget input');
  await input.waitFor({ state: 'visible', timeout: TIMEOUT });
  await input.fill('>' + title);
  const row = page.locator('.quick-input-list .monaco-list-row', { hasText: title }).first();
  await row.waitFor({ state: 'visible', timeout: TIMEOUT });
  await page.keyboard.press('Enter');
}

async function openFile(page, name) {
  await page.keyboard.press('Control+P');
  const input = page.locator('.quick-input-widget input');
  await input.waitFor({ state: 'visible', timeout: TIMEOUT });
  await input.fill(name);
  await page.locator('.quick-input-list .monaco-list-row', { hasText: name }).first().waitFor({ timeout: TIMEOUT });
  await page.keyboard.press('Enter');
  await page.locator(`.tab.active[data-resource-name="${name}"], .tab.active:has-text("${name}")`).first().waitFor({ timeout: TIMEOUT });
}

// The 1-based lines of the active editor that show an error squiggle (the file must fit on the
// screen from its first line).
async function squiggleLines(page) {
  return page.evaluate(() => {
    const editor = document.querySelector('.editor-group-container.active .monaco-editor, .monaco-editor.focused')
      || document.querySelector('.monaco-editor');
    const lineHeight = parseFloat(editor.querySelector('.view-lines .view-line').style.height);
    const lines = new Set();
    for (const sq of editor.querySelectorAll('.view-overlays .squiggly-error')) {
      const row = sq.closest('.view-overlays > div');
      if (row) lines.add(Math.round(parseFloat(row.style.top) / lineHeight) + 1);
    }
    return [...lines].sort((a, b) => a - b);
  });
}

// The Problems counts in the status bar.
async function problemCounts(page) {
  const label = (await page.locator('[id="status.problems"] a, [id="status.problems"]').first().getAttribute('aria-label')) || '';
  const text = await page.locator('[id="status.problems"]').first().innerText();
  // The item reads "<errors> <warnings>" (its aria-label leaves out zero counts).
  const nums = (text.match(/\d+/g) || []).map(Number);
  return { errors: nums[0] ?? -1, warnings: nums[1] ?? -1, label: `${JSON.stringify(text)} (${label})` };
}

async function waitUntil(fn, ms = TIMEOUT) {
  const deadline = Date.now() + ms;
  let last;
  while (Date.now() < deadline) {
    last = await fn();
    if (last && last.done) return last;
    await new Promise((r) => setTimeout(r, 200));
  }
  return last || {};
}

async function main() {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'rcl-code-server-'));
  const userData = path.join(tmp, 'user-data');
  const extensions = path.join(tmp, 'extensions');
  const workspace = path.join(tmp, 'workspace');
  fs.mkdirSync(path.join(userData, 'User'), { recursive: true });
  fs.mkdirSync(workspace);
  fs.copyFileSync(path.join(SRC, 'examples/programs/fetch_bottle_llm.rcl'), path.join(workspace, 'fetch_bottle_llm.rcl'));
  fs.copyFileSync(path.join(SRC, 'editor-clients/testdata/unknown_object.rcl'), path.join(workspace, 'unknown_object.rcl'));
  fs.writeFileSync(
    path.join(userData, 'User', 'settings.json'),
    JSON.stringify(
      {
        'rcl.world': WORLD,
        'workbench.startupEditor': 'none',
        'workbench.tips.enabled': false,
        'workbench.enableExperiments': false,
        'security.workspace.trust.enabled': false,
        'telemetry.telemetryLevel': 'off',
        'extensions.autoCheckUpdates': false,
        'extensions.autoUpdate': false,
        'update.mode': 'none',
        'editor.minimap.enabled': false,
        'window.restoreWindows': 'none',
        'chat.disableAIFeatures': true,
        'git.enabled': false,
        'extensions.ignoreRecommendations': true,
      },
      null,
      2,
    ),
  );
  const childEnv = {
    ...process.env,
    HOME: tmp,
    XDG_CONFIG_HOME: path.join(tmp, 'config'),
    XDG_DATA_HOME: path.join(tmp, 'data'),
    XDG_CACHE_HOME: path.join(tmp, 'cache'),
  };
  delete childEnv.VSCODE_IPC_HOOK_CLI;
  const common = ['--user-data-dir', userData, '--extensions-dir', extensions];

  const install = spawnSync(CODE_SERVER, [...common, '--install-extension', VSIX], { env: childEnv, encoding: 'utf8' });
  check('the .vsix installs into code-server', install.status === 0, install.stdout + install.stderr);

  const port = await freePort();
  const server = spawn(
    CODE_SERVER,
    ['--auth', 'none', '--bind-addr', `127.0.0.1:${port}`, '--disable-telemetry', '--disable-update-check',
      '--disable-workspace-trust', '--disable-getting-started-override', ...common, workspace],
    { env: childEnv, stdio: ['ignore', 'pipe', 'pipe'], detached: true },
  );
  let serverLog = '';
  server.stdout.on('data', (d) => (serverLog += d));
  server.stderr.on('data', (d) => (serverLog += d));
  let browser;
  try {
    await waitForHttp(`http://127.0.0.1:${port}/healthz`, 30000);
    browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
        '--disable-sync', '--no-first-run', '--disable-dev-shm-usage'],
    });
    const context = await browser.newContext({ viewport: { width: 1400, height: 900 } });
    const page = await context.newPage();
    await page.goto(`http://127.0.0.1:${port}/?folder=${encodeURIComponent(workspace)}`, {
      waitUntil: 'domcontentloaded',
      timeout: 120000,
    });
    await page.locator('.monaco-workbench').waitFor({ timeout: 120000 });
    await page.locator('[id="status.problems"]').first().waitFor({ timeout: TIMEOUT });

    // 1. The example with errors of all three phases.
    await openFile(page, 'fetch_bottle_llm.rcl');
    const mode = await waitUntil(async () => {
      const text = (await page.locator('[id="status.editor.mode"]').first().innerText().catch(() => '')).trim();
      return { done: text === 'RCL', text };
    });
    check('the language mode is "RCL"', mode.text === 'RCL', mode.text);

    const expected = rclcCheck(path.join(workspace, 'fetch_bottle_llm.rcl'));
    const errorLines = [...new Set(expected.filter((d) => d.severity === 'error').map((d) => d.line))].sort((a, b) => a - b);
    const expectedErrors = expected.filter((d) => d.severity === 'error').length;
    const expectedWarnings = expected.filter((d) => d.severity === 'warning').length;
    const squiggles = await waitUntil(async () => {
      const lines = await squiggleLines(page);
      return { done: JSON.stringify(lines) === JSON.stringify(errorLines), lines };
    });
    check(`error squiggles on the lines rclc reports (${errorLines.join(', ')})`,
      JSON.stringify(squiggles.lines) === JSON.stringify(errorLines), `editor: ${squiggles.lines} rclc: ${errorLines}`);
    const counts = await waitUntil(async () => {
      const c = await problemCounts(page);
      return { ...c, done: c.errors === expectedErrors && c.warnings === expectedWarnings };
    });
    check(`the Problems count is rclc's (${expectedErrors} errors, ${expectedWarnings} warnings)`,
      counts.errors === expectedErrors && counts.warnings === expectedWarnings, counts.label);

    await page.keyboard.press('Control+Shift+M');
    const rows = page.locator('.markers-panel .monaco-list-row');
    await waitUntil(async () => ({ done: (await rows.count()) > 0 }), 10000);
    const shot1 = path.join(ARTIFACTS, 'vscode-diagnostics.png');
    await page.screenshot({ path: shot1 });
    check('a screenshot of the diagnostics is kept', fs.existsSync(shot1), shot1);

    // 2. RCL: Verify against world on a program that fails at runtime.
    await openFile(page, 'unknown_object.rcl');
    await waitUntil(async () => ({ done: (await problemCounts(page)).errors === expectedErrors }));
    const before = await problemCounts(page);
    await runCommand(page, 'RCL: Verify against world');
    const picture = page.frameLocator('iframe.webview.ready').frameLocator('#active-frame').locator('#rcl-verify-picture');
    // The picture, or an error notification from the extension (no such command, a failure).
    const outcome = await waitUntil(async () => {
      if ((await picture.count().catch(() => 0)) > 0) return { done: true, shown: true };
      const toasts = await page.locator('.notifications-toasts').innerText().catch(() => '');
      if (/does not offer|verification failed|not running/.test(toasts)) return { done: true, shown: toasts };
      return { done: false, shown: 'no webview after 60 s' };
    }, 60000);
    const shown = outcome.shown;
    check('the verification picture opens in a webview', shown === true, shown);
    if (shown === true) {
      const loaded = await waitUntil(async () => {
        const w = await picture.evaluate((img) => img.complete && img.naturalWidth).catch(() => 0);
        return { done: w > 0, w };
      });
      check('the picture is a loaded image', loaded.w > 0, loaded.w);
    }
    // When the command could not run there is nothing to wait for: fail the checks below fast.
    const wait = shown === true ? TIMEOUT : 1000;
    const after = await waitUntil(async () => {
      const c = await problemCounts(page);
      return { ...c, done: c.errors > before.errors };
    }, wait);
    check('a runtime diagnostic is added to Problems', after.errors > before.errors, `before ${before.label}, after ${after.label}`);
    // The Problems list is virtualised: filter it to the verified file so its rows are drawn.
    await page.locator('input[placeholder^="Filter (e.g. text"]').first().fill('unknown_object.rcl').catch(() => undefined);
    const runtimeRow = await waitUntil(async () => {
      const text = await page.locator('.markers-panel').innerText().catch(() => '');
      return { done: /R\d{3}/.test(text), text };
    }, shown === true ? 10000 : 1000);
    check('the Problems panel shows the runtime code (R...)', /R\d{3}/.test(runtimeRow.text || ''),
      (runtimeRow.text || '').split('\n').slice(0, 8).join('\n'));
    const shot2 = path.join(ARTIFACTS, 'vscode-verify.png');
    await page.screenshot({ path: shot2 });
    check('a screenshot of the verification is kept', fs.existsSync(shot2), shot2);
  } finally {
    if (browser) await browser.close().catch(() => undefined);
    try {
      process.kill(-server.pid, 'SIGTERM');
    } catch {
      // already gone
    }
    // Logs are kept beside the screenshots for when a run fails.
    fs.writeFileSync(path.join(ARTIFACTS, 'code-server.log'), serverLog);
    fs.rmSync(path.join(ARTIFACTS, 'vscode-logs'), { recursive: true, force: true });
    if (fs.existsSync(path.join(userData, 'logs'))) {
      fs.cpSync(path.join(userData, 'logs'), path.join(ARTIFACTS, 'vscode-logs'), { recursive: true });
    }
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

main()
  .catch((err) => check('the test ran to the end', false, err && err.stack))
  .finally(() => {
    console.log(`${passed} passed, ${failed} failed`);
    process.exit(failed > 0 || passed === 0 ? 1 : 0);
  });
