#include "nets/train_run.h"

#include <cmath>
#include <stdexcept>

#include "nets/metrics.h"
#include "nets/sequence_predict.h"

namespace sp::nets {

double lr_at(double base, const std::string& schedule, long step, long total) {
  const double f = total > 0 ? static_cast<double>(step) / static_cast<double>(total) : 0.0;
  if (schedule == "step") return base * std::pow(0.5, std::floor(3.0 * f));
  return base * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(M_PI * f)));
}

bool sync_step(Run& run, const std::vector<torch::Tensor>& params, double& total, double& mse, double& lp, bool stop) {
  if (!run.dp.enabled()) return false;
  const double n = run.dp.world();
  const std::vector<double> sum = run.dp.average_gradients(params, {total, mse, lp, stop ? 1.0 : 0.0});
  total = sum[0] / n, mse = sum[1] / n, lp = sum[2] / n;
  return sum[3] > 0.5;
}

Validation validate_stream(Net& net, const ModelCard& card, const TrainingSet& set, FrameCache& cache, int max_frames,
                           double dt_s) {
  MaeAccumulator mae, acc;
  std::size_t used = 0;
  for (const auto& seq : set.val) {
    if (max_frames > 0 && used >= static_cast<std::size_t>(max_frames)) break;
    auto pred = predict_frames(net, card, [&](std::size_t k) { return cache.get(seq.frames[k]); }, seq.frames.size());
    std::vector<double> label;
    for (const auto& f : seq.frames) label.push_back(f.label);
    const double unit = is_speed(card.net.arch) ? kMpsToKph : 1.0;
    for (std::size_t k = 0; k < pred.size(); ++k) mae.add(pred[k] * unit, label[k] * unit);
    if (is_speed(card.net.arch)) {
      auto ap = central_accel(pred, dt_s), al = central_accel(label, dt_s);
      for (std::size_t k = 0; k < ap.size(); ++k) acc.add(ap[k], al[k]);
    }
    used += seq.frames.size();
  }
  return {mae.mean(), is_speed(card.net.arch) ? acc.mean() : 0.0};
}

void copy_parameters(Net& from, Net& to, const std::vector<std::string>& prefixes, const std::string& what) {
  torch::NoGradGuard no_grad;
  auto dst = to.module()->named_parameters();
  for (const auto& p : from.module()->named_parameters()) {
    const std::string& name = p.key();
    bool wanted = prefixes.empty();
    for (const auto& pre : prefixes) wanted = wanted || name.rfind(pre, 0) == 0;
    if (!wanted) continue;
    torch::Tensor* d = dst.find(name);
    if (d == nullptr || d->sizes() != p.value().sizes())
      throw std::invalid_argument(what + ": parameter " + name + " does not match the new net");
    d->copy_(p.value());
  }
}

void set_lr(torch::optim::Adam& opt, double lr) {
  for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

}  // namespace sp::nets
