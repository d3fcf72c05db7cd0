#include "nets/model_io.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/types.h"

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
  const std::string pt = weights_path(model), pt_tmp = pt + ".tmp";
  const std::string json = card_path(model), json_tmp = json + ".tmp";
  const auto dir = std::filesystem::path(pt).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  std::ostringstream bytes;
  try {
    torch::save(net.module(), bytes);
  } catch (const c10::Error& e) {
    throw ModelError(pt + ": cannot write weights: " + e.what_without_backtrace());
  }
  const std::string w = bytes.str();
  card.weights_digest = weights_digest_of(w.data(), w.size());
  {
    std::ofstream out(pt_tmp, std::ios::binary | std::ios::trunc);
    out.write(w.data(), static_cast<std::streamsize>(w.size()));
    out.flush();
    if (!out) throw ModelError(pt_tmp + ": cannot write weights");
  }
  write_card(json_tmp, card);  // complete before MODEL.pt changes: the roll-forward target
  std::filesystem::rename(pt_tmp, pt);
  std::filesystem::rename(json_tmp, json);
}

namespace {

std::string read_weights(const std::string& pt) {
  if (!std::filesystem::exists(pt)) throw ModelError(pt + ": cannot open model weights (missing file?)");
  try {
    return data::read_text_bounded(pt, kMaxWeightsBytes);
  } catch (const sp::data::DatasetError& e) {
    throw ModelError(std::string(e.what()) + " (model weights)");
  }
}

// The card that goes with these weight bytes (see the header: the card, or the staged card of
// an interrupted save), or the mismatch error.
ModelCard matching_card(const std::string& model, const std::string& weights) {
  const std::string pt = weights_path(model), json = card_path(model);
  const std::string have = weights_digest_of(weights.data(), weights.size());
  std::string card_digest;
  for (int attempt = 0; attempt < 3; ++attempt) {
    ModelCard card = read_card(json);
    if (card.weights_digest.empty() || card.weights_digest == have) return card;
    card_digest = card.weights_digest;
    if (std::filesystem::exists(json + ".tmp")) {
      try {
        ModelCard staged = read_card(json + ".tmp");
        if (staged.weights_digest == have) return staged;
      } catch (const ModelError&) {
        // being written or left half-done by a kill: not the roll-forward target
      }
    }
    // A save may be publishing right now (between its renames): look again.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw ModelError(json + ": weights_digest " + card_digest + " does not match " + pt + " (" + have +
                   "): card/weights mismatch (the weights were replaced without their card)");
}

}  // namespace

LoadedModel load_model(const std::string& model) {
  const std::string pt = weights_path(model);
  (void)read_card(card_path(model));  // card errors first, before the weights are read
  const std::string weights = read_weights(pt);
  ModelCard card = matching_card(model, weights);
  Net net(card.net);
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(weights.data(), weights.size());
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
