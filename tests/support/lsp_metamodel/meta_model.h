#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

// Conformance checks against the LSP 3.17 meta model, for the language server's tests.
namespace rcl::lsp::metamodel {

using Json = nlohmann::json;

// One line per problem, each starting with a JSON path: "$.diagnostics[0].severity: ...".
// Empty means the value conforms.
using Violations = std::vector<std::string>;

// Requests that were sent and not answered yet: id → method.
using PendingRequests = std::map<Json, std::string>;

enum class Sender { Client, Server };

struct CheckOptions {
  // Also report properties a structure does not declare. The protocol allows them (its types
  // are open TypeScript interfaces and receivers ignore what they do not know), so they are
  // accepted by default; strict mode catches misspelt property names in what we send.
  bool strict = false;
};

class MetaModel {
public:
  // Throws std::runtime_error naming the file and the problem; a model with an unknown type
  // kind, an unresolvable reference or a structure cycle is refused as a whole.
  static MetaModel load(const std::string& path);
  static MetaModel fromJson(Json model, const std::string& origin = "<json>");
  // The copy configured at build time (RCL_LSP_METAMODEL_JSON), loaded once.
  static const MetaModel& lsp317();

  MetaModel(MetaModel&&) noexcept;
  MetaModel& operator=(MetaModel&&) noexcept;
  ~MetaModel();

  std::string version() const;
  // Structures, enumerations and type aliases.
  bool hasType(std::string_view name) const;
  bool hasRequest(std::string_view method) const;
  bool hasNotification(std::string_view method) const;

  Violations checkType(std::string_view typeName, const Json& value,
                       const CheckOptions& options = {}) const;
  // A null `params` stands for params left out, which only parameterless methods allow.
  Violations checkRequestParams(std::string_view method, const Json& params,
                                const CheckOptions& options = {}) const;
  Violations checkRequestResult(std::string_view method, const Json& result,
                                const CheckOptions& options = {}) const;
  Violations checkNotificationParams(std::string_view method, const Json& params,
                                     const CheckOptions& options = {}) const;

  // A whole JSON-RPC message sent by the server: a response to one of `pending` (the client's
  // requests) is checked against that request's result type (or its error against errorData),
  // a notification or server-to-client request against its params type and direction.
  Violations checkMessage(const Json& message, const PendingRequests& pending,
                          const CheckOptions& options = {}) const;
  // The same for either side; `pending` holds the requests the other side sent.
  Violations checkMessageFrom(Sender sender, const Json& message, const PendingRequests& pending,
                              const CheckOptions& options = {}) const;

  struct Data;

private:
  explicit MetaModel(std::unique_ptr<Data> data);
  std::unique_ptr<Data> data_;
};

// Follows a session in both directions: checks every message, remembers requests, and reports
// responses to unknown ids, second responses to one request and requests never answered.
class ConversationChecker {
public:
  explicit ConversationChecker(const MetaModel& model, CheckOptions options = {});

  Violations clientSent(const Json& message);
  Violations serverSent(const Json& message);
  // Requests either side sent that were not answered.
  Violations unanswered() const;

private:
  Violations record(Sender sender, const Json& message);

  const MetaModel& model_;
  CheckOptions options_;
  PendingRequests fromClient_;
  PendingRequests fromServer_;
};

} // namespace rcl::lsp::metamodel
