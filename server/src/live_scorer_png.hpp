#pragma once
// The dashboard's BEV picture of one CAV-step: 512 x 512 px over +-51.2 m around the
// ego, x (forward) up, y (left) to the left; GT green (grey when unseen), predictions red.
#include <string>

#include "coopsim/server/run_store.hpp"
#include "coopsim/server/step_record.hpp"

namespace coopsim::server {

std::string render_cav_png(const CavStep& cav);
// The same picture from a run's last stored step (runs that are not live); empty when
// the run has no step or its last step has no CAV.
std::string render_stored_frame_png(const RunStore& store, std::int64_t run_id);

}  // namespace coopsim::server
