#include "vehicle_io/can/dbc_parser.h"

#include <charconv>
#include <set>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_lexer.h"
#include "vehicle_io/can/dbc_token_cursor.h"

namespace sp::can {
namespace {

const std::set<std::string, std::less<>>& keywords() {
  static const std::set<std::string, std::less<>> k = {"VERSION",
                                                       "NS_",
                                                       "BS_",
                                                       "BU_",
                                                       "BO_",
                                                       "SG_",
                                                       "CM_",
                                                       "BA_DEF_",
                                                       "BA_",
                                                       "BA_DEF_DEF_",
                                                       "VAL_",
                                                       "VAL_TABLE_",
                                                       "SIG_VALTYPE_",
                                                       "BO_TX_BU_",
                                                       "EV_",
                                                       "ENVVAR_DATA_",
                                                       "SGTYPE_",
                                                       "SGTYPE_VAL_",
                                                       "SIG_GROUP_",
                                                       "SIG_TYPE_REF_",
                                                       "BA_DEF_SGTYPE_",
                                                       "BA_SGTYPE_",
                                                       "BA_DEF_REL_",
                                                       "BA_REL_",
                                                       "BA_DEF_DEF_REL_",
                                                       "BU_SG_REL_",
                                                       "BU_EV_REL_",
                                                       "BU_BO_REL_",
                                                       "SG_MUL_VAL_",
                                                       "CAT_DEF_",
                                                       "CAT_",
                                                       "FILTER",
                                                       "SIGTYPE_VALTYPE_",
                                                       "NS_DESC_",
                                                       "EV_DATA_"};
  return k;
}

class Parser : private TokenCursor {
 public:
  Parser(std::vector<Token> tokens, std::string source)
      : TokenCursor(std::move(tokens), std::move(source)) {}

  DbcDocument run() {
    doc_.source = source();
    while (peek().kind != TokenKind::kEnd) statement();
    return std::move(doc_);
  }

 private:
  // ---- statements ------------------------------------------------------------------------
  void statement() {
    const Token& kw = take();
    if (kw.kind != TokenKind::kIdent) fail(kw, "expected a DBC keyword, got " + describe(kw));
    const std::string& k = kw.text;
    if (k == "VERSION")
      doc_.version = expect_string("version");
    else if (k == "NS_")
      new_symbols();
    else if (k == "BS_")
      bit_timing();
    else if (k == "BU_")
      node_list();
    else if (k == "BO_")
      message(kw);
    else if (k == "SG_")
      fail(kw, "SG_ outside a BO_ message");
    else if (k == "CM_")
      comment(kw);
    else if (k == "VAL_")
      choices(kw);
    else if (k == "VAL_TABLE_")
      value_table(kw);
    else if (k == "BA_DEF_")
      attribute_definition(kw);
    else if (k == "BA_DEF_DEF_")
      attribute_default(kw);
    else if (k == "BA_")
      attribute_value(kw);
    else if (k == "SIG_VALTYPE_")
      value_type(kw);
    else if (keywords().contains(k))
      skip_statement(kw);
    else
      fail(kw, "unknown keyword '" + k + "'");
  }

  void new_symbols() {
    expect_punct(':', "after NS_");
    while (peek().kind == TokenKind::kIdent && !peek(1).is_punct(':') && peek().text != "BS_" &&
           peek().text != "BU_" && peek().text != "BO_" && peek().text != "VERSION") {
      take();
    }
  }

  void bit_timing() {
    expect_punct(':', "after BS_");
    if (peek().kind == TokenKind::kNumber) {  // BS_: baudrate : BTR1 , BTR2
      expect_uint("baudrate");
      if (accept_punct(':')) {
        expect_uint("BTR1");
        expect_punct(',', "between BTR1 and BTR2");
        expect_uint("BTR2");
      }
    }
  }

  void node_list() {
    expect_punct(':', "after BU_");
    while (peek().kind == TokenKind::kIdent && !keywords().contains(peek().text))
      doc_.nodes.push_back(take().text);
  }

  void message(const Token& kw) {
    Message m;
    m.line = kw.line;
    std::tie(m.id, m.extended) = expect_message_id();
    m.name = expect_ident("message name");
    expect_punct(':', "after message name");
    const Token& dlc_tok = peek();
    const std::uint64_t dlc = expect_uint("dlc");
    if (dlc > 64) fail(dlc_tok, "dlc " + dlc_tok.text + " exceeds 64");
    m.dlc = static_cast<int>(dlc);
    m.sender = expect_ident("sender node");
    while (peek().is(TokenKind::kIdent, "SG_")) {
      m.signals.push_back(signal(take()));
    }
    doc_.messages.push_back(std::move(m));
  }

  Signal signal(const Token& kw) {
    Signal s;
    s.line = kw.line;
    s.name = expect_ident("signal name");
    if (peek().kind == TokenKind::kIdent) mux_indicator(s, take());
    expect_punct(':', "after signal name");
    const Token& start_tok = peek();
    const std::uint64_t start = expect_uint("start bit");
    expect_punct('|', "between start bit and length");
    const Token& len_tok = peek();
    const std::uint64_t length = expect_uint("signal length");
    if (start > 511) fail(start_tok, "start bit " + start_tok.text + " out of range");
    if (length < 1 || length > 64) fail(len_tok, "signal length " + len_tok.text + " not in 1..64");
    s.start_bit = static_cast<int>(start);
    s.length = static_cast<int>(length);
    expect_punct('@', "before byte order");
    const Token& order = take();
    if (order.is(TokenKind::kNumber, "1"))
      s.byte_order = ByteOrder::kIntel;
    else if (order.is(TokenKind::kNumber, "0"))
      s.byte_order = ByteOrder::kMotorola;
    else
      fail(order, "byte order must be 0 (Motorola) or 1 (Intel), got " + describe(order));
    const Token& sign = take();
    if (sign.is_punct('+'))
      s.is_signed = false;
    else if (sign.is_punct('-'))
      s.is_signed = true;
    else
      fail(sign, "value type must be '+' (unsigned) or '-' (signed), got " + describe(sign));
    expect_punct('(', "before factor");
    s.factor = expect_double("factor");
    expect_punct(',', "between factor and offset");
    s.offset = expect_double("offset");
    expect_punct(')', "after offset");
    expect_punct('[', "before minimum");
    s.minimum = expect_double("minimum");
    expect_punct('|', "between minimum and maximum");
    s.maximum = expect_double("maximum");
    expect_punct(']', "after maximum");
    s.unit = expect_string("unit");
    if (peek().kind == TokenKind::kIdent && peek().text != "SG_" &&
        !keywords().contains(peek().text)) {
      s.receivers.push_back(take().text);
      while (accept_punct(',')) s.receivers.push_back(expect_ident("receiver node"));
    }
    return s;
  }

  void mux_indicator(Signal& s, const Token& tok) {
    const std::string& t = tok.text;
    if (t == "M") {
      s.mux = MuxRole::kMultiplexer;
      return;
    }
    std::string_view digits(t);
    if (digits.size() >= 2 && digits.front() == 'm') {
      digits.remove_prefix(1);
      if (digits.back() == 'M') {  // extended multiplexing: multiplexed and a multiplexer
        digits.remove_suffix(1);
        doc_.multiplexer_extended_lines.push_back(tok.line);
      }
      std::uint64_t v = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
      if (!digits.empty() && r.ec == std::errc() && r.ptr == digits.data() + digits.size()) {
        s.mux = MuxRole::kMultiplexed;
        s.mux_value = v;
        return;
      }
    }
    fail(tok, "bad multiplexer indicator '" + t + "' (expected M or mN)");
  }

  DbcObjectRef object_ref() {
    DbcObjectRef ref;
    if (peek().kind != TokenKind::kIdent) return ref;
    const std::string k = peek().text;
    if (k == "BU_" || k == "EV_") {
      take();
      ref.object = k;
      ref.name = expect_ident(k == "BU_" ? "node name" : "environment variable name");
    } else if (k == "BO_") {
      take();
      ref.object = k;
      std::tie(ref.id, ref.extended) = expect_message_id();
    } else if (k == "SG_") {
      take();
      ref.object = k;
      std::tie(ref.id, ref.extended) = expect_message_id();
      ref.name = expect_ident("signal name");
    }
    return ref;
  }

  void comment(const Token& kw) {
    DbcComment c;
    c.line = kw.line;
    c.target = object_ref();
    c.text = expect_string("comment text");
    expect_semicolon(kw);
    doc_.comments.push_back(std::move(c));
  }

  std::map<std::int64_t, std::string> labels(const Token& kw) {
    std::map<std::int64_t, std::string> out;
    while (!accept_punct(';')) {
      if (peek().kind == TokenKind::kEnd) fail(kw, "missing ';' for " + kw.text + " statement");
      const std::int64_t v = expect_int("value");
      out[v] = expect_string("value label");
    }
    return out;
  }

  void choices(const Token& kw) {
    if (peek().kind == TokenKind::kIdent) {  // VAL_ on an environment variable
      skip_statement(kw);
      return;
    }
    DbcChoices c;
    c.line = kw.line;
    std::tie(c.id, c.extended) = expect_message_id();
    c.signal = expect_ident("signal name");
    c.labels = labels(kw);
    doc_.choices.push_back(std::move(c));
  }

  void value_table(const Token& kw) {
    const std::string name = expect_ident("value table name");
    std::string text;
    for (const auto& [v, label] : labels(kw)) text += std::to_string(v) + " \"" + label + "\" ";
    doc_.value_tables[name] = text;
  }

  void attribute_definition(const Token& kw) {
    AttributeDefinition d;
    if (peek().kind == TokenKind::kIdent) d.object = take().text;
    d.name = expect_string("attribute name");
    d.type = expect_ident("attribute type");
    skip_statement(kw);  // ranges and enum labels are not needed by any consumer
    doc_.attribute_definitions.push_back(std::move(d));
  }

  std::string attribute_literal(const char* what) {
    if (peek().kind == TokenKind::kString) return take().text;
    const bool neg = accept_punct('-');
    const Token& tok = take();
    if (tok.kind != TokenKind::kNumber)
      fail(tok, std::string("expected ") + what + ", got " + describe(tok));
    return (neg ? "-" : "") + tok.text;
  }

  void attribute_default(const Token& kw) {
    const std::string name = expect_string("attribute name");
    const std::string value = attribute_literal("attribute default");
    expect_semicolon(kw);
    for (auto& d : doc_.attribute_definitions) {
      if (d.name == name) d.default_value = value;
    }
  }

  void attribute_value(const Token& kw) {
    DbcAttributeValue a;
    a.line = kw.line;
    a.name = expect_string("attribute name");
    a.target = object_ref();
    a.value = attribute_literal("attribute value");
    expect_semicolon(kw);
    doc_.attribute_values.push_back(std::move(a));
  }

  void value_type(const Token& kw) {
    DbcValueType v;
    v.line = kw.line;
    std::tie(v.id, v.extended) = expect_message_id();
    v.signal = expect_ident("signal name");
    accept_punct(':');
    const Token& at = peek();
    const std::uint64_t type = expect_uint("signal value type");
    if (type > 2) fail(at, "signal value type must be 0, 1 or 2");
    v.type = static_cast<int>(type);
    expect_semicolon(kw);
    doc_.value_types.push_back(v);
  }

  DbcDocument doc_;
};

}  // namespace

DbcDocument parse_dbc(std::string_view text, const std::string& source) {
  return Parser(tokenize_dbc(text, source), source).run();
}

}  // namespace sp::can
