// Live SocketCAN test: two raw CAN FD sockets on one interface exchange a classic and an FD
// frame. Needs PF_CAN and an FD-capable interface, by default vcan0, e.g.
//   ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 && ip link set up vcan0
// (DZ_TEST_CAN_IFACE names another one). Without them it SKIPS, saying why (docs/hal.md).
#include <gtest/gtest.h>
#include <poll.h>

#include <cstdlib>
#include <string>

#include "hal/host/socketcan.hpp"

namespace dz::hal::host {
namespace {

TEST(SocketCanLive, FdAndClassicFramesBetweenTwoSockets) {
  const char* env = std::getenv("DZ_TEST_CAN_IFACE");
  const std::string iface = env != nullptr ? env : "vcan0";
  SocketCan a, b;
  if (a.open(iface) != Status::Ok) {
    GTEST_SKIP() << "SocketCAN live test skipped: " << a.error()
                 << " (this kernel has no PF_CAN or no CAN FD interface '" << iface
                 << "'; CAN is tested end to end through CAN over UDP instead, docs/hal.md)";
  }
  ASSERT_EQ(b.open(iface), Status::Ok) << b.error();
  CanFrame fd;
  fd.id = 0x1ABCDEF0;
  fd.flags = kCanFlagExtended | kCanFlagFd | kCanFlagBrs;
  fd.len = 64;
  for (std::uint8_t i = 0; i < 64; ++i) fd.data[i] = i;
  CanFrame classic;
  classic.id = 0x123;
  classic.len = 3;
  classic.data[0] = 0xDE;
  ASSERT_EQ(a.send(fd), Status::Ok) << a.error();
  ASSERT_EQ(a.send(classic), Status::Ok) << a.error();
  for (const CanFrame* want : {&fd, &classic}) {
    CanFrame got;
    Status s = b.receive(got);
    for (int i = 0; i < 2000 && s == Status::Empty; ++i) {  // bound: 2 s
      ::poll(nullptr, 0, 1);
      s = b.receive(got);
    }
    ASSERT_EQ(s, Status::Ok) << b.error();
    EXPECT_EQ(got.id, want->id);
    EXPECT_EQ(got.flags, want->flags);
    ASSERT_EQ(got.len, want->len);
    for (std::size_t i = 0; i < got.len; ++i) EXPECT_EQ(got.data[i], want->data[i]);
  }
}

}  // namespace
}  // namespace dz::hal::host
