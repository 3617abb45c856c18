#include "app/studio/backend_client.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace app {

namespace {

using Io = ChildProcess::Io;

std::string seconds_text(std::chrono::milliseconds ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", static_cast<double>(ms.count()) / 1000.0);
  return buf;
}

// The start of a line for a message: at most `n` bytes, control bytes as '?'.
std::string excerpt(const std::string& line, size_t n) {
  std::string out;
  for (size_t i = 0; i < line.size() && i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    out += c < 0x20 || c == 0x7f ? '?' : line[i];
  }
  return line.size() > n ? out + "..." : out;
}

std::string last_line(const std::string& text) {
  const size_t nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

}  // namespace

BackendClient::BackendClient(BackendOptions options) : options_(std::move(options)) {
  label_ = "backend '" + excerpt(options_.command, 300) + "'";
}

BackendClient::~BackendClient() { stop(); }

void BackendClient::start() {
  stop();
  std::unique_ptr<ChildProcess> child;
  try {
    child = std::make_unique<ChildProcess>(options_.command);
  } catch (const std::exception& e) {
    throw std::runtime_error(label_ + ": " + e.what());
  }
  child->stderr_prefix = label_ + ": ";
  {
    std::lock_guard<std::mutex> lock(child_mutex_);
    child_ = std::move(child);
  }
  name_.clear();
  variant_.clear();
  model::BackendRequest hello;
  hello.op = "hello";
  const model::BackendReply r = request(hello, std::max(options_.timeout, options_.startup_timeout));
  if (r.protocol != 0 && r.protocol != model::kBackendProtocol)
    fail_and_stop(label_ + " speaks protocol " + std::to_string(r.protocol) + "; this studio speaks " +
                  std::to_string(model::kBackendProtocol));
  name_ = r.name.empty() ? "unnamed" : r.name;
  variant_ = r.variant;
}

void BackendClient::restart() { start(); }

void BackendClient::stop() {
  std::unique_ptr<ChildProcess> old;
  {
    std::lock_guard<std::mutex> lock(child_mutex_);
    old = std::move(child_);
  }
  old.reset();  // outside the lock: the child gets a moment to exit by itself
}

void BackendClient::interrupt() {
  std::lock_guard<std::mutex> lock(child_mutex_);
  interrupted_ = true;
  if (child_) child_->interrupt();
}

void BackendClient::clear_interrupt() { interrupted_ = false; }

void BackendClient::fail_and_stop(const std::string& what) {
  stopped_why_ = what;
  stop();
  throw std::runtime_error(what);
}

std::string BackendClient::exit_text(const std::string& op) {
  std::string status = child_->exit_status(std::chrono::milliseconds(500));
  if (status.empty()) status = "closed its stdout";
  const size_t partial = child_->partial().size();
  std::string m = label_ + " " + status +
                  (partial ? " in the middle of its reply to " + op + " (" + std::to_string(partial) +
                                 " bytes without a newline)"
                           : " before it replied to " + op);
  const std::string tail = last_line(child_->stderr_tail());
  if (!tail.empty()) m += "; its stderr ended: " + excerpt(tail, 200);
  return m;
}

model::BackendReply BackendClient::request(model::BackendRequest r, std::chrono::milliseconds limit_ms) {
  if (!child_)
    throw std::runtime_error(label_ + " is not running" + (stopped_why_.empty() ? "" : " (" + stopped_why_ + ")") +
                             ": Restart backend starts it again");
  const std::string& op = r.op;
  if (interrupted_) fail_and_stop(label_ + " was stopped during " + op);
  r.id = std::to_string(next_id_++);
  const auto deadline = ChildProcess::Clock::now() + limit_ms;
  const std::string limit = seconds_text(limit_ms);
  switch (child_->write_line(model::format_backend_request(r), deadline)) {
    case Io::timeout: fail_and_stop(label_ + " did not read the " + op + " request within " + limit + "; it was stopped");
    case Io::interrupted: fail_and_stop(label_ + " was stopped during " + op);
    default: break;  // closed: what it wrote before it went is still to be read, then EOF says why
  }
  std::string line;
  for (;;) {
    switch (child_->read_line(line, deadline)) {
      case Io::ok: break;
      case Io::timeout: fail_and_stop(label_ + " did not answer within " + limit + " (" + op + "); it was stopped");
      case Io::interrupted: fail_and_stop(label_ + " was stopped during " + op);
      case Io::too_long:
        fail_and_stop(label_ + " wrote more than " + std::to_string(ChildProcess::kMaxLine >> 20) +
                      " MiB without a newline in its reply to " + op);
      case Io::closed: fail_and_stop(exit_text(op));
    }
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;  // blank lines are no reply
  }
  model::BackendReply reply;
  try {
    reply = model::parse_backend_reply(line);
  } catch (const std::exception& e) {
    fail_and_stop(label_ + " wrote a line that is not a valid reply to " + op + " (" + e.what() + "): '" +
                  excerpt(line, 80) + "'");
  }
  // An error reply whose id is null answers a request the backend could not read.
  if (!reply.ok && (reply.id == r.id || reply.id == "null"))
    throw std::runtime_error(label_ + " refused " + op + ": " + reply.error);
  if (reply.id != r.id)
    fail_and_stop(label_ + " replied with id " + excerpt(reply.id, 40) + " to request " + r.id + " (" + op + ")");
  return reply;
}

void BackendClient::encode(const model::BackendSample& sample) {
  model::BackendRequest r;
  r.op = "encode";
  r.sample = sample;
  request(r, options_.timeout);
}

model::Trace BackendClient::answer(const model::BackendSample& sample, const std::string& question,
                                   const std::string& qa_id) {
  model::BackendRequest r;
  r.op = "answer";
  r.sample = sample;
  r.question = question;
  r.qa_id = qa_id;
  const model::BackendReply reply = request(r, options_.timeout);
  if (reply.trace_json.empty())
    throw std::runtime_error(label_ + " answered without a trace (reply.trace: expected a trace record, docs/traces.md)");
  model::Trace t;
  try {
    t = model::trace_from_json_line(reply.trace_json, "reply.trace");
  } catch (const std::exception& e) {
    throw std::runtime_error(label_ + " answered with an invalid trace: " + e.what());
  }
  if (!qa_id.empty() && t.qa_id != qa_id)
    throw std::runtime_error(label_ + " answered with the trace of '" + excerpt(t.qa_id, 80) + "' to a question on '" +
                             qa_id + "'");
  if (!t.sample_token.empty() && t.sample_token != sample.token)
    throw std::runtime_error(label_ + " answered about scan '" + excerpt(t.sample_token, 80) + "' to a question on '" +
                             sample.token + "'");
  return t;
}

}  // namespace app
