// The JSON value used for --json output, sidecars and checkpoint headers.
#include "engine/core/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/error.h"

namespace semdp {
namespace {

TEST(Json, RoundTripsNestedValues) {
  Json j = Json::Object();
  j.Set("name", "a \"quoted\"\nline").Set("n", 0.1).Set("flag", true).Set("none", nullptr);
  j.Set("list", Json(std::vector<double>{1, 2.5, -3e-7}));
  const Json back = Json::Parse(j.Dump());
  EXPECT_EQ(back.Get("name").AsString(), "a \"quoted\"\nline");
  EXPECT_EQ(back.Get("n").AsNumber(), 0.1);
  EXPECT_TRUE(back.Get("flag").AsBool());
  EXPECT_TRUE(back.Get("none").is_null());
  EXPECT_EQ(back.Get("list")[2].AsNumber(), -3e-7);
  EXPECT_EQ(Json::Parse(j.Dump(2)).Dump(), j.Dump());
}

TEST(Json, NonFiniteNumbersBecomeNull) {
  EXPECT_EQ(Json(std::vector<double>{NAN, INFINITY, 1}).Dump(), "[null,null,1]");
}

TEST(Json, MalformedTextIsABadInputError) {
  // Strict JSON only: no NaN or infinities, hex, plus signs, leading zeros, overflowing
  // numbers, bad escapes or lone surrogates.
  for (const char* bad :
       {"{", "[1,]", "{\"a\" 1}", "tru", "[1] x", "\"open", "nan", "[inf]", "-Infinity", "0x1A",
        "+1", "01", "1e999", "[-1e999]", "\"\\uZZZZ\"", "\"\\ud800\"", "\"\\x41\""}) {
    try {
      Json::Parse(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << bad;
    }
  }
}

// Deep nesting stops at the limit with a one-line error instead of exhausting the stack.
TEST(Json, NestingDeeperThanTheLimitIsRefused) {
  const auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  EXPECT_NO_THROW(Json::Parse(nested(Json::kMaxDepth)));
  for (int depth : {Json::kMaxDepth + 1, 100000}) {
    try {
      Json::Parse(nested(depth));
      ADD_FAILURE() << depth;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_NE(std::string(e.what()).find("nested more than 64"), std::string::npos) << e.what();
    }
  }
}

// Escapes decode to UTF-8, surrogate pairs included; integers beyond 2^53 stay exact.
TEST(Json, EscapesAndLargeIntegersAreExact) {
  const Json s = Json::Parse(R"(["\u00e9", "\ud83d\ude00", "\u0041\n"])");
  EXPECT_EQ(s[0].AsString(), "\xc3\xa9");
  EXPECT_EQ(s[1].AsString(), "\xf0\x9f\x98\x80");
  EXPECT_EQ(s[2].AsString(), "A\n");
  const Json n = Json::Parse(R"({"seed": 9007199254740993, "big": 18446744073709551615,
                                 "neg": -9223372036854775808, "half": 2.5})");
  EXPECT_EQ(n.Get("seed").AsUint64(), 9007199254740993ULL);
  EXPECT_EQ(n.Get("big").AsUint64(), 18446744073709551615ULL);
  EXPECT_EQ(n.Get("neg").AsInt64(), std::numeric_limits<long long>::min());
  EXPECT_THROW(n.Get("half").AsInt64(), Error);
  EXPECT_THROW(n.Get("neg").AsUint64(), Error);
  EXPECT_THROW(n.Get("big").AsInt64(), Error);
  // Written back exactly.
  EXPECT_EQ(Json(9007199254740993ULL).Dump(), "9007199254740993");
  EXPECT_EQ(Json::Parse(n.Dump()).Get("seed").AsUint64(), 9007199254740993ULL);
}

}  // namespace
}  // namespace semdp
