// Token-level reading for the DBC parser: look-ahead, typed expectations and statement
// skipping, each failure a DbcError naming the file and the line of the offending token.
// Internal to dbc_parser.cpp; kept apart so the parser reads as one method per statement.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_lexer.h"
#include "vehicle_io/can/dbc_parser.h"

namespace sp::can {

class TokenCursor {
 public:
  TokenCursor(std::vector<Token> tokens, std::string source)
      : t_(std::move(tokens)), src_(std::move(source)) {}

 protected:
  [[nodiscard]] const std::string& source() const { return src_; }

  const Token& peek(std::size_t ahead = 0) const {
    return t_[std::min(pos_ + ahead, t_.size() - 1)];
  }
  const Token& take() {
    const Token& tok = t_[pos_];
    if (pos_ + 1 < t_.size()) ++pos_;
    return tok;
  }
  [[noreturn]] void fail(const Token& at, const std::string& reason) { fail(at, at.line, reason); }
  /// Resynchronises at `at` but names `line` (a missing ';' is the statement's, not the next's).
  [[noreturn]] void fail(const Token& at, int line, const std::string& reason) {
    fail_pos_ = static_cast<std::size_t>(&at - t_.data());
    throw DbcError(src_, line, reason);
  }
  /// Index of the token the last fail() named (where resynchronisation starts).
  [[nodiscard]] std::size_t fail_pos() const { return fail_pos_; }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  void seek(std::size_t p) { pos_ = std::min(p, t_.size() - 1); }
  /// A name where the grammar wants one: an identifier, or a digit-leading run of letters,
  /// digits and '_' ("0_COUNTER", "2017_5") that the lexer made a number.
  static bool is_name(const Token& tok) {
    if (tok.kind == TokenKind::kIdent) return true;
    if (tok.kind != TokenKind::kNumber || tok.text.empty()) return false;
    for (char c : tok.text) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    }
    return true;
  }
  std::string expect_name(const char* what) {
    const Token& tok = take();
    if (!is_name(tok)) fail(tok, std::string("expected ") + what + ", got " + describe(tok));
    return tok.text;
  }
  static std::string describe(const Token& tok) {
    // A token in a message is cut to 40 bytes: a hostile file may hold a 20 MB one.
    const std::string text = tok.text.size() <= 40 ? tok.text : tok.text.substr(0, 40) + "...";
    switch (tok.kind) {
      case TokenKind::kEnd:
        return "end of file";
      case TokenKind::kString:
        return "string \"" + text + "\"";
      default:
        return "'" + text + "'";
    }
  }
  void expect_punct(char c, const char* what) {
    const Token& tok = take();
    if (!tok.is_punct(c))
      fail(tok, std::string("expected '") + c + "' " + what + ", got " + describe(tok));
  }
  bool accept_punct(char c) {
    if (!peek().is_punct(c)) return false;
    take();
    return true;
  }
  std::string expect_string(const char* what) {
    const Token& tok = take();
    if (tok.kind != TokenKind::kString)
      fail(tok, std::string("expected quoted ") + what + ", got " + describe(tok));
    return tok.text;
  }
  std::uint64_t expect_uint(const char* what) {
    const Token& tok = take();
    std::uint64_t v = 0;
    if (tok.kind != TokenKind::kNumber)
      fail(tok, std::string("expected ") + what + ", got " + describe(tok));
    const char* b = tok.text.data();
    const char* e = b + tok.text.size();
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e)
      fail(tok, std::string("bad ") + what + " " + describe(tok));
    return v;
  }
  std::int64_t expect_int(const char* what) {
    const bool neg = accept_punct('-');
    if (!neg) accept_punct('+');
    const Token& at = peek();
    const std::uint64_t mag = expect_uint(what);
    if (mag > (neg ? 0x8000000000000000ull : 0x7FFFFFFFFFFFFFFFull))
      fail(at, std::string(what) + " out of range");
    return neg ? static_cast<std::int64_t>(0 - mag) : static_cast<std::int64_t>(mag);
  }
  double expect_double(const char* what) {
    const bool neg = accept_punct('-');
    if (!neg) accept_punct('+');
    const Token& tok = take();
    if (tok.kind != TokenKind::kNumber)
      fail(tok, std::string("expected ") + what + ", got " + describe(tok));
    double v = 0.0;
    const char* b = tok.text.data();
    const char* e = b + tok.text.size();
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
      fail(tok, std::string("bad ") + what + " " + describe(tok));
    return neg ? -v : v;
  }
  std::pair<std::uint32_t, bool> expect_message_id() {
    const Token& at = peek();
    const std::uint64_t raw = expect_uint("message id");
    if (raw > 0xFFFFFFFFull) fail(at, "message id " + describe(at) + " does not fit 32 bits");
    return split_dbc_id(raw);
  }
  /// The raw id text of the token just before the cursor's current one, for messages.
  [[nodiscard]] const Token& previous() const { return t_[pos_ == 0 ? 0 : pos_ - 1]; }
  void expect_semicolon(const Token& start) {
    if (!accept_punct(';'))
      fail(start,
           "missing ';' at the end of this " + start.text + " statement, got " + describe(peek()));
  }

 private:
  std::vector<Token> t_;
  std::string src_;
  std::size_t pos_ = 0;
  std::size_t fail_pos_ = 0;
};

}  // namespace sp::can
