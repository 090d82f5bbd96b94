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
