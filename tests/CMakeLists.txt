# Tests: depend on the kernel and the oracles (and GoogleTest).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(topofuzz_tests
  test_errors.cpp
  test_kernel.cpp
  test_known_meshes.cpp
  test_linear_policy.cpp
  test_model.cpp
  test_random_sequences.cpp
  test_validators.cpp)
target_link_libraries(topofuzz_tests PRIVATE topofuzz::oracles topofuzz::fuzz GTest::gtest GTest::gtest_main
                      topofuzz_warnings)
gtest_discover_tests(topofuzz_tests DISCOVERY_TIMEOUT 60)
