// The TraCI parser on hand-built and hostile bytes: framing round trips, every
// truncation, wrong lengths, SUMO error statuses, and a property test over many
// random and mutated byte strings that must give a value or a TraciError, never a
// crash or an out-of-bounds read (run it under the asan preset too).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"
#include "coopsim/sim_bridge/traci_reply.hpp"
#include "coopsim/sim_bridge/traci_storage.hpp"

namespace coopsim::sim_bridge::traci {
namespace {

void status(TraciWriter& w, std::uint8_t cmd, std::uint8_t result, const std::string& msg) {
  w.begin_command(cmd);
  w.u8(result);
  w.string(msg);
  w.end_command();
}

// A simulationStep reply: OK, one simulation subscription (time, departed ids) and
// `vehicles` vehicle subscriptions (position 3D, speed, lane id).
std::vector<std::uint8_t> step_reply(int vehicles, const std::string& long_id = "") {
  TraciWriter w;
  status(w, kCmdSimStep, kStatusOk, "");
  w.i32(1 + vehicles);
  w.begin_command(kResponseSubscribeSimVariable);
  w.string("");
  w.u8(2);
  w.u8(kVarTime);
  w.u8(kStatusOk);
  w.u8(kTypeDouble);
  w.f64(12.5);
  w.u8(kVarDepartedVehicleIds);
  w.u8(kStatusOk);
  w.u8(kTypeStringList);
  w.string_list({"a", "bb", long_id});
  w.end_command();
  for (int i = 0; i < vehicles; ++i) {
    w.begin_command(kResponseSubscribeVehicleVariable);
    w.string("veh" + std::to_string(i));
    w.u8(3);
    w.u8(kVarPosition3D);
    w.u8(kStatusOk);
    w.u8(kTypePosition3D);
    w.f64(1.0 + i);
    w.f64(-2.0);
    w.f64(0.25);
    w.u8(kVarSpeed);
    w.u8(kStatusOk);
    w.u8(kTypeDouble);
    w.f64(13.9);
    w.u8(kVarLaneId);
    w.u8(kStatusOk);
    w.u8(kTypeString);
    w.string("e_0");
    w.end_command();
  }
  return w.bytes();
}

// Parses and touches every value, as the bridge does.
void parse_and_read(const std::vector<std::uint8_t>& bytes) {
  SubscriptionResults out;
  parse_step_reply(bytes.data(), bytes.size(), out);
  for (const VarValue& v : out.vars) {
    switch (v.type) {
      case kTypeDouble:
        v.as_double();
        break;
      case kTypeString:
        v.as_string();
        break;
      case kTypePosition3D:
        v.as_position3d();
        break;
      case kTypeStringList:
        v.as_string_list();
        break;
      case kTypeInteger:
        v.as_int();
        break;
      default:
        break;
    }
  }
}

TEST(TraciParser, WriterFramesShortAndLongCommands) {
  TraciWriter w;
  w.begin_message();
  w.begin_command(kCmdSimStep);
  w.f64(0.0);
  w.end_command();
  const auto& msg = w.finish();
  ASSERT_EQ(msg.size(), 4u + 1 + 1 + 8);
  EXPECT_EQ(msg[3], 14);  // total length, big-endian
  EXPECT_EQ(msg[4], 10);  // command length: itself + id + 8
  EXPECT_EQ(msg[5], kCmdSimStep);

  TraciWriter big;
  big.begin_command(kCmdSetVehicleVariable);
  big.string(std::string(300, 'x'));
  big.end_command();
  const auto& b = big.bytes();
  ASSERT_EQ(b.size(), 1u + 4 + 1 + 4 + 300);
  EXPECT_EQ(b[0], 0);  // extended length form
  EXPECT_EQ((b[3] << 8) | b[4], 310);
  TraciReader r(b.data(), b.size());
  EXPECT_EQ(r.command_length(), 305u);
  EXPECT_EQ(r.u8(), kCmdSetVehicleVariable);
  EXPECT_EQ(r.string().size(), 300u);
  EXPECT_TRUE(r.at_end());
}

TEST(TraciParser, ReadsAValidStepReply) {
  const auto bytes = step_reply(2, std::string(400, 'z'));
  SubscriptionResults out;
  parse_step_reply(bytes.data(), bytes.size(), out);
  ASSERT_EQ(out.objects.size(), 3u);
  EXPECT_EQ(out.objects[0].response_id, kResponseSubscribeSimVariable);
  EXPECT_EQ(out.vars[0].as_double(), 12.5);
  const auto ids = out.vars[1].as_string_list();
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_EQ(ids[1], "bb");
  EXPECT_EQ(ids[2].size(), 400u);
  EXPECT_EQ(out.objects[2].object_id, "veh1");
  const VarValue& pos = out.vars[out.objects[2].first_var];
  EXPECT_EQ(pos.as_position3d().x, 2.0);
  EXPECT_EQ(pos.as_position3d().z, 0.25);
  EXPECT_EQ(out.vars[out.objects[2].first_var + 2].as_string(), "e_0");
  EXPECT_THROW(pos.as_double(), TraciError);  // wrong type asked
}

TEST(TraciParser, EveryTruncationIsATypedError) {
  const auto bytes = step_reply(3);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(n));
    EXPECT_THROW(parse_and_read(cut), TraciError) << "cut at " << n;
  }
}

TEST(TraciParser, WrongCommandLengthIsATypedError) {
  auto bytes = step_reply(1);
  // The status command's length byte claims one byte more than it has.
  bytes[0] = static_cast<std::uint8_t>(bytes[0] + 1);
  try {
    parse_and_read(bytes);
    FAIL();
  } catch (const TraciError& e) {
    EXPECT_EQ(e.command(), "simulationStep");
    EXPECT_NE(std::string(e.what()).find("wrong length"), std::string::npos) << e.what();
  }
  auto extra = step_reply(1);
  extra.push_back(0);  // a byte after the last response
  EXPECT_THROW(parse_and_read(extra), TraciError);
}

TEST(TraciParser, SumoErrorStatusCarriesCommandAndMessage) {
  TraciWriter w;
  status(w, kCmdSetVehicleVariable, kStatusError, "Vehicle 'x' is not known");
  TraciReader r(w.bytes().data(), w.bytes().size());
  try {
    read_status(r, kCmdSetVehicleVariable);
    FAIL();
  } catch (const TraciError& e) {
    EXPECT_EQ(e.command(), "vehicle.set");
    EXPECT_NE(std::string(e.what()).find("Vehicle 'x' is not known"), std::string::npos);
  }
  TraciWriter other;
  status(other, kCmdGetVersion, kStatusOk, "");
  TraciReader r2(other.bytes().data(), other.bytes().size());
  EXPECT_THROW(read_status(r2, kCmdSimStep), TraciError);  // status of another command
}

TEST(TraciParser, VersionReply) {
  TraciWriter w;
  status(w, kCmdGetVersion, kStatusOk, "");
  w.begin_command(kCmdGetVersion);
  w.i32(20);
  w.string("SUMO 1.15.0");
  w.end_command();
  TraciReader r(w.bytes().data(), w.bytes().size());
  const VersionInfo v = parse_version_reply(r);
  EXPECT_EQ(v.api_version, 20);
  EXPECT_EQ(v.identifier, "SUMO 1.15.0");
}

// Property: any byte string gives a parse or a TraciError. Mutations of a valid
// reply reach deep into the parser; pure random strings test the outer framing.
TEST(TraciParser, PropertyRandomAndMutatedBytesNeverCrash) {
  std::mt19937_64 rng(20231015);
  const auto valid = step_reply(4, "long-vehicle-id");
  int parsed = 0, rejected = 0;
  for (int iter = 0; iter < 60000; ++iter) {
    std::vector<std::uint8_t> b;
    if (iter % 4 == 0) {
      b.resize(rng() % 64);
      for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    } else {
      b = valid;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % b.size();
        switch (rng() % 5) {
          case 0:
            b[at] = static_cast<std::uint8_t>(rng());
            break;
          case 1:
            b[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
            break;
          case 2:
            b.resize(at);
            break;
          case 3:
            b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng()));
            break;
          default:
            b[at] = (rng() % 2) ? 0xff : 0x00;
            break;  // extreme lengths
        }
        if (b.empty()) break;
      }
    }
    try {
      parse_and_read(b);
      ++parsed;
    } catch (const TraciError&) {
      ++rejected;
    }
    // Get replies and version replies over the same bytes.
    try {
      TraciReader r(b.data(), b.size());
      parse_get_reply(r, kCmdGetVehicleVariable, kResponseGetVehicleVariable, kVarSpeed);
    } catch (const TraciError&) {
    }
    try {
      TraciReader r(b.data(), b.size());
      parse_version_reply(r);
    } catch (const TraciError&) {
    }
  }
  EXPECT_EQ(parsed + rejected, 60000);
  EXPECT_GT(rejected, 30000);  // most mutations break the framing and are caught
}

}  // namespace
}  // namespace coopsim::sim_bridge::traci
