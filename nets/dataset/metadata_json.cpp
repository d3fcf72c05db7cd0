#include "nets/dataset/metadata_json.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/json_doc.h"

namespace sp::data {
namespace {

using nlohmann::json;

// A sequence name is a directory name inside the dataset: no separators, no "." / "..".
bool valid_sequence_name(const std::string& s) {
  if (s.empty() || s.size() > Limits::kMaxNameChars || s.front() == '.') return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.')) return false;
  return true;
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
  const JsonDoc doc = JsonDoc::load(path, Limits::kMaxIndexBytes, Limits::kMaxJsonDepth);
  if (!doc.root().is_object()) doc.fail("", "not a JSON object");
  if (doc.string("/format", Limits::kMaxTextChars) != kFormatName)
    doc.fail("/format", std::string("not a dataset (must be '") + kFormatName + "')");
  const auto version = doc.integer("/version", 0, 1 << 20);
  if (version != kFormatVersion)
    doc.fail("/version", "unsupported version " + std::to_string(version) + " (this reader knows " +
                             std::to_string(kFormatVersion) + ")");
  DatasetIndex d;
  d.meta.id = doc.string("/id", Limits::kMaxTextChars);
  d.meta.source = doc.string("/source", Limits::kMaxTextChars);
  if (d.meta.source != "sim" && d.meta.source != "import")
    doc.fail("/source", "must be 'sim' or 'import', not '" + clip(d.meta.source) + "'");
  d.meta.track = doc.opt_string("/track", Limits::kMaxTextChars, "");
  d.meta.seed = doc.opt_uinteger("/seed", 0);
  (void)doc.object("/camera");
  d.meta.camera.width = static_cast<int>(doc.integer("/camera/width", 1, Limits::kMaxCameraPixels));
  d.meta.camera.height = static_cast<int>(doc.integer("/camera/height", 1, Limits::kMaxCameraPixels));
  d.meta.camera.hfov_deg = doc.number("/camera/hfov_deg", 1e-3, 179.0);
  d.meta.camera.height_m = doc.number("/camera/height_m", -100.0, 100.0);
  d.meta.camera.rate_hz = doc.number("/camera/rate_hz", 1e-3, 1000.0);
  const std::size_t n = doc.array("/sequences", Limits::kMaxSequences);
  std::set<std::string> seen;
  d.sequences.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string ptr = "/sequences/" + std::to_string(i);
    std::string name = doc.string(ptr, Limits::kMaxNameChars);
    if (!valid_sequence_name(name))
      doc.fail(ptr, "'" + clip(name) + "' is not a sequence directory name (letters, digits, '_', '-', '.')");
    if (!seen.insert(name).second) doc.fail(ptr, "sequence '" + name + "' listed twice");
    d.sequences.push_back(std::move(name));
  }
  return d;
}

SequenceInfo parse_sequence_json(const std::string& path) {
  const JsonDoc doc = JsonDoc::load(path, Limits::kMaxSequenceJsonBytes, Limits::kMaxJsonDepth);
  if (!doc.root().is_object()) doc.fail("", "not a JSON object");
  SequenceInfo s;
  s.name = doc.string("/name", Limits::kMaxNameChars);
  s.lap = static_cast<int>(doc.integer("/lap", 0, 10000000));
  s.seed = doc.opt_uinteger("/seed", 0);
  s.style = doc.opt_string("/style", Limits::kMaxTextChars, "");
  s.appearance_json = doc.has("/appearance") ? doc.object("/appearance").dump() : "{}";
  s.kind = doc.string("/kind", Limits::kMaxTextChars);
  if (s.kind != "drive" && s.kind != "zoom_stop" && s.kind != "lateral_aug")
    doc.fail("/kind", "must be drive, zoom_stop or lateral_aug, not '" + clip(s.kind) + "'");
  s.ends_with_stop = doc.boolean("/ends_with_stop");
  s.stop_cause = doc.string("/stop_cause", Limits::kMaxTextChars);
  s.is_restart = doc.boolean("/is_restart");
  s.frames = static_cast<int>(doc.integer("/frames", 1, Limits::kMaxFramesPerSequence));
  s.complete = doc.boolean("/complete");
  if (!s.complete) doc.fail("/complete", "sequence is not complete");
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
