// hal/host: UDP (non-blocking, whole datagrams, errors), CAN over UDP end to end between two
// in-process endpoints on 127.0.0.1 (cannelloni v2), TCP and pseudo-terminal streams carrying
// COBS frames (full buffers, partial writes), SocketCAN frame conversion, the POSIX clock.
// Only 127.0.0.1, ports picked free by the kernel; every wait is bounded (kWaitMs).
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "firmware/protocol/can_fd.hpp"
#include "firmware/protocol/codec.hpp"
#include "firmware/protocol/robot_link.hpp"
#include "hal/api/can_over_datagram.hpp"
#include "hal/api/cobs_link.hpp"
#include "hal/host/fd_stream.hpp"
#include "hal/host/posix_clock.hpp"
#include "hal/host/socketcan.hpp"
#include "hal/host/udp_socket.hpp"

namespace dz::hal::host {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr int kWaitMs = 2000;  // longest a test waits for loopback data to arrive
const Ipv4Endpoint kAnyLoopbackPort{kLoopback, 0};

// Calls f() until it returns something other than Empty, polling `fd` in between, for at most
// kWaitMs. Returns f()'s last answer.
template <typename F>
Status until_not_empty(int fd, F f) {
  Status s = f();
  for (int waited = 0; s == Status::Empty && waited < kWaitMs; ++waited) {  // bound: kWaitMs
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, 1);
    s = f();
  }
  return s;
}

struct UdpPair {
  UdpSocket a, b;
  UdpPair() {
    EXPECT_EQ(a.open(kAnyLoopbackPort, std::nullopt), Status::Ok) << a.error();
    EXPECT_EQ(b.open(kAnyLoopbackPort, a.local()), Status::Ok) << b.error();
    EXPECT_EQ(a.connect(b.local()), Status::Ok) << a.error();
  }
};

TEST(Ipv4, ParsesAndPrints) {
  const auto e = parse_ipv4_endpoint("127.0.0.1:20000");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->addr, kLoopback);
  EXPECT_EQ(e->port, 20000);
  EXPECT_EQ(e->to_string(), "127.0.0.1:20000");
  for (const char* bad : {"127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "1.2.3:4", "x:1",
                          "127.0.0.1:2a", "127.0.0.1:1234567"})
    EXPECT_FALSE(parse_ipv4_endpoint(bad)) << bad;
}

TEST(Udp, WholeDatagramsBothWaysNonBlocking) {
  UdpPair p;
  std::uint8_t buf[kMaxDatagramBytes];
  std::size_t n = 0;
  EXPECT_EQ(p.b.receive(buf, sizeof buf, n), Status::Empty);  // nothing yet: returns at once
  const Bytes d1(kMaxDatagramBytes, 0xA5);
  const Bytes d2 = {1, 2, 3};
  ASSERT_EQ(p.a.send(d1.data(), d1.size()), Status::Ok);
  ASSERT_EQ(p.a.send(d2.data(), d2.size()), Status::Ok);
  ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return p.b.receive(buf, sizeof buf, n); }), Status::Ok);
  EXPECT_EQ(Bytes(buf, buf + n), d1);
  ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return p.b.receive(buf, sizeof buf, n); }), Status::Ok);
  EXPECT_EQ(Bytes(buf, buf + n), d2);
  ASSERT_EQ(p.b.send(d2.data(), d2.size()), Status::Ok);
  ASSERT_EQ(until_not_empty(p.a.fd(), [&] { return p.a.receive(buf, sizeof buf, n); }), Status::Ok);
  EXPECT_EQ(Bytes(buf, buf + n), d2);
}

TEST(Udp, TooLargeIsRefusedOrDroppedWhole) {
  UdpPair p;
  const Bytes big(kMaxDatagramBytes + 1, 1);
  EXPECT_EQ(p.a.send(big.data(), big.size()), Status::TooLarge);
  const Bytes d(100, 7);
  const Bytes next = {9};
  ASSERT_EQ(p.a.send(d.data(), d.size()), Status::Ok);
  ASSERT_EQ(p.a.send(next.data(), next.size()), Status::Ok);
  std::uint8_t small[50];
  std::size_t n = 99;
  ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return p.b.receive(small, sizeof small, n); }),
            Status::TooLarge);
  EXPECT_EQ(n, 0u);
  ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return p.b.receive(small, sizeof small, n); }),
            Status::Ok);
  EXPECT_EQ(Bytes(small, small + n), next);  // the long one was dropped whole, not cut
}

TEST(Udp, ErrorsAreReported) {
  UdpSocket s;
  std::uint8_t b[4] = {};
  std::size_t n = 0;
  EXPECT_EQ(s.send(b, 4), Status::Closed);  // never opened
  EXPECT_EQ(s.receive(b, 4, n), Status::Closed);
  ASSERT_EQ(s.open(kAnyLoopbackPort, std::nullopt), Status::Ok);
  EXPECT_EQ(s.send(b, 4), Status::InvalidArgument);  // no peer configured
  UdpSocket taken;
  EXPECT_EQ(taken.open(s.local(), std::nullopt), Status::IoError);  // port in use
  EXPECT_NE(taken.error().find("EADDRINUSE"), std::string::npos) << taken.error();
  // A peer that went away: the kernel's ICMP port-unreachable surfaces as IoError.
  Ipv4Endpoint gone;
  {
    UdpSocket tmp;
    ASSERT_EQ(tmp.open(kAnyLoopbackPort, std::nullopt), Status::Ok);
    gone = tmp.local();
  }
  ASSERT_EQ(s.connect(gone), Status::Ok);
  bool refused = false;
  for (int i = 0; i < 50 && !refused; ++i) {  // bound: 50 attempts
    if (s.send(b, 4) == Status::IoError) refused = true;
    pollfd p{s.fd(), POLLIN, 0};
    ::poll(&p, 1, 10);
    if (s.receive(b, 4, n) == Status::IoError) refused = true;
  }
  EXPECT_TRUE(refused);
  EXPECT_NE(s.error().find("ECONNREFUSED"), std::string::npos) << s.error();
}

TEST(Udp, FullReceiverLosesDatagramsWholeNeverInPart) {
  UdpPair p;
  const int small = 4096;
  ASSERT_EQ(::setsockopt(p.b.fd(), SOL_SOCKET, SO_RCVBUF, &small, sizeof small), 0);
  Bytes d(1000);
  int sent = 0;
  for (int i = 0; i < 200; ++i) {  // bound: 200 datagrams, far beyond the receive buffer
    d[0] = static_cast<std::uint8_t>(i);
    const Status s = p.a.send(d.data(), d.size());
    ASSERT_TRUE(s == Status::Ok || s == Status::Full) << to_string(s);
    if (s == Status::Ok) ++sent;
  }
  std::uint8_t buf[kMaxDatagramBytes];
  std::size_t n = 0;
  int got = 0;
  int last = -1;
  while (p.b.receive(buf, sizeof buf, n) == Status::Ok) {  // bound: the receive buffer
    EXPECT_EQ(n, d.size());
    EXPECT_GT(static_cast<int>(buf[0]), last);  // order kept, losses show as gaps
    last = buf[0];
    ++got;
  }
  EXPECT_GT(got, 0);
  EXPECT_LT(got, sent);  // the rest was lost whole: the black channel's sequence sees it
}

CanFrame frame(std::uint32_t id, std::uint8_t flags, std::uint8_t len, std::uint8_t seed) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = len;
  for (std::size_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(seed * 3 + i);
  return f;
}

TEST(CanOverUdp, EndToEndBetweenTwoEndpoints) {
  UdpPair p;
  CanOverDatagram safety(p.a);
  CanOverDatagram robot(p.b);
  // Two 2 ms cycles: robot -> safety RobotState-like fragments, safety -> robot one reply.
  for (std::uint8_t cycle = 0; cycle < 2; ++cycle) {
    std::vector<CanFrame> sent = {frame(0x100, kCanFlagFd | kCanFlagBrs, 64, cycle),
                                  frame(0x101, kCanFlagFd | kCanFlagBrs, 64, cycle + 1),
                                  frame(0x18FF0001, kCanFlagExtended | kCanFlagFd, 12, cycle),
                                  frame(0x7FF, 0, 8, cycle)};
    for (const CanFrame& f : sent) ASSERT_EQ(robot.send(f), Status::Ok);
    ASSERT_EQ(robot.flush(), Status::Ok);
    for (const CanFrame& want : sent) {
      CanFrame got;
      ASSERT_EQ(until_not_empty(p.a.fd(), [&] { return safety.receive(got); }), Status::Ok);
      EXPECT_EQ(got.id, want.id);
      EXPECT_EQ(got.flags, want.flags);
      ASSERT_EQ(got.len, want.len);
      EXPECT_EQ(Bytes(got.data, got.data + got.len), Bytes(want.data, want.data + want.len));
    }
    const CanFrame reply = frame(0x080, kCanFlagFd, 16, cycle);
    ASSERT_EQ(safety.send(reply), Status::Ok);
    ASSERT_EQ(safety.flush(), Status::Ok);
    CanFrame got;
    ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return robot.receive(got); }), Status::Ok);
    EXPECT_EQ(got.id, 0x080u);
    EXPECT_EQ(Bytes(got.data, got.data + 16), Bytes(reply.data, reply.data + 16));
  }
  EXPECT_EQ(safety.counters().datagrams_rx, 2u);
  EXPECT_EQ(safety.counters().frames_rx, 8u);
  EXPECT_EQ(safety.counters().rx_seq_gaps, 0u);
  EXPECT_EQ(robot.counters().datagrams_tx, 2u);
}

// The robot link's CAN path end to end: a RobotState PDU (docs/protocol.md) cut into CAN FD
// fragments, sent in reverse ID order (as cannelloni -s may deliver them) through CAN over UDP on
// 127.0.0.1, reassembled and decoded on the other side into the same PDU; the SpeedCommand reply
// comes back the same way.
TEST(CanOverUdp, RobotLinkPdusThroughFragmentsAndReassembly) {
  using namespace dz::proto;
  UdpPair p;
  CanOverDatagram robot(p.b);
  CanOverDatagram safety(p.a);
  RobotStatePdu rs;
  rs.joint_count = 7;
  rs.status = ControllerStatus::Running;
  rs.applied_delta = 65535;
  rs.echo_command_sequence = 41;
  for (int i = 0; i < 7; ++i) {
    rs.q_urad[i] = (i % 2 == 0 ? 1 : -1) * 1000000 * i;
    rs.qd_n_urad_s[i] = 250000 * i;
  }
  Header h;
  h.connection_id = 0x0101;
  h.sequence = 42;
  h.timestamp_us = 123456;
  h.session_id = 0x5A5A;
  std::uint8_t pdu[kRobotStatePduBytes];
  ASSERT_EQ(encode_pdu(h, rs, pdu, sizeof pdu), kRobotStatePduBytes);
  CanFdFrame frags[kCanMaxFragments];
  const std::size_t n = can_fragment(pdu, sizeof pdu, kCanDefaultBaseId, frags, kCanMaxFragments);
  ASSERT_EQ(n, 2u);
  for (std::size_t k = n; k-- > 0;) {  // bound: n fragments
    CanFrame f;
    f.id = frags[k].id;
    f.flags = kCanFlagFd | kCanFlagBrs;
    f.len = frags[k].len;
    std::memcpy(f.data, frags[k].data, f.len);
    ASSERT_EQ(robot.send(f), Status::Ok);
  }
  ASSERT_EQ(robot.flush(), Status::Ok);
  CanReassembler reassembler;
  bool complete = false;
  for (std::size_t k = 0; k < n; ++k) {  // bound: n fragments
    CanFrame got;
    ASSERT_EQ(until_not_empty(p.a.fd(), [&] { return safety.receive(got); }), Status::Ok);
    CanFdFrame cf;
    cf.id = got.id;
    cf.len = got.len;
    std::memcpy(cf.data, got.data, got.len);
    ASSERT_EQ(reassembler.push(cf, 1000u + k, &complete), Reject::None);
    EXPECT_EQ(complete, k + 1 == n);
  }
  ASSERT_TRUE(complete);
  ASSERT_EQ(reassembler.pdu_size(), kRobotStatePduBytes);
  EXPECT_EQ(Bytes(reassembler.pdu(), reassembler.pdu() + kRobotStatePduBytes),
            Bytes(pdu, pdu + kRobotStatePduBytes));
  Header hd;
  RobotStatePdu back;
  ASSERT_EQ(decode_pdu(reassembler.pdu(), reassembler.pdu_size(), hd, back), Reject::None);
  EXPECT_EQ(hd.sequence, 42u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(back.q_urad[i], rs.q_urad[i]);
    EXPECT_EQ(back.qd_n_urad_s[i], rs.qd_n_urad_s[i]);
  }

  SpeedCommandPdu sc;
  sc.delta = 30000;
  sc.stop_request = 0;
  sc.safety_state = SafetyState::Run;
  sc.echo_robot_sequence = hd.sequence;
  Header hs = h;
  hs.connection_id = 0x0102;
  hs.sequence = 7;
  std::uint8_t reply[kSpeedCommandPduBytes];
  ASSERT_EQ(encode_pdu(hs, sc, reply, sizeof reply), kSpeedCommandPduBytes);
  ASSERT_EQ(can_fragment(reply, sizeof reply, kCanDefaultBaseId, frags, kCanMaxFragments), 1u);
  CanFrame f;
  f.id = frags[0].id;
  f.flags = kCanFlagFd;
  f.len = frags[0].len;
  std::memcpy(f.data, frags[0].data, f.len);
  ASSERT_EQ(safety.send(f), Status::Ok);
  ASSERT_EQ(safety.flush(), Status::Ok);
  CanFrame got;
  ASSERT_EQ(until_not_empty(p.b.fd(), [&] { return robot.receive(got); }), Status::Ok);
  CanFdFrame cf;
  cf.id = got.id;
  cf.len = got.len;
  std::memcpy(cf.data, got.data, got.len);
  CanReassembler robot_side;
  ASSERT_EQ(robot_side.push(cf, 2000, &complete), Reject::None);
  ASSERT_TRUE(complete);
  SpeedCommandPdu sc_back;
  ASSERT_EQ(decode_pdu(robot_side.pdu(), robot_side.pdu_size(), hd, sc_back), Reject::None);
  EXPECT_EQ(sc_back.delta, 30000);
  EXPECT_EQ(sc_back.echo_robot_sequence, 42u);
}

TEST(CanOverUdp, ForeignSourceIsNotReceived) {
  UdpPair p;
  CanOverDatagram safety(p.a);
  UdpSocket intruder;
  ASSERT_EQ(intruder.open(kAnyLoopbackPort, p.a.local()), Status::Ok);
  const std::uint8_t d[] = {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x10, 0x00};
  ASSERT_EQ(intruder.send(d, sizeof d), Status::Ok);
  const std::uint8_t ok[] = {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x11, 0x00};
  ASSERT_EQ(p.b.send(ok, sizeof ok), Status::Ok);
  CanFrame got;
  ASSERT_EQ(until_not_empty(p.a.fd(), [&] { return safety.receive(got); }), Status::Ok);
  EXPECT_EQ(got.id, 0x11u);  // the connected socket took only the configured peer's datagram
  EXPECT_EQ(safety.receive(got), Status::Empty);
}

// ---- streams ----
constexpr std::size_t kPdu = 200;

Bytes pdu(std::size_t n, std::uint8_t seed) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = static_cast<std::uint8_t>(i % 9 == 0 ? 0 : i * 13 + seed);
  return b;
}

// Sends `count` PDUs from tx to rx through whatever the stream accepts, pumping and reading
// alternately (reading only after `hold` steps, so the stream fills first).
void stream_exchange(CobsLink<kPdu>& tx, CobsLink<kPdu>& rx, int rx_fd, std::size_t count,
                     int hold) {
  std::vector<Bytes> sent, got;
  std::uint8_t out[kPdu];
  bool saw_full = false;
  for (int step = 0; step < 200000 && got.size() < count; ++step) {  // bound: 200000 steps
    if (sent.size() < count) {
      const Bytes p =
          pdu(10 + (sent.size() * 37) % (kPdu - 10), static_cast<std::uint8_t>(sent.size()));
      const Status s = tx.send_pdu(p.data(), p.size());
      if (s == Status::Ok)
        sent.push_back(p);
      else
        ASSERT_EQ(s, Status::Full);
    }
    const Status ps = tx.pump();
    ASSERT_TRUE(ps == Status::Ok || ps == Status::Full) << to_string(ps);
    saw_full = saw_full || ps == Status::Full;
    if (step < hold) continue;
    std::size_t n = 0;
    Status rs = rx.receive_pdu(out, sizeof out, n);
    if (rs == Status::Empty && tx.tx_pending() == 0 && sent.size() == count) {
      pollfd p{rx_fd, POLLIN, 0};
      ::poll(&p, 1, 10);
      continue;
    }
    if (rs == Status::Ok)
      got.emplace_back(out, out + n);
    else
      ASSERT_EQ(rs, Status::Empty) << to_string(rs);
  }
  ASSERT_EQ(got.size(), count);
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(got[i], sent[i]) << i;
  if (hold > 0) {
    EXPECT_TRUE(saw_full) << "the stream never filled: the test did not test Full";
  }
  EXPECT_EQ(rx.counters().decode_errors + rx.counters().oversize_rx, 0u);
}

TEST(TcpStream, CobsFramesThroughFullSocketBuffers) {
  TcpListener l;
  ASSERT_EQ(l.open(kAnyLoopbackPort), Status::Ok) << l.error();
  FdByteStream client, server;
  std::string err;
  ASSERT_EQ(tcp_connect(l.local(), kWaitMs, client, err), Status::Ok) << err;
  Status a = Status::Empty;
  for (int i = 0; i < kWaitMs && a == Status::Empty; ++i) {  // bound: kWaitMs
    a = l.accept(server);
    if (a == Status::Empty) ::poll(nullptr, 0, 1);
  }
  ASSERT_EQ(a, Status::Ok) << l.error();
  const int small = 4096;  // the kernel doubles it; the receiver's buffer stays default
  ASSERT_EQ(::setsockopt(client.fd(), SOL_SOCKET, SO_SNDBUF, &small, sizeof small), 0);
  CobsLink<kPdu> tx(client);
  CobsLink<kPdu> rx(server);
  stream_exchange(tx, rx, server.fd(), 400, 3000);
  // Peer closes: the reader sees Closed (after draining), the writer Closed or Full, never Ok
  // with a partial frame pending forever unnoticed.
  client.close();
  std::uint8_t out[kPdu];
  std::size_t n = 0;
  EXPECT_EQ(until_not_empty(server.fd(), [&] { return rx.receive_pdu(out, sizeof out, n); }),
            Status::Closed);
  EXPECT_EQ(rx.counters().stream_errors, 1u);
}

TEST(TcpStream, ConnectRefusedIsAnError) {
  Ipv4Endpoint gone;
  {
    TcpListener tmp;
    ASSERT_EQ(tmp.open(kAnyLoopbackPort), Status::Ok);
    gone = tmp.local();
  }
  FdByteStream s;
  std::string err;
  EXPECT_EQ(tcp_connect(gone, kWaitMs, s, err), Status::IoError);
  EXPECT_NE(err.find("ECONNREFUSED"), std::string::npos) << err;
  std::uint8_t b = 0;
  std::size_t n = 0;
  EXPECT_EQ(s.write(&b, 1, n), Status::Closed);
}

TEST(PtyStream, CobsFramesThroughARawPseudoTerminal) {
  FdByteStream master, slave;
  std::string path, err;
  ASSERT_EQ(open_pty(master, path, err), Status::Ok) << err;
  ASSERT_EQ(open_tty(path, slave, err), Status::Ok) << err;
  CobsLink<kPdu> tx(master);
  CobsLink<kPdu> rx(slave);
  stream_exchange(tx, rx, slave.fd(), 1500, 3000);  // the pty buffer fills first
  CobsLink<kPdu> tx2(slave);
  CobsLink<kPdu> rx2(master);
  stream_exchange(tx2, rx2, master.fd(), 20, 0);  // and the other way
}

// ---- SocketCAN frame layout (the socket itself: hal_socketcan_live) ----
TEST(SocketCanFrames, ConvertBothWays) {
  const CanFrame fd = frame(0x1ABCDEF0, kCanFlagExtended | kCanFlagFd | kCanFlagBrs, 48, 5);
  canfd_frame lf;
  std::size_t mtu = 0;
  ASSERT_EQ(to_linux_frame(fd, lf, mtu), Status::Ok);
  EXPECT_EQ(mtu, CANFD_MTU);
  EXPECT_EQ(lf.can_id, 0x1ABCDEF0u | CAN_EFF_FLAG);
  EXPECT_EQ(lf.len, 48);
  EXPECT_EQ(lf.flags, CANFD_BRS);
  CanFrame back;
  ASSERT_EQ(from_linux_frame(lf, mtu, back), Status::Ok);
  EXPECT_EQ(back.id, fd.id);
  EXPECT_EQ(back.flags, fd.flags);
  EXPECT_EQ(Bytes(back.data, back.data + 48), Bytes(fd.data, fd.data + 48));

  const CanFrame classic = frame(0x123, 0, 8, 1);
  ASSERT_EQ(to_linux_frame(classic, lf, mtu), Status::Ok);
  EXPECT_EQ(mtu, CAN_MTU);
  EXPECT_EQ(lf.can_id, 0x123u);
  ASSERT_EQ(from_linux_frame(lf, CAN_MTU, back), Status::Ok);
  EXPECT_EQ(back.flags, 0);

  EXPECT_EQ(to_linux_frame(frame(0x800, 0, 1, 0), lf, mtu), Status::InvalidArgument);
  EXPECT_EQ(from_linux_frame(lf, 10, back), Status::Malformed);  // short read
  lf.can_id = CAN_ERR_FLAG | 0x4;
  EXPECT_EQ(from_linux_frame(lf, CAN_MTU, back), Status::Malformed);  // error frame
  lf.can_id = 0x10;
  lf.len = 13;
  EXPECT_EQ(from_linux_frame(lf, CANFD_MTU, back), Status::Malformed);  // no DLC for 13
}

TEST(PosixClock, NonDecreasing) {
  PosixMonotonicClock c;
  MonotonicTime prev, t;
  ASSERT_EQ(c.now(prev), Status::Ok);
  for (int i = 0; i < 1000; ++i) {  // bound: 1000 readings
    ASSERT_EQ(c.now(t), Status::Ok);
    ASSERT_GE(t.us, prev.us);
    prev = t;
  }
}

}  // namespace
}  // namespace dz::hal::host
