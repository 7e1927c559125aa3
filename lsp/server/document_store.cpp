#include "server/document_store.h"

#include "server/uri.h"

namespace rcl::lsp {

void DocumentStore::open(const std::string& uri, int64_t version, std::string text) {
  Document& document = documents_[uri];
  document.version = version;
  document.text = std::move(text);
  document.path = pathFromUri(uri).value_or(uri);
  document.snapshot.reset();
  document.previous.reset();
}

ChangeResult DocumentStore::change(const std::string& uri, int64_t version,
                                   const std::vector<TextChange>& changes,
                                   PositionEncoding encoding) {
  auto it = documents_.find(uri);
  if (it == documents_.end()) {
    return ChangeResult::NotOpen;
  }
  Document& document = it->second;
  if (version <= document.version) {
    return ChangeResult::Stale;
  }
  for (const TextChange& change : changes) {
    if (!change.range) {
      document.text = change.text;
      continue;
    }
    // The line index of the text as it is now: a snapshot holds one until the text changes.
    const bool current = document.snapshot != nullptr;
    const SourceText fresh = current ? SourceText() : SourceText("", document.text);
    const SourceText& source = current ? document.snapshot->source() : fresh;
    const TextRange bytes = byteRange(source, *change.range, encoding);
    document.text.replace(bytes.begin, bytes.size(), change.text);
    retire(document);
  }
  document.version = version;
  retire(document);
  return ChangeResult::Applied;
}

void DocumentStore::retire(Document& document) {
  if (document.snapshot) {
    document.previous = std::move(document.snapshot);
  }
  document.snapshot.reset();
}

bool DocumentStore::close(const std::string& uri) {
  return documents_.erase(uri) != 0;
}

std::optional<int64_t> DocumentStore::version(const std::string& uri) const {
  auto it = documents_.find(uri);
  if (it == documents_.end()) {
    return std::nullopt;
  }
  return it->second.version;
}

std::vector<std::string> DocumentStore::uris() const {
  std::vector<std::string> result;
  for (const auto& [uri, document] : documents_) {
    result.push_back(uri);
  }
  return result;
}

std::shared_ptr<const Snapshot> DocumentStore::snapshot(const std::string& uri) {
  auto it = documents_.find(uri);
  if (it == documents_.end()) {
    return nullptr;
  }
  Document& document = it->second;
  if (!document.snapshot) {
    document.snapshot = buildSnapshot(uri, document.path, document.version, document.text,
                                      commands_, warnings_, document.previous.get());
    document.previous.reset(); // the new one is the base of the next
  }
  return document.snapshot;
}

void DocumentStore::setCompileSettings(std::shared_ptr<const CommandTable> commands,
                                       bool warnings) {
  commands_ = std::move(commands);
  warnings_ = warnings;
  for (auto& [uri, document] : documents_) {
    document.snapshot.reset();
    document.previous.reset(); // compiled with other settings: not a base (another table)
  }
}

} // namespace rcl::lsp
