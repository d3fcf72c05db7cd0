// Token-level reading for the DBC parser: look-ahead, typed expectations and statement
// skipping, each failure a DbcError naming the file and the line of the offending token.
// Internal to dbc_parser.cpp; kept apart so the parser reads as one method per statement.
#pragma once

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
  [[noreturn]] void fail(const Token& at, const std::string& reason) const {
    throw DbcError(src_, at.line, reason);
  }
  static std::string describe(const Token& tok) {
    switch (tok.kind) {
      case TokenKind::kEnd:
        return "end of file";
      case TokenKind::kString:
        return "string \"" + tok.text + "\"";
      default:
        return "'" + tok.text + "'";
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
  std::string expect_ident(const char* what) {
    const Token& tok = take();
    if (tok.kind != TokenKind::kIdent)
      fail(tok, std::string("expected ") + what + ", got " + describe(tok));
    return tok.text;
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
      fail(tok, std::string("bad ") + what + " '" + tok.text + "'");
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
      fail(tok, std::string("bad ") + what + " '" + tok.text + "'");
    return neg ? -v : v;
  }
  std::pair<std::uint32_t, bool> expect_message_id() {
    const Token& at = peek();
    const std::uint64_t raw = expect_uint("message id");
    if (raw > 0xFFFFFFFFull) fail(at, "message id " + at.text + " does not fit 32 bits");
    return split_dbc_id(raw);
  }
  /// Skips to and including the ';' that ends the statement begun at `start`.
  void skip_statement(const Token& start) {
    while (!peek().is_punct(';')) {
      if (peek().kind == TokenKind::kEnd)
        fail(start, "missing ';' for " + start.text + " statement");
      take();
    }
    take();
  }
  void expect_semicolon(const Token& start) {
    if (!accept_punct(';'))
      fail(start,
           "missing ';' at the end of this " + start.text + " statement, got " + describe(peek()));
  }

 private:
  std::vector<Token> t_;
  std::string src_;
  std::size_t pos_ = 0;
};

}  // namespace sp::can
