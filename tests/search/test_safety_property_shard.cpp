// Safety-property shard DZ_SHARD of 4 (see test_safety_property_impl.hpp). One source, compiled
// once per shard with -DDZ_SHARD=k (tests/search/CMakeLists.txt); the seeds differ per shard.
#include "test_safety_property_impl.hpp"

#ifndef DZ_SHARD
#error "DZ_SHARD must be defined (0..3)"
#endif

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
  dz_safety_prop::run_shard(1000u + DZ_SHARD, DZ_SAFETY_PROP_DOUBLE, DZ_SAFETY_PROP_FLOAT);
}
