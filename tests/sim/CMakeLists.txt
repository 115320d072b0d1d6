# Host tools (sim/): JSON input validation, mesh writers, the dz CLI end to end.
dz_test_area(cli)

dz_add_test(test_sim_state test_state_io.cpp)
target_link_libraries(test_sim_state PRIVATE dz_sim)
target_compile_definitions(test_sim_state PRIVATE DZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

dz_add_test(test_sim_mesh test_mesh_io.cpp)
target_link_libraries(test_sim_mesh PRIVATE dz_sim)

# Runs the real dz binary (std::system): exit codes, one-line stderr errors, files written.
dz_add_test(test_sim_cli test_cli.cpp)
target_link_libraries(test_sim_cli PRIVATE dz_sim)
add_dependencies(test_sim_cli dz)
target_compile_definitions(test_sim_cli PRIVATE DZ_BINARY="$<TARGET_FILE:dz>"
                           DZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

dz_add_test(test_sim_scenario test_scenario.cpp)
target_link_libraries(test_sim_scenario PRIVATE dz_sim)

dz_add_test(test_sim_zone test_zone_build.cpp)
target_link_libraries(test_sim_zone PRIVATE dz_sim)
target_compile_definitions(test_sim_zone PRIVATE DZ_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# Baselines of the simulation study (sim/baselines): Zanchettin vs an LP scan, inclusions, referee.
dz_add_test(test_sim_baselines test_baselines.cpp)
target_link_libraries(test_sim_baselines PRIVATE dz_sim)

# Campaign framework: Hammersley vectors, determinism, --jobs/--shard/merge byte identity.
dz_add_test(test_sim_campaign test_campaign.cpp)
target_link_libraries(test_sim_campaign PRIVATE dz_sim)

# Small versions of part1 (20 runs), part2 (20 states), table3 (300 states) with their asserts.
dz_add_test(test_sim_studies test_studies.cpp TIMEOUT 300)
target_link_libraries(test_sim_studies PRIVATE dz_sim)

# A small campaign through GNU parallel: 3 shards merged byte-identical to the unsharded run.
add_test(NAME sim_campaign_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_parallel.sh $<TARGET_FILE:dz>)
set_tests_properties(sim_campaign_parallel PROPERTIES SKIP_RETURN_CODE ${DZ_TEST_SKIP_CODE})
dz_set_test(sim_campaign_parallel TIMEOUT 120)
