// Firmware replay image dz_fw_replay (docs/firmware-replay.md): the real executive step() of
// firmware/ in float, fed by a replay HAL. Command line (QEMU -append): "REPLAY.dzfr OUT.dzfo".
// Reads the configuration record and then one cycle record per step() through semihosting
// (tests/replay/replay_format.hpp), runs step(fw, cfg, in, now, last_cycle_us) with FwState,
// the configuration and the inputs in static storage, and writes one outputs record per cycle:
// the outputs, the instructions of step() (SysTick under -icount shift=0, 40 per tick) and the
// stack high-water mark of the cycle (the stack is repainted before each one). It also compares
// with the recorded outputs and prints the first mismatches; the host compares again
// (`dzfw-replay compare`). Exit: 0 every cycle equal, 1 parity mismatch, 2 bad command line /
// file / record, board codes for faults and heap use.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/target/board.hpp"
#include "hal/target/console.hpp"
#include "hal/target/faults.hpp"
#include "hal/target/runner_io.hpp"
#include "hal/target/semihosting.hpp"
#include "hal/target/systick.hpp"
#include "tests/replay/replay_format.hpp"

namespace {

using dz::target::Line;
namespace rp = dz::replay;

// Static storage: the firmware's whole state (~110 kB in float: the obstacle set, the search
// workspace, the sphere covers), its configuration, one cycle's inputs and the record buffers.
dz::fw::FwState<float> g_fw;
rp::Cfg g_cfg;
rp::In g_in;
std::uint8_t g_record[rp::kMaxReplayRecordBytes];
std::uint8_t g_out[256];

constexpr std::uint32_t kInstructionsPerTick = 40;  // mps2-an500, -icount shift=0 (docs/wcet.md)
constexpr std::uint32_t kMaxPrintedMismatches = 10;

std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

int fail(const char* what) {
  Line().str("fw_replay: ").str(what).put();
  return 2;
}

int fail_read(dz::target::RecordRead r) {
  switch (r) {
    case dz::target::RecordRead::TooLong: return fail("record longer than kMaxReplayRecordBytes");
    case dz::target::RecordRead::BadCrc: return fail("record CRC mismatch");
    default: return fail("truncated replay file");
  }
}

// The measured call: everything step() does, nothing of the replay HAL.
__attribute__((noinline)) dz::fw::FwOutputs<float> timed_step(dz::fw::Micros now, dz::fw::Micros last,
                                                              std::uint64_t& ticks) {
  const std::uint64_t t0 = dz::target::systick_now();
  const dz::fw::FwOutputs<float> o = dz::fw::step(g_fw, g_cfg, g_in, now, last);
  ticks = dz::target::systick_now() - t0;
  return o;
}

}  // namespace

int dz_main() {
  dz::target::enable_fault_handlers();
  dz::target::systick_start();
  static char cmd[1024];  // QEMU passes "KERNEL_PATH ARGS"
  const char* in_path = nullptr;
  const char* out_path = nullptr;
  if (!dz::target::sh_get_cmdline(cmd, sizeof cmd) || !dz::target::split_args(cmd, sizeof cmd, in_path, out_path))
    return fail("usage: -append \"REPLAY.dzfr OUT.dzfo\"");
  const std::int32_t in = dz::target::sh_open(in_path, dz::target::kShModeReadBinary);
  if (in < 0) return fail("cannot open the replay file");
  std::uint8_t header[rp::kHeaderBytes];
  std::uint32_t count = 0;
  if (!dz::target::read_exact(in, header, sizeof header) || !rp::read_header(header, rp::kMagicReplay, count))
    return fail("bad replay file header (magic, version or CRC)");
  std::uint32_t len = 0;
  dz::target::RecordRead rr = dz::target::read_record(in, g_record, sizeof g_record, len);
  if (rr != dz::target::RecordRead::Ok) return fail_read(rr);
  rp::Reader cr(g_record, len);
  if (!rp::decode_config(cr, g_cfg)) return fail("malformed configuration record");
  const std::int32_t out = dz::target::sh_open(out_path, dz::target::kShModeWriteBinary);
  if (out < 0) return fail("cannot open the outputs file");
  rp::write_header(header, rp::kMagicOutputs, count);
  if (!dz::target::write_exact(out, header, sizeof header)) return fail("cannot write the outputs file");

  std::uint32_t mismatches = 0;
  std::uint64_t max_instr = 0, sum_instr = 0, selftest_instr = 0;
  std::size_t max_stack = 0;
  for (std::uint32_t k = 0; k < count; ++k) {  // bound: kMaxCyclesPerFile (read_header)
    rr = dz::target::read_record(in, g_record, sizeof g_record, len);
    if (rr != dz::target::RecordRead::Ok) return fail_read(rr);
    rp::Reader rd(g_record, len);
    dz::fw::Micros now = 0, last = 0;
    rp::CycleOutputs expected;
    if (!rp::decode_cycle(rd, g_in, now, last, expected) || expected.index != k)
      return fail("malformed cycle record");
    const bool selftest = g_fw.state == dz::fw::SafetyState::Selftest;
    dz::target::stack_repaint();
    std::uint64_t ticks = 0;
    const dz::fw::FwOutputs<float> o = timed_step(now, last, ticks);
    const std::size_t stack = dz::target::stack_high_water();
    rp::CycleOutputs got = rp::outputs_of(k, o, g_fw);
    got.instructions = static_cast<std::uint32_t>(ticks * kInstructionsPerTick);
    got.stack_bytes = static_cast<std::uint32_t>(stack);
    if (selftest) {
      if (got.instructions > selftest_instr) selftest_instr = got.instructions;
    } else if (got.instructions > max_instr) {
      max_instr = got.instructions;
    }
    sum_instr += got.instructions;
    if (stack > max_stack) max_stack = stack;
    if (!rp::parity_equal(got, expected)) {
      if (mismatches < kMaxPrintedMismatches)
        Line().str("fw_replay: MISMATCH cycle ").dec(k).str(" state ").dec(got.state).str("/")
            .dec(expected.state).str(" delta ").hex(bits(got.delta)).str("/").hex(bits(expected.delta))
            .str(" delta1 ").hex(bits(got.delta1)).str("/").hex(bits(expected.delta1)).put();
      ++mismatches;
    }
    rp::Writer w(g_out + 4, sizeof g_out - 8);
    if (!rp::encode_result(got, w)) return fail("outputs encoding overflow");
    const std::size_t n = rp::frame_record(g_out, w.size());
    if (!dz::target::write_exact(out, g_out, n)) return fail("cannot write an outputs record");
  }
  dz::target::sh_close(in);
  dz::target::sh_close(out);
  Line().str("fw_replay: ").dec(count).str(" cycles, ").dec(mismatches)
      .str(" parity mismatches, instructions per step() max ").dec(max_instr).str(" mean ")
      .dec(count > 0 ? sum_instr / count : 0).str(" SELFTEST ").dec(selftest_instr).put();
  Line().str("fw_replay: stack high water max ").dec(max_stack).str(" B of ")
      .dec(dz::target::stack_size()).put();
  return mismatches == 0 ? 0 : 1;
}
