// Non-blocking byte streams (host only): TCP sockets and pseudo-terminals as a ByteStream.
#pragma once
#include <string>

#include "hal/api/byte_stream.hpp"
#include "hal/host/fd.hpp"
#include "hal/host/ipv4.hpp"

namespace dz::hal::host {

// Any non-blocking stream descriptor. One read(2)/send(2) per call.
class FdByteStream final : public ByteStream {
 public:
  enum class Kind { Socket, Tty };
  // Takes ownership of `fd` (made non-blocking).
  Status adopt(Fd fd, Kind kind);
  void close() { fd_.reset(); }
  bool is_open() const { return fd_.valid(); }
  int fd() const { return fd_.get(); }
  const std::string& error() const { return error_; }

  // Ok (written in [1, len]); Full (EAGAIN); Closed (EPIPE/ECONNRESET/EIO or not open); IoError.
  Status write(const std::uint8_t* data, std::size_t len, std::size_t& written) override;
  // Ok (got in [1, cap]); Empty (EAGAIN); Closed (end of stream, ECONNRESET, EIO on a pty whose
  // other side is closed); IoError.
  Status read(std::uint8_t* buf, std::size_t cap, std::size_t& got) override;

 private:
  Fd fd_;
  Kind kind_ = Kind::Socket;
  std::string error_;
};

// A listening TCP socket (setup): bind `local` (port 0 picks a free one), listen, accept.
class TcpListener {
 public:
  Status open(const Ipv4Endpoint& local);
  Ipv4Endpoint local() const { return local_endpoint(fd_.get()); }
  // One accept4(2), non-blocking: Ok (out adopted), Empty (no pending connection), IoError.
  Status accept(FdByteStream& out);
  const std::string& error() const { return error_; }

 private:
  Fd fd_;
  std::string error_;
};

// Setup: connects to `peer`, waiting at most `timeout_ms` (outside the cycle); TCP_NODELAY.
Status tcp_connect(const Ipv4Endpoint& peer, int timeout_ms, FdByteStream& out, std::string& error);

// Setup: opens a pseudo-terminal in raw mode (8 data bits, no echo, no line editing). `master`
// is the side this process keeps; `slave_path` (e.g. a /dev/pts name) is what the peer opens
// as its serial port.
Status open_pty(FdByteStream& master, std::string& slave_path, std::string& error);
// Opens a tty path (e.g. the slave of open_pty, or a real serial port) in raw mode.
Status open_tty(const std::string& path, FdByteStream& out, std::string& error);

}  // namespace dz::hal::host
