dz_test_area(unit)
dz_add_test(test_kinematics test_fk_reference.cpp test_velocity.cpp test_errors.cpp
            test_generic_chain.cpp)
# Zero-allocation proof with the counting hook owned by tests/noheap.
dz_add_test(test_kinematics_noheap test_kinematics_noheap.cpp
            ${PROJECT_SOURCE_DIR}/tests/noheap/alloc_counter.cpp LABELS noheap)
target_include_directories(test_kinematics_noheap PRIVATE ${PROJECT_SOURCE_DIR})
