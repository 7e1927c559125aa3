#include "protocol/optional_features.h"

#include "analysis/folding.h"
#include "analysis/semantic_tokens.h"
#include "analysis/symbols.h"
#include "format/formatter.h"
#include "protocol/conversions.h"

#include <nlohmann/json.hpp>

namespace rcl::lsp {

namespace {

/// One edit replacing the whole text with its canonical layout; none when it already has it.
/// A program with syntax errors is left alone (null): its structure is not known.
Json formatting(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  const auto formatted = formatSource(snapshot->unit());
  if (!formatted) {
    return nullptr;
  }
  if (*formatted == snapshot->source().text()) {
    return Json::array();
  }
  const TextRange all{0, snapshot->source().size()};
  return Json::array(
      {{{"range", rangeJson(snapshot->source(), all, state.encoding)}, {"newText", *formatted}}});
}

/// The protocol's relative encoding: per token, line delta, start delta (from the previous
/// token on the same line), length, type, modifiers; columns in the negotiated units.
std::vector<uint32_t> encodeTokens(const Snapshot& snapshot, PositionEncoding encoding) {
  std::vector<uint32_t> data;
  Position previous;
  for (const SemanticToken& token : semanticTokens(snapshot.unit())) {
    const Position start = positionAt(snapshot.source(), token.offset, encoding);
    const Position end = positionAt(snapshot.source(), token.offset + token.length, encoding);
    if (end.line != start.line || end.character <= start.character) {
      continue; // never sent: the analysis promises one line, but a client would choke on it
    }
    data.push_back(start.line - previous.line);
    data.push_back(start.line == previous.line ? start.character - previous.character
                                               : start.character);
    data.push_back(end.character - start.character);
    data.push_back(static_cast<uint32_t>(token.type));
    data.push_back(token.modifiers);
    previous = start;
  }
  return data;
}

std::string remember(ServerState& state, const std::string& uri, std::vector<uint32_t> data) {
  std::string id = std::to_string(state.nextResultId++);
  state.sentTokens[uri] = {id, std::move(data)};
  return id;
}

Json semanticTokensFull(ServerState& state, const Json& params) {
  const std::string uri = documentUri(params);
  auto snapshot = state.snapshotOf(uri);
  std::vector<uint32_t> data = encodeTokens(*snapshot, state.encoding);
  Json result = {{"data", data}};
  result["resultId"] = remember(state, uri, std::move(data));
  return result;
}

/// One edit: what lies between the common prefix and the common suffix of the two arrays.
Json semanticTokensDelta(ServerState& state, const Json& params) {
  const std::string uri = documentUri(params);
  auto snapshot = state.snapshotOf(uri);
  std::vector<uint32_t> data = encodeTokens(*snapshot, state.encoding);
  const std::string previousId = params.at("previousResultId").get<std::string>();
  auto sent = state.sentTokens.find(uri);
  if (sent == state.sentTokens.end() || sent->second.resultId != previousId) {
    Json result = {{"data", data}};
    result["resultId"] = remember(state, uri, std::move(data));
    return result; // a full result answers a delta request whose base we no longer have
  }
  const std::vector<uint32_t>& old = sent->second.data;
  size_t prefix = 0;
  while (prefix < old.size() && prefix < data.size() && old[prefix] == data[prefix]) {
    ++prefix;
  }
  size_t suffix = 0;
  while (suffix < old.size() - prefix && suffix < data.size() - prefix &&
         old[old.size() - 1 - suffix] == data[data.size() - 1 - suffix]) {
    ++suffix;
  }
  Json edits = Json::array();
  if (prefix != old.size() || prefix != data.size()) {
    edits.push_back({{"start", prefix},
                     {"deleteCount", old.size() - prefix - suffix},
                     {"data", std::vector<uint32_t>(data.begin() + static_cast<long>(prefix),
                                                    data.end() - static_cast<long>(suffix))}});
  }
  Json result = {{"edits", std::move(edits)}};
  result["resultId"] = remember(state, uri, std::move(data));
  return result;
}

Json foldingRange(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  Json ranges = Json::array();
  for (const FoldingRange& r : foldingRanges(snapshot->unit())) {
    ranges.push_back({{"startLine", r.startLine},
                      {"endLine", r.endLine},
                      {"kind", r.kind == FoldingKind::Comment ? "comment" : "region"}});
  }
  return ranges;
}

Json symbolJson(const Snapshot& snapshot, const DocumentSymbol& symbol, PositionEncoding encoding) {
  Json json = {{"name", symbol.name.empty() ? std::string("?") : symbol.name},
               {"kind", lspSymbolKind(symbol.kind)},
               {"range", rangeJson(snapshot.source(), symbol.range, encoding)},
               {"selectionRange", rangeJson(snapshot.source(), symbol.selectionRange, encoding)}};
  if (!symbol.detail.empty()) {
    json["detail"] = symbol.detail;
  }
  if (!symbol.children.empty()) {
    Json children = Json::array();
    for (const DocumentSymbol& child : symbol.children) {
      children.push_back(symbolJson(snapshot, child, encoding));
    }
    json["children"] = std::move(children);
  }
  return json;
}

Json documentSymbol(ServerState& state, const Json& params) {
  auto snapshot = state.snapshotOf(documentUri(params));
  Json symbols = Json::array();
  for (const DocumentSymbol& symbol : documentSymbols(snapshot->unit())) {
    symbols.push_back(symbolJson(*snapshot, symbol, state.encoding));
  }
  return symbols;
}

} // namespace

void addOptionalFeatureHandlers(HandlerTable& table) {
  table.capabilities["documentFormattingProvider"] = true;
  table.requests["textDocument/formatting"] = formatting;
  Json types = Json::array();
  for (std::string_view name : semanticTokenTypeNames()) {
    types.push_back(std::string(name));
  }
  Json modifiers = Json::array();
  for (std::string_view name : semanticTokenModifierNames()) {
    modifiers.push_back(std::string(name));
  }
  table.capabilities["semanticTokensProvider"] = {
      {"legend", {{"tokenTypes", std::move(types)}, {"tokenModifiers", std::move(modifiers)}}},
      {"full", {{"delta", true}}},
      {"range", false}};
  table.requests["textDocument/semanticTokens/full"] = semanticTokensFull;
  table.requests["textDocument/semanticTokens/full/delta"] = semanticTokensDelta;
  table.capabilities["foldingRangeProvider"] = true;
  table.requests["textDocument/foldingRange"] = foldingRange;
  table.capabilities["documentSymbolProvider"] = true;
  table.requests["textDocument/documentSymbol"] = documentSymbol;
}

} // namespace rcl::lsp
