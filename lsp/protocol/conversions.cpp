#include "protocol/conversions.h"

#include "analysis/diagnostic_links.h"
#include "protocol/protocol_error.h"

#include <nlohmann/json.hpp>

namespace rcl::lsp {

Json toJson(Position position) {
  return {{"line", position.line}, {"character", position.character}};
}

Json toJson(Range range) {
  return {{"start", toJson(range.start)}, {"end", toJson(range.end)}};
}

Position positionFromJson(const Json& value) {
  const auto line = value.at("line").get<int64_t>();
  const auto character = value.at("character").get<int64_t>();
  if (line < 0 || character < 0 || line > UINT32_MAX || character > UINT32_MAX) {
    throw ProtocolError(ErrorCode::InvalidParams, "a position's line and character are uintegers");
  }
  return {static_cast<uint32_t>(line), static_cast<uint32_t>(character)};
}

Range rangeFromJson(const Json& value) {
  return {positionFromJson(value.at("start")), positionFromJson(value.at("end"))};
}

Json rangeJson(const SourceText& source, TextRange range, PositionEncoding encoding) {
  return toJson(rangeOf(source, range, encoding));
}

Json locationJson(const std::string& uri, const SourceText& source, TextRange range,
                  PositionEncoding encoding) {
  return {{"uri", uri}, {"range", rangeJson(source, range, encoding)}};
}

std::string documentUri(const Json& params) {
  return params.at("textDocument").at("uri").get<std::string>();
}

uint32_t positionOffset(const Snapshot& snapshot, const Json& params, PositionEncoding encoding) {
  return offsetAt(snapshot.source(), positionFromJson(params.at("position")), encoding);
}

namespace {

int severityNumber(Severity severity) {
  switch (severity) {
  case Severity::Error:
    return 1;
  case Severity::Warning:
    return 2;
  case Severity::Info:
    return 3;
  }
  return 1;
}

} // namespace

Json diagnosticJson(const Snapshot& snapshot, const Diagnostic& diagnostic,
                    PositionEncoding encoding, const std::string& docsUri) {
  const SourceText& source = snapshot.source();
  std::string message = diagnostic.message;
  if (!diagnostic.hint.empty()) {
    message += "\nhint: " + diagnostic.hint;
  }
  Json json = {{"range", rangeJson(source, diagnostic.range, encoding)},
               {"severity", severityNumber(diagnostic.severity)},
               {"code", diagnostic.code},
               {"source", "rcl"},
               {"message", message}};
  if (!docsUri.empty()) {
    json["codeDescription"] = {{"href", diagnosticDocsLink(docsUri, diagnostic.code)}};
  }
  if (!diagnostic.related.empty()) {
    Json related = Json::array();
    for (const RelatedLocation& r : diagnostic.related) {
      related.push_back({{"location", locationJson(snapshot.uri, source, r.range, encoding)},
                         {"message", r.message}});
    }
    json["relatedInformation"] = std::move(related);
  }
  if (diagnostic.unnecessary) {
    json["tags"] = Json::array({1});
  }
  Json data = {{"phase", std::string(toString(diagnostic.phase))}};
  if (!diagnostic.fixes.empty()) {
    Json fixes = Json::array();
    for (const FixIt& fix : diagnostic.fixes) {
      fixes.push_back({{"title", fix.title},
                       {"range", rangeJson(source, fix.range, encoding)},
                       {"newText", fix.newText}});
    }
    data["fixes"] = std::move(fixes);
  }
  json["data"] = std::move(data);
  return json;
}

Json diagnosticsJson(const Snapshot& snapshot, PositionEncoding encoding,
                     const std::string& docsUri, const std::vector<Diagnostic>* runtime) {
  const Compilation& unit = snapshot.unit();
  Json list = Json::array();
  for (const Diagnostic& diagnostic : unit.diagnostics()) {
    list.push_back(diagnosticJson(snapshot, diagnostic, encoding, docsUri));
  }
  if (unit.omitted().total() > 0) {
    list.push_back(diagnosticJson(snapshot, tooManyDiagnostics(unit.source(), unit.omitted()),
                                  encoding, docsUri));
  }
  if (runtime != nullptr) {
    for (const Diagnostic& diagnostic : *runtime) {
      list.push_back(diagnosticJson(snapshot, diagnostic, encoding, docsUri));
    }
  }
  return list;
}

Json workspaceEdit(const std::string& uri, const SourceText& source,
                   const std::vector<std::pair<TextRange, std::string>>& edits,
                   PositionEncoding encoding) {
  Json list = Json::array();
  for (const auto& [range, text] : edits) {
    list.push_back({{"range", rangeJson(source, range, encoding)}, {"newText", text}});
  }
  return {{"changes", {{uri, std::move(list)}}}};
}

} // namespace rcl::lsp
