#include "nets/loss.h"

namespace sp::nets {

torch::Tensor temporal_difference_penalty(const torch::Tensor& pred, const torch::Tensor& label,
                                          const torch::Tensor& mask) {
  TORCH_CHECK(pred.sizes() == label.sizes() && pred.dim() == 2, "Lp expects pred and label [B,T]");
  if (pred.size(1) < 2) return torch::zeros({}, pred.options());
  const int64_t n = pred.size(1) - 1;
  auto d_label = label.narrow(1, 1, n) - label.narrow(1, 0, n);
  auto d_pred = pred.narrow(1, 1, n) - pred.narrow(1, 0, n);
  auto sq = (d_label - d_pred).pow(2);
  if (!mask.defined()) return sq.mean();
  TORCH_CHECK(mask.sizes() == pred.sizes(), "Lp: mask ", mask.sizes(), " vs pred ", pred.sizes());
  auto pairs = mask.narrow(1, 1, n) * mask.narrow(1, 0, n);
  return (sq * pairs).sum() / pairs.sum().clamp_min(1.0);
}

torch::Tensor weight_l2(torch::nn::Module& module) {
  torch::Tensor sum = torch::zeros({});
  for (const auto& p : module.named_parameters()) {
    const std::string& name = p.key();
    const auto dot = name.rfind('.');
    const std::string leaf = dot == std::string::npos ? name : name.substr(dot + 1);
    if (leaf.rfind("weight", 0) == 0) sum = sum + p.value().pow(2).sum();
  }
  return sum;
}

torch::Tensor ego_speed_error(const EgoTarget& ego, const torch::Tensor& mask) {
  if (!ego.pred.defined()) return torch::zeros({});
  TORCH_CHECK(ego.label.defined() && ego.pred.sizes() == ego.label.sizes(), "ego loss: pred ", ego.pred.sizes(), " vs label ",
              ego.label.defined() ? ego.label.sizes() : c10::IntArrayRef{});
  auto known = torch::isfinite(ego.label).to(ego.pred.scalar_type());
  if (mask.defined()) known = known * mask;
  const auto label = torch::nan_to_num(ego.label, 0.0);
  return ((ego.pred - label).pow(2) * known).sum() / known.sum().clamp_min(1.0);
}

LossTerms speed_loss(const torch::Tensor& pred, const torch::Tensor& label, torch::nn::Module& module,
                     const LossWeights& w, const torch::Tensor& mask, const EgoTarget& ego) {
  TORCH_CHECK(pred.sizes() == label.sizes(), "loss: pred ", pred.sizes(), " vs label ", label.sizes());
  LossTerms t;
  if (mask.defined()) {
    TORCH_CHECK(mask.sizes() == pred.sizes(), "loss: mask ", mask.sizes(), " vs pred ", pred.sizes());
    t.mse = ((pred - label).pow(2) * mask).sum() / mask.sum().clamp_min(1.0);
  } else {
    t.mse = torch::mse_loss(pred, label);
  }
  t.lp = pred.dim() == 2 ? temporal_difference_penalty(pred, label, mask) : torch::zeros({});
  t.l2 = w.lambda_reg > 0.0 ? weight_l2(module) : torch::zeros({});
  t.ego = ego_speed_error(ego, mask);
  t.total = t.mse + w.lambda_p * t.lp + w.lambda_reg * t.l2 + w.lambda_ego * t.ego;
  return t;
}

}  // namespace sp::nets
