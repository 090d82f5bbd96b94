#pragma once
// Request-body limits checked from the headers alone, before httplib reads a body.
#include <httplib.h>

#include <cstddef>

namespace coopsim::server {

// A POST must say its length: without Content-Length httplib reads "until the client
// closes", i.e. until the read timeout (400 at once instead); chunked bodies are refused
// for the same reason. A Content-Length above max_body_bytes is 413 without reading the
// body (the connection closes after the answer).
void install_body_limits(httplib::Server& http, std::size_t max_body_bytes);

}  // namespace coopsim::server
