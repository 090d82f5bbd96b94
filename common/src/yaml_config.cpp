#include "coopsim/common/yaml_config.hpp"

#include <filesystem>
#include <new>

#include "coopsim/common/file_size_cap.hpp"

namespace coopsim {

namespace {
// The cap on a YAML file read whole. Manifests, model configs and dataset protocols are
// a few KB; yaml-cpp builds a node per scalar (tens of bytes each), so a file this big
// already takes a GB to parse.
constexpr std::uintmax_t kMaxYamlFileBytes = 16 * kMiB;
}  // namespace

YamlReader YamlReader::load_file(const std::string& path) {
  if (!path_exists(path)) throw Error(path, "file not found");
  check_file_size(path, kMaxYamlFileBytes, "YAML file");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw Error(path, "expected a YAML mapping at the top level");
    return YamlReader(root, path);
  } catch (const YAML::Exception& e) {
    throw Error(path, std::string("YAML syntax error: ") + e.what());
  } catch (const std::bad_alloc&) {  // deep nesting or aliases within the size cap
    throw Error(path, "out of memory while parsing the YAML file");
  }
}

YamlReader YamlReader::load_string(const std::string& text, const std::string& origin) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw Error(origin, "expected a YAML mapping at the top level");
    return YamlReader(root, origin);
  } catch (const YAML::Exception& e) {
    throw Error(origin, std::string("YAML syntax error: ") + e.what());
  }
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    // A flow key such as `{[0, 800]: x}` is a sequence; as<std::string>() would throw
    // yaml-cpp's TypedBadConversion past the one error type (found by fuzz.scenario_manifest).
    if (!kv.first.IsScalar())
      throw Error(file_ + ": " + key_path("<key>"), "a key must be a plain name");
    const auto key = kv.first.Scalar();
    if (!seen_.count(key)) throw Error(file_ + ": " + key_path(key), "unknown key");
  }
}

std::string YamlReader::scalar_text(const std::string& key) const {
  const YAML::Node v = node_[key];
  if (v.IsScalar()) return v.Scalar();
  return v.IsSequence() ? "<sequence>" : "<mapping>";
}

}  // namespace coopsim
