// Script: BehaviorTree.CPP v4's scripting language (the `Script` / `ScriptCondition` nodes, the
// `Precondition` decorator and the `_skipIf`, `_post`, ... attributes), parsed once at load time
// and evaluated on a blackboard.
//
// Grammar (BT.CPP v4, same precedence, lowest first):
//   script     := statement (';'* statement)* ';'*
//   statement  := expr
//   expr       := NAME (':=' | '=' | '+=' | '-=' | '*=' | '/=') expr      assignment
//               | expr '?' expr ':' expr                                  ternary
//               | expr '||' expr | expr '&&' expr
//               | expr (('==' | '!=' | '<' | '>' | '<=' | '>=') expr)+    chained comparison
//               | expr ('|' | '^') expr | expr '&' expr
//               | expr ('+' | '-' | '..') expr | expr ('*' | '/') expr
//               | ('-' | '!' | '~') expr | '(' expr ')' | literal | NAME
//   literal    := integer (12, 0x1F) | real (1.5, 2e3) | 'string' | true | false
//   NAME       := [A-Za-z_@][A-Za-z0-9_]*   a blackboard entry ("@x": root blackboard) or an enum
//
// Values (as in BT.CPP): numbers are doubles (integer literals and integer entries keep an
// "integral" flag, needed by the bit operators and by integer-to-bool conversion), strings, or
// empty (an entry that exists without a value). Semantics, faithful to BT.CPP v4:
//   - `+ - * /` on numbers (no integer division: 7/2 = 3.5); `+` on two strings concatenates;
//     `..` concatenates strings and numbers (an integral number prints as "3", a real one with
//     std::to_string: "3.500000"); true/false are the numbers 1 and 0.
//   - `&&`, `||` evaluate both operands (no short-circuit) and give 1 or 0; `!` gives 1 or 0.
//   - `==` on numbers tolerates float epsilon (1.19e-7); strings compare lexicographically; a
//     string compared with a number is read as a number ("true", "false", enum names, decimal
//     text). Comparisons chain: `a < b < c` is `a < b && b < c`.
//   - `:=` creates the entry if missing; `=` requires it to exist. A new entry takes the value's
//     type (integral number -> long, real -> double, string -> std::string). Writing a number into
//     a typed entry converts to the entry's type (int, long, unsigned, double, float, bool, ...),
//     refusing a lossy conversion; a string is converted with the entry's convertFromString (or
//     an enum name into a number). `+= -= *= /=` need an initialized numeric entry (`+=` also
//     appends a string to a string entry).
//   - Every error at run time (unknown entry, "Operation not permitted", type clash) is a
//     RuntimeError naming the script; the tick that ran it fails with it.
// Bounds: a script is at most kMaxScriptChars characters and kMaxScriptDepth nested operators
// (parse errors beyond), so parsing and evaluation need bounded stack.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "bt/blackboard.h"
#include "bt/expected.h"

namespace sp::bt {

/// Names usable in scripts as numbers (BT.CPP's registerScriptingEnum).
using ScriptingEnums = std::map<std::string, int, std::less<>>;

inline constexpr std::size_t kMaxScriptChars = 8192;
inline constexpr int kMaxScriptDepth = 64;

struct ScriptValue {
  enum class Kind { Empty, Number, String };
  Kind kind = Kind::Empty;
  double number = 0.0;
  bool integral = false;  ///< an integer literal or an integer-typed entry
  std::string text;

  static ScriptValue makeNumber(double value, bool is_integral = false) {
    ScriptValue v;
    v.kind = Kind::Number;
    v.number = value;
    v.integral = is_integral;
    return v;
  }
  static ScriptValue makeString(std::string value) {
    ScriptValue v;
    v.kind = Kind::String;
    v.text = std::move(value);
    return v;
  }
  [[nodiscard]] bool isNumber() const { return kind == Kind::Number; }
  [[nodiscard]] bool isString() const { return kind == Kind::String; }
  [[nodiscard]] bool empty() const { return kind == Kind::Empty; }
  /// BT.CPP's cast<bool>(): a real is true when non-zero, an integer must be 0 or 1, a string
  /// must read as a bool ("true", "false", "1", "0"). Throws RuntimeError otherwise.
  [[nodiscard]] bool toBool() const;
  /// Printable form ("3", "3.500000", the string itself).
  [[nodiscard]] std::string toText() const;
};

class Script {
 public:
  /// Parses `source`; the error reads "position N: reason" (0-based character offset).
  static Expected<Script> parse(std::string_view source);

  /// Runs every statement on `blackboard`; returns the value of the last one.
  /// Throws RuntimeError ("script 'SOURCE': reason") on an evaluation error.
  ScriptValue evaluate(Blackboard& blackboard, const ScriptingEnums* enums) const;

  [[nodiscard]] const std::string& source() const;

  struct Program;

 private:
  explicit Script(std::shared_ptr<const Program> program) : program_(std::move(program)) {}
  std::shared_ptr<const Program> program_;
};

}  // namespace sp::bt
