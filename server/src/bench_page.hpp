#pragma once
// The benchmark-nights page served at /bench: server-rendered HTML (no script), the
// store's matrices with their machines and, for ?matrix=M[&machine=FP], the nights and
// one trend SVG per metric (bench_history.hpp's render_bench_trend_svg, inline). Stored
// strings reach the page escaped, as text.
#include <string>

#include "coopsim/server/bench_history.hpp"

namespace coopsim::server {

// Ids the tests read: #no-bench (store without bench tables), #matrices, #no-nights,
// #nights, and figure.trend[data-metric] per plot.
std::string bench_page_html(const BenchHistory& history, const std::string& matrix,
                            const std::string& machine_fingerprint);

}  // namespace coopsim::server
