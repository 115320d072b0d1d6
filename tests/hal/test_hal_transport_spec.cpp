// hal/host/transport_spec: one-line transport specifications (the options of host programs)
// parsed and refused with one clear line, and opened into working transports on 127.0.0.1;
// sleep_until on CLOCK_MONOTONIC never returns before its deadline.
#include <gtest/gtest.h>
#include <poll.h>

#include <string>

#include "hal/api/cobs_link.hpp"
#include "hal/host/posix_clock.hpp"
#include "hal/host/transport_spec.hpp"

namespace dz::hal::host {
namespace {

using Kind = TransportSpec::Kind;

TEST(TransportSpec, Parses) {
  std::string err;
  auto s = parse_transport_spec("udp:127.0.0.1:30101>127.0.0.1:40000", err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->kind, Kind::Udp);
  EXPECT_EQ(s->local.port, 30101);
  ASSERT_TRUE(s->peer);
  EXPECT_EQ(s->peer->port, 40000);
  s = parse_transport_spec("udp:0.0.0.0:30103", err);
  ASSERT_TRUE(s) << err;
  EXPECT_FALSE(s->peer);
  s = parse_transport_spec("cannelloni:0.0.0.0:20000>192.168.1.20:20000", err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->kind, Kind::Cannelloni);
  EXPECT_EQ(s->peer->addr, 0xC0A80114u);
  s = parse_transport_spec("socketcan:vcan0", err);
  ASSERT_TRUE(s) << err;
  EXPECT_EQ(s->name, "vcan0");
  s = parse_transport_spec("tcp-listen:127.0.0.1:0", err);
  ASSERT_TRUE(s && s->kind == Kind::TcpListen) << err;
  s = parse_transport_spec("tcp:127.0.0.1:5000", err);
  ASSERT_TRUE(s && s->kind == Kind::Tcp && s->peer) << err;
  s = parse_transport_spec("tty:serial0", err);
  ASSERT_TRUE(s && s->kind == Kind::Tty && s->name == "serial0") << err;
  s = parse_transport_spec("pty", err);
  ASSERT_TRUE(s && s->kind == Kind::Pty) << err;
}

TEST(TransportSpec, RefusesWithOneLine) {
  const char* bad[][2] = {
      {"udp", "expected KIND:ARGS"},
      {"udp:127.0.0.1", "local endpoint '127.0.0.1' is not a.b.c.d:port"},
      {"udp:127.0.0.1:1>x", "peer endpoint 'x'"},
      {"cannelloni:127.0.0.1:1", "cannelloni needs LOCAL>PEER"},
      {"tcp:127.0.0.1:1>127.0.0.1:2", "'>' only in udp and cannelloni"},
      {"socketcan:", "missing interface"},
      {"tty:", "missing path"},
      {"carrier-pigeon:1", "unknown kind 'carrier-pigeon'"},
  };
  for (const auto& b : bad) {
    std::string err;
    EXPECT_FALSE(parse_transport_spec(b[0], err)) << b[0];
    EXPECT_NE(err.find(b[1]), std::string::npos) << b[0] << ": " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

template <typename F>
Status wait(int fd, F f) {
  Status s = f();
  for (int i = 0; i < 2000 && s == Status::Empty; ++i) {  // bound: 2 s
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, 1);
    s = f();
  }
  return s;
}

TEST(TransportSpec, OpensWorkingTransports) {
  std::string err;
  // udp: a receive-only endpoint and a sender connected to it.
  HostDatagramLink rx, tx;
  ASSERT_EQ(rx.open(*parse_transport_spec("udp:127.0.0.1:0", err), err), Status::Ok) << err;
  const std::string to = rx.socket().local().to_string();
  ASSERT_EQ(tx.open(*parse_transport_spec("udp:127.0.0.1:0>" + to, err), err), Status::Ok) << err;
  const std::uint8_t d[3] = {1, 2, 3};
  ASSERT_EQ(tx.transport().send(d, 3), Status::Ok);
  std::uint8_t buf[8];
  std::size_t n = 0;
  ASSERT_EQ(wait(rx.socket().fd(), [&] { return rx.transport().receive(buf, sizeof buf, n); }),
            Status::Ok);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(rx.transport().send(d, 3), Status::InvalidArgument);  // receive only

  // cannelloni: two CAN links on 127.0.0.1 (the first one's peer is fixed up with connect).
  HostCanLink a, b;
  ASSERT_EQ(a.open(*parse_transport_spec("cannelloni:127.0.0.1:0>127.0.0.1:9", err), err),
            Status::Ok)
      << err;
  const std::string a_at = a.udp()->local().to_string();
  ASSERT_EQ(b.open(*parse_transport_spec("cannelloni:127.0.0.1:0>" + a_at, err), err), Status::Ok)
      << err;
  ASSERT_EQ(a.udp()->connect(b.udp()->local()), Status::Ok);
  CanFrame f;
  f.id = 0x110;
  f.flags = kCanFlagFd;
  f.len = 64;
  f.data[63] = 0x5A;
  ASSERT_EQ(b.transport().send(f), Status::Ok);
  ASSERT_EQ(b.transport().flush(), Status::Ok);
  CanFrame got;
  ASSERT_EQ(wait(a.udp()->fd(), [&] { return a.transport().receive(got); }), Status::Ok);
  EXPECT_EQ(got.id, 0x110u);
  EXPECT_EQ(got.data[63], 0x5A);

  // socketcan: here the kernel has none; the error names the call and errno.
  HostCanLink c;
  if (c.open(*parse_transport_spec("socketcan:vcan0", err), err) != Status::Ok) {
    EXPECT_NE(err.find("PF_CAN"), std::string::npos) << err;
  }
  EXPECT_EQ(c.open(*parse_transport_spec("udp:127.0.0.1:0", err), err), Status::InvalidArgument);

  // tcp-listen + tcp, then COBS frames across.
  HostStreamLink server, client;
  ASSERT_EQ(server.open(*parse_transport_spec("tcp-listen:127.0.0.1:0", err), err), Status::Ok)
      << err;
  EXPECT_EQ(server.poll_accept(), Status::Empty);
  ASSERT_EQ(client.open(*parse_transport_spec("tcp:" + server.listening().to_string(), err), err),
            Status::Ok)
      << err;
  Status acc = Status::Empty;
  for (int i = 0; i < 2000 && acc == Status::Empty; ++i) {  // bound: 2 s
    acc = server.poll_accept();
    if (acc == Status::Empty) ::poll(nullptr, 0, 1);
  }
  ASSERT_EQ(acc, Status::Ok);
  CobsLink<16> ctx(client.transport());
  CobsLink<16> srx(server.transport());
  const std::uint8_t pdu[4] = {0, 7, 0, 9};
  ASSERT_EQ(ctx.send_pdu(pdu, 4), Status::Ok);
  ASSERT_EQ(ctx.pump(), Status::Ok);
  std::uint8_t out[16];
  ASSERT_EQ(wait(server.stream().fd(), [&] { return srx.receive_pdu(out, sizeof out, n); }),
            Status::Ok);
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(out[3], 9);

  // pty and its slave as a tty.
  HostStreamLink master, slave;
  ASSERT_EQ(master.open(*parse_transport_spec("pty", err), err), Status::Ok) << err;
  ASSERT_FALSE(master.slave_path().empty());
  ASSERT_EQ(slave.open(*parse_transport_spec("tty:" + master.slave_path(), err), err), Status::Ok)
      << err;
  std::size_t w = 0;
  ASSERT_EQ(master.transport().write(pdu, 4, w), Status::Ok);
  ASSERT_EQ(wait(slave.stream().fd(), [&] { return slave.transport().read(out, 16, n); }),
            Status::Ok);
  EXPECT_EQ(n, 4u);
}

TEST(PosixClock, SleepUntilNeverReturnsEarly) {
  PosixMonotonicClock c;
  MonotonicTime t0, t1;
  ASSERT_EQ(c.now(t0), Status::Ok);
  ASSERT_EQ(sleep_until(MonotonicTime{t0.us - 1000}), Status::Ok);  // past: at once
  const MonotonicTime deadline{t0.us + 2000};                       // one 2 ms cycle
  ASSERT_EQ(sleep_until(deadline), Status::Ok);
  ASSERT_EQ(c.now(t1), Status::Ok);
  EXPECT_GE(t1.us, deadline.us);
}

}  // namespace
}  // namespace dz::hal::host
