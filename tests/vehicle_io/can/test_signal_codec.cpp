// Raw bit placement (Intel / Motorola sawtooth), sign extension, scaling, clamping, float
// signals and multiplexing, plus a property: encode then decode returns the value to within
// half a factor step for any in-range value and any layout.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {
namespace {

Signal make(int start, int length, ByteOrder order, bool is_signed, double factor = 1.0,
            double offset = 0.0) {
  Signal s;
  s.name = "S";
  s.start_bit = start;
  s.length = length;
  s.byte_order = order;
  s.is_signed = is_signed;
  s.factor = factor;
  s.offset = offset;
  return s;
}

CanFrame full_frame() {
  CanFrame f;
  f.dlc = 8;
  return f;
}

TEST(CanSignalCodec, IntelPlacesLsbAtStartBit) {
  CanFrame f = full_frame();
  insert_raw(make(4, 12, ByteOrder::kIntel, false), 0xABC, f);
  EXPECT_EQ(f.data[0], 0xC0);
  EXPECT_EQ(f.data[1], 0xAB);
  EXPECT_EQ(extract_raw(make(4, 12, ByteOrder::kIntel, false), f), 0xABCu);
}

TEST(CanSignalCodec, MotorolaFollowsTheDbcSawtooth) {
  // 7|16@0: byte 0 is the high byte. 3|12@0: bits 3..0 of byte 0, then byte 1.
  CanFrame f = full_frame();
  insert_raw(make(7, 16, ByteOrder::kMotorola, false), 0x1234, f);
  EXPECT_EQ(f.data[0], 0x12);
  EXPECT_EQ(f.data[1], 0x34);
  CanFrame g = full_frame();
  insert_raw(make(3, 12, ByteOrder::kMotorola, false), 0xABC, g);
  EXPECT_EQ(g.data[0], 0x0A);
  EXPECT_EQ(g.data[1], 0xBC);
  // A signal starting mid-byte: 12|6@0 covers byte 1 bits 4..0 and byte 2 bit 7.
  CanFrame h = full_frame();
  insert_raw(make(12, 6, ByteOrder::kMotorola, false), 0x3F, h);
  EXPECT_EQ(h.data[1], 0x1F);
  EXPECT_EQ(h.data[2], 0x80);
  EXPECT_EQ(extract_raw(make(12, 6, ByteOrder::kMotorola, false), h), 0x3Fu);
}

TEST(CanSignalCodec, SignedScaledRoundTrip) {
  Signal s = make(0, 16, ByteOrder::kIntel, true, 0.01, -5.0);
  bool clamped = true;
  const std::uint64_t raw = physical_to_raw(s, -12.34, clamped);
  EXPECT_FALSE(clamped);
  EXPECT_EQ(raw_as_integer(s, raw), -734);  // (-12.34 + 5) / 0.01
  EXPECT_NEAR(raw_to_physical(s, raw), -12.34, 1e-9);
}

TEST(CanSignalCodec, EncodeClampsToRangeAndToTheRawField) {
  Signal s = make(0, 8, ByteOrder::kIntel, false, 1.0, 0.0);
  s.minimum = 0;
  s.maximum = 100;
  bool clamped = false;
  EXPECT_EQ(physical_to_raw(s, 150.0, clamped), 100u);
  EXPECT_TRUE(clamped);
  Signal no_range = make(0, 8, ByteOrder::kIntel, true);
  EXPECT_EQ(raw_as_integer(no_range, physical_to_raw(no_range, -1000.0, clamped)), -128);
  EXPECT_TRUE(clamped);
  EXPECT_EQ(physical_to_raw(no_range, 1000.0, clamped), 127u);
}

TEST(CanSignalCodec, FloatSignalsAreBitCast) {
  Signal s = make(0, 32, ByteOrder::kIntel, false);
  s.value_type = ValueType::kFloat32;
  CanFrame f = full_frame();
  bool clamped = false;
  insert_raw(s, physical_to_raw(s, 3.25, clamped), f);
  EXPECT_DOUBLE_EQ(raw_to_physical(s, *extract_raw(s, f)), 3.25);
}

constexpr const char* kMux = R"(BU_: A
BO_ 100 MUXED: 3 A
 SG_ SEL M : 0|4@1+ (1,0) [0|15] "" A
 SG_ ALWAYS : 4|4@1+ (1,0) [0|15] "" A
 SG_ X m0 : 8|16@1- (0.5,0) [-100|100] "m" A
 SG_ Y m1 : 8|8@1+ (1,0) [0|255] "" A
)";

TEST(CanSignalCodec, MultiplexedMessagesEncodeAndDecodeOnlyTheSelectedSignals) {
  const Database db = parse_dbc_string(kMux, "mux.dbc", {.strict = true});
  const Message& m = *db.find("MUXED");
  const EncodeResult e0 = encode_message(m, {{"SEL", 0}, {"ALWAYS", 9}, {"X", -42.5}});
  ASSERT_TRUE(e0.ok()) << e0.error;
  const DecodeResult d0 = decode_message(m, e0.frame);
  EXPECT_DOUBLE_EQ(d0.find("X")->value, -42.5);
  EXPECT_DOUBLE_EQ(d0.find("ALWAYS")->value, 9);
  EXPECT_EQ(d0.find("Y"), nullptr);

  const EncodeResult e1 = encode_message(m, {{"SEL", 1}, {"Y", 200}});
  ASSERT_TRUE(e1.ok());
  const DecodeResult d1 = decode_message(m, e1.frame);
  EXPECT_DOUBLE_EQ(d1.find("Y")->value, 200);
  EXPECT_EQ(d1.find("X"), nullptr);

  EXPECT_NE(encode_message(m, {{"SEL", 1}, {"X", 1}}).error.find("belongs to multiplexer value 0"),
            std::string::npos);
  EXPECT_NE(encode_message(m, {{"X", 1}}).error.find("give its multiplexer SEL"),
            std::string::npos);
  EXPECT_NE(encode_message(m, {{"SEL", 0}, {"NOPE", 1}}).error.find("no signal NOPE"),
            std::string::npos);
  EXPECT_NE(encode_message(m, {{"SEL", 0}, {"X", std::nan("")}}).error.find("not finite"),
            std::string::npos);
}

TEST(CanSignalCodec, ShortFrameDecodesOnlyWhatFitsAndSaysSo) {
  const Database db = parse_dbc_string(kMux, "mux.dbc");
  const Message& m = *db.find("MUXED");
  CanFrame f;
  f.id = 100;
  f.dlc = 1;
  f.data[0] = 0x50;
  const DecodeResult d = decode_message(m, f);
  EXPECT_TRUE(d.dlc_mismatch);
  EXPECT_DOUBLE_EQ(d.find("ALWAYS")->value, 5);
  EXPECT_EQ(d.find("X"), nullptr);
}

RC_GTEST_PROP(CanSignalCodec, EncodeDecodeRoundTripsAnyLayout, ()) {
  const bool motorola = *rc::gen::arbitrary<bool>();
  const bool is_signed = *rc::gen::arbitrary<bool>();
  const int length = *rc::gen::inRange(2, 33);
  const int lsb_pos = *rc::gen::inRange(0, 64 - length + 1);  // Intel: LSB position
  // Motorola: any MSB position; layouts that run past byte 7 are discarded below.
  const int start = motorola ? *rc::gen::inRange(0, 64) : lsb_pos;
  const double factor = *rc::gen::element(0.001, 0.01, 0.5, 1.0, 2.5);
  const double offset = *rc::gen::element(0.0, -40.0, 12.5);
  Signal s = make(start, length, motorola ? ByteOrder::kMotorola : ByteOrder::kIntel, is_signed,
                  factor, offset);
  RC_PRE(!motorola || extract_raw(s, full_frame()).has_value());
  const double lo = is_signed ? -std::ldexp(1.0, length - 1) : 0.0;
  const double hi = is_signed ? std::ldexp(1.0, length - 1) - 1 : std::ldexp(1.0, length) - 1;
  const auto raw_int = static_cast<double>(*rc::gen::inRange<std::int64_t>(
      static_cast<std::int64_t>(lo), static_cast<std::int64_t>(hi) + 1));
  const double physical = raw_int * factor + offset;
  CanFrame f = full_frame();
  f.data.fill(0xA5);  // surrounding bits must survive
  const CanFrame before = f;
  bool clamped = false;
  insert_raw(s, physical_to_raw(s, physical, clamped), f);
  RC_ASSERT(!clamped);
  RC_ASSERT(std::fabs(raw_to_physical(s, *extract_raw(s, f)) - physical) <= factor * 0.5);
  // Bits outside the field are untouched.
  Signal all = make(0, 64, ByteOrder::kIntel, false);
  const std::uint64_t changed = *extract_raw(all, f) ^ *extract_raw(all, before);
  CanFrame ones = full_frame();
  insert_raw(s, ~0ull, ones);
  const std::uint64_t field = *extract_raw(all, ones);
  RC_ASSERT((changed & ~field) == 0u);
}

}  // namespace
}  // namespace sp::can
