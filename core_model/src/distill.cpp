#include "distill.hpp"

#include "checkpoint.hpp"
#include "coopsim/common/error.hpp"
#include "ops.hpp"

namespace coopsim::core_model {

namespace F = torch::nn::functional;

Distiller::Distiller(const CoreConfig& student, const std::string& path, bool occupied_only)
    : occupied_only_(occupied_only) {
  const std::string method = checkpoint_method(path);
  if (method != method_name(Method::kEarly))
    throw Error(path,
                "--distill-from: the teacher must be an `early` checkpoint (it sees the "
                "holistic cloud); this one is method '" +
                    method + "'");
  CoreConfig c = student;
  c.method = Method::kEarly;
  c.train.distill_from.clear();
  c.train.init_from.clear();
  c.train.resume_from.clear();
  teacher_ = std::make_unique<CoreModel>(c);
  CoreModel::Impl& t = teacher_->impl();
  load_checkpoint(t, path);  // checks grid, encoder and head shapes against the student's
  t.net->eval();
  for (torch::Tensor& p : t.net->parameters()) p.set_requires_grad(false);
}

DistillTarget Distiller::target(const TrainingSample& s) const {
  CoreModel::Impl& t = teacher_->impl();
  torch::NoGradGuard no_grad;
  std::vector<PosedCloud> partners;
  for (size_t j = 0; j < s.partner_clouds.size() && j < s.partner_poses.size(); ++j)
    partners.push_back({&s.partner_clouds[j], s.partner_poses[j]});
  const torch::Tensor bev =
      to_tensor(holistic_bev(s.ego_cloud, s.ego_pose, partners, t.config.bev));
  DistillTarget out;
  out.features = t.net->encoder->forward(bev);
  if (occupied_only_) {
    // A feature cell is occupied when any input cell under it holds a point (density > 0).
    const int64_t stride = t.config.net.feature_stride();
    const torch::Tensor occupied = (bev.amax(1, true) > 0).to(torch::kFloat32);
    out.weight = stride > 1 ? F::max_pool2d(occupied, F::MaxPool2dFuncOptions(stride)) : occupied;
  }
  return out;
}

torch::Tensor distill_loss(const torch::Tensor& student, const DistillTarget& target) {
  if (student.sizes() != target.features.sizes())
    throw Error("distill_loss", "student features " + std::to_string(student.numel()) +
                                    " values, teacher " + std::to_string(target.features.numel()) +
                                    ": not the same feature grid");
  const torch::Tensor sq = (student - target.features).pow(2);
  if (!target.weight.defined()) return sq.mean();
  const double cells = target.weight.sum().item<double>();
  return (sq * target.weight).sum() / std::max(1.0, cells * static_cast<double>(student.size(1)));
}

}  // namespace coopsim::core_model
