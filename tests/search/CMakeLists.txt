dz_test_area(unit)
dz_add_test(test_policies test_policies.cpp)
dz_add_test(test_safety_params test_safety_params.cpp)
dz_add_test(test_closed_form test_closed_form.cpp TIMEOUT 45)  # 4.9 s Release, 69 s ASan
dz_add_test(test_delta_search test_delta_search.cpp)
dz_add_test(test_delta_search_methods test_delta_search_methods.cpp)
dz_add_test(test_delta_search_wcet test_delta_search_wcet.cpp)
# One binary, four tests: test_safety_property_shard0..3 run it with DZ_SHARD=k.
add_executable(test_safety_property_shard test_safety_property_shard.cpp)
target_link_libraries(test_safety_property_shard PRIVATE dz_safety GTest::gtest GTest::gtest_main)
target_compile_options(test_safety_property_shard PRIVATE ${DZ_WARNINGS})
foreach(shard 0 1 2 3)
  # 9.4-10.5 s Release, 28-62 s ASan
  add_test(NAME test_safety_property_shard${shard}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/core/ctest_gtest.sh $<TARGET_FILE:test_safety_property_shard>)
  set_tests_properties(test_safety_property_shard${shard} PROPERTIES SKIP_RETURN_CODE ${DZ_TEST_SKIP_CODE}
                       ENVIRONMENT "DZ_SHARD=${shard}")
  dz_set_test(test_safety_property_shard${shard} TIMEOUT 60 LABELS property)
endforeach()
dz_add_test(test_closed_form_vs_search test_closed_form_vs_search.cpp LABELS crosscheck
            TIMEOUT 60)  # 9.0 s Release, 39 s ASan
dz_add_test(test_safety_property_monotone test_safety_property_monotone.cpp LABELS property)
dz_add_test(test_safety_property_experiments test_safety_property_experiments.cpp LABELS property)
target_link_libraries(test_safety_property_experiments PRIVATE dz_sim)  # sim/loop/paper_experiments
dz_add_test(test_delta_search_swept test_delta_search_swept.cpp)
dz_add_test(test_swept_triangle test_swept_triangle.cpp)  # 0.3 s Release
dz_add_test(test_domain_limits test_domain_limits.cpp)
dz_add_test(test_closed_form_domain test_closed_form_domain.cpp)
dz_add_test(test_review_regressions test_review_regressions.cpp)
dz_add_test(test_certified_steps test_certified_steps.cpp LABELS property TIMEOUT 300)  # 5 s Release (user), ASan not measured
dz_add_test(test_zero_length_links test_zero_length_links.cpp)
dz_add_test(test_broad_levels test_broad_levels.cpp)
