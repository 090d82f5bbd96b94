#pragma once
// Private: DDS return-code checking. Every DDS call in comm goes through one of these,
// so a failure names the call and Cyclone's own text for the code.
#include <dds/dds.h>

#include <string>

#include "coopsim/common/error.hpp"

namespace coopsim::comm::detail {

// For calls returning dds_return_t (negative = error).
inline dds_return_t dds_check(dds_return_t rc, const char* call, const std::string& what = "") {
  if (rc < 0) {
    throw Error(std::string("dds ") + call + (what.empty() ? "" : " (" + what + ")"),
                dds_strretcode(rc));
  }
  return rc;
}

// For calls returning an entity handle (negative = error).
inline dds_entity_t dds_entity(dds_entity_t e, const char* call, const std::string& what = "") {
  return static_cast<dds_entity_t>(dds_check(e, call, what));
}

}  // namespace coopsim::comm::detail
