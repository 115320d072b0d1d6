dz_add_test(test_sampled_hull test_sampled_hull.cpp)
dz_add_test(test_exact_dz test_exact_dz.cpp)
dz_add_test(test_exact_mesh test_exact_mesh.cpp)
