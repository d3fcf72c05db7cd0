#include "nets/model_card.h"
#include "common/fnv1a.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/json_doc.h"
#include "nets/dataset/types.h"

namespace sp::nets {

using nlohmann::json;


void InputSpec::validate() const {
  if (frame_w < 1 || frame_h < 1) throw std::invalid_argument("input: frame size must be positive");
  if (crop_w < 1 || crop_h < 1 || crop_w > frame_w || crop_h > frame_h)
    throw std::invalid_argument("input: crop must be positive and fit in the frame");
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(mean[c]) || !std::isfinite(std[c]) || std[c] <= 0.0F || !std::isfinite(motion_std[c]) ||
        motion_std[c] <= 0.0F)
      throw std::invalid_argument("input: mean must be finite, std and motion_std > 0");
}

namespace {
json to_json_base(const ModelCard& card) {
  json convs = json::array();
  for (const auto& c : card.net.convs)
    convs.push_back({{"out_channels", c.out_channels}, {"kernel", c.kernel}, {"stride", c.stride}});
  return {{"format", ModelCard::kFormat},
          {"version", ModelCard::kVersion},
          {"arch", to_string(card.net.arch)},
          {"net", {{"input_h", card.net.input_h}, {"input_w", card.net.input_w}, {"convs", convs},
                   {"fc", card.net.fc}, {"temporal", card.net.temporal}, {"ego_head", card.net.ego_head},
                   {"motion_input", card.net.motion_input}}},
          {"input", {{"frame_w", card.input.frame_w}, {"frame_h", card.input.frame_h},
                     {"crop_w", card.input.crop_w}, {"crop_h", card.input.crop_h}, {"color", "RGB"},
                     {"scale", "1/255"}, {"mean", card.input.mean}, {"std", card.input.std},
                     {"motion_std", card.input.motion_std}}},
          {"output", card.output},
          {"label_scale", card.label_scale},
          {"data_ids", card.data_ids},
          {"training", card.training},
          {"metrics", card.metrics},
          {"commit", card.commit},
          {"seed", card.seed},
          {"parameter_count", card.parameter_count}};
}


ModelCard card_from_doc(const data::JsonDoc& d) {
  const std::string& file = d.path();
  const std::size_t kText = 256;
  if (!d.root().is_object()) d.fail("", "not a JSON object");
  if (d.opt_string("/format", kText, "") != ModelCard::kFormat) d.fail("/format", "not a speedpilot model card");
  const auto version = d.integer("/version", 0, 1 << 20);
  if (version != ModelCard::kVersion) d.fail("/version", "unsupported card version " + std::to_string(version));
  ModelCard c;
  try {
    c.net.arch = arch_from_string(d.string("/arch", kText));
  } catch (const std::invalid_argument& e) {
    d.fail("/arch", e.what());
  }
  (void)d.object("/net");
  c.net.input_h = static_cast<int>(d.integer("/net/input_h", 1, NetLimits::kMaxInputPixels));
  c.net.input_w = static_cast<int>(d.integer("/net/input_w", 1, NetLimits::kMaxInputPixels));
  const std::size_t convs = d.array("/net/convs", NetLimits::kMaxConvs);
  for (std::size_t i = 0; i < convs; ++i) {
    const std::string at = "/net/convs/" + std::to_string(i);
    (void)d.object(at);
    ConvSpec cs;
    cs.out_channels = static_cast<int>(d.integer(at + "/out_channels", 1, NetLimits::kMaxChannels));
    cs.kernel = static_cast<int>(d.integer(at + "/kernel", 1, NetLimits::kMaxKernel));
    cs.stride = static_cast<int>(d.integer(at + "/stride", 1, NetLimits::kMaxStride));
    c.net.convs.push_back(cs);
  }
  const std::size_t fcs = d.array("/net/fc", NetLimits::kMaxFcLayers);
  for (std::size_t i = 0; i < fcs; ++i)
    c.net.fc.push_back(static_cast<int>(d.integer("/net/fc/" + std::to_string(i), 1, NetLimits::kMaxWidth)));
  c.net.temporal = static_cast<int>(d.integer("/net/temporal", 0, NetLimits::kMaxWidth));
  c.net.ego_head = d.has("/net/ego_head") && d.boolean("/net/ego_head");  // absent: cards before the head
  c.net.motion_input = d.has("/net/motion_input") && d.boolean("/net/motion_input");  // absent: cards before it
  try {
    c.net.validate();  // the cross-field rules: map sizes, layer counts per arch, total parameters
  } catch (const std::invalid_argument& e) {
    d.fail("/net", e.what());
  }
  (void)d.object("/input");
  const int kMaxFrame = 8192;
  c.input.frame_w = static_cast<int>(d.integer("/input/frame_w", 1, kMaxFrame));
  c.input.frame_h = static_cast<int>(d.integer("/input/frame_h", 1, kMaxFrame));
  c.input.crop_w = static_cast<int>(d.integer("/input/crop_w", 1, kMaxFrame));
  c.input.crop_h = static_cast<int>(d.integer("/input/crop_h", 1, kMaxFrame));
  for (const std::string key : {"mean", "std", "motion_std"}) {
    const std::string at = "/input/" + key;
    if (key == "motion_std" && !d.has(at)) continue;  // absent: cards before the motion input
    if (d.array(at, 3) != 3) d.fail(at, "expected 3 values (R, G, B)");
    for (int k = 0; k < 3; ++k) {
      const double lo = key == "mean" ? -1e3 : 0.0;  // std > 0: InputSpec::validate(), on the float
      const auto v = static_cast<float>(d.number(at + "/" + std::to_string(k), lo, 1e3));
      (key == "mean" ? c.input.mean : key == "std" ? c.input.std : c.input.motion_std)[static_cast<std::size_t>(k)] = v;
    }
  }
  try {
    c.input.validate();
  } catch (const std::invalid_argument& e) {
    d.fail("/input", e.what());
  }
  if (c.net.input_h != c.input.crop_h || c.net.input_w != c.input.crop_w)
    d.fail("/net", "net input size differs from the input crop");
  c.output = d.string("/output", kText);
  const std::string want = is_speed(c.net.arch) ? "label_speed_mps" : "curvature_1pm";
  if (c.output != want)
    d.fail("/output", "'" + data::clip(c.output) + "' does not match arch (expected " + want + ")");
  c.label_scale = d.number("/label_scale", 1e-9, 1e9);
  const std::size_t ids = d.array("/data_ids", 10000);
  for (std::size_t i = 0; i < ids; ++i) c.data_ids.push_back(d.string("/data_ids/" + std::to_string(i), kText));
  if (d.has("/training")) c.training = d.object("/training");
  if (d.has("/metrics")) c.metrics = d.object("/metrics");
  c.commit = d.opt_string("/commit", kText, "");
  c.seed = d.opt_uinteger("/seed", 0);
  c.parameter_count = d.integer("/parameter_count", 0, NetLimits::kMaxParameters);
  if (c.parameter_count != c.net.parameter_count())
    d.fail("/parameter_count", std::to_string(c.parameter_count) + " differs from the " +
                                   std::to_string(c.net.parameter_count()) + " of the net described");
  c.weights_digest = d.opt_string("/weights_digest", kText, "");
  if (!c.weights_digest.empty() && (c.weights_digest.size() != 24 || c.weights_digest.rfind("fnv1a64:", 0) != 0))
    d.fail("/weights_digest", "'" + data::clip(c.weights_digest) + "' is not fnv1a64:<16 hex digits>");
  (void)file;
  return c;
}

template <typename F>
ModelCard as_model_error(F&& f) {
  try {
    return f();
  } catch (const sp::data::DatasetError& e) {
    throw ModelError(e.what());
  }
}

}  // namespace

json to_json(const ModelCard& card) {
  json j = to_json_base(card);
  if (!card.weights_digest.empty()) j["weights_digest"] = card.weights_digest;
  return j;
}

std::string weights_digest_of(const void* data, std::size_t size) {
  const std::uint64_t h = Fnv1a{}.add_bytes(data, size).value();
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

ModelCard card_from_json(const json& j, const std::string& file, const std::string& text) {
  // Re-serialised when no source is given: lines then refer to dump(2), still bounded.
  return as_model_error([&] {
    return card_from_doc(data::JsonDoc::parse(file, text.empty() ? j.dump(2) : text, kMaxCardDepth));
  });
}

ModelCard card_from_text(const std::string& text, const std::string& file) {
  return as_model_error([&] { return card_from_doc(data::JsonDoc::parse(file, text, kMaxCardDepth)); });
}

ModelCard read_card(const std::string& json_path) {
  if (!std::filesystem::exists(json_path)) throw ModelError(json_path + ": cannot open model card (missing file?)");
  return as_model_error([&] { return card_from_doc(data::JsonDoc::load(json_path, kMaxCardBytes, kMaxCardDepth)); });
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
