dz_test_area(unit)
dz_add_test(test_sampled_hull test_sampled_hull.cpp)
dz_add_test(test_exact_dz test_exact_dz.cpp)
dz_add_test(test_exact_mesh test_exact_mesh.cpp)
dz_add_test(test_table3 test_table3.cpp)

# Printed-figure tool for Table III (not a test): table3_study [n_states] [seed] [meshes]
add_executable(table3_study table3_study.cpp)
target_link_libraries(table3_study PRIVATE dz_safety)
target_compile_options(table3_study PRIVATE ${DZ_WARNINGS})
