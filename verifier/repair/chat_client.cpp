#include "repair/chat_client.h"

#include <algorithm>
#include <chrono>
#include <curl/curl.h>
#include <nlohmann/json.hpp>
#include <thread>

namespace rcl::verifier {

namespace {

/// curl_global_init is not thread-safe; the first client does it once for the process.
void initCurlOnce() {
  static const bool done = [] {
    curl_global_init(CURL_GLOBAL_DEFAULT);
    return true;
  }();
  (void)done;
}

size_t appendBody(char* data, size_t size, size_t count, void* user) {
  static_cast<std::string*>(user)->append(data, size * count);
  return size * count;
}

struct HttpResult {
  bool transportOk = false; // false: no HTTP answer (connection refused, timeout...)
  std::string transportError;
  long status = 0;
  std::string body;
};

HttpResult post(const std::string& url, const std::string& body, const ChatOptions& options) {
  HttpResult result;
  CURL* curl = curl_easy_init();
  if (curl == nullptr) {
    result.transportError = "cannot start an HTTP request (curl_easy_init failed)";
    return result;
  }
  char errorBuffer[CURL_ERROR_SIZE] = {};
  curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
  headers = curl_slist_append(headers, "Accept: application/json");
  // No "Expect: 100-continue" round trip before the (large) prompt: many small servers never
  // answer it, and curl would wait a second each time.
  headers = curl_slist_append(headers, "Expect:");
  const std::string auth = "Authorization: Bearer " + options.apiKey;
  if (!options.apiKey.empty()) {
    headers = curl_slist_append(headers, auth.c_str());
  }
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, appendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &result.body);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errorBuffer);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT, options.timeoutSeconds);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT, std::min(options.timeoutSeconds, 30L));
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L); // timeouts without SIGALRM
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L);
  const CURLcode code = curl_easy_perform(curl);
  if (code == CURLE_OK) {
    result.transportOk = true;
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &result.status);
  } else {
    result.transportError = errorBuffer[0] != '\0' ? errorBuffer : curl_easy_strerror(code);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return result;
}

std::string excerpt(const std::string& body) {
  std::string out = body.substr(0, 200);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20) {
      c = ' ';
    }
  }
  return body.size() > 200 ? out + "..." : out;
}

std::string replyText(const std::string& body) {
  const nlohmann::json reply = nlohmann::json::parse(body, nullptr, false);
  if (reply.is_discarded()) {
    throw ChatError("the endpoint's reply is not JSON: " + excerpt(body));
  }
  if (reply.is_object() && reply.contains("error")) {
    const auto& e = reply["error"];
    const std::string message = e.is_object() && e.contains("message") && e["message"].is_string()
                                    ? e["message"].get<std::string>()
                                    : e.dump();
    throw ChatError("the endpoint reported an error: " + excerpt(message));
  }
  if (!reply.is_object() || !reply.contains("choices") || !reply["choices"].is_array() ||
      reply["choices"].empty()) {
    throw ChatError("the endpoint's reply has no choices: " + excerpt(body));
  }
  const auto& choice = reply["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object() ||
      !choice["message"].contains("content") || !choice["message"]["content"].is_string()) {
    throw ChatError("the endpoint's reply has no choices[0].message.content text: " +
                    excerpt(body));
  }
  return choice["message"]["content"].get<std::string>();
}

} // namespace

std::string chatCompletionsUrl(const std::string& endpoint) {
  std::string url = endpoint;
  while (!url.empty() && url.back() == '/') {
    url.pop_back();
  }
  const std::string suffix = "/chat/completions";
  if (url.size() < suffix.size() ||
      url.compare(url.size() - suffix.size(), suffix.size(), suffix) != 0) {
    url += suffix;
  }
  return url;
}

ChatClient::ChatClient(ChatOptions options) : options_(std::move(options)) {
  initCurlOnce();
}

std::string ChatClient::complete(const std::vector<ChatMessage>& messages) const {
  nlohmann::json request;
  request["model"] = options_.model;
  request["temperature"] = options_.temperature;
  request["stream"] = false;
  request["messages"] = nlohmann::json::array();
  for (const ChatMessage& m : messages) {
    request["messages"].push_back({{"role", m.role}, {"content", m.content}});
  }
  // Invalid UTF-8 (a model may echo anything) becomes U+FFFD instead of throwing.
  const std::string body = request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::string url = chatCompletionsUrl(options_.endpoint);
  long backoff = options_.backoffMilliseconds;
  std::string lastProblem;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    if (attempt > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(backoff));
      backoff *= 2;
    }
    ++attempts_;
    const HttpResult http = post(url, body, options_);
    if (!http.transportOk) {
      lastProblem = "cannot reach " + url + ": " + http.transportError;
      continue;
    }
    if (http.status == 429 || http.status >= 500) {
      lastProblem =
          url + " answered HTTP " + std::to_string(http.status) + ": " + excerpt(http.body);
      continue;
    }
    if (http.status < 200 || http.status >= 300) {
      throw ChatError(url + " answered HTTP " + std::to_string(http.status) + ": " +
                      excerpt(http.body));
    }
    return replyText(http.body);
  }
  throw ChatError(lastProblem + " (gave up after " + std::to_string(options_.retries + 1) +
                  " attempts)");
}

} // namespace rcl::verifier
