#include "nets/model_card.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sp::nets {

using nlohmann::json;

void InputSpec::validate() const {
  if (frame_w < 1 || frame_h < 1) throw std::invalid_argument("input: frame size must be positive");
  if (crop_w < 1 || crop_h < 1 || crop_w > frame_w || crop_h > frame_h)
    throw std::invalid_argument("input: crop must be positive and fit in the frame");
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(mean[c]) || !std::isfinite(std[c]) || std[c] <= 0.0F)
      throw std::invalid_argument("input: mean must be finite and std > 0");
}

json to_json(const ModelCard& card) {
  json convs = json::array();
  for (const auto& c : card.net.convs)
    convs.push_back({{"out_channels", c.out_channels}, {"kernel", c.kernel}, {"stride", c.stride}});
  return {{"format", ModelCard::kFormat},
          {"version", ModelCard::kVersion},
          {"arch", to_string(card.net.arch)},
          {"net", {{"input_h", card.net.input_h}, {"input_w", card.net.input_w}, {"convs", convs},
                   {"fc", card.net.fc}, {"temporal", card.net.temporal}}},
          {"input", {{"frame_w", card.input.frame_w}, {"frame_h", card.input.frame_h},
                     {"crop_w", card.input.crop_w}, {"crop_h", card.input.crop_h}, {"color", "RGB"},
                     {"scale", "1/255"}, {"mean", card.input.mean}, {"std", card.input.std}}},
          {"output", card.output},
          {"label_scale", card.label_scale},
          {"data_ids", card.data_ids},
          {"training", card.training},
          {"metrics", card.metrics},
          {"commit", card.commit},
          {"seed", card.seed},
          {"parameter_count", card.parameter_count}};
}

ModelCard card_from_json(const json& j, const std::string& file) {
  auto fail = [&](const std::string& why) -> ModelError { return ModelError(file + ": " + why); };
  try {
    if (j.value("format", "") != ModelCard::kFormat) throw fail("not a speedpilot model card (format)");
    if (j.at("version").get<int>() != ModelCard::kVersion)
      throw fail("unsupported card version " + j.at("version").dump());
    ModelCard c;
    c.net.arch = arch_from_string(j.at("arch").get<std::string>());
    const json& n = j.at("net");
    c.net.input_h = n.at("input_h").get<int>();
    c.net.input_w = n.at("input_w").get<int>();
    for (const auto& cj : n.at("convs"))
      c.net.convs.push_back({cj.at("out_channels").get<int>(), cj.at("kernel").get<int>(), cj.at("stride").get<int>()});
    c.net.fc = n.at("fc").get<std::vector<int>>();
    c.net.temporal = n.at("temporal").get<int>();
    const json& in = j.at("input");
    c.input.frame_w = in.at("frame_w").get<int>();
    c.input.frame_h = in.at("frame_h").get<int>();
    c.input.crop_w = in.at("crop_w").get<int>();
    c.input.crop_h = in.at("crop_h").get<int>();
    c.input.mean = in.at("mean").get<std::array<float, 3>>();
    c.input.std = in.at("std").get<std::array<float, 3>>();
    c.output = j.at("output").get<std::string>();
    c.label_scale = j.at("label_scale").get<double>();
    c.data_ids = j.at("data_ids").get<std::vector<std::string>>();
    c.training = j.value("training", json::object());
    c.metrics = j.value("metrics", json::object());
    c.commit = j.value("commit", "");
    c.seed = j.value("seed", std::uint64_t{0});
    c.parameter_count = j.at("parameter_count").get<std::int64_t>();
    c.net.validate();
    c.input.validate();
    if (c.net.input_h != c.input.crop_h || c.net.input_w != c.input.crop_w)
      throw fail("net input size differs from the input crop");
    if (!(c.label_scale > 0.0) || !std::isfinite(c.label_scale)) throw fail("label_scale must be > 0");
    const std::string want = is_speed(c.net.arch) ? "label_speed_mps" : "curvature_1pm";
    if (c.output != want) throw fail("output '" + c.output + "' does not match arch (expected " + want + ")");
    return c;
  } catch (const ModelError&) {
    throw;
  } catch (const std::exception& e) {
    throw fail(e.what());
  }
}

ModelCard read_card(const std::string& json_path) {
  std::ifstream in(json_path);
  if (!in) throw ModelError(json_path + ": cannot open model card (missing file?)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n');
    throw ModelError(json_path + ":" + std::to_string(line) + ": corrupt model card: " + e.what());
  }
  return card_from_json(j, json_path);
}

void write_card(const std::string& json_path, const ModelCard& card) {
  const std::string tmp = json_path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw ModelError(json_path + ": cannot write model card");
    out << to_json(card).dump(2) << "\n";
    if (!out) throw ModelError(json_path + ": write failed");
  }
  std::filesystem::rename(tmp, json_path);
}

std::string model_stem(const std::string& path) {
  for (const char* ext : {".pt", ".json"}) {
    const std::string e = ext;
    if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0)
      return path.substr(0, path.size() - e.size());
  }
  return path;
}

}  // namespace sp::nets
