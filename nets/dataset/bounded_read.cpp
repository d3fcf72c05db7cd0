#include "nets/dataset/bounded_read.h"

#include <algorithm>
#include <fstream>
#include <istream>
#include <vector>

#include "nets/dataset/types.h"

namespace sp::data {

std::string read_text_bounded(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(path, 0, "cannot open");
  std::string text;
  // Chunks, not the file size: /dev/zero, pipes and growing files report no usable size.
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes)
      throw DatasetError(path, 0, "larger than " + std::to_string(max_bytes) + " bytes (refused)");
    text.append(buf, got);
  }
  if (in.bad()) throw DatasetError(path, 0, "read error");
  return text;
}

LineRead getline_bounded(std::istream& in, std::string& line, std::size_t max_len) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  bool any = false;
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      if (!any) return LineRead::kEof;
      break;
    }
    any = true;
    if (c == '\n') break;
    if (line.size() == max_len) return LineRead::kTooLong;
    line.push_back(static_cast<char>(c));
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return LineRead::kOk;
}

JsonScan json_scan(std::string_view text, int max_depth, std::string_view pointer) {
  JsonScan r;
  struct Frame {
    bool object;
    std::string key;
    std::size_t index;
  };
  const bool track = !pointer.empty();
  std::vector<Frame> stack;
  int depth = 0, line = 1;
  bool expect_key = false, found = false;
  auto value_starts = [&] {
    if (!track || found) return;
    std::string p;
    for (const Frame& f : stack) {
      p += '/';
      p += f.object ? f.key : std::to_string(f.index);
      if (p.size() > pointer.size()) return;
    }
    if (p == pointer) {
      r.pointer_line = line;
      found = true;
    }
  };
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    switch (c) {
      case '\n': ++line; break;
      case ' ': case '\t': case '\r': break;
      case '"': {
        const bool is_key = track && expect_key && !stack.empty() && stack.back().object;
        std::string s;
        std::size_t j = i + 1;
        for (; j < n && text[j] != '"'; ++j) {
          if (text[j] == '\n') ++line;
          if (text[j] == '\\') ++j;
          else if (is_key && s.size() <= pointer.size()) s.push_back(text[j]);
        }
        if (is_key) {
          stack.back().key = std::move(s);
          expect_key = false;
        } else {
          value_starts();
        }
        i = j;
        break;
      }
      case '{':
      case '[':
        value_starts();
        if (++depth > max_depth) {
          r.too_deep_at = i;
          return r;
        }
        if (track) stack.push_back({c == '{', std::string(), 0});
        expect_key = c == '{';
        break;
      case '}':
      case ']':
        if (depth > 0) --depth;
        if (track && !stack.empty()) stack.pop_back();
        expect_key = false;
        break;
      case ',':
        if (track && !stack.empty()) {
          if (stack.back().object) expect_key = true;
          else ++stack.back().index;
        }
        break;
      case ':': expect_key = false; break;
      default:  // a number or literal: one value, up to the next delimiter
        value_starts();
        while (i + 1 < n) {
          const char d = text[i + 1];
          if (d == ',' || d == ']' || d == '}' || d == ':' || d == '"' || d == '{' || d == '[' || d == ' ' ||
              d == '\t' || d == '\r' || d == '\n')
            break;
          ++i;
        }
        break;
    }
  }
  return r;
}

int line_of(std::string_view text, std::size_t byte) {
  const std::size_t upto = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
}

std::string clip(std::string_view s, std::size_t max_chars) {
  if (s.size() <= max_chars) return std::string(s);
  return std::string(s.substr(0, max_chars)) + "... (" + std::to_string(s.size()) + " bytes)";
}

}  // namespace sp::data
