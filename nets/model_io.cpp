#include "nets/model_io.h"

#include <filesystem>
#include <sstream>

namespace sp::nets {
namespace {

std::string shape_str(c10::IntArrayRef s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

// Reads tensor "a.b.c" from the nested archives torch::save writes per submodule.
bool read_nested(torch::serialize::InputArchive& root, const std::string& name, torch::Tensor& out) {
  auto dot = name.find('.');
  if (dot == std::string::npos) return root.try_read(name, out);
  torch::serialize::InputArchive child;
  if (!root.try_read(name.substr(0, dot), child)) return false;
  return read_nested(child, name.substr(dot + 1), out);
}

std::size_t count_tensors(torch::serialize::InputArchive& ar) {
  std::size_t n = 0;
  for (const auto& key : ar.keys()) {
    torch::Tensor t;
    torch::serialize::InputArchive child;
    if (ar.try_read(key, t))
      ++n;
    else if (ar.try_read(key, child))
      n += count_tensors(child);
  }
  return n;
}

}  // namespace

void save_model(const std::string& model, Net& net, ModelCard card) {
  card.net = net.spec();
  card.parameter_count = net.parameter_count();
  const std::string pt = weights_path(model), tmp = pt + ".tmp";
  const auto dir = std::filesystem::path(pt).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  try {
    torch::save(net.module(), tmp);
  } catch (const c10::Error& e) {
    throw ModelError(pt + ": cannot write weights: " + e.what_without_backtrace());
  }
  std::filesystem::rename(tmp, pt);
  write_card(card_path(model), card);
}

LoadedModel load_model(const std::string& model) {
  const std::string pt = weights_path(model);
  ModelCard card = read_card(card_path(model));
  Net net(card.net);
  if (!std::filesystem::exists(pt)) throw ModelError(pt + ": cannot open model weights (missing file?)");
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(pt);
  } catch (const c10::Error& e) {
    throw ModelError(pt + ": corrupt model weights: " + e.what_without_backtrace());
  }
  auto module = net.module();
  std::size_t expected = 0;
  torch::NoGradGuard no_grad;
  auto load_one = [&](const std::string& name, torch::Tensor& dst) {
    torch::Tensor src;
    if (!read_nested(ar, name, src))
      throw ModelError(pt + ": weights lack '" + name + "' which the card's arch '" + to_string(card.net.arch) +
                       "' needs (card/weights mismatch)");
    if (src.sizes() != dst.sizes())
      throw ModelError(pt + ": '" + name + "' has shape " + shape_str(src.sizes()) + ", the card says " +
                       shape_str(dst.sizes()) + " (card/weights mismatch)");
    dst.copy_(src);
    ++expected;
  };
  for (auto& p : module->named_parameters()) load_one(p.key(), p.value());
  for (auto& b : module->named_buffers()) load_one(b.key(), b.value());
  const std::size_t stored = count_tensors(ar);
  if (stored != expected)
    throw ModelError(pt + ": holds " + std::to_string(stored) + " tensors, the card's arch '" +
                     to_string(card.net.arch) + "' has " + std::to_string(expected) + " (card/weights mismatch)");
  if (net.parameter_count() != card.parameter_count)
    throw ModelError(card_path(model) + ": parameter_count " + std::to_string(card.parameter_count) +
                     " differs from the weights' " + std::to_string(net.parameter_count()));
  module->eval();
  return {std::move(card), std::move(net)};
}

}  // namespace sp::nets
