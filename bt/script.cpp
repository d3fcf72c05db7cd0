#include "bt/script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <typeindex>
#include <vector>

namespace sp::bt {

namespace {

// ---------------------------------------------------------------- tokens

enum class Tok {
  End, Error, Integer, Real, String, Boolean, Name,
  Plus, Minus, Star, Slash, DotDot, Amp, Pipe, Caret, Tilde, Bang, AmpAmp, PipePipe,
  EqEq, BangEq, Less, Greater, LessEq, GreaterEq,
  ColonEq, Eq, PlusEq, MinusEq, StarEq, SlashEq,
  Question, Colon, LParen, RParen, Semicolon
};

struct Token {
  Tok type = Tok::End;
  std::string_view text;
  std::size_t pos = 0;
};

bool identStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '@';
}
bool identChar(char c) { return identStart(c) || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool hexDigit(char c) { return digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

Tok twoCharOperator(char a, char b) {
  const char pair[3] = {a, b, 0};
  static const std::pair<std::string_view, Tok> kOps[] = {
      {"..", Tok::DotDot}, {"&&", Tok::AmpAmp}, {"||", Tok::PipePipe}, {"==", Tok::EqEq},
      {"!=", Tok::BangEq}, {"<=", Tok::LessEq}, {">=", Tok::GreaterEq}, {":=", Tok::ColonEq},
      {"+=", Tok::PlusEq}, {"-=", Tok::MinusEq}, {"*=", Tok::StarEq}, {"/=", Tok::SlashEq}};
  for (const auto& [text, tok] : kOps) {
    if (text == std::string_view(pair, 2)) return tok;
  }
  return Tok::Error;
}

Tok oneCharOperator(char c) {
  switch (c) {
    case '+': return Tok::Plus;
    case '-': return Tok::Minus;
    case '*': return Tok::Star;
    case '/': return Tok::Slash;
    case '&': return Tok::Amp;
    case '|': return Tok::Pipe;
    case '^': return Tok::Caret;
    case '~': return Tok::Tilde;
    case '!': return Tok::Bang;
    case '<': return Tok::Less;
    case '>': return Tok::Greater;
    case '=': return Tok::Eq;
    case '?': return Tok::Question;
    case ':': return Tok::Colon;
    case '(': return Tok::LParen;
    case ')': return Tok::RParen;
    case ';': return Tok::Semicolon;
    default: return Tok::Error;
  }
}

// Scans a number starting at `i`; returns Integer, Real or Error and advances `i`.
Tok scanNumber(std::string_view s, std::size_t& i) {
  const std::size_t n = s.size();
  const auto skipGarbage = [&] {
    while (i < n && (identChar(s[i]) || s[i] == '.')) ++i;
  };
  if (s[i] == '0' && i + 1 < n && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
    i += 2;
    bool ok = i < n && hexDigit(s[i]);
    while (i < n && hexDigit(s[i])) ++i;
    if (i < n && (s[i] == '.' || identChar(s[i]))) {
      ok = false;
      skipGarbage();
    }
    return ok ? Tok::Integer : Tok::Error;
  }
  bool real = false;
  while (i < n && digit(s[i])) ++i;
  if (i < n && s[i] == '.') {
    if (i + 1 < n && s[i + 1] == '.') {
      // "65..x": the integer 65 then the concatenation operator
    } else if (i + 1 < n && digit(s[i + 1])) {
      real = true;
      ++i;
      while (i < n && digit(s[i])) ++i;
    } else {
      ++i;
      skipGarbage();
      return Tok::Error;
    }
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    real = true;
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= n || !digit(s[i])) {
      skipGarbage();
      return Tok::Error;
    }
    while (i < n && digit(s[i])) ++i;
  }
  if (i < n && identStart(s[i])) {
    skipGarbage();
    return Tok::Error;
  }
  return real ? Tok::Real : Tok::Integer;
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (c == '\'') {
      const std::size_t close = s.find('\'', i + 1);
      if (close == std::string_view::npos) {
        tokens.push_back({Tok::Error, s.substr(start, 1), start});
        i = s.size();
      } else {
        tokens.push_back({Tok::String, s.substr(start + 1, close - start - 1), start});
        i = close + 1;
      }
      continue;
    }
    if (digit(c)) {
      const Tok type = scanNumber(s, i);
      tokens.push_back({type, s.substr(start, i - start), start});
      continue;
    }
    if (identStart(c)) {
      ++i;
      while (i < s.size() && identChar(s[i])) ++i;
      const std::string_view text = s.substr(start, i - start);
      tokens.push_back({text == "true" || text == "false" ? Tok::Boolean : Tok::Name, text, start});
      continue;
    }
    if (i + 1 < s.size()) {
      const Tok two = twoCharOperator(c, s[i + 1]);
      if (two != Tok::Error) {
        tokens.push_back({two, s.substr(start, 2), start});
        i += 2;
        continue;
      }
    }
    tokens.push_back({oneCharOperator(c), s.substr(start, 1), start});
    ++i;
  }
  tokens.push_back({Tok::End, {}, s.size()});
  return tokens;
}

// ---------------------------------------------------------------- syntax tree

enum class Op {
  Literal, Name, Negate, Complement, Not,
  Add, Sub, Mul, Div, Concat, BitAnd, BitOr, BitXor, And, Or,
  Compare, Ternary,
  AssignCreate, AssignExisting, AssignAdd, AssignSub, AssignMul, AssignDiv
};

enum class Cmp { Eq, Ne, Lt, Gt, Le, Ge };

struct Node {
  Op op = Op::Literal;
  ScriptValue literal;
  std::string name;
  std::vector<int> kids;
  std::vector<Cmp> comparisons;
  int depth = 1;
};

const char* opText(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Concat: return "..";
    case Op::BitAnd: return "&";
    case Op::BitOr: return "|";
    case Op::BitXor: return "^";
    case Op::And: return "&&";
    case Op::Or: return "||";
    case Op::AssignCreate: return ":=";
    case Op::AssignExisting: return "=";
    case Op::AssignAdd: return "+=";
    case Op::AssignSub: return "-=";
    case Op::AssignMul: return "*=";
    case Op::AssignDiv: return "/=";
    default: return "?";
  }
}

const char* cmpText(Cmp cmp) {
  switch (cmp) {
    case Cmp::Eq: return "==";
    case Cmp::Ne: return "!=";
    case Cmp::Lt: return "<";
    case Cmp::Gt: return ">";
    case Cmp::Le: return "<=";
    case Cmp::Ge: return ">=";
  }
  return "?";
}

class ParseError : public std::runtime_error {
 public:
  ParseError(std::size_t pos, const std::string& what)
      : std::runtime_error("position " + std::to_string(pos) + ": " + what) {}
};

std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 40;
  if (text.size() <= kMax) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMax)) + "...'";
}

}  // namespace

struct Script::Program {
  std::string source;
  std::vector<Node> nodes;
  std::vector<int> statements;
};

namespace {

// Binding powers, as BT.CPP v4 (higher binds tighter).
constexpr int kAssignBP = 2;
constexpr int kTernaryBP = 4;
constexpr int kComparisonBP = 10;
constexpr int kPrefixBP = 20;

int leftBindingPower(Tok t) {
  switch (t) {
    case Tok::ColonEq: case Tok::Eq: case Tok::PlusEq: case Tok::MinusEq: case Tok::StarEq:
    case Tok::SlashEq:
      return kAssignBP;
    case Tok::Question: return kTernaryBP;
    case Tok::PipePipe: return 6;
    case Tok::AmpAmp: return 8;
    case Tok::EqEq: case Tok::BangEq: case Tok::Less: case Tok::Greater: case Tok::LessEq:
    case Tok::GreaterEq:
      return kComparisonBP;
    case Tok::Pipe: case Tok::Caret: return 12;
    case Tok::Amp: return 14;
    case Tok::Plus: case Tok::Minus: case Tok::DotDot: return 16;
    case Tok::Star: case Tok::Slash: return 18;
    default: return -1;
  }
}

bool isComparison(Tok t) { return leftBindingPower(t) == kComparisonBP; }
bool isAssignment(Tok t) { return leftBindingPower(t) == kAssignBP; }

class Parser {
 public:
  Parser(std::vector<Token> tokens, Script::Program& program)
      : tokens_(std::move(tokens)), program_(program) {}

  void parseAll() {
    while (peek().type != Tok::End) {
      program_.statements.push_back(parseExpr(0));
      while (peek().type == Tok::Semicolon) advance();
    }
    if (program_.statements.empty()) throw ParseError(0, "empty script");
  }

 private:
  const Token& peek() const { return tokens_[current_]; }
  const Token& advance() {
    const Token& token = tokens_[current_];
    if (token.type != Tok::End) ++current_;
    return token;
  }

  int add(Node node, std::size_t pos) {
    for (const int kid : node.kids) {
      node.depth = std::max(node.depth, program_.nodes[static_cast<std::size_t>(kid)].depth + 1);
    }
    if (node.depth > kMaxScriptDepth) {
      throw ParseError(pos, "expression nested deeper than " + std::to_string(kMaxScriptDepth));
    }
    program_.nodes.push_back(std::move(node));
    return static_cast<int>(program_.nodes.size() - 1);
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.nesting_ > kMaxScriptDepth) {
        throw ParseError(parser.peek().pos,
                         "expression nested deeper than " + std::to_string(kMaxScriptDepth));
      }
    }
    ~DepthGuard() { --parser.nesting_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& parser;
  };

  int unary(Op op, std::size_t pos) {
    Node node;
    node.op = op;
    node.kids = {parseExpr(kPrefixBP)};
    return add(std::move(node), pos);
  }

  int parsePrefix() {
    const Token token = advance();
    switch (token.type) {
      case Tok::Minus: return unary(Op::Negate, token.pos);
      case Tok::Tilde: return unary(Op::Complement, token.pos);
      case Tok::Bang: return unary(Op::Not, token.pos);
      case Tok::LParen: {
        const int inner = parseExpr(0);
        if (peek().type != Tok::RParen) {
          throw ParseError(peek().pos, "expected ')' (got " + describe(peek()) + ")");
        }
        advance();
        return inner;
      }
      case Tok::Boolean: {
        Node node;
        node.literal = ScriptValue::makeNumber(token.text == "true" ? 1.0 : 0.0);
        return add(std::move(node), token.pos);
      }
      case Tok::Integer: {
        std::int64_t value = 0;
        const bool hex = token.text.size() > 2 && token.text[0] == '0' &&
                         (token.text[1] == 'x' || token.text[1] == 'X');
        const char* first = token.text.data() + (hex ? 2 : 0);
        const char* last = token.text.data() + token.text.size();
        const auto [end, ec] = std::from_chars(first, last, value, hex ? 16 : 10);
        if (ec != std::errc() || end != last) {
          throw ParseError(token.pos, "integer out of range: " + quoted(token.text));
        }
        Node node;
        node.literal = ScriptValue::makeNumber(static_cast<double>(value), true);
        return add(std::move(node), token.pos);
      }
      case Tok::Real: {
        double value = 0.0;
        const auto [end, ec] =
            std::from_chars(token.text.data(), token.text.data() + token.text.size(), value);
        if (ec != std::errc() || end != token.text.data() + token.text.size()) {
          throw ParseError(token.pos, "real number out of range: " + quoted(token.text));
        }
        Node node;
        node.literal = ScriptValue::makeNumber(value);
        return add(std::move(node), token.pos);
      }
      case Tok::String: {
        Node node;
        node.literal = ScriptValue::makeString(std::string(token.text));
        return add(std::move(node), token.pos);
      }
      case Tok::Name: {
        Node node;
        node.op = Op::Name;
        node.name = std::string(token.text);
        return add(std::move(node), token.pos);
      }
      case Tok::Error:
        throw ParseError(token.pos, "invalid token " + quoted(token.text));
      default:
        throw ParseError(token.pos, "expected an operand (got " + describe(token) + ")");
    }
  }

  static std::string describe(const Token& token) {
    return token.type == Tok::End ? std::string("end of script") : quoted(token.text);
  }

  int parseExpr(int min_bp) {
    const DepthGuard guard(*this);
    int left = parsePrefix();
    for (;;) {
      const Token& token = peek();
      const int lbp = leftBindingPower(token.type);
      if (lbp < 0 || lbp < min_bp) break;
      if (isAssignment(token.type)) {
        left = parseAssignment(left);
        break;
      }
      if (token.type == Tok::Question) {
        left = parseTernary(left);
        break;
      }
      if (isComparison(token.type)) {
        left = parseComparison(left);
        continue;
      }
      const Token op = advance();
      Node node;
      node.op = binaryOp(op.type);
      node.kids = {left, parseExpr(lbp + 1)};
      left = add(std::move(node), op.pos);
    }
    return left;
  }

  static Op binaryOp(Tok t) {
    switch (t) {
      case Tok::Plus: return Op::Add;
      case Tok::Minus: return Op::Sub;
      case Tok::Star: return Op::Mul;
      case Tok::Slash: return Op::Div;
      case Tok::DotDot: return Op::Concat;
      case Tok::Amp: return Op::BitAnd;
      case Tok::Pipe: return Op::BitOr;
      case Tok::Caret: return Op::BitXor;
      case Tok::AmpAmp: return Op::And;
      default: return Op::Or;
    }
  }

  int parseAssignment(int left) {
    const Token op = advance();
    if (program_.nodes[static_cast<std::size_t>(left)].op != Op::Name) {
      throw ParseError(op.pos, "the left operand of '" + std::string(op.text) +
                                   "' must be a blackboard entry name");
    }
    Node node;
    switch (op.type) {
      case Tok::ColonEq: node.op = Op::AssignCreate; break;
      case Tok::Eq: node.op = Op::AssignExisting; break;
      case Tok::PlusEq: node.op = Op::AssignAdd; break;
      case Tok::MinusEq: node.op = Op::AssignSub; break;
      case Tok::StarEq: node.op = Op::AssignMul; break;
      default: node.op = Op::AssignDiv; break;
    }
    node.kids = {left, parseExpr(0)};
    return add(std::move(node), op.pos);
  }

  int parseTernary(int condition) {
    const Token question = advance();
    const int then_branch = parseExpr(0);
    if (peek().type != Tok::Colon) {
      throw ParseError(peek().pos, "expected ':' in a ternary expression (got " +
                                       describe(peek()) + ")");
    }
    advance();
    const int else_branch = parseExpr(kTernaryBP);
    Node node;
    node.op = Op::Ternary;
    node.kids = {condition, then_branch, else_branch};
    return add(std::move(node), question.pos);
  }

  int parseComparison(int first) {
    Node node;
    node.op = Op::Compare;
    node.kids = {first};
    const std::size_t pos = peek().pos;
    while (isComparison(peek().type)) {
      switch (advance().type) {
        case Tok::EqEq: node.comparisons.push_back(Cmp::Eq); break;
        case Tok::BangEq: node.comparisons.push_back(Cmp::Ne); break;
        case Tok::Less: node.comparisons.push_back(Cmp::Lt); break;
        case Tok::Greater: node.comparisons.push_back(Cmp::Gt); break;
        case Tok::LessEq: node.comparisons.push_back(Cmp::Le); break;
        default: node.comparisons.push_back(Cmp::Ge); break;
      }
      node.kids.push_back(parseExpr(kComparisonBP + 1));
    }
    return add(std::move(node), pos);
  }

  std::vector<Token> tokens_;
  std::size_t current_ = 0;
  int nesting_ = 0;
  Script::Program& program_;
};

// ---------------------------------------------------------------- evaluation

[[noreturn]] void fail(const std::string& reason) { throw RuntimeError(reason); }

std::string notInitialized(const char* side, const char* op) {
  return std::string("the ") + side + " operand of [" + op + "] is not initialized";
}

std::string formatReal(double value) { return std::to_string(value); }

// Reads an arithmetic or string entry as a script value; nullopt for other types.
std::optional<ScriptValue> readEntry(const Blackboard::Entry& entry) {
  const std::any& v = entry.value;
  if (!v.has_value()) return ScriptValue{};
  if (const auto* s = std::any_cast<std::string>(&v)) return ScriptValue::makeString(*s);
  if (const auto* x = std::any_cast<double>(&v)) return ScriptValue::makeNumber(*x);
  if (const auto* x = std::any_cast<float>(&v)) return ScriptValue::makeNumber(*x);
  if (const auto* x = std::any_cast<int>(&v)) return ScriptValue::makeNumber(*x, true);
  if (const auto* x = std::any_cast<long>(&v)) return ScriptValue::makeNumber(static_cast<double>(*x), true);
  if (const auto* x = std::any_cast<long long>(&v)) return ScriptValue::makeNumber(static_cast<double>(*x), true);
  if (const auto* x = std::any_cast<unsigned>(&v)) return ScriptValue::makeNumber(*x, true);
  if (const auto* x = std::any_cast<unsigned long>(&v)) return ScriptValue::makeNumber(static_cast<double>(*x), true);
  if (const auto* x = std::any_cast<bool>(&v)) return ScriptValue::makeNumber(*x ? 1.0 : 0.0, true);
  if (const auto* x = std::any_cast<std::int16_t>(&v)) return ScriptValue::makeNumber(*x, true);
  if (const auto* x = std::any_cast<std::uint16_t>(&v)) return ScriptValue::makeNumber(*x, true);
  if (const auto* x = std::any_cast<std::int8_t>(&v)) return ScriptValue::makeNumber(*x, true);
  if (const auto* x = std::any_cast<std::uint8_t>(&v)) return ScriptValue::makeNumber(*x, true);
  return std::nullopt;
}

// BT.CPP's StringToDouble: true/false, enum names, else decimal text.
double stringToNumber(const std::string& text, const ScriptingEnums* enums) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (enums != nullptr) {
    if (const auto it = enums->find(text); it != enums->end()) return it->second;
  }
  try {
    return convertFromString<double>(text);
  } catch (const std::exception&) {
    fail("cannot read the string " + quoted(text) + " as a number");
  }
}

template <typename T>
Result storeIntegral(Blackboard& board, const std::string& key, double value) {
  // max() + 1 is a power of two, exact in a double (max() itself may round up to it)
  if (std::trunc(value) != value || value < static_cast<double>(std::numeric_limits<T>::lowest()) ||
      value >= static_cast<double>(std::numeric_limits<T>::max()) + 1.0) {
    return unexpected("cannot store " + formatDouble(value) + " in entry '" + key + "' of type " +
                      typeName<T>() + " without loss");
  }
  return board.set<T>(key, static_cast<T>(value));
}

// Writes a number into an existing entry of arithmetic type, converting to that type.
Result storeNumber(Blackboard& board, const std::string& key, const std::type_index& type,
                   double value) {
  if (type == typeid(double)) return board.set<double>(key, value);
  if (type == typeid(float)) return board.set<float>(key, static_cast<float>(value));
  if (type == typeid(int)) return storeIntegral<int>(board, key, value);
  if (type == typeid(long)) return storeIntegral<long>(board, key, value);
  if (type == typeid(long long)) return storeIntegral<long long>(board, key, value);
  if (type == typeid(unsigned)) return storeIntegral<unsigned>(board, key, value);
  if (type == typeid(unsigned long)) return storeIntegral<unsigned long>(board, key, value);
  if (type == typeid(std::int16_t)) return storeIntegral<std::int16_t>(board, key, value);
  if (type == typeid(std::uint16_t)) return storeIntegral<std::uint16_t>(board, key, value);
  if (type == typeid(std::int8_t)) return storeIntegral<std::int8_t>(board, key, value);
  if (type == typeid(std::uint8_t)) return storeIntegral<std::uint8_t>(board, key, value);
  if (type == typeid(bool)) {
    if (value != 0.0 && value != 1.0) {
      return unexpected("cannot store " + formatDouble(value) + " in the bool entry '" + key + "'");
    }
    return board.set<bool>(key, value != 0.0);
  }
  return unexpected("entry '" + key + "' is not numeric");
}

bool isNumericType(const std::type_index& type) {
  static const std::type_index kTypes[] = {
      typeid(double), typeid(float), typeid(int), typeid(long), typeid(long long),
      typeid(unsigned), typeid(unsigned long), typeid(std::int16_t), typeid(std::uint16_t),
      typeid(std::int8_t), typeid(std::uint8_t), typeid(bool)};
  return std::find(std::begin(kTypes), std::end(kTypes), type) != std::end(kTypes);
}

bool sameNumber(double a, double b) {
  return std::abs(a - b) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

template <typename T>
bool compare(const T& a, const T& b, Cmp cmp) {
  if constexpr (std::is_same_v<T, double>) {
    if (cmp == Cmp::Eq) return sameNumber(a, b);
    if (cmp == Cmp::Ne) return !sameNumber(a, b);
  }
  switch (cmp) {
    case Cmp::Eq: return a == b;
    case Cmp::Ne: return a != b;
    case Cmp::Lt: return a < b;
    case Cmp::Gt: return a > b;
    case Cmp::Le: return a <= b;
    case Cmp::Ge: return a >= b;
  }
  return false;
}

std::int64_t toInteger(const ScriptValue& v, const char* op) {
  if (std::trunc(v.number) != v.number || v.number < -9.2e18 || v.number > 9.2e18) {
    fail(std::string("[") + op + "] needs integer operands, got " + formatDouble(v.number));
  }
  return static_cast<std::int64_t>(v.number);
}

class Evaluator {
 public:
  Evaluator(const Script::Program& program, Blackboard& board, const ScriptingEnums* enums)
      : program_(program), board_(board), enums_(enums) {}

  ScriptValue eval(int index) {
    const Node& node = program_.nodes[static_cast<std::size_t>(index)];
    switch (node.op) {
      case Op::Literal: return node.literal;
      case Op::Name: return readName(node.name);
      case Op::Negate: case Op::Complement: case Op::Not: return unary(node);
      case Op::Compare: return comparison(node);
      case Op::Ternary: {
        const ScriptValue c = eval(node.kids[0]);
        bool taken = false;
        if (c.isString()) {
          taken = !c.text.empty();
        } else if (c.isNumber()) {
          taken = c.number != 0.0;
        } else {
          fail("the condition of [?] is not initialized");
        }
        return eval(taken ? node.kids[1] : node.kids[2]);
      }
      case Op::AssignCreate: case Op::AssignExisting: case Op::AssignAdd: case Op::AssignSub:
      case Op::AssignMul: case Op::AssignDiv:
        return assign(node);
      default: return binary(node);
    }
  }

 private:
  ScriptValue readName(const std::string& name) const {
    if (enums_ != nullptr) {
      if (const auto it = enums_->find(name); it != enums_->end()) {
        return ScriptValue::makeNumber(it->second);
      }
    }
    const std::shared_ptr<Blackboard::Entry> entry = board_.getEntry(name);
    if (!entry) fail("variable not found: '" + name + "'");
    const std::optional<ScriptValue> value = readEntry(*entry);
    if (!value) fail("entry '" + name + "' holds " + entry->type_name + ", which scripts cannot read");
    return *value;
  }

  ScriptValue unary(const Node& node) {
    const ScriptValue v = eval(node.kids[0]);
    if (v.isString()) fail("invalid operator for a string");
    if (v.empty()) fail("the operand of a unary operator is not initialized");
    switch (node.op) {
      case Op::Negate: return ScriptValue::makeNumber(-v.number);
      case Op::Complement:
        if (v.number > 9.2e18 || v.number < -9.2e18) fail("number out of range for [~]");
        return ScriptValue::makeNumber(static_cast<double>(~static_cast<std::int64_t>(v.number)));
      default: return ScriptValue::makeNumber(v.number != 0.0 ? 0.0 : 1.0);
    }
  }

  ScriptValue binary(const Node& node) {
    const ScriptValue l = eval(node.kids[0]);
    const ScriptValue r = eval(node.kids[1]);
    const char* op = opText(node.op);
    if (l.empty()) fail(notInitialized("left", op));
    if (r.empty()) fail(notInitialized("right", op));
    if (l.isNumber() && r.isNumber()) {
      switch (node.op) {
        case Op::Add: return ScriptValue::makeNumber(l.number + r.number);
        case Op::Sub: return ScriptValue::makeNumber(l.number - r.number);
        case Op::Mul: return ScriptValue::makeNumber(l.number * r.number);
        case Op::Div: return ScriptValue::makeNumber(l.number / r.number);
        case Op::BitAnd:
          return ScriptValue::makeNumber(static_cast<double>(toInteger(l, op) & toInteger(r, op)));
        case Op::BitOr:
          return ScriptValue::makeNumber(static_cast<double>(toInteger(l, op) | toInteger(r, op)));
        case Op::BitXor:
          return ScriptValue::makeNumber(static_cast<double>(toInteger(l, op) ^ toInteger(r, op)));
        case Op::And: return ScriptValue::makeNumber(l.toBool() && r.toBool() ? 1.0 : 0.0);
        case Op::Or: return ScriptValue::makeNumber(l.toBool() || r.toBool() ? 1.0 : 0.0);
        default: break;  // '..' on two numbers
      }
    } else if (l.isString() && r.isString() && node.op == Op::Add) {
      return ScriptValue::makeString(l.text + r.text);
    } else if (node.op == Op::Concat) {
      return ScriptValue::makeString(l.toText() + r.toText());
    }
    fail(std::string("operation not permitted: [") + op + "] on " +
         (l.isString() ? "a string" : "a number") + " and " +
         (r.isString() ? "a string" : "a number"));
  }

  ScriptValue comparison(const Node& node) {
    ScriptValue l = eval(node.kids[0]);
    for (std::size_t i = 0; i < node.comparisons.size(); ++i) {
      ScriptValue r = eval(node.kids[i + 1]);
      const Cmp cmp = node.comparisons[i];
      if (l.empty()) fail(notInitialized("left", cmpText(cmp)));
      if (r.empty()) fail(notInitialized("right", cmpText(cmp)));
      bool holds = false;
      if (l.isNumber() && r.isNumber()) {
        holds = compare(l.number, r.number, cmp);
      } else if (l.isString() && r.isString()) {
        holds = compare(l.text, r.text, cmp);
      } else if (l.isString()) {
        holds = compare(stringToNumber(l.text, enums_), r.number, cmp);
      } else {
        holds = compare(l.number, stringToNumber(r.text, enums_), cmp);
      }
      if (!holds) return ScriptValue::makeNumber(0.0);
      l = std::move(r);
    }
    return ScriptValue::makeNumber(1.0);
  }

  ScriptValue assign(const Node& node) {
    const std::string& key = program_.nodes[static_cast<std::size_t>(node.kids[0])].name;
    const char* op = opText(node.op);
    std::shared_ptr<Blackboard::Entry> entry = board_.getEntry(key);
    if (!entry && node.op != Op::AssignCreate) {
      fail("the blackboard entry '" + key + "' does not exist; use [:=] to create it");
    }
    const ScriptValue value = eval(node.kids[1]);
    if (value.empty()) fail(notInitialized("right", op));
    const bool untyped = !entry || !entry->value.has_value();

    if (node.op == Op::AssignCreate || node.op == Op::AssignExisting) {
      Result written;
      if (untyped && (!entry || entry->type == typeid(void))) {
        if (value.isString()) {
          written = board_.set(key, value.text);
        } else if (value.integral) {
          written = board_.set<long>(key, static_cast<long>(value.number));
        } else {
          written = board_.set<double>(key, value.number);
        }
      } else if (entry->type == typeid(std::string)) {
        if (!value.isString()) {
          fail("cannot assign a number to the string entry '" + key + "'");
        }
        written = board_.set(key, value.text);
      } else if (value.isString()) {
        if (isNumericType(entry->type) && enums_ != nullptr && enums_->count(value.text) > 0) {
          written = storeNumber(board_, key, entry->type, enums_->at(value.text));
        } else {
          written = board_.set(key, value.text);  // the entry's convertFromString
        }
      } else if (isNumericType(entry->type)) {
        written = storeNumber(board_, key, entry->type, value.number);
      } else {
        fail("cannot assign a number to entry '" + key + "' of type " + entry->type_name);
      }
      if (!written) fail(written.error());
      return readName(key);
    }

    if (untyped) fail(notInitialized("left", op));
    const std::optional<ScriptValue> current = readEntry(*entry);
    if (!current) fail("entry '" + key + "' holds " + entry->type_name + ", which scripts cannot read");
    Result written;
    if (value.isNumber()) {
      if (!current->isNumber()) fail(std::string("[") + op + "] needs a numeric entry, '" + key + "' is a string");
      double result = current->number;
      switch (node.op) {
        case Op::AssignAdd: result += value.number; break;
        case Op::AssignSub: result -= value.number; break;
        case Op::AssignMul: result *= value.number; break;
        default: result /= value.number; break;
      }
      written = storeNumber(board_, key, entry->type, result);
    } else {
      if (node.op != Op::AssignAdd) fail(std::string("[") + op + "] is not supported for strings");
      if (entry->type != typeid(std::string)) {
        fail("cannot append a string to entry '" + key + "' of type " + entry->type_name);
      }
      written = board_.set(key, current->toText() + value.text);
    }
    if (!written) fail(written.error());
    return readName(key);
  }

  const Script::Program& program_;
  Blackboard& board_;
  const ScriptingEnums* enums_;
};

}  // namespace

bool ScriptValue::toBool() const {
  switch (kind) {
    case Kind::Number:
      if (!integral) return number != 0.0;
      if (number == 0.0 || number == 1.0) return number != 0.0;
      fail("cannot convert the integer " + formatDouble(number) + " to bool (only 0 or 1)");
    case Kind::String:
      try {
        return convertFromString<bool>(text);
      } catch (const std::exception&) {
        fail("cannot convert the string " + quoted(text) + " to bool");
      }
    case Kind::Empty:
      break;
  }
  fail("the script's result is not initialized");
}

std::string ScriptValue::toText() const {
  if (kind == Kind::String) return text;
  if (kind == Kind::Empty) return {};
  if (integral) return std::to_string(static_cast<std::int64_t>(number));
  return formatReal(number);
}

Expected<Script> Script::parse(std::string_view source) {
  if (source.size() > kMaxScriptChars) {
    return unexpected("position " + std::to_string(kMaxScriptChars) + ": script longer than " +
                      std::to_string(kMaxScriptChars) + " characters");
  }
  auto program = std::make_shared<Program>();
  program->source = std::string(source);
  try {
    Parser parser(tokenize(program->source), *program);
    parser.parseAll();
  } catch (const ParseError& e) {
    return unexpected(e.what());
  }
  return Script(std::move(program));
}

ScriptValue Script::evaluate(Blackboard& blackboard, const ScriptingEnums* enums) const {
  Evaluator evaluator(*program_, blackboard, enums);
  try {
    ScriptValue last;
    for (const int statement : program_->statements) last = evaluator.eval(statement);
    return last;
  } catch (const RuntimeError& e) {
    throw RuntimeError("script " + quoted(program_->source) + ": " + e.what());
  }
}

const std::string& Script::source() const { return program_->source; }

}  // namespace sp::bt
