// The JSON value used for --json output, sidecars and checkpoint headers.
#include "engine/core/json.h"

#include <gtest/gtest.h>

#include <cmath>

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
  for (const char* bad : {"{", "[1,]", "{\"a\" 1}", "tru", "[1] x", "\"open"}) {
    try {
      Json::Parse(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput) << bad;
    }
  }
}

}  // namespace
}  // namespace semdp
