#pragma once

#include "lsp_metamodel/meta_model.h"

#include <string>
#include <unordered_map>
#include <vector>

// The indexed model shared by meta_model.cpp (loading) and conformance_checker.cpp (checking).
// Type nodes are pointers into `model`, which never changes after loading.
namespace rcl::lsp::metamodel {

struct Property {
  std::string name;
  const Json* type = nullptr;
  bool optional = false;
};

// A structure or structure literal with its inherited properties flattened in: own properties
// first, so a redefinition (CreateFile.kind narrowing ResourceOperation.kind) wins.
struct Structure {
  std::string name;
  std::vector<Property> properties;
  const Property* find(std::string_view property) const;
};

struct Method {
  std::string name;
  const Json* params = nullptr; // null: the method takes no params
  const Json* result = nullptr; // requests only
  const Json* errorData = nullptr;
  std::string direction; // clientToServer, serverToClient or both
};

struct MetaModel::Data {
  Json model;
  std::string origin;
  std::unordered_map<std::string, Structure> structures;
  std::unordered_map<const Json*, Structure> literals; // keyed by the literal's type node
  std::unordered_map<std::string, const Json*> enumerations;
  std::unordered_map<std::string, const Json*> aliases;
  std::unordered_map<std::string, Method> requests;
  std::unordered_map<std::string, Method> notifications;
};

} // namespace rcl::lsp::metamodel
