// The requests about a position or range of one document: hover, completion, signature help,
// definition, references, rename, code actions, inlay hints. Each converts positions, calls
// the analysis API and converts the answer back.
#include "analysis/code_actions.h"
#include "analysis/completion.h"
#include "analysis/hover.h"
#include "analysis/inlay_hints.h"
#include "analysis/navigation.h"
#include "analysis/signature_help.h"
#include "protocol/conversions.h"
#include "protocol/protocol_error.h"
#include "protocol/server_state.h"

#include <nlohmann/json.hpp>

namespace rcl::lsp {

namespace {

DocFormat docFormat(bool markdown) {
  return markdown ? DocFormat::Markdown : DocFormat::PlainText;
}

/// MarkupContent of `text`, written in `format`.
Json markup(DocFormat format, std::string text) {
  return {{"kind", format == DocFormat::Markdown ? "markdown" : "plaintext"},
          {"value", std::move(text)}};
}

Json handleHover(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const DocFormat format = docFormat(state.client.markdownHover);
  auto info =
      lsp::hover(snapshot->unit(), positionOffset(*snapshot, params, state.encoding), format);
  if (!info) {
    return nullptr;
  }
  return {{"contents", markup(format, std::move(info->text))},
          {"range", rangeJson(snapshot->source(), info->range, state.encoding)}};
}

int completionKind(CompletionKind kind) {
  switch (kind) {
  case CompletionKind::Keyword:
    return 14;
  case CompletionKind::Command:
  case CompletionKind::Query:
    return 3; // Function
  case CompletionKind::Variable:
    return 6;
  case CompletionKind::Object:
    return 12; // Value
  }
  return 1;
}

/// Sorted by what is most likely wanted: variables, commands, keywords, in table order.
std::string sortText(CompletionKind kind, size_t index) {
  const char group = kind == CompletionKind::Object     ? '0'
                     : kind == CompletionKind::Variable ? '1'
                     : kind == CompletionKind::Keyword  ? '3'
                                                        : '2';
  std::string number = std::to_string(index);
  return std::string(1, group) + std::string(6 - std::min<size_t>(6, number.size()), '0') + number;
}

Json handleCompletion(ServerState& state, const Json& params) {
  const std::string uri = documentUri(params);
  auto snapshot = state.snapshotOf(uri);
  const uint32_t offset = positionOffset(*snapshot, params, state.encoding);
  const DocFormat format = docFormat(state.client.markdownCompletion);
  const CompletionResult result =
      complete(snapshot->unit(), offset,
               state.worlds.objectNames(snapshot->source().path(), state.settings), format);
  const Json range = rangeJson(snapshot->source(), result.replace, state.encoding);
  Json items = Json::array();
  for (size_t i = 0; i < result.candidates.size(); ++i) {
    const CompletionCandidate& c = result.candidates[i];
    const bool snippet = state.client.snippets && !c.snippet.empty();
    Json item = {{"label", c.label},
                 {"kind", completionKind(c.kind)},
                 {"sortText", sortText(c.kind, i)},
                 {"insertTextFormat", snippet ? 2 : 1},
                 {"textEdit", {{"range", range}, {"newText", snippet ? c.snippet : c.plainText}}}};
    if (!c.detail.empty()) {
      item["detail"] = c.detail;
    }
    if (!c.documentation.empty()) {
      item["documentation"] = markup(format, c.documentation);
    }
    items.push_back(std::move(item));
  }
  return {{"isIncomplete", false}, {"items", std::move(items)}};
}

Json handleSignatureHelp(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const DocFormat format = docFormat(state.client.markdownSignature);
  const auto info = lsp::signatureHelp(snapshot->unit(),
                                       positionOffset(*snapshot, params, state.encoding), format);
  if (!info) {
    return nullptr;
  }
  // A plain string is plain text in LSP; Markdown needs a MarkupContent.
  const auto documentation = [&](const std::string& text) {
    return format == DocFormat::Markdown ? markup(format, text) : Json(text);
  };
  Json parameters = Json::array();
  for (const SignatureParameter& p : info->parameters) {
    parameters.push_back({{"label", Json::array({p.label.first, p.label.second})},
                          {"documentation", documentation(p.documentation)}});
  }
  return {{"signatures", Json::array({{{"label", info->label},
                                       {"documentation", documentation(info->documentation)},
                                       {"parameters", std::move(parameters)}}})},
          {"activeSignature", 0},
          {"activeParameter", info->activeParameter}};
}

Json locations(const Snapshot& snapshot, const std::vector<TextRange>& ranges,
               PositionEncoding encoding) {
  Json list = Json::array();
  for (const TextRange& range : ranges) {
    list.push_back(locationJson(snapshot.uri, snapshot.source(), range, encoding));
  }
  return list;
}

Json handleDefinition(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const auto ranges =
      definitions(snapshot->unit(), positionOffset(*snapshot, params, state.encoding));
  if (ranges.empty()) {
    return nullptr;
  }
  return locations(*snapshot, ranges, state.encoding);
}

Json handleReferences(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  bool includeDeclaration = true;
  if (params.contains("context")) {
    includeDeclaration = params.at("context").at("includeDeclaration").get<bool>();
  }
  return locations(*snapshot,
                   lsp::references(snapshot->unit(),
                                   positionOffset(*snapshot, params, state.encoding),
                                   includeDeclaration),
                   state.encoding);
}

Json handlePrepareRename(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const auto range =
      lsp::prepareRename(snapshot->unit(), positionOffset(*snapshot, params, state.encoding));
  if (!range) {
    return nullptr;
  }
  return {{"range", rangeJson(snapshot->source(), *range, state.encoding)},
          {"placeholder", std::string(snapshot->source().slice(*range))}};
}

Json handleRename(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const RenameResult result =
      lsp::rename(snapshot->unit(), positionOffset(*snapshot, params, state.encoding),
                  params.at("newName").get<std::string>());
  if (!result.error.empty()) {
    throw ProtocolError(ErrorCode::RequestFailed, result.error);
  }
  std::vector<std::pair<TextRange, std::string>> edits;
  for (const TextRange& range : result.edits) {
    edits.emplace_back(range, params.at("newName").get<std::string>());
  }
  return workspaceEdit(snapshot->uri, snapshot->source(), edits, state.encoding);
}

Json handleCodeAction(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  if (params.contains("context") && params["context"].contains("only")) {
    bool wanted = false;
    for (const Json& kind : params["context"]["only"]) {
      const std::string k = kind.get<std::string>();
      wanted = wanted || k == "quickfix" || k.empty();
    }
    if (!wanted) {
      return Json::array();
    }
  }
  const TextRange range =
      byteRange(snapshot->source(), rangeFromJson(params.at("range")), state.encoding);
  Json actions = Json::array();
  std::vector<QuickFix> fixes = quickFixes(snapshot->unit(), range);
  if (const auto* runtime = state.runtimeDiagnostics(snapshot->uri, snapshot->version)) {
    for (QuickFix& fix : quickFixes(*runtime, range)) {
      fixes.push_back(std::move(fix));
    }
  }
  for (const QuickFix& fix : fixes) {
    std::vector<std::pair<TextRange, std::string>> edits;
    for (const FixIt& edit : fix.edits) {
      edits.emplace_back(edit.range, edit.newText);
    }
    actions.push_back(
        {{"title", fix.title},
         {"kind", "quickfix"},
         {"diagnostics", Json::array({diagnosticJson(*snapshot, *fix.diagnostic, state.encoding,
                                                     state.docsUri())})},
         {"isPreferred", fix.preferred},
         {"edit", workspaceEdit(snapshot->uri, snapshot->source(), edits, state.encoding)}});
  }
  return actions;
}

Json handleInlayHint(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const TextRange range =
      byteRange(snapshot->source(), rangeFromJson(params.at("range")), state.encoding);
  Json hints = Json::array();
  for (const InlayHintInfo& hint : inlayHints(snapshot->unit(), range)) {
    const bool parameter = hint.kind == InlayHintKind::Parameter;
    hints.push_back(
        {{"position", toJson(positionAt(snapshot->source(), hint.offset, state.encoding))},
         {"label", hint.label},
         {"kind", parameter ? 2 : 1},
         {"paddingRight", parameter}});
  }
  return hints;
}

} // namespace

void addLanguageFeatureHandlers(HandlerTable& table) {
  table.capabilities["hoverProvider"] = true;
  table.requests["textDocument/hover"] = handleHover;
  // '"': object names after approach/grasp/get_objects.
  table.capabilities["completionProvider"] = {{"triggerCharacters", Json::array({"\""})},
                                              {"resolveProvider", false}};
  table.requests["textDocument/completion"] = handleCompletion;
  table.capabilities["signatureHelpProvider"] = {
      {"triggerCharacters", Json::array({" ", "(", ","})},
      {"retriggerCharacters", Json::array({","})}};
  table.requests["textDocument/signatureHelp"] = handleSignatureHelp;
  table.capabilities["definitionProvider"] = true;
  table.requests["textDocument/definition"] = handleDefinition;
  table.capabilities["referencesProvider"] = true;
  table.requests["textDocument/references"] = handleReferences;
  table.capabilities["renameProvider"] = {{"prepareProvider", true}};
  table.requests["textDocument/prepareRename"] = handlePrepareRename;
  table.requests["textDocument/rename"] = handleRename;
  table.capabilities["codeActionProvider"] = {{"codeActionKinds", Json::array({"quickfix"})}};
  table.requests["textDocument/codeAction"] = handleCodeAction;
  table.capabilities["inlayHintProvider"] = true;
  table.requests["textDocument/inlayHint"] = handleInlayHint;
}

} // namespace rcl::lsp
