#pragma once
// Between the analysis API's types (byte offsets, compiler diagnostics) and LSP JSON. With
// transport/, the only place values cross into JSON.

#include "analysis/positions.h"
#include "analysis/snapshot.h"
#include "transport/json_value.h"

#include <string>
#include <vector>

namespace rcl::lsp {

Json toJson(Position position);
Json toJson(Range range);
/// {"line", "character"}; throws json exceptions (InvalidParams) when malformed.
Position positionFromJson(const Json& value);
Range rangeFromJson(const Json& value);

Json rangeJson(const SourceText& source, TextRange range, PositionEncoding encoding);
Json locationJson(const std::string& uri, const SourceText& source, TextRange range,
                  PositionEncoding encoding);

/// params.textDocument.uri.
std::string documentUri(const Json& params);
/// The byte offset of params.position in `snapshot`.
uint32_t positionOffset(const Snapshot& snapshot, const Json& params, PositionEncoding encoding);

/// An LSP Diagnostic: code, codeDescription (the docs entry), source "rcl", the message with
/// the hint on a second line, relatedInformation, tags (Unnecessary), and data holding the
/// fix-its (so a client can resolve quick fixes without asking).
Json diagnosticJson(const Snapshot& snapshot, const Diagnostic& diagnostic,
                    PositionEncoding encoding, const std::string& docsUri);
/// Every diagnostic of the snapshot, plus one S099 info when the cap dropped some, plus
/// `runtime` (the last rcl.runtimeVerify's, when still valid for this version).
Json diagnosticsJson(const Snapshot& snapshot, PositionEncoding encoding,
                     const std::string& docsUri, const std::vector<Diagnostic>* runtime = nullptr);

/// {"changes": {uri: [TextEdit...]}} replacing each range with its text.
Json workspaceEdit(const std::string& uri, const SourceText& source,
                   const std::vector<std::pair<TextRange, std::string>>& edits,
                   PositionEncoding encoding);

} // namespace rcl::lsp
