# fixedgl_fuzzer: libFuzzer drives FixedGL's GL and OSMesa entry points from
# bytes (gl_fuzzer.cpp). Linked with the library's objects, as the internal
# tests are; the executable defines the gl* symbols exactly once.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIXEDGL_FUZZ needs clang (CC=clang CXX=clang++)")
endif()

add_executable(fixedgl_fuzzer
  gl_fuzzer.cpp fuzz_contexts.cpp fuzz_generators.cpp fuzz_arrays.cpp fuzz_entrypoints.cpp)
target_include_directories(fixedgl_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fixedgl_fuzzer PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_fuzzer PRIVATE fixedgl_core m ${CMAKE_DL_LIBS} pthread)
target_link_options(fixedgl_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
