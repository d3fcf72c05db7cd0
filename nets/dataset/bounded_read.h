// Bounded reading of the files a user hands the dataset and model loaders: whole text files
// up to a byte cap, lines up to a length cap, JSON nesting up to a depth cap (checked by a
// linear pre-scan before any parser recurses or allocates a tree), the line of a JSON field
// for error messages, and tokens clipped before they go into a message. Torch-free.
//
// Contract:
//  - read_text_bounded() returns the whole file, or throws DatasetError(path, 0, reason) when
//    it cannot be opened or holds more than max_bytes (checked before reading it all).
//  - getline_bounded() reads one '\n'-terminated line (the '\n' and a trailing '\r' removed);
//    it returns kTooLong after consuming at most max_len + 1 bytes of a longer line, never
//    storing more than max_len characters.
//  - json_scan() walks JSON text once, O(size), no allocation beyond the container stack up to
//    max_depth: it reports the byte offset where the nesting first exceeds max_depth, and the
//    line of the value at a JSON pointer ("/net/convs/3/out_channels"; 0 when absent). It does
//    not validate the syntax (the parser does that afterwards).
//  - clip() returns s, or its first max_chars characters followed by "... (N bytes)".
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

namespace sp::data {

std::string read_text_bounded(const std::string& path, std::size_t max_bytes);

enum class LineRead { kOk, kEof, kTooLong };
LineRead getline_bounded(std::istream& in, std::string& line, std::size_t max_len);

struct JsonScan {
  std::size_t too_deep_at = std::string_view::npos;  ///< byte offset, npos when within the bound
  int pointer_line = 0;                              ///< line (1-based) of the value at `pointer`
};
JsonScan json_scan(std::string_view text, int max_depth, std::string_view pointer = {});

/// 1-based line of byte offset `byte` (clamped to the text).
int line_of(std::string_view text, std::size_t byte);

std::string clip(std::string_view s, std::size_t max_chars = 64);

}  // namespace sp::data
