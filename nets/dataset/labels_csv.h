// labels.csv: one header line, then one row per frame with the columns of FrameLabel in order.
// Numbers are written with 9 significant digits; stop_dist_m = -1 stands for "no stop point".
//
// Contract: read_labels_csv() accepts exactly what write_label_row() writes and throws
// DatasetError(file, line, reason) on anything else: wrong header, wrong column count, a value
// that is not a finite number, frame indices out of order, a line over kMaxCsvLineChars (never
// read whole), more than kMaxFramesPerSequence rows, a text cell over kMaxCsvTextChars, a speed
// over kMaxSpeedMps. Offending cells are clipped in the message.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "nets/dataset/types.h"

namespace sp::data {

/// The header line (no trailing newline).
const std::string& labels_csv_header();

void write_label_row(std::ostream& out, const FrameLabel& label);

std::vector<FrameLabel> read_labels_csv(const std::string& path);

}  // namespace sp::data
