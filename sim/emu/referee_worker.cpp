#include "sim/emu/referee_worker.hpp"

namespace dz::emu {

RefereeWorker::RefereeWorker(const sim::Referee& referee, std::FILE* trace)
    : referee_(referee), trace_(trace), th_([this] { run(); }) {}

RefereeWorker::~RefereeWorker() { finish(); }

void RefereeWorker::push(const RefereeSample& s) {
  {
    std::lock_guard<std::mutex> l(m_);
    q_.push_back(s);
    if (q_.size() > max_backlog_) max_backlog_ = q_.size();
  }
  cv_.notify_one();
}

void RefereeWorker::finish() {
  {
    std::lock_guard<std::mutex> l(m_);
    done_ = true;
  }
  cv_.notify_one();
  if (th_.joinable()) th_.join();
}

void RefereeWorker::run() {
  for (;;) {
    RefereeSample s;
    {
      std::unique_lock<std::mutex> l(m_);
      cv_.wait(l, [this] { return done_ || !q_.empty(); });
      if (q_.empty()) return;  // done and drained
      s = q_.front();
      q_.pop_front();
    }
    judge(referee_, s, tally_);
    if (trace_) write_trace_row(trace_, s.row);
  }
}

}  // namespace dz::emu
