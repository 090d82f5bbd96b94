#include "coopsim/server/http_server.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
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
};

HttpServer::HttpServer(LiveRuns& runs, HttpOptions options)
    : impl_(std::make_unique<Impl>(runs, std::move(options))) {
  httplib::Server& http = impl_->http;
  install_read_routes(http, runs);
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
  if (o.port == 0) {
    port_ = impl_->http.bind_to_any_port(o.host);
  } else {
    port_ = impl_->http.bind_to_port(o.host, o.port) ? o.port : -1;
  }
  if (port_ < 0)
    throw Error("--http " + o.host + ":" + std::to_string(o.port),
                "cannot bind (in use or bad host)");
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
}

}  // namespace coopsim::server
