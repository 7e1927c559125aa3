#include "runtime/segment_python.h"

#include "cfg/cfg.h"
#include "codegen/python_literals.h"

#include <set>

namespace rcl::verifier {

std::optional<std::string> pythonLiteral(const RuntimeValue& value) {
  switch (value.kind()) {
  case RuntimeValue::Kind::Unknown:
    return std::nullopt;
  case RuntimeValue::Kind::Number:
    return pythonFloatLiteral(value.asNumber());
  case RuntimeValue::Kind::Bool:
    return std::string(value.truthy() ? "True" : "False");
  case RuntimeValue::Kind::String:
    return pythonStringLiteral(value.asString());
  case RuntimeValue::Kind::Tuple:
  case RuntimeValue::Kind::List: {
    const bool tuple = value.kind() == RuntimeValue::Kind::Tuple;
    std::string out = tuple ? "(" : "[";
    for (size_t i = 0; i < value.elements().size(); ++i) {
      auto element = pythonLiteral(value.elements()[i]);
      if (!element) {
        return std::nullopt;
      }
      out += (i ? ", " : "") + *element;
    }
    if (tuple && value.elements().size() == 1) {
      out += ",";
    }
    return out + (tuple ? ")" : "]");
  }
  }
  return std::nullopt;
}

CodegenResult segmentPython(const Compilation& compilation, const std::vector<VerifiedStep>& steps,
                            const RuntimeData& before) {
  // Variables the segment reads before it assigns them come from earlier segments.
  std::set<std::string, std::less<>> assigned;
  std::set<std::string, std::less<>> carried;
  std::vector<SegmentStep> out;
  std::vector<SegmentStep> prelude;
  for (const VerifiedStep& step : steps) {
    if (step.isLoopBinding) {
      SegmentStep binding;
      binding.variable = step.bindName;
      binding.pythonValue = pythonLiteral(step.bindValue).value_or("None");
      out.push_back(std::move(binding));
      assigned.insert(step.bindName);
      continue;
    }
    std::vector<std::string_view> reads;
    const Node* s = step.statement;
    if (s->kind == NodeKind::Assign) {
      collectReads(s->child(1), reads);
    } else {
      for (const Node* arg : s->children) {
        collectReads(arg, reads);
      }
    }
    for (std::string_view name : reads) {
      if (assigned.count(name) == 0 && carried.count(name) == 0) {
        carried.insert(std::string(name));
        const auto it = before.variables.find(name);
        if (it != before.variables.end()) {
          if (auto literal = pythonLiteral(it->second.value)) {
            prelude.push_back(SegmentStep{nullptr, std::string(name), *literal});
          }
        }
      }
    }
    if (s->kind == NodeKind::Assign) {
      assigned.insert(std::string(s->child(0)->text));
    }
    out.push_back(SegmentStep{s, {}, {}});
  }
  prelude.insert(prelude.end(), out.begin(), out.end());
  return emitPythonSteps(prelude, compilation.source(), compilation.commands());
}

} // namespace rcl::verifier
