// Tokenizer for DBC text: identifiers, numbers, quoted strings (may span lines) and single
// punctuation characters, each tagged with the line it starts on.
//
// Contract: numbers are unsigned in the token stream ('-' and '+' are punctuation; the parser
// folds a sign into the number that follows it). Strings keep their raw bytes (DBC files are
// Latin-1 or UTF-8; both pass through), with \" and \\ unescaped. An unterminated string or a
// byte that cannot start a token is a DbcError naming the file and line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sp::can {

enum class TokenKind { kIdent, kNumber, kString, kPunct, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;  ///< identifier, number text, unescaped string, or the punctuation char
  int line = 0;

  [[nodiscard]] bool is(TokenKind k, std::string_view t) const { return kind == k && text == t; }
  [[nodiscard]] bool is_punct(char c) const {
    return kind == TokenKind::kPunct && text.size() == 1 && text[0] == c;
  }
};

/// Splits the whole text; the last token is always kEnd. Throws DbcError on lexical errors.
[[nodiscard]] std::vector<Token> tokenize_dbc(std::string_view text, const std::string& source);

}  // namespace sp::can
