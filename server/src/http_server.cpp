#include "coopsim/server/http_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "http_deadline.hpp"
#include "http_limits.hpp"
#include "http_routes.hpp"

namespace coopsim::server {

HttpOptions parse_http_address(const std::string& text, const std::string& where) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw UsageError(where, "expected HOST:PORT, got '" + text + "'");
  HttpOptions o;
  o.host = text.substr(0, colon);
  const std::string port = text.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port) > 65535)
    throw UsageError(where, "port must be 0..65535, got '" + port + "'");
  o.port = std::stoi(port);
  return o;
}

void send_json(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, nlohmann::json{{"error", message}, {"status", status}}.dump());
}

bool parse_run_id(const std::string& text, httplib::Response& res, std::int64_t& id) {
  if (text.empty() || text.size() > 18 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    send_error(res, 400, "malformed run id '" + text + "' (a positive integer)");
    return false;
  }
  id = std::stoll(text);
  return true;
}

struct HttpServer::Impl {
  Impl(LiveRuns& r, HttpOptions o) : runs(r), options(std::move(o)) {}
  LiveRuns& runs;
  HttpOptions options;
  httplib::Server http;
  std::unique_ptr<ConnectionDeadline> deadline;  // from bind() to stop()
};

HttpServer::HttpServer(LiveRuns& runs, HttpOptions options)
    : impl_(std::make_unique<Impl>(runs, std::move(options))) {
  httplib::Server& http = impl_->http;
  const HttpOptions& o = impl_->options;
  if (o.workers < 1 || o.read_timeout_s < 1 || o.max_body_bytes == 0)
    throw Error("HttpOptions", "workers, read_timeout_s and max_body_bytes must be positive");
  if (!std::isfinite(o.request_deadline_s) || !(o.request_deadline_s > 0.0))
    throw Error("HttpOptions", "request_deadline_s must be a positive number of seconds");
  // httplib's default also sets SO_REUSEPORT, which lets a second server bind the same
  // port and the kernel split connections between two stores. SO_REUSEADDR alone still
  // allows a restart while old connections linger in TIME_WAIT, but never two listeners.
  http.set_socket_options([](socket_t sock) {
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // The wait for a request's first byte (keep-alive timeout) and for each later read.
  http.set_keep_alive_timeout(o.read_timeout_s);
  http.set_read_timeout(o.read_timeout_s, 0);
  http.set_write_timeout(o.read_timeout_s, 0);
  // One request per connection: each connection holds a worker thread while it is open,
  // so idle keep-alive connections (browsers keep several) would starve the pool, and a
  // refused body (413) must not be read as the next request.
  http.set_keep_alive_max_count(1);
  const auto workers = static_cast<std::size_t>(o.workers);
  http.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  install_body_limits(http, o.max_body_bytes);
  install_read_routes(http, runs);
  install_bench_routes(http, runs);
  install_write_routes(http, runs, impl_->options.allow_writes);
  // Unknown paths and any other error without a body still answer JSON.
  http.set_error_handler(
      httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        send_error(res, res.status, "no such endpoint: " + req.method + " " + req.path);
        return httplib::Server::HandlerResponse::Handled;
      }));
  http.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          send_error(res, 500, e.what());
        } catch (...) {
          send_error(res, 500, "unknown error");
        }
      });
}

HttpServer::~HttpServer() {
  stop();
}

int HttpServer::bind() {
  const auto& o = impl_->options;
  errno = 0;
  if (o.port == 0) {
    port_ = impl_->http.bind_to_any_port(o.host);
  } else {
    port_ = impl_->http.bind_to_port(o.host, o.port) ? o.port : -1;
  }
  if (port_ < 0) {
    const std::string why = errno != 0 ? std::strerror(errno) : "in use or bad host";
    throw Error("--http " + o.host + ":" + std::to_string(o.port), "cannot bind: " + why);
  }
  impl_->deadline = std::make_unique<ConnectionDeadline>(port_, o.request_deadline_s);
  return port_;
}

void HttpServer::serve() {
  if (port_ < 0) bind();
  impl_->http.listen_after_bind();
}

void HttpServer::start_background() {
  if (port_ < 0) bind();
  // The socket already listens after bind(): clients may connect before this thread runs.
  thread_ = std::thread([this] { impl_->http.listen_after_bind(); });
}

void HttpServer::stop() {
  impl_->http.stop();
  if (thread_.joinable()) thread_.join();
  impl_->deadline.reset();
}

}  // namespace coopsim::server
