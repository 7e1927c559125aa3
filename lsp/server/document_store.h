#pragma once
// The open documents: their text and version as the editor last sent them, and the snapshot of
// the latest version, built when first asked for (so a burst of keystrokes compiles once).
// Used from the server's one worker thread only.

#include "analysis/positions.h"
#include "analysis/snapshot.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rcl::lsp {

/// One entry of textDocument/didChange: a range replaced by `text`, or (no range) the whole
/// document.
struct TextChange {
  std::optional<Range> range;
  std::string text;
};

enum class ChangeResult {
  Applied,
  NotOpen, // the document was never opened (or was closed)
  Stale,   // the version is not newer than the one held: ignored
};

class DocumentStore {
public:
  void open(const std::string& uri, int64_t version, std::string text);
  /// Applies `changes` in order, each against the text the previous one left.
  ChangeResult change(const std::string& uri, int64_t version,
                      const std::vector<TextChange>& changes, PositionEncoding encoding);
  bool close(const std::string& uri);

  bool isOpen(const std::string& uri) const { return documents_.count(uri) != 0; }
  std::optional<int64_t> version(const std::string& uri) const;
  std::vector<std::string> uris() const;

  /// The snapshot of the latest version, or null when the document is not open.
  std::shared_ptr<const Snapshot> snapshot(const std::string& uri);

  /// What snapshots are compiled with; changing it rebuilds every snapshot on demand.
  void setCompileSettings(std::shared_ptr<const CommandTable> commands, bool warnings);

private:
  struct Document {
    int64_t version = 0;
    std::string text;
    std::string path; // the file path for diagnostics (the URI when it names no file)
    std::shared_ptr<const Snapshot> snapshot; // of this version, or null until asked for
    /// The last snapshot built, of an older version, kept until the next one is built so that
    /// one can reuse its parse; null after a settings change.
    std::shared_ptr<const Snapshot> previous;
  };

  /// The text changed: its snapshot, if any, becomes the base of the next one.
  static void retire(Document& document);

  std::map<std::string, Document, std::less<>> documents_;
  std::shared_ptr<const CommandTable> commands_;
  bool warnings_ = true;
};

} // namespace rcl::lsp
