#include "protocol/lsp_server.h"

#include "protocol/protocol_error.h"
#include "protocol/server_state.h"
#include "server/workspace_commands.h"
#include "transport/logger.h"
#include "transport/transport.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stop_token>
#include <thread>

namespace rcl::lsp {

namespace {

struct Message {
  enum class Kind { Call, Notification, Exit, Stop, Completion } kind = Kind::Notification;
  std::string method;
  Json params;
  Json id;
  /// Completion: finishes a request whose work ran in the background (on the worker thread).
  std::function<void()> complete;
};

enum class Lifecycle { Uninitialized, Running, ShutDown };

constexpr std::chrono::microseconds kCoalesceAfter{10000};

} // namespace

struct LspServer::Impl {
  Impl(Transport& transport, Logger& log, ServerOptions options)
      : transport(transport), log(log),
        state(transport, log, std::move(options.docsUri), std::move(options.worldPart)) {
    addTextSyncHandlers(handlers);
    addLanguageFeatureHandlers(handlers);
    addWorkspaceHandlers(handlers);
    worker = std::thread([this] { work(); });
  }

  Transport& transport;
  Logger& log;
  ServerState state; // worker thread only
  HandlerTable handlers;
  Lifecycle lifecycle = Lifecycle::Uninitialized;                 // worker thread only
  std::map<std::string, std::chrono::microseconds> lastBuildTime; // worker thread only

  std::mutex mutex;
  std::condition_variable wake;     // the worker: a message was queued
  std::condition_variable exitDone; // the reader: exit was handled
  std::deque<Message> queue;
  std::set<Json> queuedCalls;    // ids of requests queued, not yet started
  std::set<Json> cancelled;      // of those, the ones the client cancelled
  std::set<Json> lifecycleCalls; // of those, initialize and shutdown: never cancelled
  /// Requests whose work runs in the background (BackgroundWork), by id, with the stop source
  /// their cancellation requests, until the worker has answered them.
  std::map<Json, std::stop_source> background;
  /// The background lane: one thread runs the background work in arrival order (a client asking
  /// for ten verifications gets them one after another, not ten threads on the cores the
  /// editor needs).
  struct Job {
    Json id;
    std::string method;
    std::shared_ptr<BackgroundWork> work;
    std::stop_source stop;
  };
  std::deque<Job> lane;
  std::condition_variable_any laneWake;
  std::jthread laneThread;        // started with the first job
  std::optional<Json> handling;   // the request the worker is handling now
  bool handlingCancelled = false; // ... and the client cancelled it meanwhile
  bool exited = false;
  int exitStatus = 1;
  std::thread worker;

  void enqueue(Message message) {
    {
      std::lock_guard lock(mutex);
      if (message.kind == Message::Kind::Call) {
        queuedCalls.insert(message.id);
        if (message.method == "initialize" || message.method == "shutdown") {
          lifecycleCalls.insert(message.id);
        }
      }
      queue.push_back(std::move(message));
    }
    wake.notify_one();
  }

  void cancel(const Json& params) {
    if (!params.is_object() || !params.contains("id")) {
      log.warning("$/cancelRequest without an id");
      return;
    }
    std::lock_guard lock(mutex);
    const Json& id = params["id"];
    // A request still waiting is answered RequestCancelled when the worker reaches it; one whose
    // work runs in the background is asked to stop; a finished one needs nothing. The
    // lifecycle requests are always answered, so the lifecycle stays well defined.
    if (queuedCalls.count(id) && !lifecycleCalls.count(id)) {
      cancelled.insert(id);
    } else if (auto it = background.find(id); it != background.end()) {
      it->second.request_stop();
    } else if (handling == id) {
      handlingCancelled = true; // its work, if it goes to the background, starts stopped
    }
  }

  /// Queues `work` for request `id` on the background lane; its completion comes back through
  /// the message queue, so the worker answers it.
  void startBackground(const Json& id, const std::string& method, BackgroundWork work) {
    std::lock_guard lock(mutex);
    Job job{id, method, std::make_shared<BackgroundWork>(std::move(work)), {}};
    if (handlingCancelled) {
      job.stop.request_stop(); // cancelled while its handler ran: it will not start
    }
    background[id] = job.stop;
    lane.push_back(std::move(job));
    if (!laneThread.joinable()) {
      laneThread = std::jthread([this](std::stop_token stop) { runLane(stop); });
    }
    laneWake.notify_one();
  }

  /// The background lane's thread: runs each job (unless it was cancelled before it started)
  /// and queues its completion.
  void runLane(std::stop_token laneStop) {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex);
        laneWake.wait(lock, laneStop, [&] { return !lane.empty(); });
        if (lane.empty()) {
          return; // the server is finishing and nothing is left
        }
        job = std::move(lane.front());
        lane.pop_front();
      }
      auto result = std::make_shared<Json>();
      std::exception_ptr error;
      const std::stop_token stop = job.stop.get_token();
      bool wasCancelled = stop.stop_requested();
      if (!wasCancelled) {
        try {
          *result = job.work->work(stop);
        } catch (...) {
          error = std::current_exception();
          wasCancelled = stop.stop_requested();
        }
      }
      Message done{Message::Kind::Completion, job.method, nullptr, job.id, {}};
      done.complete = [this, job, result, error, wasCancelled] {
        finishBackground(job.id, job.method, *job.work, std::move(*result), error, wasCancelled);
      };
      enqueue(std::move(done));
    }
  }

  /// On the worker thread: the background work of `id` ended; answer it.
  void finishBackground(const Json& id, const std::string& method, BackgroundWork& work,
                        Json result, std::exception_ptr error, bool wasCancelled) {
    {
      std::lock_guard lock(mutex);
      background.erase(id);
    }
    if (work.finally) {
      guarded(method, [&] { work.finally(state); });
    }
    if (wasCancelled) {
      transport.replyError(id, ErrorCode::RequestCancelled,
                           "request " + id.dump() + " was cancelled");
    } else if (error) {
      replyFailure(id, method, error);
    } else {
      if (work.then) {
        guarded(method, [&] { work.then(state); });
      }
      transport.reply(id, result);
    }
  }

  /// Answers every request whose work is in the background, waiting for that work to end (and,
  /// with `cancel`, asking it to stop first). shutdown waits, so each request gets the answer a
  /// server doing one thing at a time would have given; the end of the input cancels. Runs on
  /// the worker thread, or on the finishing thread once the worker is gone.
  void settleBackground(bool cancel) {
    std::unique_lock lock(mutex);
    if (cancel) {
      for (auto& [id, stop] : background) {
        stop.request_stop();
      }
    }
    while (!background.empty()) {
      auto completion = std::find_if(queue.begin(), queue.end(), [](const Message& m) {
        return m.kind == Message::Kind::Completion;
      });
      if (completion == queue.end()) {
        wake.wait(lock);
        continue;
      }
      Message done = std::move(*completion);
      queue.erase(completion);
      lock.unlock();
      done.complete();
      lock.lock();
    }
  }

  /// The background work is stopped, unanswered (after exit nobody listens), and the lane ends.
  void stopBackground() {
    {
      std::lock_guard lock(mutex);
      for (auto& [id, stop] : background) {
        stop.request_stop();
      }
    }
    if (laneThread.joinable()) {
      laneThread.request_stop();
      laneThread.join();
    }
  }

  void work() {
    for (;;) {
      Message message;
      bool wasCancelled = false;
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return !queue.empty(); });
        message = std::move(queue.front());
        queue.pop_front();
        if (message.kind == Message::Kind::Call) {
          queuedCalls.erase(message.id);
          lifecycleCalls.erase(message.id);
          wasCancelled = cancelled.erase(message.id) != 0;
          handling = message.id;
          handlingCancelled = false;
        }
      }
      switch (message.kind) {
      case Message::Kind::Stop:
        return;
      case Message::Kind::Exit: {
        std::lock_guard lock(mutex);
        exited = true;
        exitStatus = lifecycle == Lifecycle::ShutDown ? 0 : 1;
        exitDone.notify_all();
        return;
      }
      case Message::Kind::Call:
        if (wasCancelled) {
          transport.replyError(message.id, ErrorCode::RequestCancelled,
                               "request " + message.id.dump() + " was cancelled");
        } else {
          call(message);
        }
        {
          std::lock_guard lock(mutex);
          handling.reset();
        }
        break;
      case Message::Kind::Completion:
        message.complete();
        break;
      case Message::Kind::Notification:
        notify(message);
        break;
      }
      publishPending();
    }
  }

  /// Publishes the documents changed since their last diagnostics, except a slow one (its last
  /// compilation took kCoalesceAfter or more) whose next change is already queued: a burst of
  /// keystrokes in a huge document then compiles and publishes once. Small documents publish
  /// every version, which keeps what a client sees deterministic.
  void publishPending() {
    if (state.unpublished.empty()) {
      return;
    }
    std::string nextChanged;
    {
      std::lock_guard lock(mutex);
      if (!queue.empty() && queue.front().method == "textDocument/didChange") {
        const Json& params = queue.front().params;
        if (params.is_object() && params.contains("textDocument") &&
            params["textDocument"].is_object() && params["textDocument"].contains("uri") &&
            params["textDocument"]["uri"].is_string()) {
          nextChanged = params["textDocument"]["uri"].get<std::string>();
        }
      }
    }
    for (auto it = state.unpublished.begin(); it != state.unpublished.end();) {
      if (*it == nextChanged && lastBuildTime[*it] >= kCoalesceAfter) {
        ++it;
        continue;
      }
      const std::string uri = *it;
      it = state.unpublished.erase(it);
      guarded("publishing diagnostics", [&] {
        publishDiagnostics(state, uri);
        if (auto snapshot = state.documents.snapshot(uri)) {
          lastBuildTime[uri] = snapshot->buildTime;
        } else {
          lastBuildTime.erase(uri);
        }
      });
    }
  }

  template <typename F> void guarded(std::string_view what, F&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      log.error(std::string(what) + " failed: " + e.what());
    } catch (...) {
      log.error(std::string(what) + " failed");
    }
  }

  void call(const Message& message) {
    const Json& id = message.id;
    const std::string& method = message.method;
    if (method == "initialize") {
      if (lifecycle != Lifecycle::Uninitialized) {
        transport.replyError(id, ErrorCode::InvalidRequest, "initialize was already received");
        return;
      }
    } else if (lifecycle == Lifecycle::Uninitialized) {
      transport.replyError(id, ErrorCode::ServerNotInitialized,
                           "the server is not initialized: send initialize first");
      return;
    }
    if (lifecycle == Lifecycle::ShutDown) {
      transport.replyError(id, ErrorCode::InvalidRequest,
                           "the server is shut down: only exit is accepted");
      return;
    }
    bool deferred = false;
    state.runInBackground = [&](BackgroundWork work) {
      deferred = true;
      startBackground(id, method, std::move(work));
    };
    try {
      Json result;
      if (method == "initialize") {
        result = initialize(state, message.params, handlers.capabilities);
        lifecycle = Lifecycle::Running;
      } else if (method == "shutdown") {
        settleBackground(false);
        lifecycle = Lifecycle::ShutDown;
        result = nullptr;
      } else if (auto it = handlers.requests.find(method); it != handlers.requests.end()) {
        result = it->second(state, message.params);
      } else {
        state.runInBackground = nullptr;
        transport.replyError(id, ErrorCode::MethodNotFound, "unknown method '" + method + "'");
        return;
      }
      state.runInBackground = nullptr;
      if (!deferred) {
        transport.reply(id, result);
      }
    } catch (...) {
      state.runInBackground = nullptr;
      if (!deferred) {
        replyFailure(id, method, std::current_exception());
      } else {
        log.error(method + " failed after handing its work to the background");
      }
    }
  }

  /// The one error reply for a request that threw: ProtocolError carries its code, a command
  /// that cannot run is RequestFailed, a JSON type or missing-member error in the params is
  /// InvalidParams, anything else InternalError (logged).
  void replyFailure(const Json& id, const std::string& method, std::exception_ptr failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const ProtocolError& e) {
      transport.replyError(id, e.code(), e.what());
    } catch (const CommandFailed& e) {
      transport.replyError(id, ErrorCode::RequestFailed, e.what());
    } catch (const nlohmann::json::exception& e) {
      // Reading params is where json throws: a missing member or a wrong type.
      transport.replyError(id, ErrorCode::InvalidParams,
                           "invalid params for " + method + ": " + e.what());
    } catch (const std::exception& e) {
      log.error(method + " failed: " + e.what());
      transport.replyError(id, ErrorCode::InternalError,
                           "internal error in " + method + ": " + e.what());
    } catch (...) {
      log.error(method + " failed with an unknown exception");
      transport.replyError(id, ErrorCode::InternalError, "internal error in " + method);
    }
  }

  void notify(const Message& message) {
    const std::string& method = message.method;
    if (lifecycle != Lifecycle::Running) {
      if (method != "initialized") {
        log.info("dropping " + method + ": the server is " +
                 (lifecycle == Lifecycle::ShutDown ? "shut down" : "not initialized"));
      }
      return;
    }
    if (method == "initialized") {
      return;
    }
    auto it = handlers.notifications.find(method);
    if (it == handlers.notifications.end()) {
      // $/ notifications may be ignored (LSP 3.17); others are logged.
      if (method.rfind("$/", 0) != 0) {
        log.info("ignoring unknown notification " + method);
      }
      return;
    }
    guarded(method, [&] { it->second(state, message.params); });
  }
};

LspServer::LspServer(Transport& transport, Logger& log, ServerOptions options)
    : impl_(std::make_unique<Impl>(transport, log, std::move(options))) {}

LspServer::~LspServer() {
  finish();
}

bool LspServer::onNotify(std::string_view method, Json params) {
  if (method == "$/cancelRequest") {
    impl_->cancel(params);
    return true;
  }
  if (method == "exit") {
    impl_->enqueue({Message::Kind::Exit, std::string(method), nullptr, nullptr, {}});
    std::unique_lock lock(impl_->mutex);
    impl_->exitDone.wait(lock, [&] { return impl_->exited; });
    return false;
  }
  impl_->enqueue(
      {Message::Kind::Notification, std::string(method), std::move(params), nullptr, {}});
  return true;
}

bool LspServer::onCall(std::string_view method, Json params, Json id) {
  impl_->enqueue({Message::Kind::Call, std::string(method), std::move(params), std::move(id), {}});
  return true;
}

bool LspServer::onReply(Json id, Json result) {
  // The server's requests (ids "rcl/N": workspace/diagnostic/refresh) expect no result worth
  // reading; anything else answers a request the server never sent.
  if (id.is_string() && id.get<std::string>().rfind("rcl/", 0) == 0) {
    impl_->log.debug("the client answered " + id.get<std::string>());
  } else {
    impl_->log.info("ignoring a response to " + id.dump() + ": the server sent no such request");
  }
  return true;
}

bool LspServer::onReplyError(Json id, int code, std::string message, Json data) {
  impl_->log.warning("the client answered " + id.dump() + " with error " + std::to_string(code) +
                     ": " + message);
  return true;
}

int LspServer::finish() {
  if (impl_->worker.joinable()) {
    impl_->enqueue({Message::Kind::Stop, {}, nullptr, nullptr, {}});
    impl_->worker.join();
    // Background work still there (the input ended, or exit came without shutdown): stopped
    // and, unless the client said exit, answered here, the worker being gone.
    std::unique_lock lock(impl_->mutex);
    const bool answer = !impl_->exited;
    lock.unlock();
    if (answer) {
      impl_->settleBackground(true);
    }
    impl_->stopBackground();
  }
  std::lock_guard lock(impl_->mutex);
  return impl_->exited ? impl_->exitStatus : 1;
}

int runServer(Transport& transport, Logger& log, ServerOptions options) {
  LspServer server(transport, log, std::move(options));
  const LoopExit how = transport.loop(server);
  if (how == LoopExit::EndOfInput) {
    log.info("the input ended before exit");
  }
  return server.finish();
}

} // namespace rcl::lsp
