#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <mapf/io/json.hpp>
#include "io_test_util.hpp"

using namespace mapf;
using mapf::testing::expectInputError;

namespace {
json::Value parse(const std::string& text) { return json::parse(text, "doc.json"); }
void expectParseError(const std::string& text, int line, const std::string& what = "") {
  expectInputError([&] { parse(text); }, "doc.json:" + std::to_string(line) + ":", what);
}
}  // namespace

TEST(IoJson, ParsesEveryTypeWithLines) {
  const json::Value v = parse(
      "{\n"
      "  \"a\": 1,\n"
      "  \"b\": [true, false, null],\n"
      "  \"c\": {\"d\": \"text\"},\n"
      "  \"e\":\n"
      "    -2.5e3\n"
      "}\n");
  ASSERT_TRUE(v.isObject());
  EXPECT_EQ(v.line(), 1);
  ASSERT_EQ(v.members().size(), 4u);
  EXPECT_EQ(v.members()[0].first, "a");  // document order is kept
  EXPECT_EQ(v.find("a")->asNumber(), 1);
  EXPECT_EQ(v.find("a")->line(), 2);
  const json::Value& b = *v.find("b");
  EXPECT_EQ(b.line(), 3);
  ASSERT_EQ(b.items().size(), 3u);
  EXPECT_TRUE(b.items()[0].asBool());
  EXPECT_FALSE(b.items()[1].asBool());
  EXPECT_TRUE(b.items()[2].isNull());
  EXPECT_EQ(v.find("c")->find("d")->asString(), "text");
  EXPECT_EQ(v.find("c")->find("d")->line(), 4);
  EXPECT_EQ(v.find("e")->asNumber(), -2500);
  EXPECT_EQ(v.find("e")->line(), 6);
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_THROW(v.find("a")->asString(), std::logic_error);
}

TEST(IoJson, StringEscapes) {
  const json::Value v = parse(R"(["a\"b\\c\/d\n\t\r\b\f", "\u00e9\u20ac", "\ud83d\ude00"])");
  EXPECT_EQ(v.items()[0].asString(), "a\"b\\c/d\n\t\r\b\f");
  EXPECT_EQ(v.items()[1].asString(), "\xC3\xA9\xE2\x82\xAC");   // é €
  EXPECT_EQ(v.items()[2].asString(), "\xF0\x9F\x98\x80");       // U+1F600 from a surrogate pair
}

TEST(IoJson, Numbers) {
  const json::Value v = parse("[0, -0, 12, 1.5, 1e2, 2E-2, 1e-400, 9007199254740993, 0.1]");
  const auto& a = v.items();
  EXPECT_TRUE(a[0].isInteger());
  EXPECT_TRUE(a[2].isInteger());
  EXPECT_EQ(a[2].asNumber(), 12);
  EXPECT_FALSE(a[3].isInteger());
  EXPECT_EQ(a[4].asNumber(), 100);
  EXPECT_TRUE(a[4].isInteger());
  EXPECT_DOUBLE_EQ(a[5].asNumber(), 0.02);
  EXPECT_EQ(a[6].asNumber(), 0);  // underflow reads as zero
  EXPECT_EQ(a[8].asNumber(), 0.1);
}

TEST(IoJson, MalformedDocumentsNameTheLine) {
  expectParseError("", 1, "empty");
  expectParseError("{\n\"a\": 1,\n}", 3, "trailing comma");
  expectParseError("[1,\n2,\n]", 3, "trailing comma");
  expectParseError("{\"a\": 1\n\"b\": 2}", 2, "expected ',' or '}'");
  expectParseError("{\n  \"a\": 1,\n  \"a\": 2\n}", 3, "duplicate key \"a\"");
  expectParseError("{\n\n  \"a\": [1, 2\n", 3, "never closed");
  expectParseError("{\"a\":\n \"abc\n\"}", 2, "not closed on its line");
  expectParseError("[\"bad \\q escape\"]", 1, "invalid escape");
  expectParseError("[\n\"\\u12g4\"]", 2, "4 hex digits");
  expectParseError("[\"\\ud800\"]", 1, "surrogate");
  expectParseError("[\n\n01]", 3, "leading zeros");
  expectParseError("[1.]", 1, "digit must follow '.'");
  expectParseError("[-]", 1, "digit must follow '-'");
  expectParseError("[1e]", 1, "exponent");
  expectParseError("[1e999]", 1, "too large");
  expectParseError("[-18e307]", 1, "too large");
  EXPECT_EQ(parse("[0.0001e-330]").items()[0].asNumber(), 0);
  expectParseError("[tru]", 1, "unexpected");
  expectParseError("{a: 1}", 1, "key in double quotes");
  expectParseError("{\"a\" 1}", 1, "expected ':'");
  expectParseError("[1]\n[2]", 2, "extra text");
  expectParseError("// comment\n{}", 1, "comments");
  expectParseError("[\"tab\there\"]", 1, "control character");
  expectParseError("\n\n\n   @", 4, "unexpected '@'");
  expectParseError(std::string(10000, '['), 1, "nested too deeply");  // no stack overflow
}

TEST(IoJson, MissingFileIsAnInputError) {
  expectInputError([] { json::parseFile("/nonexistent/dir/x.json"); }, "/nonexistent/dir/x.json:",
                   "cannot open");
}

TEST(IoJson, FormatNumberIntegersAndRoundTrip) {
  EXPECT_EQ(json::formatNumber(0), "0");
  EXPECT_EQ(json::formatNumber(-0.0), "0");
  EXPECT_EQ(json::formatNumber(3), "3");
  EXPECT_EQ(json::formatNumber(-17), "-17");
  EXPECT_EQ(json::formatNumber(123456789012), "123456789012");
  EXPECT_EQ(json::formatNumber(0.1), "0.1");
  EXPECT_EQ(json::formatNumber(-2.5), "-2.5");
  EXPECT_EQ(json::formatNumber(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json::formatNumber(std::nan("")), "null");
  // Every double reads back exactly.
  for (double d : {1.0 / 3.0, std::sqrt(2.0), 1e-300, 6.02214076e23, 1e15, 1e300, -4.9e-324,
                   0.1 + 0.2, 1234.5678901234567}) {
    const std::string s = json::formatNumber(d);
    EXPECT_EQ(parse(s).asNumber(), d) << s;
  }
}

TEST(IoJson, WriterEscapesAndRoundTrips) {
  json::Value v = json::Value::object();
  v["name"] = "quote\" back\\ nl\n tab\t ctl\x01 é";
  v["n"] = 42;
  v["x"] = 0.1;
  v["list"] = json::Array{1, 2.5, "s", nullptr, true};
  v["empty_list"] = json::Value::array();
  v["empty_obj"] = json::Value::object();
  json::Value inner = json::Value::object();
  inner["k"] = json::Array{json::Value::object()};
  v["nested"] = inner;
  v["n"] = 43;  // operator[] on an existing key replaces it
  EXPECT_EQ(v.members().size(), 7u);

  const std::string compact = json::write(v);
  EXPECT_EQ(compact.find('\n'), std::string::npos);
  EXPECT_NE(compact.find("\\\"") , std::string::npos);
  EXPECT_NE(compact.find("\\u0001"), std::string::npos);
  EXPECT_NE(compact.find("\"n\":43"), std::string::npos);
  const std::string pretty = json::write(v, true);
  EXPECT_NE(pretty.find("\n  \"n\": 43,"), std::string::npos) << pretty;
  EXPECT_NE(pretty.find("\"empty_list\": []"), std::string::npos) << pretty;
  EXPECT_NE(pretty.find("\"list\": [1, 2.5, \"s\", null, true]"), std::string::npos) << pretty;

  for (const std::string& text : {compact, pretty}) {
    const json::Value back = parse(text);
    EXPECT_EQ(json::write(back), compact);
    EXPECT_EQ(back.find("name")->asString(), v.find("name")->asString());
    EXPECT_EQ(back.find("x")->asNumber(), 0.1);
  }
}

TEST(IoJson, SourceAndObjectReaderReportLines) {
  const std::string text = "{\n  \"count\": 2.5,\n  \"name\": 3,\n  \"typo\": 1\n}";
  const json::Value v = parse(text);
  const json::Source src{"doc.json"};
  expectInputError([&] { src.integer(*v.find("count"), "count"); }, "doc.json:2:",
                   "count must be an integer, not 2.5");
  expectInputError([&] { src.string(*v.find("name"), "name"); }, "doc.json:3:",
                   "name must be a string, not a number");
  EXPECT_EQ(src.number(*v.find("count"), "count"), 2.5);

  json::ObjectReader r(src, v, "the test");
  EXPECT_NE(r.optional("count"), nullptr);
  EXPECT_EQ(r.optional("absent"), nullptr);
  expectInputError([&] { r.required("needed"); }, "doc.json:1:", "the test has no \"needed\"");
  r.optional("name");
  expectInputError([&] { r.finish(); }, "doc.json:4:", "unknown key \"typo\"");
  r.optional("typo");
  EXPECT_NO_THROW(r.finish());
  expectInputError([&] { json::ObjectReader(src, *v.find("name"), "x"); }, "doc.json:3:",
                   "x must be an object");
}
