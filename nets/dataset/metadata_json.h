// dataset.json and sequence.json: serialisation of DatasetMeta / SequenceInfo.
//
// Contract: the parse_* functions throw DatasetError(file, line, "field: reason") naming the
// missing, mistyped or out-of-bounds field (JsonDoc; bounds in Limits): files over the size cap,
// JSON nested deeper than kMaxJsonDepth, a sequence name that is not a plain directory name or is
// listed twice, counts and sizes outside their range. They accept what the *_to_json functions
// write (extra fields are ignored).
#pragma once

#include <string>
#include <vector>

#include "nets/dataset/types.h"

namespace sp::data {

std::string dataset_to_json(const DatasetMeta& meta, const std::vector<std::string>& sequences);
std::string sequence_to_json(const SequenceInfo& info);

struct DatasetIndex {
  DatasetMeta meta;
  std::vector<std::string> sequences;
};
DatasetIndex parse_dataset_json(const std::string& path);
SequenceInfo parse_sequence_json(const std::string& path);

/// Writes `text` to path via a temporary file and a rename (readers never see half a file).
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace sp::data
