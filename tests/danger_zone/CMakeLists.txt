dz_test_area(unit)
dz_add_test(test_sampled_hull test_sampled_hull.cpp TIMEOUT 60)  # 12.5 s Release, 71 s ASan
dz_add_test(test_exact_dz test_exact_dz.cpp)
dz_add_test(test_exact_mesh test_exact_mesh.cpp)  # 5.6 s Release, 48 s ASan
dz_add_test(test_table3 test_table3.cpp)  # 6.1 s Release, 15 s ASan

# Printed-figure tool for Table III (not a test): table3_study [n_states] [seed] [meshes]
add_executable(table3_study table3_study.cpp)
target_link_libraries(table3_study PRIVATE dz_safety)
target_compile_options(table3_study PRIVATE ${DZ_WARNINGS})
