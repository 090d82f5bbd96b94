#pragma once
// The dashboard page served at "/": one self-contained HTML document (inline CSS and
// JS, plain canvas charts, no external resources) that polls the JSON API once a
// second and redraws. ?run=<id> selects a run; the newest run otherwise.
#include <string>

namespace coopsim::server {

const std::string& dashboard_html();

}  // namespace coopsim::server
