// Bad input and Embree errors become coopsim::Error naming what and where.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "coopsim/common/error.hpp"
#include "embree_device.hpp"
#include "raycast_fixtures.hpp"

namespace coopsim::raycast {
namespace {
using namespace test;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(SceneErrors, BadStaticGeometryIsNamed) {
  StaticWorld w = flat_world();
  w.buildings.push_back(box_building(0, 0, 1, 1, 5));
  w.buildings.push_back(box_building(0, 0, 1, 1, -2));
  EXPECT_NE(error_of([&] { LidarScene s(w); }).find("buildings[1]"), std::string::npos);
  w = flat_world();
  w.ground.push_back({{{0, 0}, {1, std::nan("")}, {0, 1}}, 0.0, SemanticLabel::kRoad});
  EXPECT_NE(error_of([&] { LidarScene s(w); }).find("ground[0]"), std::string::npos);
  w = flat_world();
  w.ground.push_back({{{0, 0}, {1, 0}, {0, 1}}, 0.0, SemanticLabel::kVehicle});
  EXPECT_NE(error_of([&] { LidarScene s(w); }).find("ground[0]"), std::string::npos);
}

TEST(SceneErrors, BadVehiclesAreNamed) {
  LidarScene scene(flat_world());
  VehicleBox flat = car_at(1, 1);
  flat.width_m = 0.0;
  EXPECT_NE(error_of([&] {
              scene.set_vehicles({{car_at(0, 0), 1}, {flat, 9}});
            }).find("vehicles[1] (instance 9)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              scene.set_vehicles({{car_at(0, 0), -4}});
            }).find("vehicles[0]"),
            std::string::npos);
  EXPECT_EQ(scene.vehicle_count(), 0u);
}

TEST(SceneErrors, EmbreeErrorsBecomeCoopsimErrors) {
  EmbreeDevice device("");
  EXPECT_NO_THROW(device.check("fresh device"));
  // An invalid geometry type makes Embree call the error callback.
  RTCGeometry g = rtcNewGeometry(device.get(), static_cast<RTCGeometryType>(12345));
  EXPECT_EQ(g, nullptr);
  const std::string what = error_of([&] { device.check("new geometry"); });
  EXPECT_NE(what.find("new geometry: Embree: "), std::string::npos) << what;
  EXPECT_NE(what.find("invalid geometry type"), std::string::npos) << what;
  EXPECT_NO_THROW(device.check("after the error was reported"));
}

}  // namespace
}  // namespace coopsim::raycast
