// Owned POSIX file descriptor (host only): closed on destruction, never copied.
#pragma once
#include <string>

namespace dz::hal::host {

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept;
  void reset(int fd = -1);
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// "what: strerror(errno) (ENAME)" for the current errno.
std::string errno_message(const char* what);
// Sets O_NONBLOCK on fd; false on failure (errno set).
bool set_nonblocking(int fd);

}  // namespace dz::hal::host
