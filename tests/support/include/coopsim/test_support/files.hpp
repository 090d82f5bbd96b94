#pragma once
// Reading what a test's subject wrote.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coopsim::test_support {

std::string read_bytes(const std::string& path);  // "" when the file cannot be read
nlohmann::json read_json(const std::string& path);
std::vector<nlohmann::json> read_jsonl(const std::string& path);  // blank lines skipped
// Relative path -> bytes of every regular file under root.
std::map<std::string, std::string> tree_bytes(const std::string& root);

}  // namespace coopsim::test_support
