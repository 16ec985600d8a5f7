# fixedgl_bench: the bench scenes on FixedGL and Mesa's OSMesa, through the
# conformance harness (both libraries dlopen()ed, so like the runner it must
# not link fixedgl). scripts/bench builds and runs it.
add_executable(fixedgl_bench
  main.cpp
  bench_scenes.cpp
  geometry.cpp
  measure.cpp
  report.cpp)
target_compile_options(fixedgl_bench PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_bench PRIVATE fixedgl_harness)
add_dependencies(fixedgl_bench fixedgl)
target_compile_definitions(fixedgl_bench PRIVATE
  FIXEDGL_DEFAULT_LIBRARY="$<TARGET_FILE:fixedgl>")

# Smoke test: one scene, one frame; fails on a non-zero exit or a CSV without
# the scene's row. No timing is checked.
add_test(NAME bench.smoke
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fixedgl_bench>
          -DCSV=${CMAKE_CURRENT_BINARY_DIR}/smoke.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
# The fast precision mode: runs, is labelled, and stays near refgl.
add_test(NAME bench.smoke_fast
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fixedgl_bench> -DMODE=fast
          -DCSV=${CMAKE_CURRENT_BINARY_DIR}/smoke_fast.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)
# The feature-off pairs get their alternately timed ratios.
add_test(NAME bench.smoke_pairs
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fixedgl_bench> -DMODE=pairs
          -DCSV=${CMAKE_CURRENT_BINARY_DIR}/smoke_pairs.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.cmake)

# fixedgl_kernels: Google Benchmark microbenchmarks of the hot kernels, linked
# with the library's objects like fixedgl_internal_tests (so internal
# functions are callable). Run by scripts/bench, never by ctest.
find_package(benchmark QUIET)
find_package(Threads REQUIRED)
if(benchmark_FOUND)
  add_executable(fixedgl_kernels micro/kernels.cpp)
  target_compile_options(fixedgl_kernels PRIVATE ${FIXEDGL_COMMON_FLAGS})
  target_link_libraries(fixedgl_kernels PRIVATE
    fixedgl_core benchmark::benchmark Threads::Threads m ${CMAKE_DL_LIBS})
else()
  message(STATUS "Google Benchmark (libbenchmark-dev) not found: no fixedgl_kernels")
endif()
