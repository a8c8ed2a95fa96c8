add_executable(threepoint_bench bench.cpp)
target_link_libraries(threepoint_bench PRIVATE threepoint::threepoint)
option(THREEPOINT_BENCH_NATIVE "Build the benchmark for this machine's CPU (-march=native)" ON)
set(_tp_bench_flags -O3)
if(THREEPOINT_BENCH_NATIVE)
  list(APPEND _tp_bench_flags -march=native)
endif()
target_compile_options(threepoint_bench PRIVATE ${_tp_bench_flags})
string(JOIN " " _tp_flag_string ${_tp_bench_flags})
target_compile_definitions(threepoint_bench PRIVATE
  THREEPOINT_BENCH_FLAGS="${_tp_flag_string}"
  THREEPOINT_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
