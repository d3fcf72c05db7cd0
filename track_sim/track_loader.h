// Parses and validates YAML track files (schema: docs/track_format.md).
//
// Contract: load_track_spec() either returns a spec that passed validate_track_spec(), or throws
// TrackFileError whose message reads "FILE:LINE: FIELD: reason". Unknown keys are errors, so
// a typo never silently becomes a default.
#pragma once

#include <stdexcept>
#include <string>

#include "track_sim/track_spec.h"

namespace sp::sim {

class TrackFileError : public std::runtime_error {
 public:
  TrackFileError(const std::string& file, int line, const std::string& field,
                 const std::string& reason);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

/// Reads a file. Throws TrackFileError (also for a missing file, line 0).
TrackSpec load_track_spec(const std::string& path);
/// Parses YAML text; `source_name` is used in messages.
TrackSpec parse_track_spec(const std::string& yaml_text, const std::string& source_name);

/// Semantic checks the YAML shape cannot express (positive lengths, features on the lap,
/// chicane ramps shorter than the chicane, ...). Throws TrackFileError naming the field.
void validate_track_spec(const TrackSpec& spec);

}  // namespace sp::sim
