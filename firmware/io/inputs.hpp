// Decoded inputs and outputs of one firmware cycle: what the black-channel receivers hand the
// executive after decoding (docs/firmware.md, "Cycle"). The wire formats are docs/protocol.md's;
// these structs are the firmware-side view, so the cycle logic does not depend on byte layouts.
// Time is integer microseconds of the safety unit's monotonic clock, passed in by the caller.
#pragma once
#include <cstddef>
#include <cstdint>

#include "safety/core/capacities.hpp"
#include "safety/core/vec.hpp"

namespace dz::fw {

// Human shapes per HumanFrame and vertices per polytope the firmware accepts (capacities of the
// vision link). WCET: channel 1 and channel 2 are linear in kFwMaxHumanShapes.
inline constexpr std::size_t kFwMaxHumanShapes = 32;
inline constexpr std::size_t kFwMaxPolytopeVertices = 16;
static_assert(kFwMaxHumanShapes <= kMaxShapes, "the core's obstacle set holds every shape");
static_assert(kFwMaxHumanShapes * kFwMaxPolytopeVertices <= kMaxObstacleVertices,
              "the core's vertex pool holds every polytope");

using Micros = std::uint64_t;  // us, monotonic

enum class HumanShapeKind : std::uint8_t { Sphere = 0, Capsule = 1, Polytope = 2 };
enum class SensorStatus : std::uint8_t { Ok = 0, Degraded = 1, Blind = 2 };

// One shape of the human in the robot base frame (m), NOT inflated: the firmware adds the
// human-motion margin. Sphere: centre a, radius r. Capsule: segment a-b, radius r.
// Polytope: convex hull of v[0..n_vertices) inflated by r (docs/protocol.md: its inflation, may be 0).
template <class S>
struct HumanShape {
  HumanShapeKind kind{HumanShapeKind::Sphere};
  Vec3<S> a{Vec3<S>::Zero()};
  Vec3<S> b{Vec3<S>::Zero()};
  S r{0};
  std::uint8_t n_vertices{0};
  Vec3<S> v[kFwMaxPolytopeVertices];
  std::uint8_t person_id{0};
  std::uint8_t part_id{0};
  HumanShape() {
    for (std::size_t i = 0; i < kFwMaxPolytopeVertices; ++i) v[i].setZero();  // bound: kFwMaxPolytopeVertices
  }
};

// Result of the receiver for one link this cycle (the black-channel verdict, docs/protocol.md).
enum class RxVerdict : std::uint8_t {
  None = 0,      // nothing arrived this cycle
  Accepted = 1,  // a PDU passed every check; the decoded fields below are valid
  Rejected = 2,  // something arrived and was refused (CRC, sequence, connection ID, ...)
};

template <class S>
struct HumanFrameIn {
  RxVerdict rx{RxVerdict::None};
  std::uint8_t reject_reason{0};  // receiver's reason code when rx == Rejected
  std::uint8_t crc_rejects{0};    // CRC rejects among every PDU received this cycle (0: derive
                                  // one from rx/reject_reason; crc_rate.hpp)
  std::uint32_t seq{0};
  bool resync{false};             // the receiver resynchronised on this PDU (after its watchdog
                                  // or a new session): sequence continuity restarts here
  Micros latency_us{0};           // capture-to-send latency reported by the vision unit
  SensorStatus status{SensorStatus::Blind};
  std::size_t n_shapes{0};
  HumanShape<S> shapes[kFwMaxHumanShapes];
};

enum class ControllerStatus : std::uint8_t { Ok = 0, Stopped = 1, Fault = 2 };

template <class S>
struct RobotStateIn {
  RxVerdict rx{RxVerdict::None};
  std::uint8_t reject_reason{0};
  std::uint8_t crc_rejects{0};  // as HumanFrameIn::crc_rejects
  std::uint32_t seq{0};
  bool resync{false};    // as HumanFrameIn::resync
  std::size_t n_joints{0};
  S q[kMaxJoints]{};     // rad
  S qd_n[kMaxJoints]{};  // rad/s at delta = 1
  ControllerStatus controller{ControllerStatus::Ok};
  S delta_applied{0};    // the delta the controller says it applies
  Micros robot_time_us{0};  // controller's own timestamp of q
};

// Explicit reset request (from the integrator's HMI through the robot link or a service port).
struct ResetRequestIn {
  bool present{false};
  std::uint32_t nonce{0};
  std::uint32_t token{0};
};

template <class S>
struct CycleInputs {
  RobotStateIn<S> robot;
  HumanFrameIn<S> vision;
  ResetRequestIn reset;
};

enum class StopCategory : std::uint8_t { None = 0xFF, Cat0 = 0, Cat1 = 1, Cat2 = 2 };

template <class S>
struct SpeedCommandOut {
  S delta{0};
  bool stop_request{true};
  StopCategory category{StopCategory::Cat1};
  std::uint8_t safety_state{0};
  std::uint16_t diag_code{0};
  std::uint32_t echo_robot_seq{0};
};

}  // namespace dz::fw
