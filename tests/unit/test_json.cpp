// The one JSON writer (framework/include/helmsman/json.hpp): layout, escaping, numbers that
// read back exactly, and misuse as InternalError.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "helmsman/errors.hpp"
#include "helmsman/json.hpp"

namespace helmsman {
namespace {

TEST(JsonWriter, BlockAndInlineLayout) {
  JsonWriter j;
  j.BeginObject();
  j.Field("scenario", "program05").Field("dt_T", 0.01).Field("steps", std::size_t{1200});
  j.Key("vessels").BeginArray();
  j.BeginObject(JsonWriter::kInline).Field("name", "ship").Key("xy").Array(std::vector<double>{1.5, -2});
  j.EndObject();
  j.EndArray();
  j.Key("empty").BeginArray().EndArray();
  j.Field("ok", true).Key("none").Null();
  j.EndObject();
  EXPECT_EQ(j.str(),
            "{\n"
            "  \"scenario\": \"program05\",\n"
            "  \"dt_T\": 0.01,\n"
            "  \"steps\": 1200,\n"
            "  \"vessels\": [\n"
            "    {\"name\": \"ship\", \"xy\": [1.5, -2]}\n"
            "  ],\n"
            "  \"empty\": [],\n"
            "  \"ok\": true,\n"
            "  \"none\": null\n"
            "}\n");
}

TEST(JsonWriter, NumbersReadBackExactly) {
  // The shortest text that strtod reads back to the same bits: 0.1 is "0.1", not
  // "0.10000000000000001"; 1/3 needs 16 digits; the extremes keep their exponents.
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(-3.0), "-3");
  EXPECT_EQ(FormatShortest(1e308), "1e+308");
  EXPECT_EQ(FormatShortest(1.0 / 3.0), "0.3333333333333333");
  for (double v : {1.0 / 3.0, 2.0 / 7.0, 1e-310, 6.02214076e23, -0.0, 123456789.123456789}) {
    const std::string t = FormatShortest(v);
    EXPECT_EQ(std::strtod(t.c_str(), nullptr), v) << t;
  }
  JsonWriter j;
  j.Array(std::vector<double>{std::nan(""), std::numeric_limits<double>::infinity(), 0.5});
  EXPECT_EQ(j.str(), "[null, null, 0.5]\n");  // JSON has no NaN or infinity
}

TEST(JsonWriter, EscapesStrings) {
  EXPECT_EQ(JsonEscape("a\"b\\c\nd\te\x01"), "a\\\"b\\\\c\\nd\\te\\u0001");
  JsonWriter j;
  j.BeginObject().Field("k\"ey", "v\n").EndObject();
  EXPECT_EQ(j.str(), "{\n  \"k\\\"ey\": \"v\\n\"\n}\n");
}

TEST(JsonWriter, MisuseIsAnInternalError) {
  {
    JsonWriter j;
    j.BeginObject();
    EXPECT_THROW(j.Value(1.0), InternalError);  // a value without a key
  }
  {
    JsonWriter j;
    j.BeginArray();
    EXPECT_THROW(j.Key("k"), InternalError);  // a key inside an array
    EXPECT_THROW(j.EndObject(), InternalError);
    EXPECT_THROW(j.str(), InternalError);  // still open
  }
  {
    JsonWriter j;
    j.Value(1);
    EXPECT_THROW(j.Value(2), InternalError);  // two top-level values
  }
}

}  // namespace
}  // namespace helmsman
