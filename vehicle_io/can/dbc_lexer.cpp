#include "vehicle_io/can/dbc_lexer.h"

#include <cctype>

#include "vehicle_io/can/dbc_error.h"

namespace sp::can {
namespace {

bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}


}  // namespace

std::vector<Token> tokenize_dbc(std::string_view text, const std::string& source,
                                std::vector<DbcIssue>* errors) {
  std::vector<Token> out;
  auto report = [&](int at, std::string reason) {
    if (errors == nullptr) throw DbcError(source, at, std::move(reason));
    errors->push_back({at, std::move(reason)});
  };
  int line = 1;
  int last_token_line = 0;
  auto push = [&](TokenKind k, std::string t, int at) {
    out.push_back({k, std::move(t), at, at != last_token_line});
    last_token_line = line;  // a string spanning lines ends on `line`
  };
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {  // line comment (some tools write them)
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '"') {
      const int start_line = line;
      std::string s;
      ++i;
      bool closed = false;
      while (i < n) {
        const char d = text[i];
        if (d == '"') {
          closed = true;
          ++i;
          break;
        }
        if (d == '\\' && i + 1 < n && (text[i + 1] == '"' || text[i + 1] == '\\')) {
          s.push_back(text[i + 1]);
          i += 2;
          continue;
        }
        if (d == '\n') ++line;
        s.push_back(d);
        ++i;
      }
      if (!closed) {
        report(start_line, "unterminated string (the rest of the file is inside it)");
        break;
      }
      push(TokenKind::kString, std::move(s), start_line);
      continue;
    }
    if (is_ident_start(c)) {
      const std::size_t b = i;
      while (i < n && is_ident_char(text[i])) ++i;
      push(TokenKind::kIdent, std::string(text.substr(b, i - b)), line);
      continue;
    }
    if (is_digit(c) || (c == '.' && i + 1 < n && is_digit(text[i + 1]))) {
      const std::size_t b = i;
      while (i < n) {
        const char d = text[i];
        if (is_digit(d) || d == '.' || is_ident_char(d)) {
          // Letters are taken too so that "12abc" is one bad number, not a number + ident.
          const bool exp = (d == 'e' || d == 'E');
          ++i;
          if (exp && i < n && (text[i] == '+' || text[i] == '-')) ++i;
          continue;
        }
        break;
      }
      push(TokenKind::kNumber, std::string(text.substr(b, i - b)), line);
      continue;
    }
    static constexpr std::string_view kPunct = ":|@+-(),[];";
    if (kPunct.find(c) != std::string_view::npos) {
      push(TokenKind::kPunct, std::string(1, c), line);
      ++i;
      continue;
    }
    const auto byte = static_cast<unsigned>(static_cast<unsigned char>(c));
    report(line, "unexpected character (byte " + std::to_string(byte) + ")");
    ++i;
    if (errors != nullptr && errors->size() >= kMaxDbcErrors) break;
  }
  out.push_back({TokenKind::kEnd, "", line, true});
  return out;
}

}  // namespace sp::can
