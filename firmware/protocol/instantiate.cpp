// Compiles every protocol and black-channel header with the safety flags (host and Cortex-M7)
// and instantiates each codec, so that every template is checked under -Werror.
#include "firmware/black_channel/link_diag.hpp"
#include "firmware/black_channel/receiver.hpp"
#include "firmware/protocol/can_fd.hpp"
#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/crc32c.hpp"
#include "firmware/protocol/diagnostics.hpp"
#include "firmware/protocol/human_frame.hpp"
#include "firmware/protocol/quantize.hpp"
#include "firmware/protocol/reject.hpp"
#include "firmware/protocol/robot_link.hpp"

namespace dz::proto {
template class CobsDeframer<64>;
template std::size_t encode_pdu(const Header&, const RobotStatePdu&, std::uint8_t*, std::size_t);
template std::size_t encode_pdu(const Header&, const SpeedCommandPdu&, std::uint8_t*, std::size_t);
template std::size_t encode_pdu(const Header&, const HumanFramePdu&, std::uint8_t*, std::size_t);
template std::size_t encode_pdu(const Header&, const DiagnosticsPdu&, std::uint8_t*, std::size_t);
template Reject decode_pdu(const std::uint8_t*, std::size_t, Header&, RobotStatePdu&);
template Reject decode_pdu(const std::uint8_t*, std::size_t, Header&, SpeedCommandPdu&);
template Reject decode_pdu(const std::uint8_t*, std::size_t, Header&, HumanFramePdu&);
template Reject decode_pdu(const std::uint8_t*, std::size_t, Header&, DiagnosticsPdu&);
template Reject add_shape(HumanFramePdu&, ShapeKind, std::uint8_t, std::uint8_t, const float (*)[3],
                          std::size_t, float);
template Reject add_shape(HumanFramePdu&, ShapeKind, std::uint8_t, std::uint8_t,
                          const double (*)[3], std::size_t, double);
template std::uint16_t delta_to_wire_down(float);
template std::uint16_t delta_to_wire_down(double);
template float radius_from_wire<float>(std::uint32_t);
template double radius_from_wire<double>(std::uint32_t);
template float speed_from_wire<float>(std::int32_t);
template double speed_from_wire<double>(std::int32_t);
}  // namespace dz::proto

namespace dz::bc {
template proto::Reject receive(LinkRx&, const std::uint8_t*, std::size_t, std::uint64_t, Header&,
                               proto::RobotStatePdu&);
template proto::Reject receive(LinkRx&, const std::uint8_t*, std::size_t, std::uint64_t, Header&,
                               proto::HumanFramePdu&);
template proto::Reject receive(LinkRx&, const std::uint8_t*, std::size_t, std::uint64_t, Header&,
                               proto::SpeedCommandPdu&);
template struct RxTable<2>;
}  // namespace dz::bc
