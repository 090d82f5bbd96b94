#pragma once
// The BEV segmentation classes, numbered once for the whole product: the label value
// of a cell in the model's output and its training targets, the class_id of a
// perception message's RLE mask, the BEV pictures' underlay, and the scorer's classes
// (every class but background is scored).
#include <cstddef>
#include <cstdint>

namespace coopsim {

enum class SegClass : std::uint8_t { kBackground = 0, kVehicle = 1, kRoad = 2, kLane = 3 };

constexpr std::size_t kNumScoredSegClasses = 3;
constexpr SegClass kScoredSegClasses[kNumScoredSegClasses] = {SegClass::kVehicle, SegClass::kRoad,
                                                              SegClass::kLane};

// The class as a cell label / class_id value.
constexpr std::uint8_t seg_label(SegClass c) {
  return static_cast<std::uint8_t>(c);
}
// Position of a scored class in per-class arrays (vehicle 0, road 1, lane 2).
constexpr std::size_t scored_index(SegClass c) {
  return static_cast<std::size_t>(c) - 1;
}

const char* seg_class_name(SegClass c);  // background, vehicle, road, lane

}  // namespace coopsim
