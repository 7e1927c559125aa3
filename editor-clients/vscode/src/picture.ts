// The verification picture (the SVG rcl.runtimeVerify returns) in a webview beside the editor.
import * as path from 'path';
import * as vscode from 'vscode';
import type { VerifyResult } from './extension';

let panel: vscode.WebviewPanel | undefined;

function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c] as string);
}

// The SVG comes from our own server, but it is still shown as an image (data URI) so no
// script in it can run in the webview.
function pictureHtml(webview: vscode.Webview, title: string, result: VerifyResult): string {
  const svg = Buffer.from(result.svg ?? '', 'utf8').toString('base64');
  const diagnostics = (result.diagnostics ?? [])
    .map((d) => `<li>line ${escapeHtml(String(d.line ?? '?'))} ${escapeHtml(d.code ?? '')}: ${escapeHtml(d.message ?? '')}</li>`)
    .join('');
  return `<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="UTF-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src ${webview.cspSource} data:; style-src 'unsafe-inline';">
<meta name="viewport" content="width=device-width, initial-scale=1.0">
<title>${escapeHtml(title)}</title>
<style>
  body { font-family: var(--vscode-font-family); color: var(--vscode-foreground); }
  img.rcl-verify-picture { max-width: 100%; height: auto; background: white; }
  .status { font-weight: bold; }
</style>
</head>
<body>
<p class="status" id="rcl-verify-status">Verification: ${escapeHtml(result.status ?? 'unknown')}</p>
<img class="rcl-verify-picture" id="rcl-verify-picture" alt="verification picture" src="data:image/svg+xml;base64,${svg}">
${diagnostics ? `<ul>${diagnostics}</ul>` : ''}
</body>
</html>`;
}

export function showVerifyPicture(context: vscode.ExtensionContext, document: vscode.TextDocument, result: VerifyResult) {
  const title = `RCL verify: ${path.basename(document.uri.fsPath)}`;
  if (!panel) {
    panel = vscode.window.createWebviewPanel('rclVerifyPicture', title, { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true }, {
      enableScripts: false,
      localResourceRoots: [],
    });
    panel.onDidDispose(() => (panel = undefined), undefined, context.subscriptions);
  } else {
    panel.title = title;
    panel.reveal(vscode.ViewColumn.Beside, true);
  }
  panel.webview.html = pictureHtml(panel.webview, title, result);
}
