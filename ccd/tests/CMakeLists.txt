# One GoogleTest executable per topic, each registered with ctest.
include(GoogleTest)
