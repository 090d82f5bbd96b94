#pragma once
// What a client may store through POST /api/runs and .../finish. Every stored string
// ends up in the dashboard and in reports, so it is checked here, at the one boundary
// where strangers write: known names only, bounded lengths, a plain character set.
#include <string>

namespace coopsim::server {

// The method names a run may carry: both tables of common/method_names.hpp (the model
// methods, which core_model maps onto its enum, and the eval-only ground-truth ones).
bool is_known_method(const std::string& name);
std::string known_methods_list();  // "none, early, ..." for error messages

// "" when valid, else why not. A scenario is 1..128 characters of [A-Za-z0-9._/-]
// (scenario folders and names), a git commit 0..64 of [A-Za-z0-9._+-] ("abc123-dirty").
std::string scenario_problem(const std::string& scenario);
std::string git_commit_problem(const std::string& commit);

// The statuses a finish may set.
bool is_finish_status(const std::string& status);

}  // namespace coopsim::server
