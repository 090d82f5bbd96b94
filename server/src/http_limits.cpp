#include "http_limits.hpp"

#include <string>

#include "http_routes.hpp"

namespace coopsim::server {

namespace {

using Handled = httplib::Server::HandlerResponse;

// Content-Length as a number; false for anything but 1..19 decimal digits.
bool parse_length(const std::string& text, unsigned long long& out) {
  if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  out = std::stoull(text);
  return true;
}

}  // namespace

void install_body_limits(httplib::Server& http, std::size_t max_body_bytes) {
  http.set_payload_max_length(max_body_bytes);  // backstop for any path not checked below
  http.set_pre_routing_handler(
      [max_body_bytes](const httplib::Request& req, httplib::Response& res) {
        if (req.method != "POST" && req.method != "PUT" && req.method != "PATCH")
          return Handled::Unhandled;
        const std::string where = req.method + " " + req.path + ": ";
        if (req.has_header("Transfer-Encoding")) {
          send_error(res, 400, where + "chunked bodies are not accepted, send Content-Length");
          return Handled::Handled;
        }
        unsigned long long length = 0;
        if (!req.has_header("Content-Length")) {
          send_error(res, 400, where + "Content-Length is required (send 0 for no body)");
          return Handled::Handled;
        }
        if (!parse_length(req.get_header_value("Content-Length"), length)) {
          send_error(res, 400, where + "malformed Content-Length");
          return Handled::Handled;
        }
        if (length > max_body_bytes) {
          send_error(res, 413,
                     where + "body of " + std::to_string(length) + " bytes is over the limit of " +
                         std::to_string(max_body_bytes));
          return Handled::Handled;
        }
        return Handled::Unhandled;
      });
}

}  // namespace coopsim::server
