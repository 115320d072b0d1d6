// The test vectors of docs/protocol.md appendix A, built from their decoded values. Used by
// the generator (protocol_vectors: prints the appendix) and by test_vectors (decodes the
// committed hex of vectors_hex.inc, which must equal both the encoding and the document).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reset_request.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "tests/protocol/pdu_test_util.hpp"

namespace dz::proto::vectors {

struct Vector {
  std::string name;
  std::string decoded;  // human-readable decoded values (markdown)
  std::vector<std::uint8_t> bytes;
};

inline Header hdr(std::uint16_t conn, std::uint32_t seq, std::uint32_t ts, std::uint16_t session) {
  return testing::test_header(PduType::RobotState, seq, ts, conn, session);  // type set by encode
}

template <class T>
std::vector<std::uint8_t> enc(const Header& h, const T& p) {
  return testing::encode(h, p);
}

inline std::string hdr_text(const Header& h) {
  return "connection_id " + std::to_string(h.connection_id) + ", sequence " +
         std::to_string(h.sequence) + ", timestamp_us " + std::to_string(h.timestamp_us) +
         ", session_id " + std::to_string(h.session_id);
}

std::vector<Vector> robot_state_vectors();
std::vector<Vector> speed_command_vectors();
std::vector<Vector> human_frame_vectors();
std::vector<Vector> diagnostics_vectors();
std::vector<Vector> reset_request_vectors();

inline std::vector<Vector> all() {
  std::vector<Vector> v;
  for (auto* f : {robot_state_vectors, speed_command_vectors, human_frame_vectors,
                  diagnostics_vectors, reset_request_vectors}) {
    for (auto& x : f()) v.push_back(x);
  }
  return v;
}

inline std::string hex(const std::vector<std::uint8_t>& b) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (auto x : b) {
    s += d[x >> 4];
    s += d[x & 15];
  }
  return s;
}

}  // namespace dz::proto::vectors
