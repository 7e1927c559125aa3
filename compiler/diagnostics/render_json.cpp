// The JSON renderer (render.h, "JSON"; spec section 7).

#include "diagnostics/render_json.h"

#include "diagnostics/render_text.h"

namespace rcl {
namespace {

using Json = nlohmann::ordered_json;

class JsonWriter {
public:
  explicit JsonWriter(const SourceText& source) : source_(source), positions_(source) {}

  Json diagnostic(const Diagnostic& d) {
    Json j = Json::object();
    j["phase"] = std::string(toString(d.phase));
    j["severity"] = std::string(toString(d.severity));
    j["code"] = render::validUtf8(d.code);
    position(j, d.range);
    j["message"] = render::validUtf8(d.message);
    j["fragment"] = render::fragmentOf(source_, d.range);
    if (!d.hint.empty()) {
      j["hint"] = render::validUtf8(d.hint);
    }
    if (!d.fixes.empty()) {
      Json fixes = Json::array();
      for (const FixIt& fix : d.fixes) {
        Json f = Json::object();
        f["title"] = render::validUtf8(fix.title);
        position(f, fix.range);
        f["newText"] = render::validUtf8(fix.newText);
        fixes.push_back(std::move(f));
      }
      j["fixes"] = std::move(fixes);
    }
    if (!d.related.empty()) {
      Json related = Json::array();
      for (const RelatedLocation& r : d.related) {
        Json entry = Json::object();
        position(entry, r.range);
        entry["message"] = render::validUtf8(r.message);
        related.push_back(std::move(entry));
      }
      j["related"] = std::move(related);
    }
    if (d.unnecessary) {
      j["unnecessary"] = true;
    }
    return j;
  }

private:
  void position(Json& j, TextRange range) {
    range = render::clampRange(source_, range);
    const LineColumn begin = positions_.at(range.begin);
    const LineColumn end = positions_.at(range.end);
    j["line"] = begin.line;
    j["column"] = begin.column;
    j["endLine"] = end.line;
    j["endColumn"] = end.column;
  }

  const SourceText& source_;
  render::PositionMap positions_;
};

std::string dump(const Json& j, int indent) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace

nlohmann::ordered_json diagnosticToJson(const SourceText& source, const Diagnostic& diagnostic) {
  return JsonWriter(source).diagnostic(diagnostic);
}

nlohmann::ordered_json fileToJson(const FileDiagnostics& file) {
  JsonWriter writer(file.source);
  Json diagnostics = Json::array();
  for (const Diagnostic* d : render::sortedView(file.diagnostics)) {
    diagnostics.push_back(writer.diagnostic(*d));
  }
  Json j = Json::object();
  j["file"] = render::validUtf8(file.source.path());
  j["diagnostics"] = std::move(diagnostics);
  if (file.omitted.total() > 0) {
    j["omitted"] = file.omitted.total();
  }
  return j;
}

nlohmann::ordered_json filesToJson(const std::vector<FileDiagnostics>& files) {
  if (files.size() == 1) {
    return fileToJson(files.front());
  }
  Json list = Json::array();
  for (const FileDiagnostics& file : files) {
    list.push_back(fileToJson(file));
  }
  Json j = Json::object();
  j["files"] = std::move(list);
  return j;
}

std::string renderJson(const FileDiagnostics& file, int indent) {
  return dump(fileToJson(file), indent);
}

std::string renderJson(const SourceText& source, const std::vector<Diagnostic>& diagnostics,
                       int indent) {
  return renderJson(FileDiagnostics{source, diagnostics}, indent);
}

std::string renderJsonFiles(const std::vector<FileDiagnostics>& files, int indent) {
  return dump(filesToJson(files), indent);
}

} // namespace rcl
