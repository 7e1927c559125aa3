#include "diagnostics/codes.h"
#include "lexer/units.h"
#include "sema/analysis.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace rcl::sema {

namespace {

/// "1.5", "90", ".5": a number as RCL writes it (spec section 2), nothing else.
bool isPlainNumber(std::string_view s) {
  size_t digits = 0;
  size_t points = 0;
  for (const char c : s) {
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (c == '.') {
      ++points;
    } else {
      return false;
    }
  }
  return digits > 0 && points <= 1;
}

std::string withArticle(const std::string& noun) {
  const bool vowel =
      !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + noun;
}

} // namespace

void Analyzer::command(const Node* c) {
  const CommandInfo& info = commands_.at(c->command);
  if (!c->hasError()) {
    if (info.shape == CommandShape::Pose && c->children.size() == 1) {
      checkArgument(c, info, kNone, c->children[0], evaluate(c->children[0]));
    } else {
      for (size_t i = 0; i < c->children.size() && i < info.args.size(); ++i) {
        const Node* arg = c->children[i];
        const ValueType type = info.args[i].type;
        if (type == ValueType::Any && arg->kind == NodeKind::Binary && arg->op == Op::Add &&
            c->children.size() == 1) {
          sayChain_ = arg;
          sayCommand_ = c;
        }
        stringArgument_ = type == ValueType::String ? arg : nullptr;
        argumentOf_ = c;
        const Value value = evaluate(arg);
        sayChain_ = sayCommand_ = stringArgument_ = argumentOf_ = nullptr;
        checkArgument(c, info, i, arg, value);
      }
    }
  }
  // Prerequisites, even for a statement with errors: its place in the order still counts.
  for (const std::string& prerequisite : info.prerequisites) {
    const auto index = commands_.indexOf(prerequisite);
    if (!index || (ran_.must & bit(*index))) {
      continue;
    }
    if (reporting_ && !c->hasError()) {
      const CommandInfo* pre = commands_.find(prerequisite);
      const std::string example =
          pre != nullptr && !pre->example.empty() ? pre->example : prerequisite + ";";
      const MissingPath why = ran_.missingPath(*index);
      std::string message;
      std::string hint;
      if ((ran_.may & bit(*index)) == 0) {
        message = info.name + " needs '" + prerequisite + "' to run first";
        hint = prerequisite == "slam" ? "add 'slam;' at the start of the program"
                                      : "run '" + prerequisite + "' before this " + info.name +
                                            ", e.g. '" + example + "'";
      } else if (why.kind == MissingPath::Kind::FirstRun) {
        // The loop runs the prerequisite, but after this command: the first run lacks it.
        mentionsLines_ = true;
        message = info.name + " needs '" + prerequisite + "' to run first, but on the first run " +
                  "of the '" + (why.isFor ? "for" : "while") + "' loop on line " +
                  std::to_string(line(why.at)) + " it has not run yet: it runs later in the loop";
        hint = "move the '" + prerequisite + "' above this " + info.name + ", or run '" +
               prerequisite + "' before the loop";
      } else {
        const std::string path = describe(why);
        message = "'" + prerequisite + "' may not have run on every path to this " + info.name +
                  (path.empty() ? "" : ": it does not run " + path);
        hint = prerequisite == "slam"
                   ? "add 'slam;' at the start of the program, so it runs on every path"
                   : "run '" + prerequisite + "' on every path to this " + info.name + ", e.g. '" +
                         example + "' before the 'if' or loop";
      }
      Diagnostic d = diagnostic(codes::MissingPrerequisite, c->range, message, hint);
      // The fix: insert the prerequisite on its own line before this command, or before the
      // statement that starts its line (`if a: goto 1, 2, 0;`); never before an elif or else,
      // which would break their if.
      const uint32_t lineStart = source_.lineStart(source_.lineOf(c->range.begin));
      const std::string_view line = source_.slice({lineStart, c->range.begin});
      const size_t indentEnd = std::min(line.find_first_not_of(" \t"), line.size());
      const std::string indent(line.substr(0, indentEnd));
      const std::string_view first = line.substr(indentEnd);
      const auto startsWithWord = [first](std::string_view word) {
        return first.starts_with(word) &&
               (first.size() == word.size() ||
                !(std::isalnum(static_cast<unsigned char>(first[word.size()])) ||
                  first[word.size()] == '_'));
      };
      const bool continuesAnIf = startsWithWord("elif") || startsWithWord("else");
      if (!continuesAnIf && pre && pre->shape == CommandShape::Bare) {
        const uint32_t at = lineStart + static_cast<uint32_t>(indentEnd);
        d.fixes.push_back({"Insert '" + prerequisite + ";' before this " + info.name,
                           {at, at},
                           prerequisite + ";\n" + indent});
      }
      keep(std::move(d));
    }
    // From here on the analysis assumes it holds: one report per path.
    ran(*index);
  }
  ran(c->command);
}

void Analyzer::ran(uint16_t command) {
  ran_.must |= bit(command);
  ran_.may |= bit(command);
  std::erase_if(ran_.missing, [command](const auto& entry) { return entry.first == command; });
}

void Analyzer::checkArgument(const Node* c, const CommandInfo& info, size_t index, const Node* arg,
                             const Value& value) {
  if (value.poisoned || value.type.isUnknown()) {
    return;
  }
  if (index == kNone) {
    // goto p / set_end p: one value holding the three numbers.
    std::string names;
    for (size_t i = 0; i < info.args.size(); ++i) {
      names += (i ? ", " : "") + info.args[i].name;
    }
    if (!value.type.holdsThreeNumbers()) {
      report(codes::ArgumentType, arg->range,
             info.name + " takes 3 numbers (" + names + ") or one position, got " +
                 value.type.describe(),
             "write '" + info.name + " " + names + ";', e.g. '" + info.example + "'");
      return;
    }
    for (size_t i = 0; i < value.elements.size() && i < info.args.size(); ++i) {
      if (value.elements[i]) {
        const Node* element = arg->kind == NodeKind::Tuple ? arg->child(i) : arg;
        checkRange(c, element, info, info.args[i], *value.elements[i],
                   arg->kind == NodeKind::Tuple && element->kind == NodeKind::Number);
      }
    }
    return;
  }
  const CommandArg& expected = info.args[index];
  const bool ok = expected.type == ValueType::Any || value.type.kind == expected.type;
  if (!ok) {
    std::string hint;
    if (expected.type == ValueType::String) {
      hint = "write the " + expected.name + "'s name in quotes, e.g. '" + info.example + "'";
    } else if (value.type.kind == ValueType::Tuple && info.args.size() == 1) {
      hint = info.name + " takes one number: write '" + info.example + "'";
    } else {
      hint = "write '" + info.example + "'";
    }
    Diagnostic d = diagnostic(codes::ArgumentType, arg->range,
                              info.name + " takes " + Type::of(expected.type).describe() + " (" +
                                  expected.name + "), got " + value.type.describe(),
                              hint);
    // forward "1.5": a number in quotes is the number.
    if (expected.type == ValueType::Number && arg->kind == NodeKind::String &&
        isPlainNumber(arg->text)) {
      d.message += " in quotes";
      d.hint =
          "write the number without quotes: '" + info.name + " " + std::string(arg->text) + ";'";
      d.fixes.push_back(
          {"Change to " + std::string(arg->text), arg->range, std::string(arg->text)});
    }
    keep(std::move(d));
    return;
  }
  if (value.number && expected.range.bounded()) {
    checkRange(c, arg, info, expected, *value.number, arg->kind == NodeKind::Number);
  }
}

void Analyzer::checkRange(const Node* c, const Node* where, const CommandInfo& info,
                          const CommandArg& arg, double value, bool literal) {
  if (!arg.range.bounded() || arg.range.contains(value)) {
    return;
  }
  if (!reporting_) {
    return; // a quiet pass: nothing to report, nothing to attach a fix to
  }
  // -0.3 is written as a literal too.
  literal =
      literal || (where->kind == NodeKind::Unary && where->child(0)->kind == NodeKind::Number);
  const std::string units = unitWord(arg.unit);
  // "wait needs seconds >= 0": the unit is not said twice.
  const std::string unitText = units.empty() || units == arg.name ? "" : " " + units;
  const NumberRange& range = arg.range;
  const bool belowMin =
      range.min && (value < *range.min || (range.minExclusive && value == *range.min));
  const bool isAngle = arg.unit == "deg";
  const bool aloneOnItsCommand = c->children.size() == 1 && c->child(0) == where;
  std::string hint;
  std::optional<FixIt> fix;
  const auto changeTo = [&](double v) {
    return FixIt{"Change to " + formatNumber(v), where->range, formatNumber(v)};
  };
  if (belowMin && range.min && *range.min == 0 && range.minExclusive && value == 0) {
    // forward 0; turnleft 0: the command would do nothing.
    hint = info.name + " " + formatNumber(value) + " does nothing: remove it, or use " +
           withArticle(arg.name) + " above 0" + unitText;
    if (aloneOnItsCommand) {
      fix = removeStatement(c, "'" + text(c) + ";'");
    }
  } else if (belowMin && range.min && *range.min == 0 && !info.opposite.empty() &&
             aloneOnItsCommand) {
    // forward -0.3: the other direction is the opposite command.
    const std::string rewritten = info.opposite + " " + formatNumber(-value);
    hint = "to go the other way use " + info.opposite + ": write '" + rewritten + ";'";
    if (literal) {
      fix = FixIt{"Change to '" + rewritten + "'", c->range, rewritten};
    }
  } else if (isAngle && range.max && !range.maxExclusive && range.min && *range.min < 0 &&
             std::fabs(value) > *range.max) {
    // A heading past a full turn is the same heading: goto's yaw 450 is 90.
    const double same = std::fmod(value, 360.0);
    hint = "a heading of " + formatNumber(value) + " degrees is the heading " + formatNumber(same) +
           "; use '" + formatNumber(same) + "'";
    if (literal) {
      fix = changeTo(same);
    }
  } else if (isAngle && range.max && !range.maxExclusive && value > *range.max) {
    // turnleft 400 is one full turn and 40 degrees more: the robot ends where 40 takes it.
    const double same = std::fmod(value, 360.0);
    if (same == 0) {
      hint = info.name + " " + formatNumber(value) + " ends where it started: remove it";
      if (aloneOnItsCommand) {
        fix = removeStatement(c, "'" + text(c) + ";'");
      }
    } else {
      hint = "turning " + formatNumber(value) + " degrees ends where turning " +
             formatNumber(same) + " does; use '" + formatNumber(same) + "'";
      if (literal) {
        fix = changeTo(same);
      }
    }
  } else if (range.max && value > *range.max && !range.maxExclusive) {
    hint = formatNumber(*range.max) + unitText + " is the most " + info.name + " takes; use '" +
           formatNumber(*range.max) + "' or less";
    if (literal) {
      fix = changeTo(*range.max);
    }
  } else if (belowMin && range.min && *range.min == 0 && !range.minExclusive && value < 0) {
    // wait -2: the sign is the slip.
    hint = (arg.unit == "s" ? std::string("a time") : withArticle(arg.name)) +
           " cannot be negative; use '" + formatNumber(-value) + "'";
    if (literal) {
      fix = changeTo(-value);
    }
  } else if (belowMin && range.min && !range.minExclusive) {
    hint = formatNumber(*range.min) + unitText + " is the least " + info.name + " takes; use '" +
           formatNumber(*range.min) + "' or more";
    if (literal) {
      fix = changeTo(*range.min);
    }
  } else {
    hint = "use " + withArticle(arg.name) + " in that range";
  }
  Diagnostic d =
      diagnostic(codes::ArgumentRange, where->range,
                 info.name + " needs " + range.describe(arg.name) + unitText + ", got " +
                     formatNumber(value) + (literal ? "" : " (the value of '" + text(where) + "')"),
                 hint);
  if (fix) {
    d.fixes.push_back(std::move(*fix));
  }
  keep(std::move(d));
}

} // namespace rcl::sema
