#pragma once
// A client for OpenAI-compatible chat-completions endpoints (llama.cpp server, Ollama, vLLM,
// hosted APIs), over libcurl. One call sends the whole conversation and returns the reply's
// text (choices[0].message.content).
//
// Failures it retries, with exponential backoff: connection errors, timeouts, HTTP 429 and
// 5xx. Failures it reports at once: other HTTP errors, a body that is not JSON, JSON without
// choices[0].message.content. Each becomes a ChatError whose message says what came back.
#include <stdexcept>
#include <string>
#include <vector>

namespace rcl::verifier {

struct ChatMessage {
  std::string role; // "system", "user", "assistant"
  std::string content;
};

struct ChatOptions {
  /// ".../v1/chat/completions", or a base URL such as "http://localhost:8080/v1", to which
  /// "/chat/completions" is added.
  std::string endpoint;
  std::string model = "default";
  std::string apiKey; // sent as "Authorization: Bearer ..." when not empty
  double temperature = 0;
  long timeoutSeconds = 120;       // per request, connection included
  int retries = 3;                 // extra attempts after the first
  long backoffMilliseconds = 1000; // before the first retry; doubles each time
};

class ChatError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The URL requests go to: `endpoint`, with "/chat/completions" added unless it ends so.
std::string chatCompletionsUrl(const std::string& endpoint);

class ChatClient {
public:
  explicit ChatClient(ChatOptions options);
  /// The assistant's reply; throws ChatError.
  std::string complete(const std::vector<ChatMessage>& messages) const;
  /// Requests made so far, retries included (for the log).
  int attempts() const { return attempts_; }

private:
  ChatOptions options_;
  mutable int attempts_ = 0;
};

} // namespace rcl::verifier
