# Closed-loop simulator (sim/plant, sim/human, sim/perception, sim/referee, sim/loop).
dz_test_area(simloop)

dz_add_test(test_simloop_plant test_plant.cpp)
target_link_libraries(test_simloop_plant PRIVATE dz_sim)
