// The top-level walk of the analysis: a checkpoint after each top-level statement
// (sema/checkpoints.h), and, given the analysis of the text before an edit, the reuse of its
// checkpoints for the statements the edit did not touch (the decisions are in analyzer.h, at
// PreviousAnalysis's analyse()).
//
// Why reusing a statement is the same as analysing it: the analysis of a top-level statement
// reads (a) its own tree, (b) the text of the lines it is on (fix-its remove whole lines and
// insert before a line's indentation), (c) the state at the boundary before it (the variables'
// VarStates, the CommandState, reachability and whether a dead run was reported; nothing else
// is open at the top level: no arm, no loop, an empty undo log), (d) the names assigned anywhere
// and the command table, and (e) the budgets it spends. A statement is reused only when (a) the
// parser copied it, (b) the edit is off its lines, (c) the state before it equals the previous
// run's there, offsets moved by the edit, (d) the set is the same (else there is no reuse at
// all), and (e) the budgets suffice (else the run is abandoned and done afresh). Its checkpoint
// says what it did to the state, so the state after it is the previous run's too.
#include "diagnostics/codes.h"
#include "sema/checkpoints.h"

#include <algorithm>
#include <cstring>

namespace rcl::sema {

std::string_view StringPool::intern(std::string_view text) {
  if (const auto it = index_.find(text); it != index_.end()) {
    return *it;
  }
  bytes_ += text.size() + sizeof(std::string);
  const std::string_view kept = strings_.emplace_back(text);
  index_.insert(kept);
  return kept;
}

std::span<const std::optional<double>>
StringPool::intern(std::span<const std::optional<double>> tuple) {
  if (tuple.empty()) {
    return {};
  }
  bytes_ += tuple.size() * sizeof(std::optional<double>) + sizeof(std::vector<int>);
  return tuples_.emplace_back(tuple.begin(), tuple.end());
}

Value StringPool::intern(const Value& value) {
  Value kept = value;
  if (value.string) {
    kept.string = intern(*value.string);
  }
  kept.elements = intern(value.elements);
  return kept;
}

/// The edit between two texts as one replaced range: the common prefix and suffix stay, and a
/// position of the old text moves by `delta` after it. A position inside it has no counterpart.
struct EditMap {
  uint32_t prefix = 0; // bytes the same from the start
  uint32_t oldEnd = 0; // the old text's edited range is [prefix, oldEnd)
  uint32_t newEnd = 0; // the new text's is [prefix, newEnd)
  int64_t delta = 0;
  int64_t lineDelta = 0; // lines added (or removed, negative)

  bool position(uint32_t& p) const {
    if (p == kNone || p < prefix) {
      return true;
    }
    if (p >= oldEnd) {
      p = static_cast<uint32_t>(p + delta);
      return true;
    }
    return false;
  }
  bool range(TextRange& r) const {
    if (r.begin < prefix) {
      return r.end <= prefix;
    }
    if (r.begin >= oldEnd) {
      r.begin = static_cast<uint32_t>(r.begin + delta);
      r.end = static_cast<uint32_t>(r.end + delta);
      return true;
    }
    return false;
  }
  bool path(MissingPath& m) const {
    return position(m.at) && position(m.loop) && position(m.place);
  }
  bool state(VarState& s) const { return position(s.lastDefinition); }
  bool diagnostic(Diagnostic& d) const {
    if (!range(d.range)) {
      return false;
    }
    for (FixIt& f : d.fixes) {
      if (!range(f.range)) {
        return false;
      }
    }
    for (RelatedLocation& r : d.related) {
      if (!range(r.range)) {
        return false;
      }
    }
    return true;
  }
};

namespace {

EditMap editBetween(const SourceText& before, const SourceText& after) {
  // Compared a block at a time (memcmp is vectorised): byte by byte this was a tenth of a
  // keystroke's analysis at 10k lines.
  constexpr size_t kBlock = 256;
  const std::string_view a = before.text();
  const std::string_view b = after.text();
  const size_t shorter = std::min(a.size(), b.size());
  size_t prefix = 0;
  while (prefix + kBlock <= shorter &&
         std::memcmp(a.data() + prefix, b.data() + prefix, kBlock) == 0) {
    prefix += kBlock;
  }
  while (prefix < shorter && a[prefix] == b[prefix]) {
    ++prefix;
  }
  const size_t most = shorter - prefix;
  size_t suffix = 0;
  while (suffix + kBlock <= most &&
         std::memcmp(a.data() + a.size() - suffix - kBlock, b.data() + b.size() - suffix - kBlock,
                     kBlock) == 0) {
    suffix += kBlock;
  }
  while (suffix < most && a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix]) {
    ++suffix;
  }
  EditMap edit;
  edit.prefix = static_cast<uint32_t>(prefix);
  edit.oldEnd = static_cast<uint32_t>(a.size() - suffix);
  edit.newEnd = static_cast<uint32_t>(b.size() - suffix);
  edit.delta = static_cast<int64_t>(b.size()) - static_cast<int64_t>(a.size());
  edit.lineDelta =
      static_cast<int64_t>(after.lineCount()) - static_cast<int64_t>(before.lineCount());
  return edit;
}

/// The lines `s` is on, up to the start of the next line, are off the edit (with one byte to
/// spare on either side, so a line break the edit joins or splits counts as touched).
bool linesUntouched(const SourceText& source, const Node* s, const EditMap& edit) {
  const uint32_t first = source.lineStart(source.lineOf(s->range.begin));
  const uint32_t lastLine = source.lineOf(s->range.end);
  const uint32_t end = lastLine + 1 < source.lineCount() ? source.lineStart(lastLine + 1)
                                                         : static_cast<uint32_t>(source.size());
  return end < edit.prefix || first > edit.newEnd;
}

/// Where statement k's entries begin in each of the checkpoints' vectors.
struct Begins {
  uint32_t touched = 0, writes = 0, facts = 0, clean = 0, guesses = 0, diagnostics = 0, missing = 0;
};

Begins beginsOf(const Checkpoints& c, size_t k) {
  if (k == 0) {
    return {};
  }
  const StatementCheckpoint& p = c.statements[k - 1];
  return {p.touchedEnd, p.writesEnd,      p.factsEnd,  p.cleanEnd,
          p.guessesEnd, p.diagnosticsEnd, p.missingEnd};
}

} // namespace

// --- recording -------------------------------------------------------------------------------

void Analyzer::touch(uint32_t var) {
  if (touchMark_[var] != statementNumber_) {
    touchMark_[var] = statementNumber_;
    out_->touched.push_back(var);
  }
}

void Analyzer::recordWrite(uint32_t var, const VarState& state) {
  if (comparing_) {
    // Comparing with the previous run: keep this run's value at the last equal boundary.
    sizeComparison();
    if (savedEpoch_[var] != epoch_) {
      savedEpoch_[var] = epoch_;
      saved_[var] = vars_[var];
    }
  }
  VarState kept = state;
  kept.value = out_->pool->intern(state.value);
  out_->writes.push_back({var, std::move(kept)});
}

void Analyzer::recordFact(uint32_t var, TextRange range, Type type, bool definition) {
  if (inStatement_) {
    out_->facts.push_back({var, range, type, definition});
  }
}

void Analyzer::recordClean(uint32_t var) {
  if (inStatement_) {
    out_->clean.push_back(var);
  }
}

void Analyzer::recordGuess(std::string_view name) {
  if (inStatement_) {
    out_->guesses.push_back(out_->pool->intern(name));
  }
}

void Analyzer::recordDiagnostic(const Diagnostic& d) {
  if (!inStatement_ || !checkpointsUsable_) {
    return;
  }
  if (out_->diagnostics.size() >= kMaxSemanticDiagnostics) {
    // The cap chooses among them: a statement's own list would not be the whole story.
    checkpointsUsable_ = false;
    out_->diagnostics.clear();
    return;
  }
  out_->diagnostics.push_back(d);
}

void Analyzer::beginCheckpoint() {
  ++statementNumber_;
  inStatement_ = true;
  mentionsLines_ = false;
  statementSpellingStart_ = spellingBudget_;
  statementStoreStart_ = store_.stringBytes();
}

void Analyzer::endCheckpoint(TextRange range, bool reportedHere) {
  inStatement_ = false;
  StatementCheckpoint c;
  c.range = range;
  c.touchedEnd = static_cast<uint32_t>(out_->touched.size());
  c.writesEnd = static_cast<uint32_t>(out_->writes.size());
  c.factsEnd = static_cast<uint32_t>(out_->facts.size());
  c.cleanEnd = static_cast<uint32_t>(out_->clean.size());
  c.guessesEnd = static_cast<uint32_t>(out_->guesses.size());
  c.diagnosticsEnd = static_cast<uint32_t>(out_->diagnostics.size());
  out_->missing.insert(out_->missing.end(), ran_.missing.begin(), ran_.missing.end());
  c.missingEnd = static_cast<uint32_t>(out_->missing.size());
  c.ranMust = ran_.must;
  c.ranMay = ran_.may;
  c.spelling = static_cast<uint32_t>(statementSpellingStart_ - spellingBudget_);
  c.storeBytes = static_cast<uint32_t>(store_.stringBytes() - statementStoreStart_);
  c.alive = alive_;
  c.unreachableReported = reportedHere;
  c.mentionsLines = mentionsLines_;
  out_->statements.push_back(c);
}

void Analyzer::freshStatement(const Node* s, bool& reportedHere) {
  beginCheckpoint();
  if (!alive_) {
    // As block() does: one M102 per run of statements that can never run.
    if (!reportedHere && warnings_) {
      reportUnreachable(s);
    }
    reportedHere = true;
  } else {
    statement(s, 0);
  }
  endCheckpoint(s->range, reportedHere);
}

// --- comparing with the previous run -----------------------------------------------------------

void Analyzer::sizeComparison() {
  const size_t n = vars_.size();
  if (shadowEpoch_.size() < n) {
    shadowEpoch_.resize(n, 0);
    savedEpoch_.resize(n, 0);
    differsEpoch_.resize(n, 0);
    shadow_.resize(n);
    saved_.resize(n);
  }
}

void Analyzer::resetComparison() {
  ++epoch_;
  differing_ = 0;
}

const VarState& Analyzer::previousState(uint32_t var) const {
  if (shadowEpoch_[var] == epoch_) {
    return shadow_[var];
  }
  return savedEpoch_[var] == epoch_ ? saved_[var] : vars_[var];
}

void Analyzer::compareVar(uint32_t var) {
  sizeComparison();
  const bool differs = !(previousState(var) == vars_[var]);
  const bool differed = differsEpoch_[var] == epoch_;
  if (differs && !differed) {
    differsEpoch_[var] = epoch_;
    ++differing_;
  } else if (!differs && differed) {
    differsEpoch_[var] = 0;
    --differing_;
  }
}

uint32_t Analyzer::mappedVar(const Checkpoints& old, uint32_t var) {
  if (oldToNew_[var] == kNone) {
    // Named from the pool: the previous text does not outlive this run.
    oldToNew_[var] = varId(out_->pool->intern(old.names[var]));
  }
  return oldToNew_[var];
}

bool Analyzer::advancePrevious(const Checkpoints& old, size_t k, const EditMap& edit) {
  const Begins b = beginsOf(old, k);
  for (uint32_t i = b.writes; i < old.statements[k].writesEnd; ++i) {
    const VarWrite& w = old.writes[i];
    uint32_t var = oldToNew_[w.var];
    if (var == kNone) {
      const auto it = ids_.find(old.names[w.var]);
      if (it == ids_.end()) {
        return false; // a variable this run has not met yet: not comparable
      }
      var = it->second;
    }
    VarState state = w.state;
    if (!edit.state(state)) {
      return false;
    }
    sizeComparison();
    shadowEpoch_[var] = epoch_;
    shadow_[var] = std::move(state);
    compareVar(var);
  }
  return true;
}

bool Analyzer::sameCommandState(const Checkpoints& old, size_t boundary, const EditMap& edit,
                                bool reportedHere) const {
  if (boundary == 0) {
    return ran_.must == 0 && ran_.may == 0 && ran_.missing.empty() && alive_ && !reportedHere;
  }
  const StatementCheckpoint& c = old.statements[boundary - 1];
  if (c.ranMust != ran_.must || c.ranMay != ran_.may || c.alive != alive_ ||
      c.unreachableReported != reportedHere) {
    return false;
  }
  const uint32_t begin = beginsOf(old, boundary - 1).missing;
  if (c.missingEnd - begin != ran_.missing.size()) {
    return false;
  }
  for (uint32_t i = begin; i < c.missingEnd; ++i) {
    std::pair<uint16_t, MissingPath> entry = old.missing[i];
    if (!edit.path(entry.second) || !(entry == ran_.missing[i - begin])) {
      return false;
    }
  }
  return true;
}

// --- reusing a statement -----------------------------------------------------------------------

bool Analyzer::replayStatement(const Checkpoints& old, size_t k, const EditMap& edit,
                               bool& reportedHere) {
  const StatementCheckpoint& c = old.statements[k];
  const Begins b = beginsOf(old, k);
  // Everything is moved first, so nothing changes when a position is inside the edit.
  thread_local std::vector<VarState> writes;
  thread_local std::vector<Diagnostic> diagnostics;
  thread_local std::vector<NameFact> facts;
  writes.clear();
  diagnostics.clear();
  facts.clear();
  for (uint32_t i = b.writes; i < c.writesEnd; ++i) {
    writes.push_back(old.writes[i].state);
    if (!edit.state(writes.back())) {
      return false;
    }
  }
  for (uint32_t i = b.facts; i < c.factsEnd; ++i) {
    facts.push_back(old.facts[i]);
    if (!edit.range(facts.back().range)) {
      return false;
    }
  }
  for (uint32_t i = b.diagnostics; i < c.diagnosticsEnd; ++i) {
    diagnostics.push_back(old.diagnostics[i]);
    if (!edit.diagnostic(diagnostics.back())) {
      return false;
    }
  }
  CommandState ran{c.ranMust, c.ranMay, {}};
  for (uint32_t i = b.missing; i < c.missingEnd; ++i) {
    ran.missing.push_back(old.missing[i]);
    if (!edit.path(ran.missing.back().second)) {
      return false;
    }
  }
  if (c.spelling > spellingBudget_ || !store_.charge(c.storeBytes)) {
    abandoned_ = true; // a full analysis would have run out here: do that one
    return false;
  }
  beginCheckpoint();
  spellingBudget_ -= c.spelling;
  for (uint32_t i = b.touched; i < c.touchedEnd; ++i) {
    touch(mappedVar(old, old.touched[i]));
  }
  for (uint32_t i = b.writes; i < c.writesEnd; ++i) {
    const uint32_t var = mappedVar(old, old.writes[i].var);
    out_->writes.push_back({var, writes[i - b.writes]});
    vars_[var] = writes[i - b.writes];
  }
  for (NameFact& f : facts) {
    f.var = mappedVar(old, f.var);
    VariableInfo& info = model_.variables[f.var];
    if (f.definition) {
      info.type = info.definitions.empty() ? f.type : join(info.type, f.type);
      info.definitions.push_back(f.range);
    } else {
      info.uses.push_back(f.range);
    }
    model_.nameTypes.add(f.range.begin, f.type);
    out_->facts.push_back(f);
  }
  for (uint32_t i = b.clean; i < c.cleanEnd; ++i) {
    const uint32_t var = mappedVar(old, old.clean[i]);
    cleanlyDefined_[var] = true;
    out_->clean.push_back(var);
  }
  for (uint32_t i = b.guesses; i < c.guessesEnd; ++i) {
    readAnywhere_.insert(old.guesses[i]);
    out_->guesses.push_back(old.guesses[i]);
  }
  for (Diagnostic& d : diagnostics) {
    keep(std::move(d));
  }
  ran_ = std::move(ran);
  alive_ = c.alive;
  reportedHere = c.unreachableReported;
  mentionsLines_ = c.mentionsLines;
  // endCheckpoint counts what this statement spent: what the reused one did.
  statementSpellingStart_ = spellingBudget_ + c.spelling;
  statementStoreStart_ = store_.stringBytes() - c.storeBytes;
  // The statement's range in this text (the edit map moved the old one onto it).
  TextRange range = c.range;
  edit.range(range);
  endCheckpoint(range, reportedHere);
  ++model_.reusedStatements;
  return true;
}

// --- the walk --------------------------------------------------------------------------------

void Analyzer::topLevel(const Node* program, const ParseResult* parsed,
                        const PreviousAnalysis* previous) {
  const Checkpoints* old = previous != nullptr ? previous->model.checkpoints.get() : nullptr;
  if (old != nullptr &&
      (parsed == nullptr || old->commands != &commands_ || old->warnings != warnings_ ||
       old->pool->bytes() > StringPool::kMaxPoolBytes ||
       old->assignedAnywhere.size() != assignedAnywhere_.size() ||
       !std::all_of(assignedAnywhere_.begin(), assignedAnywhere_.end(),
                    [&](std::string_view n) { return old->assignedAnywhere.count(n) != 0; }))) {
    old = nullptr;
  }
  out_ = std::make_shared<Checkpoints>();
  out_->commands = &commands_;
  out_->warnings = warnings_;
  out_->pool = old != nullptr ? old->pool : std::make_shared<StringPool>();
  out_->statements.reserve(program->children.size());

  const Node* outerBlock = currentBlock_;
  currentBlock_ = program;
  bool reportedHere = false;
  if (old == nullptr) {
    for (const Node* s : program->children) {
      freshStatement(s, reportedHere);
    }
    currentBlock_ = outerBlock;
    return;
  }

  const EditMap edit = editBetween(previous->source, source_);
  comparing_ = true;
  oldToNew_.assign(old->names.size(), kNone);
  sizeComparison();
  // The old statement a copied node came from, found by its range (top-level statements are in
  // order, and one that shares its first byte with a neighbour is not reused).
  const auto oldIndex = [&](const Node* copied) -> size_t {
    const auto it = std::lower_bound(
        old->statements.begin(), old->statements.end(), copied->range.begin,
        [](const StatementCheckpoint& c, uint32_t at) { return c.range.begin < at; });
    if (it == old->statements.end() || it->range != copied->range ||
        (std::next(it) != old->statements.end() &&
         std::next(it)->range.begin == copied->range.begin)) {
      return kNone;
    }
    return static_cast<size_t>(it - old->statements.begin());
  };
  const std::vector<std::pair<const Node*, const Node*>>& copied = parsed->copied;
  auto next = copied.begin();
  size_t synced = 0; // the previous run's boundary where the states were last equal, or kNone
  size_t oldAt = 0;  // the previous run's state is moved on to its boundary before this one
  resetComparison();
  for (const Node* s : program->children) {
    while (next != copied.end() && next->first->range.begin < s->range.begin) {
      ++next;
    }
    size_t k = kNone;
    if (next != copied.end() && next->first == s) {
      k = oldIndex(next->second);
      ++next;
    }
    if (synced != kNone && k != kNone && k >= oldAt && linesUntouched(source_, s, edit) &&
        (edit.lineDelta == 0 || !old->statements[k].mentionsLines)) {
      TextRange moved = old->statements[k].range;
      bool comparable = edit.range(moved) && moved == s->range;
      for (; comparable && oldAt < k; ++oldAt) {
        if (!advancePrevious(*old, oldAt, edit)) {
          synced = kNone; // from here on every statement is analysed
          comparable = false;
        }
      }
      if (comparable && differing_ == 0 && sameCommandState(*old, k, edit, reportedHere)) {
        if (replayStatement(*old, k, edit, reportedHere)) {
          resetComparison();
          synced = oldAt = k + 1;
          continue;
        }
        if (abandoned_) {
          break;
        }
      }
    }
    freshStatement(s, reportedHere);
    if (synced != kNone) {
      const uint32_t begin = out_->statements.size() >= 2
                                 ? out_->statements[out_->statements.size() - 2].writesEnd
                                 : 0;
      for (uint32_t i = begin; i < out_->writes.size(); ++i) {
        compareVar(out_->writes[i].var);
      }
    }
  }
  currentBlock_ = outerBlock;
}

void Analyzer::settleNames() {
  if (out_ == nullptr) {
    return;
  }
  if (!checkpointsUsable_ || store_.refused() || abandoned_) {
    out_.reset();
    return;
  }
  out_->names.reserve(model_.variables.size());
  for (const VariableInfo& v : model_.variables) {
    out_->names.push_back(v.name);
  }
  out_->assignedAnywhere = std::move(assignedAnywhere_);
  model_.checkpoints = std::move(out_);
}

} // namespace rcl::sema
