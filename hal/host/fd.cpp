#include "hal/host/fd.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dz::hal::host {

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    reset(o.fd_);
    o.fd_ = -1;
  }
  return *this;
}

void Fd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

std::string errno_message(const char* what) {
  const int e = errno;
  std::string name;
  switch (e) {
    case EAFNOSUPPORT:
      name = "EAFNOSUPPORT";
      break;
    case EPROTONOSUPPORT:
      name = "EPROTONOSUPPORT";
      break;
    case EACCES:
      name = "EACCES";
      break;
    case EPERM:
      name = "EPERM";
      break;
    case ENODEV:
      name = "ENODEV";
      break;
    case EADDRINUSE:
      name = "EADDRINUSE";
      break;
    case ECONNREFUSED:
      name = "ECONNREFUSED";
      break;
    case ETIMEDOUT:
      name = "ETIMEDOUT";
      break;
    case EINVAL:
      name = "EINVAL";
      break;
    default:
      name = "errno " + std::to_string(e);
      break;
  }
  return std::string(what) + ": " + std::strerror(e) + " (" + name + ")";
}

bool set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

}  // namespace dz::hal::host
