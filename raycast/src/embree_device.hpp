#pragma once
// RAII Embree device whose error callback records the error instead of letting it
// pass silently; check() turns a recorded error into coopsim::Error. The callback
// must not throw through Embree's C frames, hence record-then-check.
#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace coopsim::raycast {

class EmbreeDevice {
 public:
  explicit EmbreeDevice(const std::string& config);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  // Throws coopsim::Error(where, "<embree error>") when an error was recorded since
  // the last check (or rtcGetDeviceError reports one).
  void check(const std::string& where) const;

 private:
  static void on_error(void* self, RTCError code, const char* message);

  RTCDevice device_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::string pending_;
};

const char* embree_error_name(RTCError code);

}  // namespace coopsim::raycast
