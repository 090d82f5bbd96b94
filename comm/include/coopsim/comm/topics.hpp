#pragma once
// THE table of coopsim DDS topics: names (part of the interface), QoS and size limits,
// declared once. Every writer and reader takes its QoS from here.
//
// Why these QoS (DEPENDENCY-NOTES "Cyclone DDS"): readers are RELIABLE on every topic
// (a best-effort reader lost samples written right after discovery). Per-agent topics
// are keyed by the sender, so KEEP_LAST depths apply per agent.
//   world       RELIABLE, TRANSIENT_LOCAL, keep-last 8: a late-joining agent still gets
//               the latest world; a slow agent can lag a few steps without losing one.
//   features    RELIABLE, VOLATILE, keep-last 4 per sender: old features are useless
//               (the receiver's window is a few steps), so a bounded queue, not keep-all.
//   perception  RELIABLE, keep-last 32 per agent: the server may lag behind the agents.
//   control     RELIABLE, keep-last 16 per agent.
//   ready       RELIABLE, keep-last 64 per agent: the lockstep barrier must not miss one.
//   points      RELIABLE, keep-last 2 per agent: ~1.5 MB samples (early baseline).
//   boxes       RELIABLE, keep-last 8 per agent (late baseline).
#include <cstddef>
#include <cstdint>

namespace coopsim::comm {

enum class Reliability : uint8_t { reliable, best_effort };
enum class Durability : uint8_t { volatile_, transient_local };
enum class History : uint8_t { keep_last, keep_all };

struct QosProfile {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_;
  History history = History::keep_last;
  int32_t depth = 1;            // keep-last depth (per instance)
  double max_blocking_s = 1.0;  // how long a reliable write may block on a full queue
};

struct TopicSpec {
  const char* name;
  QosProfile qos;
  size_t max_sample_bytes;  // larger received samples are dropped as oversized
};

enum class Topic : uint8_t { world, features, perception, control, ready, points, boxes };
inline constexpr size_t kTopicCount = 7;

constexpr size_t kKiB = 1024, kMiB = 1024 * 1024;

// Indexed by Topic.
inline constexpr TopicSpec kTopics[kTopicCount] = {
    {"coopsim_world",
     {Reliability::reliable, Durability::transient_local, History::keep_last, 8, 1.0},
     4 * kMiB},
    {"coopsim_features",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 4, 1.0},
     8 * kMiB},
    {"coopsim_perception",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 32, 1.0},
     4 * kMiB},
    {"coopsim_control",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 16, 1.0},
     4 * kKiB},
    {"coopsim_ready",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 64, 1.0},
     4 * kKiB},
    {"coopsim_points",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 2, 1.0},
     16 * kMiB},
    {"coopsim_boxes",
     {Reliability::reliable, Durability::volatile_, History::keep_last, 8, 1.0},
     1 * kMiB},
};

constexpr const TopicSpec& topic_spec(Topic t) {
  return kTopics[static_cast<size_t>(t)];
}

// Longest agent / vehicle id accepted on the wire (longer: the sample is malformed).
constexpr size_t kMaxIdChars = 128;

}  // namespace coopsim::comm
