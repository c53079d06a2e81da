// cli/json.h: the one JSON writer of every --json output.
#include "cli/json.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ruleta::cli {
namespace {

TEST(JsonObject, MembersInOrderWithRoundTripNumbers) {
  JsonObject inner;
  inner.add("a", 1).add("b", std::nan(""));
  JsonObject j;
  j.add("x", 0.1)
      .add("n", std::uint64_t{18446744073709551615u})
      .add("ok", true)
      .add("s", "q\"\\\n")
      .add("v", std::vector<double>{1.0, INFINITY})
      .add("m", std::vector<std::vector<double>>{{0.5}, {}})
      .add("o", inner)
      .add("list", std::vector<JsonObject>{inner, JsonObject{}});
  EXPECT_EQ(j.str(),
            "{\"x\": 0.10000000000000001, \"n\": 18446744073709551615, \"ok\": true, \"s\": "
            "\"q\\\"\\\\\\n\", "
            "\"v\": [1, null], \"m\": [[0.5], []], \"o\": {\"a\": 1, \"b\": null}, "
            "\"list\": [{\"a\": 1, \"b\": null}, {}]}");
  EXPECT_EQ(JsonObject::number(1.0 / 3.0), "0.33333333333333331");
  EXPECT_EQ(std::stod(JsonObject::number(1.0 / 3.0)), 1.0 / 3.0);
}

TEST(JsonObject, MergeAppendsMembers) {
  JsonObject a, b;
  a.add("a", 1);
  b.add("b", 2).add("c", 3);
  EXPECT_EQ(JsonObject{}.merge(b).str(), "{\"b\": 2, \"c\": 3}");
  EXPECT_EQ(a.merge(JsonObject{}).merge(b).str(), "{\"a\": 1, \"b\": 2, \"c\": 3}");
}

}  // namespace
}  // namespace ruleta::cli
