dz_test_area(noheap)
dz_add_test(test_noheap test_noheap.cpp alloc_counter.cpp)
target_include_directories(test_noheap PRIVATE ${PROJECT_SOURCE_DIR})
