#pragma once
// Private: the adapter between the plain messages and the idlc-generated C types, the
// only place that converts. Writing borrows: the C sample points into the plain
// message's strings and vectors (_release = false), plus `Scratch` for nested arrays,
// so a write serializes straight from the caller's buffers without a copy.
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim_msgs.h"

namespace coopsim::comm::detail {

struct Scratch {
  std::vector<coopsim_dds_Vehicle> vehicles;
  std::vector<coopsim_dds_Box> boxes;
  std::vector<coopsim_dds_SegClass> seg;
  std::vector<char*> strings, strings2;
  std::vector<coopsim_dds_StageTiming> timings;
};

template <class Msg>
struct DdsType;
template <>
struct DdsType<WorldMsg> {
  using C = coopsim_dds_World;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_World_desc; }
};
template <>
struct DdsType<FeatureMsg> {
  using C = coopsim_dds_Features;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_Features_desc; }
};
template <>
struct DdsType<PerceptionMsg> {
  using C = coopsim_dds_Perception;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_Perception_desc; }
};
template <>
struct DdsType<ControlMsg> {
  using C = coopsim_dds_Control;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_Control_desc; }
};
template <>
struct DdsType<ReadyMsg> {
  using C = coopsim_dds_Ready;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_Ready_desc; }
};
template <>
struct DdsType<PointsMsg> {
  using C = coopsim_dds_Points;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_Points_desc; }
};
template <>
struct DdsType<BoxesMsg> {
  using C = coopsim_dds_BoxList;
  static const dds_topic_descriptor_t* desc() { return &coopsim_dds_BoxList_desc; }
};

void to_c(const WorldMsg& m, coopsim_dds_World& c, Scratch& s);
void to_c(const FeatureMsg& m, coopsim_dds_Features& c, Scratch& s);
void to_c(const PerceptionMsg& m, coopsim_dds_Perception& c, Scratch& s);
void to_c(const ControlMsg& m, coopsim_dds_Control& c, Scratch& s);
void to_c(const ReadyMsg& m, coopsim_dds_Ready& c, Scratch& s);
void to_c(const PointsMsg& m, coopsim_dds_Points& c, Scratch& s);
void to_c(const BoxesMsg& m, coopsim_dds_BoxList& c, Scratch& s);

void from_c(const coopsim_dds_World& c, WorldMsg& m);
void from_c(const coopsim_dds_Features& c, FeatureMsg& m);
void from_c(const coopsim_dds_Perception& c, PerceptionMsg& m);
void from_c(const coopsim_dds_Control& c, ControlMsg& m);
void from_c(const coopsim_dds_Ready& c, ReadyMsg& m);
void from_c(const coopsim_dds_Points& c, PointsMsg& m);
void from_c(const coopsim_dds_BoxList& c, BoxesMsg& m);

}  // namespace coopsim::comm::detail
