#include "sim/campaign/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace dz::sim {

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(long done) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.1 : 10.0)) return;
  last_ = now;
  draw(done, false);
}

void Progress::finish(long done) {
  if (quiet_) return;
  draw(done, true);
}

void Progress::draw(long done, bool final_line) {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = el > 0 ? double(done) / el : 0.0;
  const double eta = rate > 0 ? double(total_ - done) / rate : 0.0;
  const double frac = total_ > 0 ? double(done) / double(total_) : 1.0;
  if (tty_) {
    constexpr int kWidth = 30;
    char bar[kWidth + 1];
    const int fill = int(frac * kWidth);
    for (int i = 0; i < kWidth; ++i) bar[i] = i < fill ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r%s [%s] %ld/%ld runs  %.1f runs/s  ETA %4.0f s ", label_.c_str(), bar,
                 done, total_, rate, eta);
    if (final_line) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "%s: %ld/%ld runs (%.0f%%), %.1f runs/s, %s %.0f s\n", label_.c_str(),
                 done, total_, 100.0 * frac, rate, final_line ? "elapsed" : "ETA",
                 final_line ? el : eta);
  }
  std::fflush(stderr);
}

}  // namespace dz::sim
