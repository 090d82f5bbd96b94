#include "embree_device.hpp"

#include "coopsim/common/error.hpp"

namespace coopsim::raycast {

const char* embree_error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error code";
}

EmbreeDevice::EmbreeDevice(const std::string& config) {
  device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device_) {
    throw Error(
        "embree device '" + config + "'",
        std::string("rtcNewDevice failed: ") + embree_error_name(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
  check("embree device '" + config + "'");
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
  auto* dev = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(dev->mutex_);
  if (dev->pending_.empty()) {  // keep the first error: later ones are usually follow-ups
    dev->pending_ =
        std::string(embree_error_name(code)) + (message ? std::string(": ") + message : "");
  }
}

void EmbreeDevice::check(const std::string& where) const {
  std::string what;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    what.swap(pending_);
  }
  const RTCError code = rtcGetDeviceError(device_);
  if (what.empty() && code != RTC_ERROR_NONE) what = embree_error_name(code);
  if (!what.empty()) throw Error(where, "Embree: " + what);
}

}  // namespace coopsim::raycast
