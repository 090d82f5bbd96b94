#include "coopsim/common/seg_class.hpp"

namespace coopsim {

const char* seg_class_name(SegClass c) {
  switch (c) {
    case SegClass::kBackground:
      return "background";
    case SegClass::kVehicle:
      return "vehicle";
    case SegClass::kRoad:
      return "road";
    case SegClass::kLane:
      return "lane";
  }
  return "unknown";
}

}  // namespace coopsim
