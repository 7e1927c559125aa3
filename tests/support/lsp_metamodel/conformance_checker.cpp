#include "lsp_metamodel/meta_model.h"
#include "lsp_metamodel/meta_model_data.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>

namespace rcl::lsp::metamodel {
namespace {

// Deeper than any protocol value; a guard against values (or alias cycles) that would
// otherwise exhaust the stack.
// Nested checks: about six per level of an LSPAny array, two or three per level of nested
// structures, so values 160 to 400 levels deep are still checked (protocol values are a few
// levels deep) and deeper ones are reported. Each check takes some hundred bytes of stack, a few
// kilobytes under AddressSanitizer, so this stays far from an 8 MiB stack either way.
constexpr int kMaxDepth = 1000;
constexpr int kMaxAliasDepth = 100;
constexpr double kIntegerMin = -2147483648.0; // the spec's integer: -2^31 .. 2^31 - 1
constexpr double kIntegerMax = 2147483647.0;

bool isIdentifier(std::string_view name) {
  if (name.empty() || (name[0] >= '0' && name[0] <= '9')) {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '$';
    if (!ok) {
      return false;
    }
  }
  return true;
}

std::string member(const std::string& path, std::string_view name) {
  if (isIdentifier(name)) {
    return path + "." + std::string(name);
  }
  return path + "[" + Json(std::string(name)).dump() + "]";
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

// A preview of `value` for messages. Bounded: dumping a whole deep value at every level of a
// failed check would be quadratic (and dump() recurses).
class Preview {
public:
  static std::string of(const Json& value) {
    Preview preview;
    preview.append(value, 0);
    if (preview.truncated_ || preview.text_.size() > kLimit) {
      preview.text_.resize(std::min(preview.text_.size(), kLimit - 3));
      preview.text_ += "...";
    }
    return preview.text_;
  }

private:
  static constexpr std::size_t kLimit = 60;

  bool full() {
    truncated_ = truncated_ || text_.size() >= kLimit;
    return truncated_;
  }

  void append(const Json& value, int depth) {
    if (full()) {
      return;
    }
    if (!value.is_structured()) {
      text_ += value.dump(-1, ' ', false, Json::error_handler_t::replace);
      return;
    }
    const bool isObject = value.is_object();
    text_ += isObject ? '{' : '[';
    if (!value.empty() && depth >= 3) {
      truncated_ = true;
      return;
    }
    bool first = true;
    for (const auto& [key, entry] : value.items()) {
      if (full()) {
        return;
      }
      text_ += first ? "" : ",";
      first = false;
      if (isObject) {
        text_ += Json(key).dump(-1, ' ', false, Json::error_handler_t::replace) + ":";
      }
      append(entry, depth + 1);
    }
    text_ += isObject ? '}' : ']';
  }

  std::string text_;
  bool truncated_ = false;
};

std::string brief(const Json& value) {
  return Preview::of(value);
}

std::string kindOf(const Json& value) {
  switch (value.type()) {
  case Json::value_t::object:
    return "an object";
  case Json::value_t::array:
    return "an array";
  case Json::value_t::string:
    return "a string";
  case Json::value_t::boolean:
    return "a boolean";
  case Json::value_t::null:
    return "null";
  default:
    return "a number";
  }
}

std::string got(const Json& value) {
  if (value.is_object() || value.is_array()) {
    return kindOf(value) + " " + brief(value);
  }
  return brief(value);
}

bool isIntegral(const Json& value, double low, double high) {
  if (value.is_number_unsigned()) {
    return static_cast<double>(value.get<std::uint64_t>()) <= high;
  }
  if (value.is_number_integer()) {
    const auto number = static_cast<double>(value.get<std::int64_t>());
    return number >= low && number <= high;
  }
  if (value.is_number_float()) {
    const double number = value.get<double>();
    return std::isfinite(number) && std::floor(number) == number && number >= low && number <= high;
  }
  return false;
}

// RFC 3986: scheme ":" ... — a bare path where a URI belongs is a classic server bug.
bool hasUriScheme(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0) {
    return false;
  }
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = text[i];
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool ok =
        alpha || (i > 0 && ((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.'));
    if (!ok) {
      return false;
    }
  }
  return true;
}

bool isRequestId(const Json& id) {
  return id.is_number_integer() || id.is_string();
}

class TypeChecker {
public:
  TypeChecker(const MetaModel::Data& data, const CheckOptions& options)
      : data_(data), options_(options) {}

  void check(const Json& type, const Json& value, const std::string& path, Violations& out) const {
    check(type, value, path, out, 0, options_.strict);
  }

  void checkNamed(const std::string& name, const Json& value, const std::string& path,
                  Violations& out) const {
    checkNamed(name, value, path, out, 0, options_.strict);
  }

  std::string describe(const Json& type) const {
    const std::string kind = type.at("kind").get<std::string>();
    if (kind == "base" || kind == "reference") {
      return type.at("name").get<std::string>();
    }
    if (kind == "array") {
      const Json& element = type.at("element");
      const std::string inner = describe(element);
      const std::string elementKind = element.at("kind").get<std::string>();
      return (elementKind == "or" || elementKind == "and") ? "(" + inner + ")[]" : inner + "[]";
    }
    if (kind == "map") {
      return "map<" + describe(type.at("key")) + ", " + describe(type.at("value")) + ">";
    }
    if (kind == "or" || kind == "and" || kind == "tuple") {
      const char* separator = kind == "or" ? " | " : kind == "and" ? " & " : ", ";
      std::string text;
      for (const Json& item : type.at("items")) {
        text += (text.empty() ? "" : separator) + describe(item);
      }
      return kind == "tuple" ? "[" + text + "]" : text;
    }
    if (kind == "literal") {
      return data_.literals.at(&type).name;
    }
    return type.at("value").dump(); // stringLiteral, integerLiteral, booleanLiteral
  }

private:
  // The recursion runs through here, so it keeps its own frame small and leaves temporaries
  // to the helpers; under AddressSanitizer every temporary costs stack.
  void check(const Json& type, const Json& value, const std::string& path, Violations& out,
             int depth, bool reportExtras) const {
    if (depth > kMaxDepth) {
      reportTooDeep(path, out);
      return;
    }
    const std::string& kind = type.at("kind").get_ref<const std::string&>();
    if (kind == "reference") {
      checkNamed(type.at("name").get_ref<const std::string&>(), value, path, out, depth + 1,
                 reportExtras);
    } else if (kind == "array" || kind == "tuple") {
      checkArray(type, kind == "tuple", value, path, out, depth);
    } else if (kind == "map") {
      checkMap(type, value, path, out, depth);
    } else if (kind == "literal") {
      checkStructure(data_.literals.at(&type), value, path, out, depth, reportExtras);
    } else if (kind == "or") {
      checkOr(type, value, path, out, depth, reportExtras);
    } else if (kind == "and") {
      checkAnd(type, value, path, out, depth, reportExtras);
    } else if (!fitsScalar(type, value)) {
      reportMismatch(type, value, path, out);
    }
  }

  [[gnu::noinline]] static void reportTooDeep(const std::string& path, Violations& out) {
    out.push_back(path + ": nested too deeply to check");
  }

  [[gnu::noinline]] void reportMismatch(const Json& type, const Json& value,
                                        const std::string& path, Violations& out) const {
    out.push_back(path + ": expected " + describe(type) + ", got " + got(value));
  }

  // base, stringLiteral, integerLiteral and booleanLiteral types.
  static bool fitsScalar(const Json& type, const Json& value) {
    if (type.at("kind").get_ref<const std::string&>() == "base") {
      return fitsBase(type.at("name").get_ref<const std::string&>(), value);
    }
    return type.at("value") == value;
  }

  [[gnu::noinline]] void checkArray(const Json& type, bool isTuple, const Json& value,
                                    const std::string& path, Violations& out, int depth) const {
    if (!value.is_array() || (isTuple && value.size() != type.at("items").size())) {
      reportMismatch(type, value, path, out);
      return;
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
      const Json& elementType = isTuple ? type.at("items")[i] : type.at("element");
      check(elementType, value[i], element(path, i), out, depth + 1, options_.strict);
    }
  }

  [[gnu::noinline]] void checkMap(const Json& type, const Json& value, const std::string& path,
                                  Violations& out, int depth) const {
    if (!value.is_object()) {
      reportMismatch(type, value, path, out);
      return;
    }
    for (const auto& [key, entry] : value.items()) {
      const std::string entryPath = member(path, key);
      check(type.at("key"), Json(key), entryPath + " (key)", out, depth + 1, options_.strict);
      check(type.at("value"), entry, entryPath, out, depth + 1, options_.strict);
    }
  }

  void checkNamed(const std::string& name, const Json& value, const std::string& path,
                  Violations& out, int depth, bool reportExtras) const {
    if (const auto structure = data_.structures.find(name); structure != data_.structures.end()) {
      checkStructure(structure->second, value, path, out, depth, reportExtras);
    } else if (const auto alias = data_.aliases.find(name); alias != data_.aliases.end()) {
      check(alias->second->at("type"), value, path, out, depth + 1, reportExtras);
    } else if (const auto enumeration = data_.enumerations.find(name);
               enumeration != data_.enumerations.end()) {
      checkEnumeration(name, *enumeration->second, value, path, out);
    } else {
      out.push_back(path + ": the model has no type '" + name + "'");
    }
  }

  void checkStructure(const Structure& structure, const Json& value, const std::string& path,
                      Violations& out, int depth, bool reportExtras) const {
    if (!value.is_object()) {
      out.push_back(path + ": expected " + structure.name + " (an object), got " + got(value));
      return;
    }
    for (const Property& property : structure.properties) {
      const auto found = value.find(property.name);
      if (found == value.end()) {
        if (!property.optional) {
          out.push_back(path + ": missing required property \"" + property.name + "\" of " +
                        structure.name);
        }
        continue;
      }
      check(*property.type, *found, member(path, property.name), out, depth + 1, options_.strict);
    }
    if (reportExtras) {
      for (const auto& [key, entry] : value.items()) {
        if (structure.find(key) == nullptr) {
          out.push_back(member(path, key) + ": " + structure.name + " has no property \"" + key +
                        "\"");
        }
      }
    }
  }

  void checkEnumeration(const std::string& name, const Json& entry, const Json& value,
                        const std::string& path, Violations& out) const {
    const std::string& base = entry.at("type").at("name").get_ref<const std::string&>();
    if (!fitsBase(base, value)) {
      out.push_back(path + ": expected " + name + " (a " + base + "), got " + got(value));
      return;
    }
    if (entry.value("supportsCustomValues", false)) {
      return;
    }
    std::string known;
    std::size_t listed = 0;
    for (const Json& candidate : entry.at("values")) {
      if (candidate.at("value") == value) {
        return;
      }
      if (++listed <= 12) {
        known += (known.empty() ? "" : ", ") + candidate.at("value").dump();
      }
    }
    if (listed > 12) {
      known += ", ...";
    }
    out.push_back(path + ": " + brief(value) + " is not a value of " + name + " (" + known + ")");
  }

  // On failure, names the alternatives and explains the closest one: among those whose JSON
  // kind fits, the one with the fewest violations.
  void checkOr(const Json& type, const Json& value, const std::string& path, Violations& out,
               int depth, bool reportExtras) const {
    const Json& items = type.at("items");
    std::vector<Violations> attempts(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      check(items[i], value, path, attempts[i], depth + 1, reportExtras);
      if (attempts[i].empty()) {
        return;
      }
    }
    std::size_t best = items.size();
    std::size_t fitting = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!shapeFits(items[i], value, 0)) {
        continue;
      }
      ++fitting;
      if (best == items.size() || attempts[i].size() < attempts[best].size()) {
        best = i;
      }
    }
    if (best == items.size()) {
      out.push_back(path + ": expected " + describe(type) + ", got " + got(value));
      return;
    }
    // With one plausible alternative (`Hover | null` given an object) its own explanation is
    // clearer without the list of the others.
    if (fitting > 1) {
      out.push_back(path + ": matches none of " + describe(type) + "; closest is " +
                    describe(items[best]) + ":");
    }
    out.insert(out.end(), std::make_move_iterator(attempts[best].begin()),
               std::make_move_iterator(attempts[best].end()));
  }

  void checkAnd(const Json& type, const Json& value, const std::string& path, Violations& out,
                int depth, bool reportExtras) const {
    // Each part sees only its own properties, so extras are judged against all parts together.
    for (const Json& item : type.at("items")) {
      check(item, value, path, out, depth + 1, false);
    }
    std::set<std::string> declared;
    if (!reportExtras || !value.is_object() || !collectProperties(type, declared, depth)) {
      return;
    }
    for (const auto& [key, entry] : value.items()) {
      if (declared.count(key) == 0) {
        out.push_back(member(path, key) + ": " + describe(type) + " has no property \"" + key +
                      "\"");
      }
    }
  }

  // The property names of a structure-like type; false if it is not one.
  bool collectProperties(const Json& type, std::set<std::string>& names, int depth) const {
    if (depth > kMaxDepth) {
      return false;
    }
    const std::string& kind = type.at("kind").get_ref<const std::string&>();
    const Structure* structure = nullptr;
    if (kind == "literal") {
      structure = &data_.literals.at(&type);
    } else if (kind == "and") {
      for (const Json& item : type.at("items")) {
        if (!collectProperties(item, names, depth + 1)) {
          return false;
        }
      }
      return true;
    } else if (kind == "reference") {
      const std::string& name = type.at("name").get_ref<const std::string&>();
      if (const auto alias = data_.aliases.find(name); alias != data_.aliases.end()) {
        return collectProperties(alias->second->at("type"), names, depth + 1);
      }
      const auto found = data_.structures.find(name);
      if (found == data_.structures.end()) {
        return false;
      }
      structure = &found->second;
    } else {
      return false;
    }
    for (const Property& property : structure->properties) {
      names.insert(property.name);
    }
    return true;
  }

  // Whether `value` has the JSON kind `type` wants, ignoring everything inside it. `depth`
  // only counts alias and union levels, which a sane model keeps shallow.
  bool shapeFits(const Json& type, const Json& value, int depth) const {
    if (depth > kMaxAliasDepth) {
      return false;
    }
    const std::string& kind = type.at("kind").get_ref<const std::string&>();
    if (kind == "base") {
      return fitsBase(type.at("name").get_ref<const std::string&>(), value);
    }
    if (kind == "reference") {
      const std::string& name = type.at("name").get_ref<const std::string&>();
      if (data_.structures.count(name) > 0) {
        return value.is_object();
      }
      if (const auto alias = data_.aliases.find(name); alias != data_.aliases.end()) {
        return shapeFits(alias->second->at("type"), value, depth + 1);
      }
      if (const auto enumeration = data_.enumerations.find(name);
          enumeration != data_.enumerations.end()) {
        return fitsBase(enumeration->second->at("type").at("name").get_ref<const std::string&>(),
                        value);
      }
      return false;
    }
    if (kind == "array" || kind == "tuple") {
      return value.is_array();
    }
    if (kind == "map" || kind == "literal") {
      return value.is_object();
    }
    if (kind == "or" || kind == "and") {
      bool any = false;
      bool all = true;
      for (const Json& item : type.at("items")) {
        const bool fits = shapeFits(item, value, depth + 1);
        any = any || fits;
        all = all && fits;
      }
      return kind == "or" ? any : all;
    }
    if (kind == "stringLiteral") {
      return value.is_string();
    }
    if (kind == "integerLiteral") {
      return value.is_number();
    }
    return value.is_boolean();
  }

  static bool fitsBase(const std::string& name, const Json& value) {
    if (name == "string" || name == "RegExp") {
      return value.is_string();
    }
    if (name == "URI" || name == "DocumentUri") {
      return value.is_string() && hasUriScheme(value.get_ref<const std::string&>());
    }
    if (name == "integer") {
      return isIntegral(value, kIntegerMin, kIntegerMax);
    }
    if (name == "uinteger") {
      return isIntegral(value, 0, kIntegerMax);
    }
    if (name == "decimal") {
      return value.is_number();
    }
    if (name == "boolean") {
      return value.is_boolean();
    }
    return value.is_null();
  }

  const MetaModel::Data& data_;
  const CheckOptions& options_;
};

// `params` null means absent.
void checkParams(const TypeChecker& checker, const Method& method, const Json* params,
                 const std::string& path, Violations& out) {
  const bool absent = params == nullptr || params->is_null();
  if (method.params == nullptr) {
    if (!absent) {
      out.push_back(path + ": " + method.name + " takes no params");
    }
    return;
  }
  if (absent) {
    out.push_back(
        path + ": " + method.name + " requires params (" +
        (method.params->is_array() ? std::string("an array") : checker.describe(*method.params)) +
        ")");
    return;
  }
  if (!method.params->is_array()) {
    checker.check(*method.params, *params, path, out);
    return;
  }
  const Json& types = *method.params;
  if (!params->is_array() || params->size() != types.size()) {
    out.push_back(path + ": expected an array of " + std::to_string(types.size()) +
                  " params, got " + got(*params));
    return;
  }
  for (std::size_t i = 0; i < types.size(); ++i) {
    checker.check(types[i], (*params)[i], element(path, i), out);
  }
}

const char* senderName(Sender sender) {
  return sender == Sender::Client ? "client" : "server";
}

// Whether `direction` lets `sender` send the message.
bool maySend(Sender sender, const std::string& direction) {
  return direction == "both" ||
         direction == (sender == Sender::Client ? "clientToServer" : "serverToClient");
}

// "Notification and requests whose methods start with '$/' are messages which are protocol
// implementation dependent": unknown ones are allowed and cannot be checked.
bool isImplementationDependent(const std::string& method) {
  return method.rfind("$/", 0) == 0;
}

} // namespace

Violations MetaModel::checkType(std::string_view typeName, const Json& value,
                                const CheckOptions& options) const {
  Violations out;
  if (!hasType(typeName)) {
    out.push_back("$: the model has no type '" + std::string(typeName) + "'");
    return out;
  }
  TypeChecker(*data_, options).checkNamed(std::string(typeName), value, "$", out);
  return out;
}

Violations MetaModel::checkRequestParams(std::string_view method, const Json& params,
                                         const CheckOptions& options) const {
  const auto found = data_->requests.find(std::string(method));
  if (found == data_->requests.end()) {
    return {"$: the model has no request '" + std::string(method) + "'"};
  }
  Violations out;
  checkParams(TypeChecker(*data_, options), found->second, &params, "$", out);
  return out;
}

Violations MetaModel::checkRequestResult(std::string_view method, const Json& result,
                                         const CheckOptions& options) const {
  const auto found = data_->requests.find(std::string(method));
  if (found == data_->requests.end()) {
    return {"$: the model has no request '" + std::string(method) + "'"};
  }
  Violations out;
  TypeChecker(*data_, options).check(*found->second.result, result, "$", out);
  return out;
}

Violations MetaModel::checkNotificationParams(std::string_view method, const Json& params,
                                              const CheckOptions& options) const {
  const auto found = data_->notifications.find(std::string(method));
  if (found == data_->notifications.end()) {
    return {"$: the model has no notification '" + std::string(method) + "'"};
  }
  Violations out;
  checkParams(TypeChecker(*data_, options), found->second, &params, "$", out);
  return out;
}

Violations MetaModel::checkMessage(const Json& message, const PendingRequests& pending,
                                   const CheckOptions& options) const {
  return checkMessageFrom(Sender::Server, message, pending, options);
}

Violations MetaModel::checkMessageFrom(Sender sender, const Json& message,
                                       const PendingRequests& pending,
                                       const CheckOptions& options) const {
  Violations out;
  if (!message.is_object()) {
    out.push_back("$: a JSON-RPC message must be an object, got " + got(message));
    return out;
  }
  const TypeChecker checker(*data_, options);
  if (message.value("jsonrpc", Json()) != "2.0") {
    out.push_back("$.jsonrpc: must be \"2.0\"");
  }
  if (options.strict) {
    static const std::set<std::string> kMembers = {"jsonrpc", "id",     "method",
                                                   "params",  "result", "error"};
    for (const auto& [key, entry] : message.items()) {
      if (kMembers.count(key) == 0) {
        out.push_back(member("$", key) + ": not a JSON-RPC message member");
      }
    }
  }
  const auto id = message.find("id");
  const bool hasId = id != message.end();
  const bool hasResult = message.contains("result");
  const bool hasError = message.contains("error");

  if (const auto methodMember = message.find("method"); methodMember != message.end()) {
    if (!methodMember->is_string()) {
      out.push_back("$.method: must be a string, got " + got(*methodMember));
      return out;
    }
    const std::string method = methodMember->get<std::string>();
    if (hasResult || hasError) {
      out.push_back("$: a request or notification has no \"result\" or \"error\"");
    }
    const Json* params = nullptr;
    if (const auto found = message.find("params"); found != message.end()) {
      params = &*found;
      if (!found->is_object() && !found->is_array()) {
        out.push_back("$.params: must be an object or an array when present, got " + got(*found));
      }
    }
    if (hasId && !isRequestId(*id)) {
      out.push_back("$.id: a request id must be an integer or a string, got " + got(*id));
    }
    const auto& table = hasId ? data_->requests : data_->notifications;
    const auto found = table.find(method);
    if (found == table.end()) {
      if (!isImplementationDependent(method)) {
        out.push_back("$.method: the model has no " +
                      std::string(hasId ? "request" : "notification") + " '" + method + "'");
      }
      return out;
    }
    if (!maySend(sender, found->second.direction)) {
      out.push_back("$.method: " + method + " is " + found->second.direction + "; the " +
                    senderName(sender) + " must not send it");
    }
    checkParams(checker, found->second, params, "$.params", out);
    return out;
  }

  if (!hasId) {
    out.push_back("$: neither a request, a notification nor a response (no \"method\", no \"id\")");
    return out;
  }
  if (!isRequestId(*id) && !id->is_null()) {
    out.push_back("$.id: must be an integer, a string or null, got " + got(*id));
  }
  if (hasResult == hasError) {
    out.push_back("$: a response needs exactly one of \"result\" and \"error\"");
    return out;
  }
  if (hasError) {
    const Json& error = message.at("error");
    if (!error.is_object()) {
      out.push_back("$.error: must be an object, got " + got(error));
      return out;
    }
    if (!error.contains("code") || !isIntegral(error.at("code"), kIntegerMin, kIntegerMax)) {
      out.push_back("$.error.code: must be an integer");
    }
    if (!error.contains("message") || !error.at("message").is_string()) {
      out.push_back("$.error.message: must be a string");
    }
  }
  if (id->is_null()) {
    if (hasResult) {
      out.push_back("$.id: a successful response must carry the request's id");
    }
    return out;
  }
  const auto request = pending.find(*id);
  if (request == pending.end()) {
    out.push_back("$.id: " + brief(*id) + " answers no pending request");
    return out;
  }
  const auto method = data_->requests.find(request->second);
  if (method == data_->requests.end()) {
    out.push_back("$.id: the pending request's method '" + request->second +
                  "' is not in the model");
    return out;
  }
  const Sender requester = sender == Sender::Client ? Sender::Server : Sender::Client;
  if (!maySend(requester, method->second.direction)) {
    out.push_back("$.id: answers " + request->second + ", which the " + senderName(requester) +
                  " must not send");
  }
  if (hasResult) {
    checker.check(*method->second.result, message.at("result"), "$.result", out);
  } else if (method->second.errorData != nullptr && message.at("error").contains("data")) {
    checker.check(*method->second.errorData, message.at("error").at("data"), "$.error.data", out);
  }
  return out;
}

ConversationChecker::ConversationChecker(const MetaModel& model, CheckOptions options)
    : model_(model), options_(options) {}

Violations ConversationChecker::clientSent(const Json& message) {
  return record(Sender::Client, message);
}

Violations ConversationChecker::serverSent(const Json& message) {
  return record(Sender::Server, message);
}

Violations ConversationChecker::record(Sender sender, const Json& message) {
  PendingRequests& own = sender == Sender::Client ? fromClient_ : fromServer_;
  PendingRequests& other = sender == Sender::Client ? fromServer_ : fromClient_;
  Violations out = model_.checkMessageFrom(sender, message, other, options_);
  if (!message.is_object() || !message.contains("id") || !isRequestId(message.at("id"))) {
    return out;
  }
  const Json& id = message.at("id");
  if (!message.contains("method")) {
    other.erase(id); // answered; a second answer will find nothing pending
    return out;
  }
  if (!message.at("method").is_string()) {
    return out;
  }
  if (const auto previous = own.find(id); previous != own.end()) {
    out.push_back("$.id: " + brief(id) + " is still in use by a pending " + previous->second +
                  " request");
    return out;
  }
  own.emplace(id, message.at("method").get<std::string>());
  return out;
}

Violations ConversationChecker::unanswered() const {
  Violations out;
  for (const auto& [sender, pending] :
       {std::pair{Sender::Client, &fromClient_}, std::pair{Sender::Server, &fromServer_}}) {
    for (const auto& [id, method] : *pending) {
      out.push_back("request " + brief(id) + " (" + method + ") from the " + senderName(sender) +
                    " was never answered");
    }
  }
  return out;
}

} // namespace rcl::lsp::metamodel
