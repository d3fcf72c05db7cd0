#include "nets/loss.h"

namespace sp::nets {

torch::Tensor temporal_difference_penalty(const torch::Tensor& pred, const torch::Tensor& label) {
  TORCH_CHECK(pred.sizes() == label.sizes() && pred.dim() == 2, "Lp expects pred and label [B,T]");
  if (pred.size(1) < 2) return torch::zeros({}, pred.options());
  auto d_label = label.narrow(1, 1, label.size(1) - 1) - label.narrow(1, 0, label.size(1) - 1);
  auto d_pred = pred.narrow(1, 1, pred.size(1) - 1) - pred.narrow(1, 0, pred.size(1) - 1);
  return (d_label - d_pred).pow(2).mean();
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

LossTerms speed_loss(const torch::Tensor& pred, const torch::Tensor& label, torch::nn::Module& module,
                     const LossWeights& w) {
  TORCH_CHECK(pred.sizes() == label.sizes(), "loss: pred ", pred.sizes(), " vs label ", label.sizes());
  LossTerms t;
  t.mse = torch::mse_loss(pred, label);
  t.lp = pred.dim() == 2 ? temporal_difference_penalty(pred, label) : torch::zeros({});
  t.l2 = w.lambda_reg > 0.0 ? weight_l2(module) : torch::zeros({});
  t.total = t.mse + w.lambda_p * t.lp + w.lambda_reg * t.l2;
  return t;
}

}  // namespace sp::nets
