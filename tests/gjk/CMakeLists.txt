dz_add_test(test_gjk test_gjk.cpp)
