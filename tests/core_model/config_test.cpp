#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/config.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    YamlReader r = YamlReader::load_string(yaml, "test.yaml");
    load_core_config(r);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, DefaultsAreTheLiteGrid) {
  const CoreConfig c;
  EXPECT_EQ(c.bev.grid.rows(), 256);
  EXPECT_EQ(c.bev.channels(), 11);
  EXPECT_EQ(c.net.feature_stride(), 2);
  EXPECT_NEAR(c.compression.ratio(), 0.81, 1e-12);
  EXPECT_EQ(c.train.learning_rate, 0.002);
}

TEST(Config, PaperGridFileLoads) {
  const CoreConfig c = load_core_config_file(std::string(COOPSIM_SOURCE_DIR) +
                                             "/core_model/configs/paper_grid.yaml");
  EXPECT_EQ(c.bev.grid.cols(), 704);
  EXPECT_EQ(c.bev.grid.rows(), 200);
  EXPECT_EQ(c.method, Method::kCore);
  EXPECT_EQ(c.threads, 2);
}

TEST(Config, WideMessageFileKeepsTheLiteGrid) {
  const CoreConfig c = load_core_config_file(std::string(COOPSIM_SOURCE_DIR) +
                                             "/core_model/configs/wide_message.yaml");
  EXPECT_EQ(c.bev.grid.cols(), 256);
  EXPECT_EQ(c.net.message_channels, c.net.feature_channels);
  EXPECT_EQ(c.net.compressor_stride, 1);
}

TEST(Config, BadValuesNameTheFileAndKey) {
  EXPECT_NE(error_of("network: {feature_chanels: 8}").find("test.yaml: network.feature_chanels"),
            std::string::npos);
  EXPECT_NE(error_of("compression: {top_k: 1.5}").find("compression.top_k"), std::string::npos);
  EXPECT_NE(error_of("method: v2v_net").find("unknown fusion method"), std::string::npos);
  EXPECT_NE(
      error_of("compression: {confidence_threshold: 1.5}").find("compression.confidence_threshold"),
      std::string::npos);
  EXPECT_NE(error_of("network: {v2v_rounds: 0}").find("network.v2v_rounds"), std::string::npos);
  EXPECT_NE(error_of("compression: {quant: fp8}").find("compression.quant"), std::string::npos);
  EXPECT_NE(error_of("network: {encoder_strides: [2, 3]}").find("stride must be 1 or 2"),
            std::string::npos);
  EXPECT_NE(error_of("bev: {grid: {x_min_m: -10, x_max_m: 10.1}}").find("whole number of cells"),
            std::string::npos);
  EXPECT_EQ(error_of("method: fcooper\ncompression: {quant: int8}"), "");
}

TEST(Config, SpatialRatioSweepSetsKEqualR) {
  CoreConfig c;
  for (double r : {1.0, 0.8, 0.6, 0.4, 0.2, 0.1}) {
    c.set_spatial_ratio(r);
    EXPECT_NEAR(c.compression.top_k, std::sqrt(r), 1e-12);
    EXPECT_NEAR(c.compression.ratio(), r, 1e-12);
  }
  EXPECT_THROW(c.set_spatial_ratio(0.0), Error);
  EXPECT_THROW(c.set_spatial_ratio(1.2), Error);
  EXPECT_EQ(method_from_name("core_norecon"), Method::kCoreNoRecon);
  EXPECT_EQ(method_from_name("attfuse"), Method::kAttFuse);
  EXPECT_EQ(method_from_name("v2vnet"), Method::kV2VNet);
  EXPECT_EQ(method_from_name("disconet"), Method::kDiscoNet);
  EXPECT_EQ(method_from_name("where2comm"), Method::kWhere2comm);
  for (const std::string& m : method_names()) EXPECT_EQ(method_name(method_from_name(m)), m);
  EXPECT_EQ(method_name(Method::kLate), "late");
}

TEST(Config, VehicleClassAnchorsFileGivesFourAnchorsPerCell) {
  EXPECT_EQ(CoreConfig{}.detection.anchors_per_cell(), 2);  // the shipped weights' one size
  const CoreConfig c = load_core_config_file(std::string(COOPSIM_SOURCE_DIR) +
                                             "/core_model/configs/vehicle_classes.yaml");
  ASSERT_EQ(c.detection.anchor_sizes.size(), 2u);
  EXPECT_EQ(c.detection.anchors_per_cell(), 4);
  EXPECT_EQ(c.detection.anchor_sizes[1].length_m, 12.0);
  EXPECT_NE(error_of("detection: {anchor_sizes: [[4.5, 1.8, 1.5]]}").find("detection.anchor_sizes"),
            std::string::npos);
  EXPECT_NE(error_of("detection: {anchor_sizes: [[45, 1.8, 1.5, 0]]}").find("[0.1, 30] m"),
            std::string::npos);
  EXPECT_NE(error_of("detection: {anchor_sizes: []}").find("1 to 8 sizes"), std::string::npos);
}
