#include "coopsim/common/yaml_config.hpp"

#include <filesystem>

namespace coopsim {

YamlReader YamlReader::load_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path, "file not found");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw Error(path, "expected a YAML mapping at the top level");
    return YamlReader(root, path);
  } catch (const YAML::Exception& e) {
    throw Error(path, std::string("YAML syntax error: ") + e.what());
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
    const auto key = kv.first.as<std::string>();
    if (!seen_.count(key)) throw Error(file_ + ": " + key_path(key), "unknown key");
  }
}

std::string YamlReader::scalar_text(const std::string& key) const {
  const YAML::Node v = node_[key];
  if (v.IsScalar()) return v.Scalar();
  return v.IsSequence() ? "<sequence>" : "<mapping>";
}

}  // namespace coopsim
