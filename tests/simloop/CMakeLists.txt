# Closed-loop simulator (sim/plant, sim/human, sim/perception, sim/referee, sim/loop).
dz_test_area(simloop)

dz_add_test(test_simloop_plant test_plant.cpp)
target_link_libraries(test_simloop_plant PRIVATE dz_sim)

dz_add_test(test_simloop_human test_human.cpp)
target_link_libraries(test_simloop_human PRIVATE dz_sim)
target_compile_definitions(test_simloop_human PRIVATE DZ_MOCAP_DIR="${PROJECT_SOURCE_DIR}/sim/data/mocap")

# A 10 s demo scenario (p, pa, p_lagged) through the real core: zero referee violations for p, pa.
dz_add_test(test_simloop_loop test_loop.cpp TIMEOUT 120)  # 2.7 s Release, 62 s ASan
target_link_libraries(test_simloop_loop PRIVATE dz_sim)
target_compile_definitions(test_simloop_loop PRIVATE DZ_MOCAP_DIR="${PROJECT_SOURCE_DIR}/sim/data/mocap")

# Small part3 (10 s, one run; the eq. 8 analysis on sweep and bridge; p on the triangles) and
# experiments (10 ms) through their Study objects.
dz_add_test(test_simloop_studies test_studies_loop.cpp TIMEOUT 120)  # 3.4 s Release
target_link_libraries(test_simloop_studies PRIVATE dz_sim)
