#include "rclc/world/eval/summary.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rcl::rclc {

namespace {

using Json = nlohmann::ordered_json;

const Json& field(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) {
    throw std::invalid_argument(std::string("no field '") + key + "'");
  }
  return object.at(key);
}

std::string stringField(const Json& object, const char* key) {
  const Json& value = field(object, key);
  if (!value.is_string()) {
    throw std::invalid_argument(std::string("field '") + key + "' is not a string");
  }
  return value.get<std::string>();
}

const Json& arrayField(const Json& object, const char* key) {
  const Json& value = field(object, key);
  if (!value.is_array()) {
    throw std::invalid_argument(std::string("field '") + key + "' is not an array");
  }
  return value;
}

size_t countField(const Json& object, const char* key) {
  const Json& value = field(object, key);
  if (!value.is_number_unsigned()) {
    throw std::invalid_argument(std::string("field '") + key + "' is not a count");
  }
  return value.get<size_t>();
}

/// The first diagnostic of `diagnostics` (sorted by position, as the loop reports them) that is
/// an error, in `phase` when given.
const Json* firstError(const Json& diagnostics, const char* phase = nullptr) {
  for (const Json& d : diagnostics) {
    if (d.is_object() && d.value("severity", "") == "error" &&
        (phase == nullptr || d.value("phase", "") == phase)) {
      return &d;
    }
  }
  return nullptr;
}

/// The run's "minClearance" (a number or null; a record written before it existed has none),
/// and the line of the first motion whose margin it is.
std::pair<std::optional<double>, std::optional<size_t>> clearanceOf(const Json& run) {
  if (!run.contains("minClearance") || run.at("minClearance").is_null()) {
    return {};
  }
  const Json& value = run.at("minClearance");
  if (!value.is_number()) {
    throw std::invalid_argument("field 'minClearance' is not a number or null");
  }
  const double metres = value.get<double>();
  for (const Json& round : run.at("rounds")) {
    if (!round.is_object() || !round.contains("clearance") || !round["clearance"].is_array()) {
      continue;
    }
    for (const Json& motion : round["clearance"]) {
      if (motion.is_object() && motion.value("metres", Json()) == value &&
          motion.contains("line") && motion["line"].is_number_unsigned()) {
        return {metres, motion["line"].get<size_t>()};
      }
    }
  }
  return {metres, std::nullopt};
}

std::optional<double> smaller(std::optional<double> a, std::optional<double> b) {
  if (!a || !b) {
    return a ? a : b;
  }
  return std::min(*a, *b);
}

EvalFailure failureAt(const std::string& file, std::string outcome, const Json& diagnostic) {
  EvalFailure f;
  f.file = file;
  f.outcome = std::move(outcome);
  if (diagnostic.contains("line") && diagnostic["line"].is_number_unsigned()) {
    f.line = diagnostic["line"].get<size_t>();
  }
  if (diagnostic.contains("column") && diagnostic["column"].is_number_unsigned()) {
    f.column = diagnostic["column"].get<size_t>();
  }
  f.code = diagnostic.value("code", "");
  f.message = diagnostic.value("message", "");
  return f;
}

/// One program's counts, and its failure when it did not complete.
std::pair<EvalCounts, std::optional<EvalFailure>> countRecord(const Json& record,
                                                              const std::string& file) {
  EvalCounts c;
  c.programs = 1;
  if (record.contains("error")) {
    c.notEvaluated = 1;
    return {c, EvalFailure{file, "not evaluated", {}, {}, "", stringField(record, "error"), {}}};
  }
  const Json& run = field(record, "run");
  const std::string status = stringField(run, "status");
  const Json& rounds = arrayField(run, "rounds");
  const Json& diagnostics = arrayField(run, "diagnostics");
  c.collisions = countField(run, "collisions");
  // Records written before the count existed merge as having had no such stop.
  c.environmentChanges =
      run.contains("environmentChanges") ? countField(run, "environmentChanges") : 0;
  c.minClearance = clearanceOf(run).first;
  const std::string reason = run.contains("reason") ? stringField(run, "reason") : "";
  if (rounds.empty()) { // not run: compile errors
    const Json* error = firstError(diagnostics);
    if (status != "error" || error == nullptr) {
      throw std::invalid_argument("a run without rounds must have a compile error");
    }
    const std::string phase = error->value("phase", "");
    size_t& counter = phase == "lexical" ? c.lexical : phase == "syntactic" ? c.syntax : c.semantic;
    counter = 1;
    return {c, failureAt(file, phase == "syntactic" ? "syntax" : phase, *error)};
  }
  // The loop stops at the first pass that finds an error, so a first pass with one is the
  // only round.
  c.passedFirstTime = status == "error" && rounds.size() == 1 ? 0 : 1;
  for (const Json& round : rounds) {
    if (field(round, "suspendedAt").is_object()) {
      c.suspended = 1;
    }
    if (!arrayField(round, "explore").empty()) {
      c.explored = 1;
    }
  }
  if (status == "complete") {
    c.completed = 1;
    return {c, std::nullopt};
  }
  if (status == "error") {
    c.runtime = 1;
    if (const Json* error = firstError(diagnostics, "runtime")) {
      c.runtimeByCode[error->value("code", "")] = 1;
      return {c, failureAt(file, "runtime", *error)};
    }
    c.runtimeByCode["(none)"] = 1;
    return {c, EvalFailure{file, "runtime", {}, {}, "", reason, {}}};
  }
  if (status != "stuck") {
    throw std::invalid_argument("unknown status '" + status + "'");
  }
  c.stuck = 1;
  return {c, EvalFailure{file, "stuck", {}, {}, "", reason, {}}};
}

nlohmann::ordered_json metresJson(std::optional<double> metres) {
  return metres ? nlohmann::ordered_json(*metres) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json countsJson(const EvalCounts& c) {
  nlohmann::ordered_json out;
  out["programs"] = c.programs;
  out["passedFirstTime"] = c.passedFirstTime;
  out["compileErrors"] = {{"lexical", c.lexical}, {"syntax", c.syntax}, {"semantic", c.semantic}};
  out["runtimeErrors"] = c.runtime;
  nlohmann::ordered_json byCode = nlohmann::ordered_json::object();
  for (const auto& [code, n] : c.runtimeByCode) {
    byCode[code] = n;
  }
  out["runtimeErrorsByCode"] = std::move(byCode);
  out["stuck"] = c.stuck;
  out["notEvaluated"] = c.notEvaluated;
  out["completed"] = c.completed;
  out["suspended"] = c.suspended;
  out["explored"] = c.explored;
  out["collisions"] = c.collisions;
  out["environmentChanges"] = c.environmentChanges;
  out["minClearance"] = metresJson(c.minClearance);
  return out;
}

std::string percent(size_t part, size_t whole) {
  if (whole == 0) {
    return "-";
  }
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * double(part) / double(whole));
  return text;
}

std::string failureLine(const EvalFailure& f) {
  std::string out = f.file;
  if (f.line) {
    out += ":" + std::to_string(*f.line) + ":" + std::to_string(f.column.value_or(1)) + " " +
           f.code + " " + f.message;
  } else {
    out += " " + f.outcome + ": " + f.message;
  }
  return out;
}

/// Columns padded to their widest cell: the columns `left` names left-aligned (the names), the
/// others right-aligned (the numbers).
std::string alignedTable(const std::vector<std::vector<std::string>>& rows,
                         const std::vector<size_t>& left) {
  std::vector<size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()));
    for (size_t i = 0; i < row.size(); ++i) {
      width[i] = std::max(width[i], row[i].size());
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      line += i == 0 ? "" : "  ";
      line += std::count(left.begin(), left.end(), i) ? row[i] + pad : pad + row[i];
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    out += line + "\n";
  }
  return out;
}

} // namespace

void EvalCounts::add(const EvalCounts& o) {
  // Every counter, in one list: a counter added to EvalCounts and left out here would make a
  // --merge of shards disagree with the run it came from.
  static constexpr size_t EvalCounts::*kCounters[] = {&EvalCounts::programs,
                                                      &EvalCounts::passedFirstTime,
                                                      &EvalCounts::lexical,
                                                      &EvalCounts::syntax,
                                                      &EvalCounts::semantic,
                                                      &EvalCounts::runtime,
                                                      &EvalCounts::stuck,
                                                      &EvalCounts::notEvaluated,
                                                      &EvalCounts::suspended,
                                                      &EvalCounts::explored,
                                                      &EvalCounts::completed,
                                                      &EvalCounts::collisions,
                                                      &EvalCounts::environmentChanges};
  static_assert(sizeof(kCounters) / sizeof(kCounters[0]) * sizeof(size_t) +
                        sizeof(std::map<std::string, size_t>) + sizeof(std::optional<double>) ==
                    sizeof(EvalCounts),
                "kCounters names every counter of EvalCounts (runtimeByCode and minClearance "
                "are added below)");
  for (const auto counter : kCounters) {
    this->*counter += o.*counter;
  }
  for (const auto& [code, n] : o.runtimeByCode) {
    runtimeByCode[code] += n;
  }
  minClearance = smaller(minClearance, o.minClearance);
}

void EvalSummary::add(const nlohmann::ordered_json& record) {
  const std::string file = stringField(record, "file");
  const std::string model = stringField(record, "model");
  const std::string world = stringField(record, "world");
  const Json& category = field(record, "category");
  if (!category.is_null() && !category.is_string()) {
    throw std::invalid_argument("field 'category' is not a string");
  }
  if (total_.programs > 0 && world != world_) {
    throw std::invalid_argument("the record is of world '" + world + "', the others of '" + world_ +
                                "'");
  }
  auto [counts, failure] = countRecord(record, file);
  if (record.contains("run")) {
    const auto [metres, line] = clearanceOf(record.at("run"));
    clearance_.push_back({file, metres, line});
    if (failure) {
      failure->minClearance = metres;
    }
  }
  world_ = world;
  total_.add(counts);
  rows_[model][category.is_string() ? category.get<std::string>() : "uncategorized"].add(counts);
  if (failure) {
    failing_.push_back(std::move(*failure));
  }
}

nlohmann::ordered_json EvalSummary::toJson() const {
  nlohmann::ordered_json out;
  out["world"] = world_;
  out["programs"] = total_.programs;
  out["total"] = countsJson(total_);
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  for (const auto& [model, categories] : rows_) {
    EvalCounts modelTotal;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& [category, counts] : categories) {
      modelTotal.add(counts);
      nlohmann::ordered_json row;
      row["category"] = category;
      row.update(countsJson(counts));
      rows.push_back(std::move(row));
    }
    nlohmann::ordered_json entry;
    entry["model"] = model;
    entry["total"] = countsJson(modelTotal);
    entry["categories"] = std::move(rows);
    models.push_back(std::move(entry));
  }
  out["models"] = std::move(models);
  nlohmann::ordered_json failing = nlohmann::ordered_json::array();
  for (const EvalFailure& f : failing_) {
    nlohmann::ordered_json entry;
    entry["file"] = f.file;
    entry["outcome"] = f.outcome;
    entry["line"] = f.line ? nlohmann::ordered_json(*f.line) : nullptr;
    entry["column"] = f.column ? nlohmann::ordered_json(*f.column) : nullptr;
    entry["code"] = f.code.empty() ? nullptr : nlohmann::ordered_json(f.code);
    entry["message"] = f.message;
    entry["minClearance"] = metresJson(f.minClearance);
    failing.push_back(std::move(entry));
  }
  out["failing"] = std::move(failing);
  nlohmann::ordered_json clearance = nlohmann::ordered_json::array();
  for (const EvalClearance& c : clearance_) {
    clearance.push_back({{"file", c.file},
                         {"minClearance", metresJson(c.metres)},
                         {"line", c.line ? nlohmann::ordered_json(*c.line) : nullptr}});
  }
  out["clearance"] = std::move(clearance);
  return out;
}

std::string EvalSummary::clearanceLine() const {
  // The program nearest a known obstacle; the first in record order on a tie.
  const EvalClearance* closest = nullptr;
  for (const EvalClearance& c : clearance_) {
    if (c.metres && (closest == nullptr || *c.metres < *closest->metres)) {
      closest = &c;
    }
  }
  if (closest == nullptr) {
    return "smallest clearance to a known obstacle: none in range\n";
  }
  char metres[32];
  std::snprintf(metres, sizeof metres, "%.3f", *closest->metres);
  return std::string("smallest clearance to a known obstacle: ") + metres + " m (" + closest->file +
         (closest->line ? ":" + std::to_string(*closest->line) : "") + ")\n";
}

std::string EvalSummary::table() const {
  const bool unevaluated = total_.notEvaluated > 0;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"model",   "category",  "programs", "passed 1st", "lexical",
                                     "syntax",  "semantic",  "runtime",  "stuck",      "completed",
                                     "success", "suspended", "explored", "env stops"};
  if (unevaluated) {
    header.push_back("not evaluated");
  }
  rows.push_back(header);
  const auto line = [&](const std::string& model, const std::string& category,
                        const EvalCounts& c) {
    std::vector<std::string> row = {model,
                                    category,
                                    std::to_string(c.programs),
                                    std::to_string(c.passedFirstTime),
                                    std::to_string(c.lexical),
                                    std::to_string(c.syntax),
                                    std::to_string(c.semantic),
                                    std::to_string(c.runtime),
                                    std::to_string(c.stuck),
                                    std::to_string(c.completed),
                                    percent(c.completed, c.programs),
                                    std::to_string(c.suspended),
                                    std::to_string(c.explored),
                                    std::to_string(c.environmentChanges)};
    if (unevaluated) {
      row.push_back(std::to_string(c.notEvaluated));
    }
    rows.push_back(std::move(row));
  };
  for (const auto& [model, categories] : rows_) {
    EvalCounts modelTotal;
    for (const auto& [category, counts] : categories) {
      line(model, category, counts);
      modelTotal.add(counts);
    }
    if (categories.size() > 1) {
      line(model, "(all)", modelTotal);
    }
  }
  line("(all)", "(all)", total_);

  std::ostringstream out;
  out << total_.programs << " program" << (total_.programs == 1 ? "" : "s") << " on " << world_
      << "\n\n";
  out << alignedTable(rows, {0, 1});
  if (!total_.runtimeByCode.empty()) {
    out << "\nruntime failures by code:\n";
    std::vector<std::vector<std::string>> codes;
    for (const auto& [code, n] : total_.runtimeByCode) {
      std::string where;
      for (const auto& [model, categories] : rows_) {
        EvalCounts modelTotal;
        for (const auto& [category, counts] : categories) {
          modelTotal.add(counts);
        }
        if (auto it = modelTotal.runtimeByCode.find(code); it != modelTotal.runtimeByCode.end()) {
          where += (where.empty() ? "" : ", ") + model + " " + std::to_string(it->second);
        }
      }
      codes.push_back({"  " + code, std::to_string(n), where});
    }
    out << alignedTable(codes, {0, 2});
  }
  out << "\ncollisions on the truth map: " << total_.collisions
      << (total_.collisions > 0 ? " (verifier bugs)" : "") << "\n";
  out << clearanceLine();
  if (!failing_.empty()) {
    out << "\nfailing programs (" << failing_.size() << "):\n";
    for (const EvalFailure& f : failing_) {
      out << "  " << failureLine(f) << "\n";
    }
  }
  return out.str();
}

} // namespace rcl::rclc
