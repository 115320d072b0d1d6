dz_add_test(test_kinematics test_fk_reference.cpp test_velocity.cpp test_errors.cpp)
