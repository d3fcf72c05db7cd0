// Model card: the JSON that travels with every MODEL.pt and says how to build, feed and read the
// network — architecture + shapes, input spec and normalization, label scale, training data ids,
// hyper-parameters, metrics, project commit and seed. Torch-free.
//
// Files: a model named MODEL is the pair MODEL.pt (weights) + MODEL.json (card);
// model_stem() accepts MODEL, MODEL.pt or MODEL.json.
//
// Contract: read_card() throws ModelError "FILE:LINE: field: reason" for a missing or oversized
// (kMaxCardBytes) file, JSON nested deeper than kMaxCardDepth, bad JSON, a wrong
// "format"/"version", a missing, ill-typed or out-of-range field (every architecture field is
// bounded by NetLimits, the total parameter count included, before any network is built), a
// spec that does not validate, or a parameter_count that differs from the spec's. Offending
// tokens are clipped in messages. The card is parsed without LibTorch (library sp::model_card).
// write_card() writes atomically (temp file + rename).
//
// weights_digest ("fnv1a64:<16 hex>" of MODEL.pt's bytes) ties the card to its weights: the
// loader refuses a pair whose digests differ (model_io.h). Cards written before it existed
// have none and are loaded unchecked.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "nets/net_spec.h"

namespace sp::nets {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct InputSpec {
  int frame_w = 320;  ///< camera frame, pixels
  int frame_h = 240;
  int crop_w = 300;   ///< network input (sub-crop), pixels
  int crop_h = 240;
  std::array<float, 3> mean{0.5F, 0.5F, 0.5F};  ///< RGB, of pixel values in [0,1]
  std::array<float, 3> std{0.25F, 0.25F, 0.25F};
  /// Motion input (NetSpec::motion_input): the difference channels are divided by this, the std
  /// of consecutive normalized frames' difference fitted on training pairs, so they enter the
  /// trunk at the scale of the frame channels. 1: cards without it.
  std::array<float, 3> motion_std{1.0F, 1.0F, 1.0F};
  void validate() const;  ///< throws std::invalid_argument
};

struct ModelCard {
  static constexpr const char* kFormat = "speedpilot-model";
  static constexpr int kVersion = 1;

  NetSpec net;
  InputSpec input;
  std::string output = "label_speed_mps";  ///< the label column learned ("curvature_1pm" for LateralNet)
  double label_scale = 10.0;               ///< SI value = network output * label_scale
  std::vector<std::string> data_ids;       ///< dataset ids the model was trained on
  nlohmann::json training = nlohmann::json::object();  ///< hyper-parameters as run
  nlohmann::json metrics = nlohmann::json::object();   ///< validation metrics
  std::string commit;                      ///< `git rev-parse --short HEAD` at train time
  std::uint64_t seed = 0;
  std::int64_t parameter_count = 0;        ///< checked against the weights at load
  std::string weights_digest;              ///< "fnv1a64:..." of MODEL.pt; "" on older cards
};

inline constexpr std::size_t kMaxCardBytes = 4u << 20;
inline constexpr int kMaxCardDepth = 64;

/// "fnv1a64:<16 lower-case hex>" of the bytes.
std::string weights_digest_of(const void* data, std::size_t size);

nlohmann::json to_json(const ModelCard& card);
/// `file` names the card in error messages; `text` (the card's source) gives the line numbers.
ModelCard card_from_json(const nlohmann::json& j, const std::string& file, const std::string& text = {});
/// Parses card text in memory (what read_card() does after reading the file).
ModelCard card_from_text(const std::string& text, const std::string& file);
ModelCard read_card(const std::string& json_path);
void write_card(const std::string& json_path, const ModelCard& card);

std::string model_stem(const std::string& path);
[[nodiscard]] inline std::string weights_path(const std::string& model) { return model_stem(model) + ".pt"; }
[[nodiscard]] inline std::string card_path(const std::string& model) { return model_stem(model) + ".json"; }

}  // namespace sp::nets
