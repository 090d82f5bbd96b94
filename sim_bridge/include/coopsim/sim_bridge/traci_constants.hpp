#pragma once
// The one table of TraCI protocol numbers coopsim uses (API version 20, SUMO 1.15),
// copied by meaning from SUMO's TraCIConstants.h: the high nibble of a command id is
// the operation (0xa get, 0xb get response, 0xc set, 0xd subscribe, 0xe subscription
// response), the low nibble the domain (4 vehicle, b simulation). Nothing else in
// coopsim may spell a TraCI number.
#include <cstdint>

namespace coopsim::sim_bridge::traci {

constexpr int kApiVersion = 20;  // SUMO 1.15

// --- Commands ---------------------------------------------------------------
constexpr std::uint8_t kCmdGetVersion = 0x00;
constexpr std::uint8_t kCmdSimStep = 0x02;
constexpr std::uint8_t kCmdSetOrder = 0x03;
constexpr std::uint8_t kCmdSlowDown = 0x14;  // a vehicle "set" variable
constexpr std::uint8_t kCmdClose = 0x7f;

constexpr std::uint8_t kCmdGetVehicleVariable = 0xa4;
constexpr std::uint8_t kResponseGetVehicleVariable = 0xb4;
constexpr std::uint8_t kCmdSetVehicleVariable = 0xc4;
constexpr std::uint8_t kCmdSubscribeVehicleVariable = 0xd4;
constexpr std::uint8_t kResponseSubscribeVehicleVariable = 0xe4;

constexpr std::uint8_t kCmdGetSimVariable = 0xab;
constexpr std::uint8_t kResponseGetSimVariable = 0xbb;
constexpr std::uint8_t kCmdSubscribeSimVariable = 0xdb;
constexpr std::uint8_t kResponseSubscribeSimVariable = 0xeb;

// Any variable-subscription response lies in this range (induction loop .. bus stop);
// context subscriptions (0x9X) are not used by coopsim and rejected by the parser.
constexpr std::uint8_t kResponseSubscribeFirst = 0xe0;
constexpr std::uint8_t kResponseSubscribeLast = 0xef;

// --- Status of a command -------------------------------------------------------
constexpr std::uint8_t kStatusOk = 0x00;
constexpr std::uint8_t kStatusNotImplemented = 0x01;
constexpr std::uint8_t kStatusError = 0xff;

// --- Data types ------------------------------------------------------------------
constexpr std::uint8_t kTypePosition2D = 0x01;
constexpr std::uint8_t kTypePosition3D = 0x03;
constexpr std::uint8_t kTypeRoadMapPosition = 0x04;
constexpr std::uint8_t kTypeLonLat = 0x00;
constexpr std::uint8_t kTypeLonLatAlt = 0x02;
constexpr std::uint8_t kTypeBoundingBox = 0x05;
constexpr std::uint8_t kTypePolygon = 0x06;
constexpr std::uint8_t kTypeUByte = 0x07;
constexpr std::uint8_t kTypeByte = 0x08;
constexpr std::uint8_t kTypeInteger = 0x09;
constexpr std::uint8_t kTypeDouble = 0x0b;
constexpr std::uint8_t kTypeString = 0x0c;
constexpr std::uint8_t kTypeStringList = 0x0e;
constexpr std::uint8_t kTypeCompound = 0x0f;
constexpr std::uint8_t kTypeDoubleList = 0x10;
constexpr std::uint8_t kTypeColor = 0x11;

// --- Vehicle variables -------------------------------------------------------------
constexpr std::uint8_t kVarSlope = 0x36;       // degrees, positive uphill
constexpr std::uint8_t kVarPosition3D = 0x39;  // front bumper centre, metres
constexpr std::uint8_t kVarSpeed = 0x40;       // m/s (also the setSpeed variable)
constexpr std::uint8_t kVarPosition = 0x42;    // front bumper centre, 2D
constexpr std::uint8_t kVarAngle = 0x43;       // degrees clockwise from north
constexpr std::uint8_t kVarLength = 0x44;
constexpr std::uint8_t kVarAccel = 0x46;
constexpr std::uint8_t kVarDecel = 0x47;
constexpr std::uint8_t kVarWidth = 0x4d;
constexpr std::uint8_t kVarType = 0x4f;
constexpr std::uint8_t kVarLaneId = 0x51;
constexpr std::uint8_t kVarLanePosition = 0x56;
constexpr std::uint8_t kVarSpeedMode = 0xb3;
constexpr std::uint8_t kVarHeight = 0xbc;

// --- Simulation variables ------------------------------------------------------------
constexpr std::uint8_t kVarTime = 0x66;  // seconds (double)
constexpr std::uint8_t kVarDepartedVehicleIds = 0x74;
constexpr std::uint8_t kVarArrivedVehicleIds = 0x7a;
constexpr std::uint8_t kVarMinExpectedVehicles = 0x7d;
constexpr std::uint8_t kVarCollidingVehicleCount = 0x80;
constexpr std::uint8_t kVarCollidingVehicleIds = 0x81;
constexpr std::uint8_t kVarCollisions = 0x23;  // compound: 9 typed fields per collision

// Subscription time window meaning "for the whole run" (SUMO's INVALID_DOUBLE_VALUE).
constexpr double kSubscribeBeginAlways = -1073741824.0;
constexpr double kSubscribeEndAlways = 1.0e300;

// Name of a command id for error messages ("simulationStep", ...).
const char* command_name(std::uint8_t command_id);

}  // namespace coopsim::sim_bridge::traci
