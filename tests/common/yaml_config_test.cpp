#include <gtest/gtest.h>

#include "coopsim/common/yaml_config.hpp"

using namespace coopsim;

TEST(YamlReader, KeepsDefaultsReadsValuesAndRejectsOutOfRange) {
  auto r = YamlReader::load_string("range_m: 80\nchild: {rate_hz: 5}\n", "test.yaml");
  double range_m = 70.0, other = 1.5;
  r.get("range_m", range_m, 0.0, 500.0);
  r.get("other", other, 0.0, 10.0);
  EXPECT_DOUBLE_EQ(range_m, 80.0);
  EXPECT_DOUBLE_EQ(other, 1.5);
  auto c = r.child("child");
  int rate = 10;
  EXPECT_THROW(c.get("rate_hz", rate, 6, 20), Error);
  try {
    c.get("rate_hz", rate, 6, 20);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml: child.rate_hz"), std::string::npos);
  }
}

TEST(YamlReader, UnknownKeyAndBadTypeAreErrors) {
  auto r = YamlReader::load_string("rnage_m: 80\n", "t.yaml");
  double range_m = 70;
  r.get("range_m", range_m);
  EXPECT_THROW(r.finish(), Error);
  auto b = YamlReader::load_string("n: abc\n", "t.yaml");
  int n = 0;
  EXPECT_THROW(b.get("n", n), Error);
  EXPECT_THROW(YamlReader::load_file("/nonexistent.yaml"), Error);
  EXPECT_THROW(YamlReader::load_string("a: [1,\n", "t.yaml"), Error);
}

TEST(YamlReader, NanAndInfAreErrorsNamingFileAndKey) {
  auto message_of = [](const std::string& text, bool limited) {
    auto r = YamlReader::load_string(text, "scenario.yaml");
    auto c = r.child("connectivity");
    double v = 70.0;
    try {
      limited ? c.get("range_m", v, 0.0, 500.0) : c.get("range_m", v);
    } catch (const Error& e) {
      EXPECT_EQ(v, 70.0) << "the default stays";
      return std::string(e.what());
    }
    return std::string("no error, got ") + std::to_string(v);
  };
  for (const char* bad : {".nan", ".NaN", ".inf", "-.inf"}) {
    for (const bool limited : {true, false}) {
      const std::string msg =
          message_of(std::string("connectivity: {range_m: ") + bad + "}", limited);
      EXPECT_EQ(msg, std::string("scenario.yaml: connectivity.range_m: value '") + bad +
                         "' is not a finite number")
          << bad << (limited ? " (limited)" : "");
    }
  }
  float f = 1.0f;
  auto r = YamlReader::load_string("f: .nan\n", "t.yaml");
  EXPECT_THROW(r.get("f", f), Error);
}
