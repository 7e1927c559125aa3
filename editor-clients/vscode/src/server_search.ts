// Where rcl-lsp is, without VS Code (server.ts reads the setting and calls this; the test
// test/server-search.test.js runs it under plain node): the rcl.server.path setting, else the
// server bundled in the extension, else rcl-lsp on PATH (where the Debian package installs it,
// /usr/bin/rcl-lsp, and where its .vsix, which bundles no server, finds it). When none is
// found, a message that says what to do.
import * as fs from 'fs';
import * as path from 'path';

export interface ServerSearch {
  path?: string;
  source: string;
  message: string;
}

function isExecutable(file: string): boolean {
  try {
    fs.accessSync(file, fs.constants.X_OK);
    return fs.statSync(file).isFile();
  } catch {
    return false;
  }
}

function onPath(name: string, searchPath: string): string | undefined {
  for (const dir of searchPath.split(path.delimiter)) {
    if (dir && isExecutable(path.join(dir, name))) {
      return path.join(dir, name);
    }
  }
  return undefined;
}

/// `configured` is the rcl.server.path setting ('' when unset), `searchPath` the PATH to search.
export function searchServer(configured: string, extensionPath: string, searchPath: string, home: string): ServerSearch {
  configured = configured.trim();
  if (configured) {
    const resolved = configured.startsWith('~') ? path.join(home, configured.slice(1)) : configured;
    if (isExecutable(resolved)) {
      return { path: resolved, source: 'rcl.server.path', message: '' };
    }
    return {
      source: 'rcl.server.path',
      message:
        `RCL: the setting rcl.server.path is '${configured}', which is not an executable file. ` +
        'Point it at the rcl-lsp binary (cmake --build build --target rcl-lsp builds build/bin/rcl-lsp), or clear it to use the bundled server.',
    };
  }
  const bundled = path.join(extensionPath, 'server', 'rcl-lsp');
  // The bundled server runs rcl.runtimeVerify in the verifier's part, bundled beside it.
  const bundledPart = path.join(extensionPath, 'libexec', 'rcl', 'rclc-world');
  for (const file of [bundled, bundledPart]) {
    if (fs.existsSync(file) && !isExecutable(file)) {
      // A .vsix is a zip: an unpacker that drops the file mode leaves a program not executable.
      try {
        fs.chmodSync(file, 0o755);
      } catch {
        // the server: reported below as not found; the part: named by rcl.runtimeVerify's error
      }
    }
  }
  if (isExecutable(bundled)) {
    return { path: bundled, source: 'bundled', message: '' };
  }
  const found = onPath('rcl-lsp', searchPath);
  if (found) {
    return { path: found, source: 'PATH', message: '' };
  }
  return {
    source: 'none',
    message:
      'RCL: no language server found. This extension has no bundled rcl-lsp and there is none on PATH. ' +
      'Install the rcl package (it puts rcl-lsp in /usr/bin), or build it (cmake --build build --target rcl-lsp) and set rcl.server.path to build/bin/rcl-lsp, or put it on PATH, then run "RCL: Restart language server".',
  };
}
