# The small shared helpers of compiler/support: the number formatter, percent-encoding,
# enumerator names, trimming.
add_executable(rcl-support-tests
  number_format_test.cpp
  percent_encoding_test.cpp
  enum_names_test.cpp
  trim_test.cpp)
target_link_libraries(rcl-support-tests PRIVATE rcl_support GTest::gtest_main)
gtest_discover_tests(rcl-support-tests)
