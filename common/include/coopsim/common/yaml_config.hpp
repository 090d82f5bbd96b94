#pragma once
// Typed, range-checked reading of YAML config blocks.
//
// Every component has one config struct with its defaults in the struct itself; its
// loader walks a YamlReader, which keeps the default when a key is absent, rejects a
// value outside [min, max] (never clamps), and names the file and the dotted key in
// every error. `finish()` rejects keys nobody read, so a typo is an error, not a
// silently ignored setting.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "coopsim/common/error.hpp"

namespace coopsim {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string file, std::string prefix = "")
      : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {}

  // Loads a whole file; a missing file or a syntax error is a coopsim::Error.
  static YamlReader load_file(const std::string& path);
  // Parses YAML text (tests, CLI overrides); `origin` names it in errors.
  static YamlReader load_string(const std::string& text, const std::string& origin);

  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }

  // Optional scalar: `out` keeps its default when the key is absent. A floating-point
  // value must be finite: YAML's .nan / .inf are errors, here, naming file and key
  // (a NaN passes every later `<` / `>` check and would be blamed on whoever checks).
  template <class T>
  void get(const std::string& key, T& out) {
    if (!has(key)) return;
    seen_.insert(key);
    T value = out;
    try {
      value = node_[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "cannot read value '" + scalar_text(key) + "'");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value))
        fail(key, "value '" + scalar_text(key) + "' is not a finite number");
    }
    out = std::move(value);
  }

  // Optional numeric scalar with inclusive limits.
  template <class T>
  void get(const std::string& key, T& out, T min_value, T max_value) {
    T value = out;
    get(key, value);
    if (!(value >= min_value && value <= max_value)) {
      std::ostringstream msg;
      msg << "value " << value << " outside [" << min_value << ", " << max_value << "]";
      fail(key, msg.str());
    }
    out = std::move(value);
  }

  // Required scalar.
  template <class T>
  void require(const std::string& key, T& out) {
    if (!has(key)) fail(key, "missing required key");
    get(key, out);
  }

  // A nested map; absent keys give an empty reader (all defaults).
  YamlReader child(const std::string& key) {
    if (has(key)) seen_.insert(key);
    YAML::Node sub = has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map);
    if (!sub.IsMap()) fail(key, "expected a mapping");
    return YamlReader(sub, file_, key_path(key));
  }

  // Marks a key as consumed when the caller reads node()[key] itself.
  void mark_seen(const std::string& key) { seen_.insert(key); }

  // Rejects unknown keys (typos).
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(file_ + ": " + key_path(key), what);
  }

 private:
  std::string scalar_text(const std::string& key) const;

  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

}  // namespace coopsim
