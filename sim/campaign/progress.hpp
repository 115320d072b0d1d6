// Progress of a long campaign on stderr: a redrawn bar with rate and ETA on a terminal, plain
// periodic lines (every 10 s and at the end) when stderr is not a TTY (logs of batch engines).
#pragma once
#include <chrono>
#include <string>

namespace dz::sim {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet);
  void update(long done);  // cheap; redraws at most 10 times a second
  void finish(long done);

 private:
  void draw(long done, bool final_line);
  std::string label_;
  long total_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace dz::sim
