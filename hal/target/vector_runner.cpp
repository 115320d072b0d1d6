// Certification-vector runner image (docs/vectors.md). Command line (QEMU -append):
//   "VECTORS.dzv RESULTS.dzr"
// Reads every vector record through semihosting, checks its CRC, runs the float core
// (tests/vectors/vector_run.hpp, the same source as the host exporter), and writes one result record
// per vector: the result fields plus the instructions of the delta computation (SysTick under
// -icount shift=0: 40 instructions per tick) and the stack high-water mark of that vector (the
// stack is repainted before each one). The host compares (`dz vectors compare`). It also
// compares on the target and prints the first mismatches. Exit: 0 all vectors run and equal,
// 1 parity mismatch, 2 bad command line / file / record, board codes for faults and heap use.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/faults.hpp"
#include "hal/target/runner_io.hpp"
#include "hal/target/semihosting.hpp"
#include "hal/target/systick.hpp"
#include "tests/vectors/vector_format.hpp"
#include "tests/vectors/vector_run.hpp"

namespace {

using dz::target::Line;
namespace vec = dz::vec;

// Static storage: the obstacle set (~60 kB), the search workspace (~21 kB, the warm-start tables),
// one decoded vector and one record buffer.
dz::ObstacleSet<float> g_set;
dz::SearchWorkspace g_ws;
vec::VectorInput g_input;
std::uint8_t g_record[vec::kMaxRecordBytes];
std::uint8_t g_out[512];

constexpr std::uint32_t kInstructionsPerTick = 40;  // mps2-an500, -icount shift=0 (docs/wcet.md)
constexpr std::size_t kMaxPrintedMismatches = 10;

struct SysTickTimer {
  std::uint64_t t0{0}, ticks{0};
  void start() { t0 = dz::target::systick_now(); }
  void stop() { ticks = dz::target::systick_now() - t0; }
};

std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

int fail(const char* what) {
  Line().str("vector_runner: ").str(what).put();
  return 2;
}

}  // namespace

int dz_main() {
  dz::target::enable_fault_handlers();
  dz::target::systick_start();
  static char cmd[1024];  // QEMU passes "KERNEL_PATH ARGS"
  const char* in_path = nullptr;
  const char* out_path = nullptr;
  if (!dz::target::sh_get_cmdline(cmd, sizeof cmd) || !dz::target::split_args(cmd, sizeof cmd, in_path, out_path))
    return fail("usage: -append \"VECTORS.dzv RESULTS.dzr\"");
  const std::int32_t in = dz::target::sh_open(in_path, dz::target::kShModeReadBinary);
  if (in < 0) return fail("cannot open the vector file");
  std::uint8_t header[vec::kHeaderBytes];
  std::uint32_t count = 0;
  if (!dz::target::read_exact(in, header, sizeof header) || !vec::read_header(header, vec::kMagicVectors, count))
    return fail("bad vector file header (magic, version or CRC)");
  const std::int32_t out = dz::target::sh_open(out_path, dz::target::kShModeWriteBinary);
  if (out < 0) return fail("cannot open the result file");
  vec::write_header(header, vec::kMagicResults, count);
  if (!dz::target::write_exact(out, header, sizeof header)) return fail("cannot write the result file");

  std::uint32_t mismatches = 0;
  std::uint64_t max_instr = 0, sum_instr = 0;
  std::size_t max_stack = 0;
  for (std::uint32_t k = 0; k < count; ++k) {  // bound: kMaxVectorsPerFile (read_header)
    std::uint32_t len = 0;
    const dz::target::RecordRead rr = dz::target::read_record(in, g_record, sizeof g_record, len);
    if (rr == dz::target::RecordRead::Truncated) return fail("truncated vector file");
    if (rr == dz::target::RecordRead::TooLong) return fail("record longer than kMaxRecordBytes");
    if (rr == dz::target::RecordRead::BadCrc) return fail("record CRC mismatch");
    vec::Reader rd(g_record, len);
    vec::VectorResult expected;
    if (!vec::decode_vector(rd, g_input, expected)) return fail("malformed vector record");

    dz::target::stack_repaint();
    SysTickTimer timer;
    vec::VectorResult got = vec::run_vector(g_input, g_set, g_ws, timer);
    const std::size_t stack = dz::target::stack_high_water();
    got.instructions = static_cast<std::uint32_t>(timer.ticks * kInstructionsPerTick);
    got.stack_bytes = static_cast<std::uint32_t>(stack);
    if (got.instructions > max_instr) max_instr = got.instructions;
    sum_instr += got.instructions;
    if (stack > max_stack) max_stack = stack;
    if (!vec::parity_equal(got, expected)) {
      if (mismatches < kMaxPrintedMismatches)
        Line().str("vector_runner: MISMATCH vector ").dec(got.id).str(" delta bits got ")
            .hex(bits(got.delta)).str(" want ").hex(bits(expected.delta)).put();
      ++mismatches;
    }
    vec::Writer w(g_out + 4, sizeof g_out - 8);
    if (!vec::encode_result(got, w)) return fail("result encoding overflow");
    const std::uint32_t n = static_cast<std::uint32_t>(w.size());
    const std::uint32_t crc = dz::proto::crc32c(g_out + 4, n);
    for (int b = 0; b < 4; ++b) {  // bound: 4
      g_out[b] = static_cast<std::uint8_t>(n >> (8 * b));
      g_out[4 + n + static_cast<std::uint32_t>(b)] = static_cast<std::uint8_t>(crc >> (8 * b));
    }
    if (!dz::target::write_exact(out, g_out, n + 8)) return fail("cannot write a result record");
  }
  dz::target::sh_close(in);
  dz::target::sh_close(out);
  Line().str("vector_runner: ").dec(count).str(" vectors, ").dec(mismatches)
      .str(" parity mismatches, instructions per delta max ").dec(max_instr).str(" mean ")
      .dec(count > 0 ? sum_instr / count : 0).str(", stack high water max ").dec(max_stack)
      .str(" B of ").dec(dz::target::stack_size()).put();
  return mismatches == 0 ? 0 : 1;
}
