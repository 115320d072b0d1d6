// Compiles every hal/api header (and instantiates the templates) under the safety flags.
#include "hal/api/byte_stream.hpp"
#include "hal/api/can.hpp"
#include "hal/api/can_over_datagram.hpp"
#include "hal/api/cannelloni.hpp"
#include "hal/api/cobs_link.hpp"
#include "hal/api/datagram.hpp"
#include "hal/api/memory_transports.hpp"
#include "hal/api/ring.hpp"
#include "hal/api/status.hpp"
#include "hal/api/time.hpp"

namespace dz::hal {
template class Ring<std::uint8_t, 16>;
template class MemoryCanEndpoint<4>;
template class MemoryDatagramEndpoint<2, 256>;
template class MemoryStreamEndpoint<64>;
template class MemoryPair<MemoryCanEndpoint<4>, Ring<CanFrame, 4>>;
template class CobsLink<256>;
}  // namespace dz::hal

// Emits the non-template inline code too (odr-used), so that it is compiled for the target.
namespace dz::hal {
Status check_can_over_datagram(DatagramTransport& link, CanFrame& frame) {
  CanOverDatagram can(link);
  Status s = can.send(frame);
  if (s == Status::Ok) s = can.flush();
  if (s == Status::Ok) s = can.receive(frame);
  return s;
}
Status check_clock(ManualClock& clock, MonotonicTime& t) { return clock.now(t); }
}  // namespace dz::hal
