#include "nets/dataset/metadata_json.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sp::data {
namespace {

using nlohmann::json;

json load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DatasetError(path, 0, "cannot open");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw DatasetError(path, 0, std::string("invalid JSON: ") + e.what());
  }
}

template <typename T>
T field(const json& j, const char* key, const std::string& path) {
  if (!j.contains(key)) throw DatasetError(path, 0, std::string("missing field '") + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw DatasetError(path, 0, std::string("field '") + key + "' has the wrong type");
  }
}

}  // namespace

std::string dataset_to_json(const DatasetMeta& m, const std::vector<std::string>& sequences) {
  json j;
  j["format"] = kFormatName;
  j["version"] = kFormatVersion;
  j["id"] = m.id;
  j["source"] = m.source;
  j["track"] = m.track;
  j["seed"] = m.seed;
  j["camera"] = {{"width", m.camera.width},     {"height", m.camera.height},
                 {"hfov_deg", m.camera.hfov_deg}, {"height_m", m.camera.height_m},
                 {"rate_hz", m.camera.rate_hz}};
  j["sequences"] = sequences;
  return j.dump(2) + "\n";
}

std::string sequence_to_json(const SequenceInfo& s) {
  json j;
  j["name"] = s.name;
  j["lap"] = s.lap;
  j["seed"] = s.seed;
  j["style"] = s.style;
  j["appearance"] = json::parse(s.appearance_json.empty() ? "{}" : s.appearance_json);
  j["kind"] = s.kind;
  j["ends_with_stop"] = s.ends_with_stop;
  j["stop_cause"] = s.stop_cause;
  j["is_restart"] = s.is_restart;
  j["frames"] = s.frames;
  j["complete"] = s.complete;
  return j.dump(2) + "\n";
}

DatasetIndex parse_dataset_json(const std::string& path) {
  const json j = load(path);
  if (field<std::string>(j, "format", path) != kFormatName)
    throw DatasetError(path, 0, std::string("not a dataset (format must be '") + kFormatName + "')");
  const int version = field<int>(j, "version", path);
  if (version != kFormatVersion)
    throw DatasetError(path, 0, "unsupported version " + std::to_string(version) + " (this reader knows " +
                                    std::to_string(kFormatVersion) + ")");
  DatasetIndex d;
  d.meta.id = field<std::string>(j, "id", path);
  d.meta.source = field<std::string>(j, "source", path);
  if (d.meta.source != "sim" && d.meta.source != "import")
    throw DatasetError(path, 0, "source must be 'sim' or 'import', not '" + d.meta.source + "'");
  d.meta.track = j.value("track", std::string());
  d.meta.seed = j.value("seed", std::uint64_t{0});
  const json cam = field<json>(j, "camera", path);
  d.meta.camera.width = field<int>(cam, "width", path);
  d.meta.camera.height = field<int>(cam, "height", path);
  d.meta.camera.hfov_deg = field<double>(cam, "hfov_deg", path);
  d.meta.camera.height_m = field<double>(cam, "height_m", path);
  d.meta.camera.rate_hz = field<double>(cam, "rate_hz", path);
  if (d.meta.camera.width <= 0 || d.meta.camera.height <= 0 || d.meta.camera.rate_hz <= 0.0)
    throw DatasetError(path, 0, "camera width, height and rate_hz must be > 0");
  d.sequences = field<std::vector<std::string>>(j, "sequences", path);
  return d;
}

SequenceInfo parse_sequence_json(const std::string& path) {
  const json j = load(path);
  SequenceInfo s;
  s.name = field<std::string>(j, "name", path);
  s.lap = field<int>(j, "lap", path);
  s.seed = j.value("seed", std::uint64_t{0});
  s.style = j.value("style", std::string());
  s.appearance_json = j.contains("appearance") ? j["appearance"].dump() : "{}";
  s.kind = field<std::string>(j, "kind", path);
  if (s.kind != "drive" && s.kind != "zoom_stop" && s.kind != "lateral_aug")
    throw DatasetError(path, 0, "kind must be drive, zoom_stop or lateral_aug, not '" + s.kind + "'");
  s.ends_with_stop = field<bool>(j, "ends_with_stop", path);
  s.stop_cause = field<std::string>(j, "stop_cause", path);
  s.is_restart = field<bool>(j, "is_restart", path);
  s.frames = field<int>(j, "frames", path);
  s.complete = field<bool>(j, "complete", path);
  if (!s.complete) throw DatasetError(path, 0, "sequence is not complete");
  if (s.frames <= 0) throw DatasetError(path, 0, "frames must be > 0");
  return s;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("write failed: " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace sp::data
