// CRC-32C against its published check values and an independent bitwise implementation;
// COBS against the published examples, round trips, worst-case size and every reject reason.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/crc32c.hpp"

namespace dz::proto {
namespace {

// Independent reference: bit at a time, MSB-first on the NON-reflected polynomial 0x1EDC6F41
// with explicit bit reversal of every input byte and of the result (the definition, not the
// table algorithm).
std::uint32_t reflect(std::uint32_t v, int bits) {
  std::uint32_t r = 0;
  for (int i = 0; i < bits; ++i) {
    if (v & (1u << i)) r |= 1u << (bits - 1 - i);
  }
  return r;
}
std::uint32_t crc32c_bitwise(const std::uint8_t* d, std::size_t n) {
  std::uint32_t reg = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    reg ^= reflect(d[i], 8) << 24;
    for (int k = 0; k < 8; ++k) reg = (reg & 0x80000000u) ? (reg << 1) ^ 0x1EDC6F41u : (reg << 1);
  }
  return reflect(reg, 32) ^ 0xFFFFFFFFu;
}

TEST(Crc32c, CheckValue) {
  const char* s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s);
  EXPECT_EQ(crc32c(p, 9), 0xE3069283u);
  EXPECT_EQ(crc32c(p, 9), kCrc32cCheck);
  EXPECT_EQ(crc32c_bitwise(p, 9), 0xE3069283u);
  constexpr std::uint8_t kDigits[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  static_assert(crc32c(kDigits, 9) == 0xE3069283u, "CRC-32C check value at compile time");
  static_assert(crc32c(kDigits, 0) == 0u, "empty input");
}

// RFC 3720 B.4 test patterns (iSCSI): 32 bytes of zeros, of 0xFF, incrementing, decrementing.
TEST(Crc32c, Rfc3720Vectors) {
  std::uint8_t b[32];
  std::memset(b, 0, 32);
  EXPECT_EQ(crc32c(b, 32), 0x8A9136AAu);
  std::memset(b, 0xFF, 32);
  EXPECT_EQ(crc32c(b, 32), 0x62A8AB43u);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(crc32c(b, 32), 0x46DD794Eu);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(31 - i);
  EXPECT_EQ(crc32c(b, 32), 0x113FDB5Cu);
}

TEST(Crc32c, MatchesBitwiseOnRandomData) {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> d(1500);
  for (int t = 0; t < 200; ++t) {
    const std::size_t n = rng() % d.size();
    for (auto& x : d) x = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc32c(d.data(), n), crc32c_bitwise(d.data(), n)) << n;
    // Chained updates equal one pass.
    const std::size_t k = n / 3;
    const std::uint32_t r = crc32c_final(crc32c_update(crc32c_update(kCrc32cInit, d.data(), k),
                                                       d.data() + k, n - k));
    ASSERT_EQ(r, crc32c(d.data(), n));
  }
}

std::vector<std::uint8_t> enc(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out(cobs_max_encoded_size(in.size()));
  const CobsResult r = cobs_encode(in.data(), in.size(), out.data(), out.size());
  EXPECT_EQ(r.reason, Reject::None);
  out.resize(r.size);
  return out;
}
std::vector<std::uint8_t> dec(const std::vector<std::uint8_t>& in, Reject expect = Reject::None) {
  std::vector<std::uint8_t> out(in.size() + 1);
  const CobsResult r = cobs_decode(in.data(), in.size(), out.data(), out.size());
  EXPECT_EQ(r.reason, expect);
  out.resize(r.size);
  return out;
}

// Published examples (Wikipedia "Consistent Overhead Byte Stuffing", examples 1-6, minimal form).
TEST(Cobs, PublishedExamples) {
  using V = std::vector<std::uint8_t>;
  EXPECT_EQ(enc(V{}), (V{0x01}));
  EXPECT_EQ(enc(V{0x00}), (V{0x01, 0x01}));
  EXPECT_EQ(enc(V{0x00, 0x00}), (V{0x01, 0x01, 0x01}));
  EXPECT_EQ(enc(V{0x00, 0x11, 0x00}), (V{0x01, 0x02, 0x11, 0x01}));
  EXPECT_EQ(enc(V{0x11, 0x22, 0x00, 0x33}), (V{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(enc(V{0x11, 0x22, 0x33, 0x44}), (V{0x05, 0x11, 0x22, 0x33, 0x44}));
  EXPECT_EQ(enc(V{0x11, 0x00, 0x00, 0x00}), (V{0x02, 0x11, 0x01, 0x01, 0x01}));
  V v254;
  for (int i = 1; i <= 254; ++i) v254.push_back(static_cast<std::uint8_t>(i));
  V e254 = enc(v254);
  ASSERT_EQ(e254.size(), 255u);  // 0xFF block, no trailing code byte
  EXPECT_EQ(e254[0], 0xFF);
  V v255 = v254;
  v255.push_back(0xFF);
  V e255 = enc(v255);
  ASSERT_EQ(e255.size(), 257u);
  EXPECT_EQ(e255[255], 0x02);
  EXPECT_EQ(e255[256], 0xFF);
  // The non-minimal form (extra 0x01 after a final 0xFF block) decodes to the same bytes.
  V e254x = e254;
  e254x.push_back(0x01);
  EXPECT_EQ(dec(e254x), v254);
}

TEST(Cobs, RoundTripAndWorstCaseSize) {
  std::mt19937 rng(11);
  for (int t = 0; t < 2000; ++t) {
    const std::size_t n = rng() % 1200;
    std::vector<std::uint8_t> d(n);
    const unsigned zero_odds = rng() % 4;  // 0: no zeros at all (worst-case length)
    for (auto& x : d) {
      x = static_cast<std::uint8_t>(1 + rng() % 255);
      if (zero_odds && rng() % (zero_odds * 8) == 0) x = 0;
    }
    const auto e = enc(d);
    ASSERT_LE(e.size(), cobs_max_encoded_size(n));
    for (auto x : e) ASSERT_NE(x, 0);
    if (zero_odds == 0 && n > 0) {
      ASSERT_EQ(e.size(), cobs_max_encoded_size(n)) << n;
    }
    ASSERT_EQ(dec(e), d);
    // One byte short of the needed capacity fails, never writes beyond it.
    std::vector<std::uint8_t> small(e.size() - 1 + 8, 0xAA);
    const CobsResult r = cobs_encode(d.data(), n, small.data(), e.size() - 1);
    ASSERT_EQ(r.reason, Reject::CobsOverflow);
    for (std::size_t i = e.size() - 1; i < small.size(); ++i) ASSERT_EQ(small[i], 0xAA);
  }
}

TEST(Cobs, EveryRejectReason) {
  using V = std::vector<std::uint8_t>;
  dec(V{}, Reject::CobsEmpty);
  dec(V{0x02, 0x00}, Reject::CobsZeroByte);
  dec(V{0x00}, Reject::CobsZeroByte);
  dec(V{0x05, 0x11, 0x22}, Reject::CobsTruncated);
  std::uint8_t out[2];
  const V e{0x05, 0x11, 0x22, 0x33, 0x44};
  EXPECT_EQ(cobs_decode(e.data(), e.size(), out, 2).reason, Reject::CobsOverflow);
  std::uint8_t o1[1];
  EXPECT_EQ(cobs_encode(e.data(), 2, o1, 0).reason, Reject::CobsOverflow);
}

TEST(Cobs, DeframerResynchronises) {
  CobsDeframer<8> d;
  using E = CobsDeframer<8>::Event;
  // idle delimiters are ignored
  EXPECT_EQ(d.push(0), E::None);
  // a good frame 11 22 00 33
  for (int b : {0x03, 0x11, 0x22, 0x02}) EXPECT_EQ(d.push(static_cast<std::uint8_t>(b)), E::None);
  EXPECT_EQ(d.push(0x33), E::None);
  ASSERT_EQ(d.push(0), E::Frame);
  ASSERT_EQ(d.frame_size(), 4u);
  EXPECT_EQ(d.frame()[3], 0x33);
  // an over-long frame is dropped whole, the next one is good
  for (int i = 0; i < 20; ++i) EXPECT_EQ(d.push(0x07), E::None);
  EXPECT_EQ(d.push(0), E::Error);
  EXPECT_EQ(d.last_error(), Reject::CobsOverflow);
  EXPECT_EQ(d.push(0x02), E::None);
  EXPECT_EQ(d.push(0x09), E::None);
  ASSERT_EQ(d.push(0), E::Frame);
  EXPECT_EQ(d.frame_size(), 1u);
  // a truncated frame is an error
  EXPECT_EQ(d.push(0x05), E::None);
  EXPECT_EQ(d.push(0), E::Error);
  EXPECT_EQ(d.last_error(), Reject::CobsTruncated);
}

}  // namespace
}  // namespace dz::proto
