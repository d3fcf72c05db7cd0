#include "vehicle_io/can/dbc_parser.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>

#include "vehicle_io/can/can_frame.h"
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
  Parser(std::vector<Token> tokens, std::string source, std::vector<DbcIssue> lex_errors)
      : TokenCursor(std::move(tokens), std::move(source)) {
    doc_.errors = std::move(lex_errors);
  }

  DbcDocument run() {
    doc_.source = source();
    while (peek().kind != TokenKind::kEnd && doc_.errors.size() < kMaxDbcErrors) {
      const std::size_t start = pos();
      try {
        statement();
      } catch (const DbcError& e) {
        record(e);
        resync(start, /*stop_at_signal=*/false);
      }
    }
    if (doc_.errors.size() >= kMaxDbcErrors) {
      doc_.errors.resize(kMaxDbcErrors);
      doc_.errors.push_back({doc_.errors.back().line, "too many errors; stopped reading here"});
    }
    return std::move(doc_);
  }

 private:
  void record(const DbcError& e) { doc_.errors.push_back({e.line(), e.reason()}); }

  static bool is_keyword(const Token& t) {
    return t.kind == TokenKind::kIdent && keywords().contains(t.text);
  }

  // After an error: go on at the failing token if it starts a line with a keyword (a missing
  // ';' before the next statement), else at the next line-leading keyword. SG_ lines are
  // skipped too unless `stop_at_signal` (inside a message, a bad signal loses only itself).
  void resync(std::size_t start, bool stop_at_signal) {
    std::size_t p = std::max(fail_pos(), start);
    seek(p);
    auto stops = [&](const Token& t) {
      if (t.kind == TokenKind::kEnd) return true;
      if (!t.line_start || !is_keyword(t)) return false;
      return stop_at_signal || t.text != "SG_";
    };
    if (p > start && stops(peek())) return;
    take();
    while (!stops(peek())) take();
  }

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
    else if (k == "SG_MUL_VAL_")
      mux_values(kw);
    else if (keywords().contains(k))
      skip_to_semicolon(kw);
    else
      fail(kw, "unknown keyword " + describe(kw));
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
    while (is_name(peek()) && !is_keyword(peek())) doc_.nodes.push_back(take().text);
  }

  void message(const Token& kw) {
    Message m;
    m.line = kw.line;
    const Token& id_tok = peek();
    std::tie(m.id, m.extended) = expect_message_id();
    std::uint64_t raw_id = 0;
    std::from_chars(id_tok.text.data(), id_tok.text.data() + id_tok.text.size(), raw_id);
    const bool flagged = (raw_id & 0x80000000ull) != 0;
    m.name = expect_name("message name");
    expect_punct(':', "after message name");
    const Token& dlc_tok = peek();
    const std::uint64_t dlc = expect_uint("dlc");
    if (dlc > 64) fail(dlc_tok, "dlc " + describe(dlc_tok) + " exceeds 64 bytes (CAN FD's maximum)");
    m.dlc = static_cast<int>(dlc);
    m.sender = expect_name("sender node");
    while (peek().is(TokenKind::kIdent, "SG_")) {
      const std::size_t start = pos();
      try {
        m.signals.push_back(signal(take()));
      } catch (const DbcError& e) {
        record(e);
        resync(start, /*stop_at_signal=*/true);
        if (doc_.errors.size() >= kMaxDbcErrors) break;
      }
    }
    if (m.name == "VECTOR__INDEPENDENT_SIG_MSG") {  // CANdb++'s holder of unplaced signals
      doc_.skipped_ids.push_back(dbc_id_key(m.id, m.extended));
      return;
    }
    if (!flagged && m.id > kStandardIdMask && m.id <= kExtendedIdMask) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%X", static_cast<unsigned>(m.id));
      doc_.warnings.push_back({m.line, "message " + m.name + ": id " + hex +
                                           " has more than 11 bits but not the extended flag "
                                           "(bit 31): read as a 29-bit extended id"});
    }
    doc_.messages.push_back(std::move(m));
  }

  Signal signal(const Token& kw) {
    Signal s;
    s.line = kw.line;
    s.name = expect_name("signal name");
    if (peek().kind == TokenKind::kIdent) mux_indicator(s, take());
    expect_punct(':', "after signal name");
    const Token& start_tok = peek();
    const std::uint64_t start = expect_uint("start bit");
    expect_punct('|', "between start bit and length");
    const Token& len_tok = peek();
    const std::uint64_t length = expect_uint("signal length");
    if (start > 511) fail(start_tok, "start bit " + describe(start_tok) + " out of range 0..511");
    if (length < 1 || length > 64)
      fail(len_tok, "signal length " + describe(len_tok) + " not in 1..64");
    s.start_bit = static_cast<int>(start);
    s.length = static_cast<int>(length);
    expect_punct('@', "before byte order");
    const Token& order = take();
    if (order.is(TokenKind::kNumber, "1"))
      s.byte_order = ByteOrder::kIntel;
    else if (order.is(TokenKind::kNumber, "0"))
      s.byte_order = ByteOrder::kMotorola;
    else if (order.is(TokenKind::kNumber, "1-") || order.is(TokenKind::kNumber, "0-"))
      fail(order, "byte order and sign must be separate tokens, got " + describe(order));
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
    if (is_name(peek()) && !is_keyword(peek()) && !peek().line_start) {
      s.receivers.push_back(take().text);
      while (accept_punct(',')) s.receivers.push_back(expect_name("receiver node"));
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
        s.mux_switch_too = true;
      }
      std::uint64_t v = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
      if (!digits.empty() && r.ec == std::errc() && r.ptr == digits.data() + digits.size()) {
        s.mux = MuxRole::kMultiplexed;
        s.mux_value = v;
        return;
      }
    }
    fail(tok, "bad multiplexer indicator " + describe(tok) + " (expected M, mN or mNM)");
  }

  DbcObjectRef object_ref() {
    DbcObjectRef ref;
    if (peek().kind != TokenKind::kIdent) return ref;
    const std::string k = peek().text;
    if (k == "BU_" || k == "EV_") {
      take();
      ref.object = k;
      ref.name = expect_name(k == "BU_" ? "node name" : "environment variable name");
    } else if (k == "BO_") {
      take();
      ref.object = k;
      std::tie(ref.id, ref.extended) = expect_message_id();
    } else if (k == "SG_") {
      take();
      ref.object = k;
      std::tie(ref.id, ref.extended) = expect_message_id();
      ref.name = expect_name("signal name");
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
      if (peek().line_start && is_keyword(peek()))
        fail(peek(), kw.line,
             "missing ';' at the end of this " + kw.text + " statement (line " +
                 std::to_string(peek().line) + " starts a " + peek().text + ")");
      const std::int64_t v = expect_int("value");
      out[v] = expect_string("value label");
    }
    return out;
  }

  /// Skips to and including the ';' that ends the statement begun at `kw`; a keyword that
  /// starts a line before it means the ';' is missing.
  void skip_to_semicolon(const Token& kw) {
    while (!peek().is_punct(';')) {
      if (peek().kind == TokenKind::kEnd) fail(kw, "missing ';' for " + kw.text + " statement");
      if (peek().line_start && is_keyword(peek()))
        fail(peek(), kw.line,
             "missing ';' at the end of this " + kw.text + " statement (line " +
                 std::to_string(peek().line) + " starts a " + peek().text + ")");
      take();
    }
    take();
  }

  static bool all_digits(const std::string& t) {
    return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  }

  void choices(const Token& kw) {
    if (peek().kind == TokenKind::kIdent ||
        (is_name(peek()) && !all_digits(peek().text))) {  // VAL_ on an environment variable
      skip_to_semicolon(kw);
      return;
    }
    DbcChoices c;
    c.line = kw.line;
    std::tie(c.id, c.extended) = expect_message_id();
    c.signal = expect_name("signal name");
    c.labels = labels(kw);
    doc_.choices.push_back(std::move(c));
  }

  void value_table(const Token& kw) {
    const std::string name = expect_name("value table name");
    std::string text;
    for (const auto& [v, label] : labels(kw)) text += std::to_string(v) + " \"" + label + "\" ";
    doc_.value_tables[name] = text;
  }

  void attribute_definition(const Token& kw) {
    AttributeDefinition d;
    if (peek().kind == TokenKind::kIdent) d.object = take().text;
    d.name = expect_string("attribute name");
    d.type = expect_name("attribute type");
    if (d.type == "ENUM") {
      while (peek().kind == TokenKind::kString) {
        if (d.enum_labels.size() >= 4096) fail(peek(), "more than 4096 ENUM labels");
        d.enum_labels.push_back(take().text);
        if (!accept_punct(',')) break;
      }
      expect_semicolon(kw);
    } else {
      skip_to_semicolon(kw);  // INT/HEX/FLOAT ranges are not needed by any consumer
    }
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
    v.signal = expect_name("signal name");
    accept_punct(':');
    const Token& at = peek();
    const std::uint64_t type = expect_uint("signal value type");
    if (type > 2) fail(at, "signal value type must be 0, 1 or 2");
    v.type = static_cast<int>(type);
    expect_semicolon(kw);
    doc_.value_types.push_back(v);
  }

  // SG_MUL_VAL_ id signal switch lo-hi[, lo-hi]... ;
  void mux_values(const Token& kw) {
    DbcMuxValues v;
    v.line = kw.line;
    std::tie(v.id, v.extended) = expect_message_id();
    v.signal = expect_name("signal name");
    v.switch_name = expect_name("multiplexer switch name");
    do {
      const Token& lo_tok = peek();
      const std::uint64_t lo = expect_uint("range start");
      expect_punct('-', "between range start and end");
      const std::uint64_t hi = expect_uint("range end");
      if (hi < lo) fail(lo_tok, "range " + std::to_string(lo) + "-" + std::to_string(hi) +
                                    " ends before it starts");
      if (v.ranges.size() >= 4096) fail(lo_tok, "more than 4096 ranges");
      v.ranges.emplace_back(lo, hi);
    } while (accept_punct(','));
    expect_semicolon(kw);
    doc_.mux_values.push_back(std::move(v));
  }

  DbcDocument doc_;
};

}  // namespace

DbcDocument parse_dbc(std::string_view text, const std::string& source) {
  std::vector<DbcIssue> lex_errors;
  std::vector<Token> tokens = tokenize_dbc(text, source, &lex_errors);
  return Parser(std::move(tokens), source, std::move(lex_errors)).run();
}

}  // namespace sp::can
