#include "lsp_metamodel/meta_model.h"

#include "lsp_metamodel/meta_model_data.h"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rcl::lsp::metamodel {
namespace {

const std::set<std::string, std::less<>> kBaseTypes = {
    "URI", "DocumentUri", "integer", "uinteger", "decimal", "RegExp", "string", "boolean", "null"};

// Builds the index and refuses a model it could not check against, naming where the problem is.
class Indexer {
public:
  explicit Indexer(MetaModel::Data& data) : data_(data) {}

  void run() {
    const Json& model = data_.model;
    if (!model.is_object()) {
      fail("$", "the model must be an object");
    }
    for (const char* section :
         {"requests", "notifications", "structures", "enumerations", "typeAliases"}) {
      if (!model.contains(section) || !model.at(section).is_array()) {
        fail("$", std::string("missing array \"") + section + "\"");
      }
    }
    for (const Json& entry : model.at("enumerations")) {
      data_.enumerations[nameOf(entry, "$.enumerations")] = &entry;
    }
    for (const Json& entry : model.at("typeAliases")) {
      data_.aliases[nameOf(entry, "$.typeAliases")] = &entry;
    }
    for (const Json& entry : model.at("structures")) {
      structureEntries_[nameOf(entry, "$.structures")] = &entry;
    }
    for (const auto& [name, entry] : structureEntries_) {
      flatten(name);
    }
    indexMethods("requests", data_.requests);
    indexMethods("notifications", data_.notifications);
    for (const auto& [name, entry] : data_.aliases) {
      validate(entry->at("type"), "$.typeAliases." + name);
    }
    for (const auto& [name, entry] : data_.enumerations) {
      validateEnumeration(*entry, "$.enumerations." + name);
    }
    for (const auto& [name, structure] : data_.structures) {
      for (const Property& property : structure.properties) {
        validate(*property.type, "$.structures." + name + "." + property.name);
      }
    }
  }

private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw std::runtime_error(data_.origin + ": " + path + ": " + problem);
  }

  std::string nameOf(const Json& entry, const std::string& path) const {
    if (!entry.is_object() || !entry.contains("name") || !entry.at("name").is_string()) {
      fail(path, "an entry without a string \"name\"");
    }
    return entry.at("name").get<std::string>();
  }

  std::vector<Property> propertiesOf(const Json& owner, const std::string& path) const {
    std::vector<Property> properties;
    if (!owner.contains("properties") || !owner.at("properties").is_array()) {
      fail(path, "no \"properties\" array");
    }
    for (const Json& property : owner.at("properties")) {
      if (!property.contains("type")) {
        fail(path, "a property without a type");
      }
      properties.push_back(
          {nameOf(property, path), &property.at("type"), property.value("optional", false)});
    }
    return properties;
  }

  const Structure& flatten(const std::string& name) {
    if (const auto done = data_.structures.find(name); done != data_.structures.end()) {
      return done->second;
    }
    const std::string path = "$.structures." + name;
    if (!inProgress_.insert(name).second) {
      fail(path, "inherits from itself");
    }
    const Json& entry = *structureEntries_.at(name);
    Structure structure{name, propertiesOf(entry, path)};
    for (const char* relation : {"extends", "mixins"}) {
      if (!entry.contains(relation)) {
        continue;
      }
      for (const Json& base : entry.at(relation)) {
        if (base.value("kind", "") != "reference" || !base.contains("name") ||
            structureEntries_.count(base.at("name").get<std::string>()) == 0) {
          fail(path, std::string("\"") + relation + "\" names something that is not a structure");
        }
        for (const Property& inherited : flatten(base.at("name").get<std::string>()).properties) {
          if (structure.find(inherited.name) == nullptr) {
            structure.properties.push_back(inherited);
          }
        }
      }
    }
    inProgress_.erase(name);
    return data_.structures.emplace(name, std::move(structure)).first->second;
  }

  void indexMethods(const char* section, std::unordered_map<std::string, Method>& out) {
    const bool isRequest = std::string_view(section) == "requests";
    for (const Json& entry : data_.model.at(section)) {
      const std::string path = std::string("$.") + section;
      if (!entry.is_object() || !entry.contains("method") || !entry.at("method").is_string()) {
        fail(path, "an entry without a string \"method\"");
      }
      Method method;
      method.name = entry.at("method").get<std::string>();
      method.direction = entry.value("messageDirection", "");
      const std::string where = path + "[\"" + method.name + "\"]";
      if (method.direction != "clientToServer" && method.direction != "serverToClient" &&
          method.direction != "both") {
        fail(where, "unknown messageDirection '" + method.direction + "'");
      }
      if (entry.contains("params")) {
        method.params = &entry.at("params");
        if (method.params->is_array()) {
          for (const Json& item : *method.params) {
            validate(item, where + ".params");
          }
        } else {
          validate(*method.params, where + ".params");
        }
      }
      if (isRequest) {
        if (!entry.contains("result")) {
          fail(where, "a request without a result type");
        }
        method.result = &entry.at("result");
        validate(*method.result, where + ".result");
      }
      if (entry.contains("errorData")) {
        method.errorData = &entry.at("errorData");
        validate(*method.errorData, where + ".errorData");
      }
      out[method.name] = std::move(method);
    }
  }

  void validateEnumeration(const Json& entry, const std::string& path) const {
    const std::string base = entry.contains("type") ? entry.at("type").value("name", "") : "";
    if (base != "string" && base != "integer" && base != "uinteger") {
      fail(path, "an enumeration must be of type string, integer or uinteger");
    }
    if (!entry.contains("values") || !entry.at("values").is_array()) {
      fail(path, "no \"values\" array");
    }
    for (const Json& value : entry.at("values")) {
      const bool ok = value.contains("value") && (base == "string" ? value.at("value").is_string()
                                                                   : value.at("value").is_number());
      if (!ok) {
        fail(path, "a value that is not a " + base);
      }
    }
  }

  void validate(const Json& type, const std::string& path) {
    if (!type.is_object() || !type.contains("kind") || !type.at("kind").is_string()) {
      fail(path, "a type without a \"kind\"");
    }
    const std::string kind = type.at("kind").get<std::string>();
    const auto need = [&](const char* member) -> const Json& {
      if (!type.contains(member)) {
        fail(path, "a " + kind + " type without \"" + member + "\"");
      }
      return type.at(member);
    };
    if (kind == "base") {
      if (kBaseTypes.count(need("name").get<std::string>()) == 0) {
        fail(path, "unknown base type " + type.at("name").dump());
      }
    } else if (kind == "reference") {
      const std::string name = need("name").get<std::string>();
      if (structureEntries_.count(name) == 0 && data_.enumerations.count(name) == 0 &&
          data_.aliases.count(name) == 0) {
        fail(path, "reference to unknown type '" + name + "'");
      }
    } else if (kind == "array") {
      validate(need("element"), path + "[]");
    } else if (kind == "map") {
      validate(need("key"), path + "{key}");
      validate(need("value"), path + "{value}");
    } else if (kind == "and" || kind == "or" || kind == "tuple") {
      const Json& items = need("items");
      if (!items.is_array() || (kind != "tuple" && items.empty())) {
        fail(path, "\"items\" must be a non-empty array");
      }
      const std::string itemPath = path + "(" + kind + ")";
      for (const Json& item : items) {
        validate(item, itemPath);
      }
    } else if (kind == "literal") {
      const Json& value = need("value");
      Structure literal{"", propertiesOf(value, path)};
      literal.name = "{";
      for (const Property& property : literal.properties) {
        literal.name += literal.name.size() > 1 ? ", " : " ";
        literal.name += property.name;
        literal.name += property.optional ? "?" : "";
        validate(*property.type, path + "." + property.name);
      }
      literal.name += " }";
      data_.literals.emplace(&type, std::move(literal));
    } else if (kind == "stringLiteral") {
      if (!need("value").is_string()) {
        fail(path, "a stringLiteral whose value is not a string");
      }
    } else if (kind == "integerLiteral") {
      if (!need("value").is_number_integer()) {
        fail(path, "an integerLiteral whose value is not an integer");
      }
    } else if (kind == "booleanLiteral") {
      if (!need("value").is_boolean()) {
        fail(path, "a booleanLiteral whose value is not a boolean");
      }
    } else {
      fail(path, "unknown type kind '" + kind + "'");
    }
  }

  MetaModel::Data& data_;
  std::unordered_map<std::string, const Json*> structureEntries_;
  std::set<std::string> inProgress_;
};

} // namespace

const Property* Structure::find(std::string_view property) const {
  for (const Property& candidate : properties) {
    if (candidate.name == property) {
      return &candidate;
    }
  }
  return nullptr;
}

MetaModel::MetaModel(std::unique_ptr<Data> data) : data_(std::move(data)) {}
MetaModel::MetaModel(MetaModel&&) noexcept = default;
MetaModel& MetaModel::operator=(MetaModel&&) noexcept = default;
MetaModel::~MetaModel() = default;

MetaModel MetaModel::fromJson(Json model, const std::string& origin) {
  auto data = std::make_unique<Data>();
  data->model = std::move(model);
  data->origin = origin;
  Indexer(*data).run();
  return MetaModel(std::move(data));
}

MetaModel MetaModel::load(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::runtime_error(path + ": cannot open the LSP meta model");
  }
  std::ostringstream text;
  text << file.rdbuf();
  Json model = Json::parse(text.str(), nullptr, false);
  if (model.is_discarded()) {
    throw std::runtime_error(path + ": the LSP meta model is not valid JSON");
  }
  return fromJson(std::move(model), path);
}

const MetaModel& MetaModel::lsp317() {
  static const MetaModel model = load(RCL_LSP_METAMODEL_JSON);
  return model;
}

std::string MetaModel::version() const {
  return data_->model.contains("metaData") ? data_->model.at("metaData").value("version", "") : "";
}

bool MetaModel::hasType(std::string_view name) const {
  const std::string key(name);
  return data_->structures.count(key) + data_->enumerations.count(key) + data_->aliases.count(key) >
         0;
}

bool MetaModel::hasRequest(std::string_view method) const {
  return data_->requests.count(std::string(method)) > 0;
}

bool MetaModel::hasNotification(std::string_view method) const {
  return data_->notifications.count(std::string(method)) > 0;
}

} // namespace rcl::lsp::metamodel
