#include "checkpoint.hpp"

#include <cstdint>
#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>

#include "checkpoint_guard.hpp"
#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"

namespace coopsim::core_model {

namespace {
constexpr const char* kMetaKey = "coopsim_meta";
constexpr const char* kFormat = "coopsim-core-checkpoint";
// The cap on a checkpoint file: the shipped ones are 0.2-0.3 MB and the paper-size CORE
// tens of MB, while torch's reader sizes its buffers from the zip records it finds.
constexpr std::uintmax_t kMaxCheckpointBytes = 1024 * kMiB;
}  // namespace

void save_checkpoint(const CoreModel::Impl& m, const std::string& path, const std::string& extra) {
  nlohmann::json meta;
  meta["format"] = kFormat;
  meta["format_version"] = kCheckpointFormatVersion;
  meta["shape"] = nlohmann::json::parse(shape_json(m.config));
  meta["config"] = nlohmann::json::parse(config_json(m.config));
  meta["extra"] = nlohmann::json::parse(extra);
  try {
    torch::serialize::OutputArchive archive;
    m.net->save(archive);
    archive.write(kMetaKey, c10::IValue(meta.dump()));
    // Write then rename, so a crash never leaves a half checkpoint under the real name.
    const std::string tmp = path + ".tmp";
    archive.save_to(tmp);
    rename_into_place(tmp, path);
  } catch (const c10::Error& e) {
    throw Error(path, std::string("cannot write checkpoint: ") + e.what_without_backtrace());
  } catch (const std::filesystem::filesystem_error& e) {
    throw Error(path, std::string("cannot write checkpoint: ") + e.what());
  }
}

namespace {

// Opens a coopsim checkpoint: the archive and its checked metadata (format, version).
nlohmann::json read_meta(const std::string& path, torch::serialize::InputArchive& archive) {
  if (!path_exists(path)) throw Error(path, "checkpoint not found");
  check_file_size(path, kMaxCheckpointBytes, "checkpoint");
  check_checkpoint_container(path);
  nlohmann::json meta;
  try {
    archive.load_from(path);
    c10::IValue v;
    if (!archive.try_read(kMetaKey, v) || !v.isString())
      throw Error(path, "not a coopsim checkpoint (no coopsim_meta)");
    meta = nlohmann::json::parse(v.toStringRef());
  } catch (const c10::Error& e) {
    throw Error(path, std::string("cannot read checkpoint: ") + e.what_without_backtrace());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("corrupt checkpoint metadata: ") + e.what());
  } catch (const std::bad_alloc&) {  // a record whose header claims more than memory holds
    throw Error(path, "cannot read checkpoint: out of memory (a corrupt or forged file?)");
  }
  if (meta.value("format", "") != kFormat) throw Error(path, "not a coopsim checkpoint");
  if (meta.value("format_version", -1) != kCheckpointFormatVersion)
    throw Error(path, "checkpoint format version " +
                          std::to_string(meta.value("format_version", -1)) + ", this build reads " +
                          std::to_string(kCheckpointFormatVersion));
  if (!meta.contains("shape") || !meta["shape"].is_object())
    throw Error(path, "corrupt checkpoint metadata: no shape");
  // Checkpoints written before anchor sizes were configurable had one size (2 anchors a
  // cell) and no key for it; they load, and warm-start, a config of one size.
  if (!meta["shape"].contains("anchors_per_cell")) meta["shape"]["anchors_per_cell"] = 2;
  return meta;
}

}  // namespace

std::string load_checkpoint(CoreModel::Impl& m, const std::string& path) {
  torch::serialize::InputArchive archive;
  nlohmann::json meta = read_meta(path, archive);
  const nlohmann::json want = nlohmann::json::parse(shape_json(m.config));
  // `late` is not a network of its own: it runs the single-agent network of `none` on
  // every CAV and exchanges boxes, so either method's checkpoint serves the other
  // (one training instead of two identical ones).
  const auto network_of = [](const nlohmann::json& method) {
    return method == "late" ? nlohmann::json("none") : method;
  };
  std::string diff;
  for (auto it = want.begin(); it != want.end(); ++it) {
    const auto have = meta["shape"].find(it.key());
    const bool same =
        have != meta["shape"].end() &&
        (it.key() == "method" ? network_of(*have) == network_of(it.value()) : *have == it.value());
    if (!same)
      diff += " " + it.key() + " (checkpoint " +
              (have == meta["shape"].end() ? std::string("absent") : have->dump()) + ", config " +
              it.value().dump() + ");";
  }
  if (!diff.empty()) throw Error(path, "checkpoint does not fit the config:" + diff);
  try {
    m.net->load(archive);
  } catch (const c10::Error& e) {
    throw Error(path, std::string("checkpoint tensors do not fit: ") + e.what_without_backtrace());
  } catch (const std::bad_alloc&) {
    throw Error(path, "cannot read checkpoint tensors: out of memory (a corrupt or forged file?)");
  }
  m.net->eval();
  return meta["extra"].dump();
}

namespace {

// Copies, module by module, every parameter and buffer of `module` that the archive
// holds under the same name with the same shape; returns how many were copied and
// appends the dotted names of the copied parameters to `names` (when given).
std::size_t copy_matching(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                          const std::string& prefix, std::vector<std::string>* names) {
  std::size_t copied = 0;
  torch::NoGradGuard no_grad;
  const auto copy_one = [&](const std::string& name, torch::Tensor& dst, bool is_buffer) {
    torch::Tensor src;
    if (archive.try_read(name, src, is_buffer) && src.sizes() == dst.sizes()) {
      dst.copy_(src);
      ++copied;
      if (names && !is_buffer) names->push_back(prefix + name);
    }
  };
  for (auto& p : module.named_parameters(false)) copy_one(p.key(), p.value(), false);
  for (auto& b : module.named_buffers(false)) copy_one(b.key(), b.value(), true);
  for (auto& child : module.named_children()) {
    torch::serialize::InputArchive sub;
    if (archive.try_read(child.key(), sub))
      copied += copy_matching(*child.value(), sub, prefix + child.key() + ".", names);
  }
  return copied;
}

}  // namespace

std::size_t init_from_checkpoint(CoreModel::Impl& m, const std::string& path,
                                 std::vector<std::string>* copied_parameters) {
  torch::serialize::InputArchive archive;
  const nlohmann::json meta = read_meta(path, archive);
  // The grid and the shapes of the shared modules (encoder, heads) must agree: they decide
  // whether a shared tensor means the same thing in both networks. Those are exactly the
  // shape of the single-agent network; the method's own modules are not copied.
  CoreConfig shared = m.config;
  shared.method = Method::kNone;
  const nlohmann::json want = nlohmann::json::parse(shape_json(shared));
  for (auto it = want.begin(); it != want.end(); ++it) {
    if (it.key() == "method") continue;
    const auto have = meta["shape"].find(it.key());
    if (have == meta["shape"].end() || *have != it.value())
      throw Error(path, "--init-from: " + it.key() + " differs (checkpoint " +
                            (have == meta["shape"].end() ? "absent" : have->dump()) + ", config " +
                            it.value().dump() + ")");
  }
  return copy_matching(*m.net, archive, "", copied_parameters);
}

std::string checkpoint_method(const std::string& path) {
  torch::serialize::InputArchive archive;
  const nlohmann::json meta = read_meta(path, archive);
  const auto method = meta["shape"].find("method");
  if (method == meta["shape"].end() || !method->is_string())
    throw Error(path, "corrupt checkpoint metadata: no method");
  return method->get<std::string>();
}

std::size_t CoreModel::init_from(const std::string& path) {
  return init_from_checkpoint(*impl_, path);
}

void CoreModel::save(const std::string& path) const {
  save_checkpoint(*impl_, path);
}
void CoreModel::load(const std::string& path) {
  load_checkpoint(*impl_, path);
}

}  // namespace coopsim::core_model
