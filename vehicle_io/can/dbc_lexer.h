// Tokenizer for DBC text: identifiers, numbers, quoted strings (may span lines) and single
// punctuation characters, each tagged with the line it starts on and whether it is the first
// token of its line (the parser resynchronises on line-leading keywords after an error).
//
// Contract: numbers are unsigned in the token stream ('-' and '+' are punctuation; the parser
// folds a sign into the number that follows it). A run of digits, letters and '_' that starts
// with a digit ("0_COUNTER", "2017_5") is one kNumber token; the parser takes it as a name where
// a name is expected. Strings keep their raw bytes (DBC files are Latin-1 or UTF-8; both pass
// through), with \" and \\ unescaped. A byte that cannot start a token is reported and skipped;
// an unterminated string is reported and ends the text. Errors go to `errors` when given, else
// the first one is thrown as DbcError naming the file and line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vehicle_io/can/dbc_error.h"

namespace sp::can {

enum class TokenKind { kIdent, kNumber, kString, kPunct, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;  ///< identifier, number text, unescaped string, or the punctuation char
  int line = 0;
  bool line_start = false;  ///< first token on its line

  [[nodiscard]] bool is(TokenKind k, std::string_view t) const { return kind == k && text == t; }
  [[nodiscard]] bool is_punct(char c) const {
    return kind == TokenKind::kPunct && text.size() == 1 && text[0] == c;
  }
};

/// Splits the whole text; the last token is always kEnd.
[[nodiscard]] std::vector<Token> tokenize_dbc(std::string_view text, const std::string& source,
                                              std::vector<DbcIssue>* errors = nullptr);

}  // namespace sp::can
