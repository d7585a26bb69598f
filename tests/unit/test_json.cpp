// platform/outputs/json.hpp: the reports' layout and number format (the text the golden reports and
// scripts/timing_fingerprint.sh compare), the strict reader's refusals with their place, and the
// lenient accessors the sweep uses on reports read back from disk.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "outputs/json.hpp"

using demvp::Json;

namespace {

std::string parse_error(const std::string& text) {
  Json j;
  std::string err;
  EXPECT_FALSE(demvp::parse_json(text, j, err)) << text;
  EXPECT_TRUE(j.is_null());
  return err;
}

}  // namespace

TEST(Json, LayoutIsTwoSpacesInInsertionOrder) {
  Json j = Json::object();
  j["zeta"] = 1;
  j["alpha"] = Json::array();
  j["list"] = Json::array();
  j["list"].push_back(true);
  j["list"].push_back(Json());
  j["list"].push_back("a");
  j["nested"]["empty"] = Json::object();
  EXPECT_EQ(demvp::dump_json(j),
            "{\n"
            "  \"zeta\": 1,\n"
            "  \"alpha\": [],\n"
            "  \"list\": [\n"
            "    true,\n"
            "    null,\n"
            "    \"a\"\n"
            "  ],\n"
            "  \"nested\": {\n"
            "    \"empty\": {}\n"
            "  }\n"
            "}\n");
  EXPECT_EQ(demvp::dump_json(j, 0), "{\"zeta\":1,\"alpha\":[],\"list\":[true,null,\"a\"],\"nested\":{\"empty\":{}}}\n");
}

TEST(Json, DoublesInTheShortestFormThatReadsBack) {
  auto d = [](double v) { return demvp::dump_json(Json(v), 0); };
  EXPECT_EQ(d(3e8), "3e+08\n");  // not nlohmann's 300000000.0
  EXPECT_EQ(d(1.0), "1\n");
  EXPECT_EQ(d(0.0), "0\n");
  EXPECT_EQ(d(-0.0025), "-0.0025\n");
  EXPECT_EQ(d(0.1 + 0.2), "0.30000000000000004\n");
  EXPECT_EQ(d(8.840000000000001e-05), "8.840000000000001e-05\n");
  EXPECT_EQ(d(1e-300), "1e-300\n");
  EXPECT_EQ(d(std::nan("")), "null\n");
  EXPECT_EQ(d(std::numeric_limits<double>::infinity()), "null\n");
  EXPECT_EQ(demvp::dump_json(Json(static_cast<uint64_t>(18446744073709551615ull)), 0), "18446744073709551615\n");
  EXPECT_EQ(demvp::dump_json(Json(static_cast<int64_t>(-9223372036854775807ll - 1)), 0), "-9223372036854775808\n");
  // Every double prints as one that reads back to the same bits.
  for (double v : {0.1, 1.0 / 3, 2.0 / 3e-9, 6.02214076e23, 5e-324, 1.7976931348623157e308}) {
    Json back;
    std::string err;
    ASSERT_TRUE(demvp::parse_json(d(v), back, err)) << err;
    EXPECT_EQ(back.get<double>(), v);
  }
}

TEST(Json, StringsEscaped) {
  EXPECT_EQ(demvp::dump_json(Json("a\"b\\c\nd\te\x01"), 0), "\"a\\\"b\\\\c\\nd\\te\\u0001\"\n");
  EXPECT_EQ(demvp::dump_json(Json("\xc3\xa9"), 0), "\"\xc3\xa9\"\n");  // UTF-8 as is
  EXPECT_EQ(demvp::dump_json(Json("a\xff"), 0), "\"a\xef\xbf\xbd\"\n");  // not UTF-8: U+FFFD
}

TEST(Json, ReportReadsBackToTheSameText) {
  Json r = Json::object();
  r["complete"] = true;
  r["particles"] = 2000;
  r["config"] = "[run]\nsteps = 2\n";
  r["time_per_step_s"] = 0.002436716676;
  r["units"]["contact_check_unit0"]["clock_hz"] = 3e7;
  r["units"]["contact_check_unit0"]["stalls"] = Json::object();
  r["missed"] = Json::array({Json::array({1, 2})});
  const std::string text = demvp::dump_json(r);
  Json back;
  std::string err;
  ASSERT_TRUE(demvp::parse_json(text, back, err)) << err;
  EXPECT_EQ(demvp::dump_json(back), text);
}

TEST(Json, MalformedTextRefusedWithItsPlace) {
  EXPECT_NE(parse_error("").find("unexpected end of input"), std::string::npos) << parse_error("");
  std::string e = parse_error("{\n  \"a\": 1,\n  \"b\": tru }");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid literal"), std::string::npos) << e;
  e = parse_error("{\"a\": 1");  // truncated
  EXPECT_NE(e.find("unexpected end of input"), std::string::npos) << e;
  e = parse_error("{\"a\": 1} x");
  EXPECT_NE(e.find("expected end of input"), std::string::npos) << e;
  e = parse_error("{\"a\": \"\xff\"}");
  EXPECT_NE(e.find("UTF-8"), std::string::npos) << e;
  e = parse_error("[01]");
  EXPECT_NE(e.find("line 1, column 3"), std::string::npos) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
  // Deep nesting: refused beyond 64 levels (the parser itself does not recurse).
  EXPECT_EQ(parse_error(std::string(100000, '[')), "nesting deeper than 64 levels");
  Json j;
  std::string err;
  EXPECT_TRUE(demvp::parse_json(std::string(64, '[') + std::string(64, ']'), j, err)) << err;
  EXPECT_FALSE(demvp::parse_json(std::string(65, '[') + std::string(65, ']'), j, err));
  // Whitespace around the value is allowed.
  EXPECT_TRUE(demvp::parse_json(" \n{\"a\": [1, 2.5, \"x\", null, false]}\n\n", j, err)) << err;
}

TEST(Json, FileErrorsNameTheFile) {
  Json j;
  std::string err;
  EXPECT_FALSE(demvp::read_json_file("/nonexistent/sweep.json", j, err));
  EXPECT_EQ(err, "cannot read '/nonexistent/sweep.json'");
  const std::string path = std::string(DEMVP_BINARY_DIR) + "/test_json_truncated.json";
  std::ofstream(path) << "{\n  \"points\": [\n";
  EXPECT_FALSE(demvp::read_json_file(path, j, err));
  EXPECT_EQ(err.rfind(path + ": parse error at line 3", 0), 0u) << err;
  std::remove(path.c_str());
}

TEST(Json, LenientAccessorsOnReadBackReports) {
  Json r;
  std::string err;
  ASSERT_TRUE(demvp::parse_json(R"({"n": 7, "x": 2.5, "t": true, "s": "str", "units": {"u": {"busy_s": 0.5}},
                                  "list": [1, 2], "big": 1e300, "bad_units": 3})", r, err)) << err;
  EXPECT_EQ(demvp::integer(r, "n"), 7);
  EXPECT_EQ(demvp::num(r, "n"), 7.0);
  EXPECT_EQ(demvp::num(r, "x"), 2.5);
  EXPECT_EQ(demvp::integer(r, "x"), 2);
  EXPECT_EQ(demvp::num(r, "t"), 1.0);
  EXPECT_EQ(demvp::text(r, "s"), "str");
  EXPECT_EQ(demvp::num(r, "units", "u", "busy_s"), 0.5);
  // Absent, or of another type: null, 0, "" (no exception, no undefined conversion).
  EXPECT_TRUE(demvp::field(r, "absent").is_null());
  EXPECT_TRUE(demvp::field(r, "n", "deeper").is_null());
  EXPECT_EQ(demvp::num(r, "s"), 0.0);
  EXPECT_EQ(demvp::text(r, "n"), "");
  EXPECT_EQ(demvp::integer(r, "big"), 0);
  EXPECT_EQ(demvp::num(r, "bad_units", "u", "busy_s"), 0.0);
  EXPECT_TRUE(demvp::members(demvp::field(r, "bad_units")).empty());
  EXPECT_TRUE(demvp::elements(demvp::field(r, "units")).empty());
  EXPECT_EQ(demvp::elements(demvp::field(r, "list")).size(), 2u);
  EXPECT_EQ(demvp::members(demvp::field(r, "units")).size(), 1u);
}
