#include "hal/host/fd_stream.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace dz::hal::host {

Status FdByteStream::adopt(Fd fd, Kind kind) {
  kind_ = kind;
  if (!fd.valid() || !set_nonblocking(fd.get())) {
    error_ = errno_message("adopt");
    fd_.reset();
    return Status::IoError;
  }
  fd_ = std::move(fd);
  error_.clear();
  return Status::Ok;
}

Status FdByteStream::write(const std::uint8_t* data, std::size_t len, std::size_t& written) {
  written = 0;
  if (!fd_.valid()) return Status::Closed;
  if (data == nullptr && len != 0) return Status::InvalidArgument;
  if (len == 0) return Status::Ok;
  const ssize_t n = kind_ == Kind::Socket
                        ? ::send(fd_.get(), data, len, MSG_DONTWAIT | MSG_NOSIGNAL)
                        : ::write(fd_.get(), data, len);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Full;
    error_ = errno_message("write");
    if (errno == EPIPE || errno == ECONNRESET || errno == EIO) return Status::Closed;
    return Status::IoError;
  }
  if (n == 0) return Status::Full;
  written = static_cast<std::size_t>(n);
  return Status::Ok;
}

Status FdByteStream::read(std::uint8_t* buf, std::size_t cap, std::size_t& got) {
  got = 0;
  if (!fd_.valid()) return Status::Closed;
  if (buf == nullptr && cap != 0) return Status::InvalidArgument;
  if (cap == 0) return Status::Empty;
  const ssize_t n = ::read(fd_.get(), buf, cap);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Empty;
    error_ = errno_message("read");
    if (errno == ECONNRESET || errno == EIO) return Status::Closed;
    return Status::IoError;
  }
  if (n == 0) return Status::Closed;  // end of stream
  got = static_cast<std::size_t>(n);
  return Status::Ok;
}

Status TcpListener::open(const Ipv4Endpoint& local) {
  fd_.reset(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd_.valid()) {
    error_ = errno_message("socket(AF_INET, SOCK_STREAM)");
    return Status::IoError;
  }
  const int one = 1;
  ::setsockopt(fd_.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const sockaddr_in la = local.to_sockaddr();
  if (::bind(fd_.get(), reinterpret_cast<const sockaddr*>(&la), sizeof la) != 0 ||
      ::listen(fd_.get(), 1) != 0) {
    error_ = errno_message(("bind/listen " + local.to_string()).c_str());
    fd_.reset();
    return Status::IoError;
  }
  return Status::Ok;
}

Status TcpListener::accept(FdByteStream& out) {
  if (!fd_.valid()) return Status::Closed;
  Fd c(::accept4(fd_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
  if (!c.valid()) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::Empty;
    error_ = errno_message("accept");
    return Status::IoError;
  }
  const int one = 1;
  ::setsockopt(c.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return out.adopt(std::move(c), FdByteStream::Kind::Socket);
}

Status tcp_connect(const Ipv4Endpoint& peer, int timeout_ms, FdByteStream& out,
                   std::string& error) {
  Fd s(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!s.valid()) {
    error = errno_message("socket(AF_INET, SOCK_STREAM)");
    return Status::IoError;
  }
  const sockaddr_in pa = peer.to_sockaddr();
  if (::connect(s.get(), reinterpret_cast<const sockaddr*>(&pa), sizeof pa) != 0) {
    if (errno != EINPROGRESS) {
      error = errno_message(("connect " + peer.to_string()).c_str());
      return Status::IoError;
    }
    pollfd p{s.get(), POLLOUT, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    int soerr = 0;
    socklen_t len = sizeof soerr;
    if (r != 1 || ::getsockopt(s.get(), SOL_SOCKET, SO_ERROR, &soerr, &len) != 0 || soerr != 0) {
      errno = r == 0 ? ETIMEDOUT : soerr;
      error = errno_message(("connect " + peer.to_string()).c_str());
      return Status::IoError;
    }
  }
  const int one = 1;
  ::setsockopt(s.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return out.adopt(std::move(s), FdByteStream::Kind::Socket);
}

namespace {
bool make_raw(int fd) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return false;
  ::cfmakeraw(&t);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  return ::tcsetattr(fd, TCSANOW, &t) == 0;
}
}  // namespace

Status open_pty(FdByteStream& master, std::string& slave_path, std::string& error) {
  Fd m(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!m.valid() || ::grantpt(m.get()) != 0 || ::unlockpt(m.get()) != 0) {
    error = errno_message("posix_openpt");
    return Status::IoError;
  }
  char name[128];
  if (::ptsname_r(m.get(), name, sizeof name) != 0) {
    error = errno_message("ptsname_r");
    return Status::IoError;
  }
  if (!make_raw(m.get())) {
    error = errno_message("tcsetattr (pty master)");
    return Status::IoError;
  }
  slave_path = name;
  return master.adopt(std::move(m), FdByteStream::Kind::Tty);
}

Status open_tty(const std::string& path, FdByteStream& out, std::string& error) {
  Fd t(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!t.valid() || !make_raw(t.get())) {
    error = errno_message(("open " + path).c_str());
    return Status::IoError;
  }
  return out.adopt(std::move(t), FdByteStream::Kind::Tty);
}

}  // namespace dz::hal::host
