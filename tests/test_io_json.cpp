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

TEST(IoJson, LinesInANestedMultiLineDocument) {
  const json::Value v = parse(
      "\n"                                   // 1
      "{\"agents\": [\n"                     // 2
      "    {\"id\": 0,\n"                    // 3
      "     \"path\": [{\"t\": 0, \"x\": 1},\n"  // 4
      "              {\"t\": 1,\n"           // 5
      "               \"x\": [],\n"          // 6
      "\n"                                   // 7
      "               \"y\": {}}]},\n"       // 8
      "    {\"id\":\n"                       // 9
      "\n"                                   // 10
      "      \"late\"}\n"                    // 11
      "  ],\n"                               // 12
      "  \"rules\": {\"forbid\": [\"vertex\",\n"  // 13
      "                        \"edge\"]}}\n");  // 14
  EXPECT_EQ(v.line(), 2);
  const json::Value& agents = *v.find("agents");
  EXPECT_EQ(agents.line(), 2);
  const json::Value& a0 = agents.items()[0];
  EXPECT_EQ(a0.line(), 3);
  EXPECT_EQ(a0.find("id")->line(), 3);
  const json::Value& path = *a0.find("path");
  EXPECT_EQ(path.line(), 4);
  EXPECT_EQ(path.items()[0].line(), 4);
  EXPECT_EQ(path.items()[0].find("x")->line(), 4);
  EXPECT_EQ(path.items()[1].line(), 5);
  EXPECT_EQ(path.items()[1].find("t")->line(), 5);
  EXPECT_EQ(path.items()[1].find("x")->line(), 6);  // an empty list
  EXPECT_EQ(path.items()[1].find("y")->line(), 8);  // an empty object after a blank line
  EXPECT_EQ(agents.items()[1].line(), 9);
  EXPECT_EQ(agents.items()[1].find("id")->line(), 11);  // a value starts where it is, not at its key
  const json::Value& forbid = *v.find("rules")->find("forbid");
  EXPECT_EQ(forbid.line(), 13);
  EXPECT_EQ(forbid.items()[0].line(), 13);
  EXPECT_EQ(forbid.items()[1].line(), 14);
}

TEST(IoJson, NumbersAtTheEndOfALineOrOfTheFile) {
  // The lexer knows a number has ended only when it has read the next character, which
  // here is the newline: the number still belongs to the line before.
  const json::Value list = parse("[1,\n-2\n,\n3.5\n\n,4e2\n]");
  ASSERT_EQ(list.items().size(), 4u);
  EXPECT_EQ(list.items()[0].line(), 1);
  EXPECT_EQ(list.items()[1].line(), 2);
  EXPECT_EQ(list.items()[2].line(), 4);
  EXPECT_EQ(list.items()[3].line(), 6);
  const json::Value obj = parse("{\"a\":\n  7\n,\"b\": 8\r\n,\"c\": true\n,\"d\": null\n}");
  EXPECT_EQ(obj.find("a")->line(), 2);
  EXPECT_EQ(obj.find("b")->line(), 3);  // Windows line ends
  EXPECT_EQ(obj.find("c")->line(), 4);
  EXPECT_EQ(obj.find("d")->line(), 5);
  EXPECT_EQ(parse("5").line(), 1);  // the end of the text right after the number
  EXPECT_EQ(parse("\n\n-5.25").line(), 3);
  EXPECT_EQ(parse("\n\n5\n").line(), 3);
  EXPECT_EQ(parse("\n\n5\n\n\n").asNumber(), 5);
  // Errors after a number at the end of a line are on the line that follows.
  expectParseError("[1\n2]", 2, "expected ',' or ']' in list, got '2'");
  expectParseError("[1]\n\n7", 3, "extra text");
}

TEST(IoJson, DuplicateKeysAreErrorsOnTheirLine) {
  expectParseError("{\"a\": 1, \"a\": 1}", 1, "duplicate key \"a\"");
  expectParseError("{\n\"x\": {\"k\": 1,\n\n \"k\": [2]}}", 4, "duplicate key \"k\"");
  // The same key in different objects is fine.
  const json::Value v = parse("[{\"a\": 1}, {\"a\": 2, \"b\": {\"a\": 3}}]");
  EXPECT_EQ(v.items()[1].find("b")->find("a")->asNumber(), 3);
  // Large objects (checked with a set) too: the 41st key repeats the 7th.
  std::string big = "{";
  for (int i = 0; i < 40; ++i) big += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",\n";
  EXPECT_EQ(parse(big + "\"last\": 0}").members().size(), 41u);
  expectParseError(big + "\"k7\": 0}", 41, "duplicate key \"k7\"");
}

TEST(IoJson, TruncatedDocumentsNameTheLineOfWhatIsOpen) {
  expectParseError("{\"agents\": [\n  {\"start\": [0, 1]},\n", 1, "list opened here is never closed");
  expectParseError("{\"agents\": [\n  {\"start\": [0, 1],\n", 2,
                   "object opened here is never closed");
  expectParseError("[\n  {\"start\": [0,\n", 2, "list opened here is never closed");
  expectParseError("[\n  {\"a\": 1\n\n", 2, "object opened here is never closed");
  expectParseError("[1,\n\"abc", 2, "string opened here is never closed");
  expectParseError("{\n\"a\"\n", 3, "expected ':' after key \"a\", got end of file");
  expectParseError("{\n\"a\":\n", 3, "unexpected end of file (expected a value)");
  expectParseError("[\n-", 2, "a digit must follow '-'");
  expectParseError("[\nnul", 2, "unexpected text 'n'");
  expectParseError("\n\n", 3, "file is empty");
  // Every prefix of a document is an error on a line of that prefix.
  const std::string doc = "{\"agents\": [\n  {\"start\": [0, 1], \"goal\": [2, 3]},\n"
                          "  {\"start\": [4, 5], \"goal\": [6, 7], \"name\": \"b\"}\n],\n"
                          "\"rules\": {\"forbid\": [\"vertex\"], \"radius\": 0.25}}\n";
  EXPECT_NO_THROW(parse(doc));
  for (size_t k = 0; k + 1 < doc.size(); ++k) {
    const std::string prefix = doc.substr(0, k);
    int lines = 1;
    for (char c : prefix) lines += c == '\n';
    try {
      parse(prefix);
      ADD_FAILURE() << "prefix of " << k << " characters parsed";
    } catch (const InputError& e) {
      EXPECT_GE(e.line(), 1) << e.what();
      EXPECT_LE(e.line(), lines) << e.what();
    }
  }
}

TEST(IoJson, MoreMalformedDocuments) {
  expectParseError("[0-1]", 1, "expected ',' or ']' in list, got '-'");
  expectParseError("[\n08e]", 2, "leading zeros");
  expectParseError("07", 1, "leading zeros");
  expectParseError("{\"a\": ]}", 1, "unexpected ']' (expected a value)");
  expectParseError("{\"a\" // c\n: 1}", 1, "expected ':' after key \"a\", got '/'");
  expectParseError("[\"a\\", 1, "string opened here is never closed");
  expectParseError("[1] \"abc", 1, "extra text after the JSON value: '\"'");
  expectParseError("[\"a\x01\"]", 1, "control character");
  expectParseError("[\x01]", 1, "unexpected byte 0x01");
  // Strings must be UTF-8 (RFC 8259): Latin-1, overlong forms and surrogates are refused.
  expectParseError("[\n\"caf\xe9\"]", 2, "not UTF-8");
  expectParseError("[\"\xc0\xaf\"]", 1, "not UTF-8");
  expectParseError("[\"\xed\xa0\x80\"]", 1, "not UTF-8");
  expectParseError("[\"\xf4\x90\x80\x80\"]", 1, "not UTF-8");
  expectParseError("[\"\xe2\x82\"]", 1, "not UTF-8");
  EXPECT_EQ(parse("[\"caf\xc3\xa9\"]").items()[0].asString(), "caf\xc3\xa9");
  EXPECT_EQ(parse("[\"\xe2\x82\xac \xf0\x9f\x98\x80\"]").items()[0].asString(), "\xe2\x82\xac \xf0\x9f\x98\x80");
  // Values may sit 256 lists or objects deep.
  EXPECT_NO_THROW(parse(std::string(257, '[') + std::string(257, ']')));
  expectParseError("\n" + std::string(258, '[') + std::string(258, ']'), 2, "nested too deeply");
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
