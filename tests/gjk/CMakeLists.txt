dz_test_area(unit)
dz_add_test(test_gjk test_gjk.cpp)
# Cross-check against libccd: the adapter source is compiled in directly so that this test
# does not depend on the rest of dz_sim.
dz_add_test(test_gjk_crosscheck test_gjk_crosscheck.cpp ${PROJECT_SOURCE_DIR}/sim/lib/ccd_adapter.cpp
            LABELS crosscheck TIMEOUT 120)  # 26 s Release, 101 s ASan
target_link_libraries(test_gjk_crosscheck PRIVATE PkgConfig::CCD)
dz_add_test(test_ccd_adapter test_ccd_adapter.cpp ${PROJECT_SOURCE_DIR}/sim/lib/ccd_adapter.cpp
            LABELS crosscheck)
target_link_libraries(test_ccd_adapter PRIVATE PkgConfig::CCD)
dz_add_test(test_gjk_warm test_gjk_warm.cpp)
dz_add_test(test_packed_support test_packed_support.cpp)
dz_add_test(test_gjk_domain_corners test_gjk_domain_corners.cpp)
dz_add_test(test_hull_polytope test_hull_polytope.cpp)
