// Host transports from one-line specifications (dzfw options, emulators, tools):
//   udp:LOCAL>PEER          datagrams, bound to LOCAL, connected to PEER   (DatagramTransport)
//   udp:LOCAL               datagrams, receive only (send answers InvalidArgument)
//   cannelloni:LOCAL>PEER   CAN frames in cannelloni v2 datagrams          (CanTransport)
//   socketcan:IFACE         SocketCAN raw CAN FD socket, e.g. socketcan:vcan0 (CanTransport)
//   tcp-listen:LOCAL        TCP, accepts one connection (ByteStream; accept with poll_accept)
//   tcp:PEER                TCP, connects to PEER                           (ByteStream)
//   tty:PATH                serial port or pty slave in raw mode            (ByteStream)
//   pty                     a new pseudo-terminal; slave_path() is what the peer opens
// LOCAL / PEER are a.b.c.d:port (port 0 in LOCAL: the kernel picks one). Host only.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "hal/api/byte_stream.hpp"
#include "hal/api/can.hpp"
#include "hal/api/can_over_datagram.hpp"
#include "hal/api/datagram.hpp"
#include "hal/host/fd_stream.hpp"
#include "hal/host/ipv4.hpp"
#include "hal/host/socketcan.hpp"
#include "hal/host/udp_socket.hpp"

namespace dz::hal::host {

struct TransportSpec {
  enum class Kind { Udp, Cannelloni, SocketCan, TcpListen, Tcp, Tty, Pty };
  Kind kind = Kind::Udp;
  Ipv4Endpoint local;                // Udp, Cannelloni, TcpListen
  std::optional<Ipv4Endpoint> peer;  // Udp (optional), Cannelloni, Tcp
  std::string name;                  // SocketCan interface, Tty path
};

// Parses one specification; nullopt with `error` set to one line saying what is wrong.
std::optional<TransportSpec> parse_transport_spec(const std::string& text, std::string& error);

// A datagram link opened from a spec of kind Udp.
class HostDatagramLink {
 public:
  Status open(const TransportSpec& spec, std::string& error);
  DatagramTransport& transport() { return udp_; }
  UdpSocket& socket() { return udp_; }

 private:
  UdpSocket udp_;
};

// A CAN link opened from a spec of kind Cannelloni or SocketCan.
class HostCanLink {
 public:
  Status open(const TransportSpec& spec, std::string& error);
  // Valid after a successful open().
  CanTransport& transport() { return over_ ? static_cast<CanTransport&>(*over_) : socketcan_; }
  // The UDP socket of a cannelloni link (nullptr for SocketCAN).
  UdpSocket* udp() { return over_ ? &udp_ : nullptr; }

 private:
  UdpSocket udp_;
  std::unique_ptr<CanOverDatagram> over_;
  SocketCan socketcan_;
};

// A byte stream opened from a spec of kind TcpListen, Tcp, Tty or Pty.
class HostStreamLink {
 public:
  // Tcp waits at most `connect_timeout_ms` (setup, outside the cycle).
  Status open(const TransportSpec& spec, std::string& error, int connect_timeout_ms = 2000);
  // TcpListen: takes a pending connection (Ok), Empty if none yet; Ok at once for other kinds or
  // once connected. Non-blocking: call it every cycle until Ok.
  Status poll_accept();
  ByteStream& transport() { return stream_; }
  FdByteStream& stream() { return stream_; }
  const std::string& slave_path() const { return slave_path_; }  // Pty
  Ipv4Endpoint listening() const { return listener_.local(); }   // TcpListen

 private:
  FdByteStream stream_;
  TcpListener listener_;
  bool listening_ = false;
  std::string slave_path_;
};

}  // namespace dz::hal::host
