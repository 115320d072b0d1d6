// Safety-property shard k of 4 (see test_safety_property_impl.hpp). One binary; ctest runs it
// four times with the environment DZ_SHARD=k (tests/search/CMakeLists.txt: the tests
// test_safety_property_shard0..3); the seeds differ per shard. Compiled once instead of once per
// shard (it was 4 x ~22 s of compile time in each of host-release and host-asan).
#include <cstdlib>
#include <cstring>

#include "test_safety_property_impl.hpp"

// 4 shards x 26000 = 104000 scenarios in Release (~10 s per shard); a quarter under the
// sanitizers (host-asan, toolchain/asan.cmake: ~37 s per shard at the full count), a fortieth in
// Debug builds (unoptimised Eigen is ~50x slower).
#if defined(DZ_SANITIZED_BUILD)
#define DZ_SAFETY_PROP_SCALE 4
#elif defined(NDEBUG)
#define DZ_SAFETY_PROP_SCALE 1
#else
#define DZ_SAFETY_PROP_SCALE 40
#endif
#ifndef DZ_SAFETY_PROP_DOUBLE
#define DZ_SAFETY_PROP_DOUBLE (20000 / DZ_SAFETY_PROP_SCALE)
#endif
#ifndef DZ_SAFETY_PROP_FLOAT
#define DZ_SAFETY_PROP_FLOAT (6000 / DZ_SAFETY_PROP_SCALE)
#endif

TEST(SafetyProperty, Shard) {
  const char* k = std::getenv("DZ_SHARD");
  // A missing or malformed shard fails: a run that checked nothing must not pass.
  ASSERT_TRUE(k != nullptr && std::strlen(k) == 1 && k[0] >= '0' && k[0] <= '3')
      << "set DZ_SHARD to 0, 1, 2 or 3";
  dz_safety_prop::run_shard(1000u + static_cast<unsigned>(k[0] - '0'), DZ_SAFETY_PROP_DOUBLE,
                            DZ_SAFETY_PROP_FLOAT);
}
