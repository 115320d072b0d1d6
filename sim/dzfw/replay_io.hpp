// Host side of the firmware replays (tests/replay/replay_format.hpp, docs/firmware-replay.md):
// a recorder that appends one cycle record per step() (used by `dzfw --record` and
// `dzfw-replay generate`) and a reader of whole replay / outputs files. Host only (STL, stdio).
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "tests/replay/replay_format.hpp"

namespace dz::fwhost {

class ReplayRecorder {
 public:
  ReplayRecorder() = default;
  ReplayRecorder(const ReplayRecorder&) = delete;
  ReplayRecorder& operator=(const ReplayRecorder&) = delete;
  ~ReplayRecorder() { (void)close(); }

  // Creates the file: a provisional header (count 0) and the configuration record.
  bool open(const std::string& path, const replay::Cfg& cfg, std::string& err) {
    f_ = std::fopen(path.c_str(), "wb");
    if (f_ == nullptr) { err = "cannot create the replay file '" + path + "'"; return false; }
    count_ = 0;
    std::uint8_t h[replay::kHeaderBytes];
    replay::write_header(h, replay::kMagicReplay, 0);
    replay::Writer w(buf_.data() + 4, buf_.size() - 8);
    if (std::fwrite(h, 1, sizeof h, f_) != sizeof h || !replay::encode_config(cfg, w) || !put(w.size())) {
      err = "cannot write the replay file '" + path + "'";
      return false;
    }
    return true;
  }
  bool is_open() const { return f_ != nullptr; }

  // One cycle: the inputs step() received and what it returned (fw after the call).
  bool add(const replay::In& in, fw::Micros now, fw::Micros last_cycle_us, const fw::FwOutputs<float>& out,
           const fw::FwState<float>& fw) {
    if (f_ == nullptr || count_ >= replay::kMaxCyclesPerFile) return false;
    replay::Writer w(buf_.data() + 4, buf_.size() - 8);
    const replay::CycleOutputs o = replay::outputs_of(count_, out, fw);
    if (!replay::encode_cycle(count_, in, now, last_cycle_us, o, w) || !put(w.size())) return false;
    ++count_;
    return true;
  }

  // Writes the final count into the header and closes the file.
  bool close() {
    if (f_ == nullptr) return true;
    std::uint8_t h[replay::kHeaderBytes];
    replay::write_header(h, replay::kMagicReplay, count_);
    const bool ok = std::fseek(f_, 0, SEEK_SET) == 0 && std::fwrite(h, 1, sizeof h, f_) == sizeof h;
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    return ok && closed;
  }
  std::uint32_t count() const { return count_; }

 private:
  bool put(std::size_t n) {
    const std::size_t total = replay::frame_record(buf_.data(), n);
    return std::fwrite(buf_.data(), 1, total, f_) == total;
  }
  std::FILE* f_{nullptr};
  std::uint32_t count_{0};
  std::vector<std::uint8_t> buf_ = std::vector<std::uint8_t>(replay::kMaxReplayRecordBytes + 8);
};

// A whole file in memory, split into its records (payloads), after the header and CRC checks.
struct RecordFile {
  std::uint32_t count{0};
  std::vector<std::vector<std::uint8_t>> records;
};

// magic: kMagicReplay (count + 1 records: the configuration first) or kMagicOutputs (count).
inline bool read_records(const std::string& path, std::uint32_t magic, RecordFile& out, std::string& err) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) { err = "cannot open '" + path + "'"; return false; }
  std::vector<std::uint8_t> data;
  std::uint8_t chunk[65536];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) data.insert(data.end(), chunk, chunk + n);
  std::fclose(f);
  if (data.size() < replay::kHeaderBytes) { err = path + ": shorter than a header"; return false; }
  std::uint8_t h[replay::kHeaderBytes];
  std::copy(data.begin(), data.begin() + replay::kHeaderBytes, h);
  if (!replay::read_header(h, magic, out.count)) { err = path + ": bad header (magic, version or CRC)"; return false; }
  const std::size_t want = out.count + (magic == replay::kMagicReplay ? 1u : 0u);
  std::size_t pos = replay::kHeaderBytes;
  auto le32 = [&](std::size_t p) {
    return std::uint32_t(data[p]) | std::uint32_t(data[p + 1]) << 8 | std::uint32_t(data[p + 2]) << 16 |
           std::uint32_t(data[p + 3]) << 24;
  };
  for (std::size_t k = 0; k < want; ++k) {
    if (pos + 4 > data.size()) { err = path + ": truncated at record " + std::to_string(k); return false; }
    const std::uint32_t len = le32(pos);
    if (len > replay::kMaxReplayRecordBytes || pos + 8 + len > data.size()) {
      err = path + ": record " + std::to_string(k) + " too long or truncated";
      return false;
    }
    if (proto::crc32c(data.data() + pos + 4, len) != le32(pos + 4 + len)) {
      err = path + ": record CRC mismatch at record " + std::to_string(k);
      return false;
    }
    out.records.emplace_back(data.begin() + long(pos + 4), data.begin() + long(pos + 4 + len));
    pos += 8 + len;
  }
  if (pos != data.size()) { err = path + ": bytes after the last record"; return false; }
  return true;
}

}  // namespace dz::fwhost
