#include "sema/analysis.h"

namespace rcl::sema {

uint32_t Analyzer::varId(std::string_view name) {
  // Found before inserting: emplace() allocates its node first and frees it again when the
  // name is there already, which it is for nearly every use (14 556 malloc/free pairs per
  // 10k-line program, 5 % of the analysis).
  if (const auto it = ids_.find(name); it != ids_.end()) {
    if (inStatement_) {
      touch(it->second);
    }
    return it->second;
  }
  const auto id = static_cast<uint32_t>(vars_.size());
  ids_.emplace(name, id);
  vars_.emplace_back();
  cleanlyDefined_.push_back(false);
  touchMark_.push_back(0);
  model_.variables.push_back({name, {}, {}, Type::unknown()});
  if (inStatement_) {
    touch(id);
  }
  return id;
}

void Analyzer::set(uint32_t var, VarState state) {
  // Only an open arm or loop body is ever rolled back. Outside them an undo entry would live to
  // the end: 120 bytes per top-level assignment, 120 MB for a million lines.
  if (openScopes_ > 0) {
    log_.emplace_back(var, vars_[var]);
  } else if (inStatement_) {
    recordWrite(var, state);
  }
  vars_[var] = std::move(state);
}

bool Analyzer::firstSight(uint32_t var) {
  if (seen_.size() < vars_.size()) {
    seen_.resize(vars_.size(), 0);
  }
  if (seen_[var] == sightings_) {
    return false;
  }
  seen_[var] = sightings_;
  return true;
}

Delta Analyzer::capture(size_t base) {
  Delta d;
  ++sightings_;
  for (size_t i = base; i < log_.size(); ++i) {
    const uint32_t var = log_[i].first;
    if (firstSight(var)) {
      d.vars.emplace_back(var, vars_[var]);
    }
  }
  d.commands = ran_;
  d.alive = alive_;
  return d;
}

void Analyzer::rollback(size_t base) {
  while (log_.size() > base) {
    vars_[log_.back().first] = std::move(log_.back().second);
    log_.pop_back();
  }
}

MissingPath MissingPath::of(const Node* s, Kind kind, uint32_t arm, const Node* loop) {
  MissingPath path;
  path.kind = kind;
  path.at = s->range.begin;
  path.loop = loop != nullptr ? loop->range.begin : kNone;
  path.arm = arm;
  path.isFor = s->kind == NodeKind::For;
  path.manyConditions = s->children.size() > 2;
  path.place = s->range.begin;
  if (kind == Kind::Arm) {
    path.isElse = s->hasElse() && 2 * arm + 1 == s->children.size();
    if (path.isElse) {
      path.place = s->children.back()->range.begin;
    } else if (const Node* condition = s->child(2 * arm)) {
      path.place = condition->range.begin;
    }
  }
  return path;
}

std::string Analyzer::describe(const MissingPath& path) const {
  using Kind = MissingPath::Kind;
  if (path.at == kNone || path.kind == Kind::None) {
    return "";
  }
  mentionsLines_ = true;
  const std::string line = std::to_string(this->line(path.at));
  switch (path.kind) {
  case Kind::Arm:
    if (path.isElse) {
      return "in the 'else' branch on line " + std::to_string(this->line(path.place));
    }
    return "when the '" + std::string(path.arm == 0 ? "if" : "elif") + "' branch on line " +
           std::to_string(this->line(path.place)) + " is taken";
  case Kind::NoArm:
    return path.manyConditions
               ? "when none of the conditions of the 'if' on line " + line + " holds"
               : "when the condition of the 'if' on line " + line + " is false";
  case Kind::ZeroRuns:
  case Kind::FirstRun: // a use after the loop never sees FirstRun; inside it, message() says it
    return "when the '" + std::string(path.isFor ? "for" : "while") + "' loop on line " + line +
           " runs zero times";
  case Kind::Break:
    return "when the 'break' on line " + line + " leaves the loop";
  case Kind::None:
    break;
  }
  return "";
}

void Analyzer::joinInto(size_t base, const std::vector<Delta>& paths, const CommandState& before) {
  // The current state is the base (everything after `base` rolled back). Join the live paths.
  std::vector<const Delta*> live;
  for (const Delta& d : paths) {
    if (d.alive) {
      live.push_back(&d);
    }
  }
  if (live.empty()) {
    alive_ = false;
    return;
  }
  alive_ = true;
  std::vector<uint32_t> touched;
  ++sightings_;
  for (const Delta* d : live) {
    for (const auto& [var, _] : d->vars) {
      if (firstSight(var)) {
        touched.push_back(var);
      }
    }
  }
  (void)base;
  for (uint32_t var : touched) {
    VarState joined;
    bool first = true;
    for (const Delta* d : live) {
      const VarState* s = &vars_[var];
      for (const auto& [v, state] : d->vars) {
        if (v == var) {
          s = &state;
          break;
        }
      }
      if (first) {
        joined = *s;
        first = false;
        continue;
      }
      joined.must = joined.must && s->must;
      if (joined.may && s->may) {
        joined.value = join(joined.value, s->value, store_);
      } else if (s->may) {
        joined.value = s->value;
      }
      joined.may = joined.may || s->may;
      if (s->lastDefinition != kNone) {
        joined.lastDefinition = s->lastDefinition;
      }
    }
    if (!(joined == vars_[var])) {
      set(var, std::move(joined));
    }
  }
  CommandState out{~0ULL, 0, {}};
  for (const Delta* d : live) {
    out.must &= d->commands.must;
    out.may |= d->commands.may;
  }
  // For each command run on some paths only, one path that lacks it. A path that ran nothing of
  // it since `before` is explained by itself ("in the 'else' branch") when `before` lacked it
  // on every path, else by what explained `before`. A path that ran it on some of its own inner
  // paths is explained by its inner path. Paths that end in a break come last: "when the loop
  // runs zero times" reads better after a loop than naming one of its breaks.
  uint64_t partial = out.may & ~out.must;
  while (partial != 0) {
    const auto c = static_cast<uint16_t>(__builtin_ctzll(partial));
    partial &= partial - 1;
    const uint64_t b = bit(c);
    MissingPath why;
    for (int round = 0; round < 3 && why.kind == MissingPath::Kind::None; ++round) {
      for (const Delta* d : live) {
        if ((d->commands.must & b) != 0) {
          continue;
        }
        const bool addedNothing = (d->commands.may & ~before.may & b) == 0;
        const bool isBreak = d->path.kind == MissingPath::Kind::Break;
        if (round == 0 && addedNothing && !isBreak) {
          why = (before.may & b) == 0 ? d->path : before.missingPath(c);
        } else if (round == 1 && addedNothing && isBreak) {
          why = (before.may & b) == 0 ? d->path : before.missingPath(c);
        } else if (round == 2) {
          why = d->commands.missingPath(c);
        }
        // Inside a loop's body "before the command on the first run" explains the head; on
        // the ways out of the loop the same path is its zero runs or a break.
        if (why.kind == MissingPath::Kind::FirstRun && d->path.at != kNone &&
            (d->path.kind == MissingPath::Kind::ZeroRuns ||
             d->path.kind == MissingPath::Kind::Break) &&
            why.at == (d->path.kind == MissingPath::Kind::Break ? d->path.loop : d->path.at)) {
          why = d->path;
        }
        if (why.kind != MissingPath::Kind::None) {
          break;
        }
      }
    }
    out.missing.emplace_back(c, why);
  }
  ran_ = out;
}

} // namespace rcl::sema
