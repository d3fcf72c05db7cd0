// Model card: the JSON that travels with every MODEL.pt and says how to build, feed and read the
// network — architecture + shapes, input spec and normalization, label scale, training data ids,
// hyper-parameters, metrics, project commit and seed. Torch-free.
//
// Files: a model named MODEL is the pair MODEL.pt (weights) + MODEL.json (card);
// model_stem() accepts MODEL, MODEL.pt or MODEL.json.
//
// Contract: read_card() throws ModelError naming the file (and line for JSON syntax errors)
// for a missing file, bad JSON, a wrong "format"/"version", a missing or ill-typed field, or a
// spec that does not validate. write_card() writes atomically (temp file + rename).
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
};

nlohmann::json to_json(const ModelCard& card);
/// `file` is only used in error messages.
ModelCard card_from_json(const nlohmann::json& j, const std::string& file);
ModelCard read_card(const std::string& json_path);
void write_card(const std::string& json_path, const ModelCard& card);

std::string model_stem(const std::string& path);
[[nodiscard]] inline std::string weights_path(const std::string& model) { return model_stem(model) + ".pt"; }
[[nodiscard]] inline std::string card_path(const std::string& model) { return model_stem(model) + ".json"; }

}  // namespace sp::nets
