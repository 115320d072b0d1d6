// Compiles every protocol header with the safety flags (host and Cortex-M7).
#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/crc32c.hpp"
#include "firmware/protocol/reject.hpp"

namespace dz::proto {
template class CobsDeframer<64>;
}  // namespace dz::proto
