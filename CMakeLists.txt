cmake_minimum_required(VERSION 3.16)
project(FixedGL VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FIXEDGL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FIXEDGL_BUILD_TESTS "Build unit tests and the conformance runner" ON)
option(FIXEDGL_BUILD_BENCH "Build bench/ (fixedgl_bench, the kernel microbenchmarks) without the tests" OFF)
# The GL-call fuzzer (tests/fuzz/): clang only; the library's objects get
# libFuzzer's coverage instrumentation, ASan and UBSan. Build its one target,
# fixedgl_fuzzer (scripts/fuzz does), not the whole tree.
option(FIXEDGL_FUZZ "Build the libFuzzer GL-call fuzzer (clang)" OFF)
# ThreadSanitizer for the thread tests (scripts/test builds only those).
option(FIXEDGL_TSAN "Build with ThreadSanitizer" OFF)

include(GNUInstallDirs)

# Exact mode reproduces llvmpipe's arithmetic: the compiler must never fuse a
# multiply-add on its own (mesa-reference.md, "FMA policy"). Fusion happens
# only where llvmpipe fuses, through numerics/fma.h.
set(FIXEDGL_COMMON_FLAGS -Wall -Wextra -ffp-contract=off -fno-math-errno)
if(FIXEDGL_SANITIZE)
  list(APPEND FIXEDGL_COMMON_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
       -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The environment of tests that run Mesa's OSMesa in the same process: the
# sanitizers leave Mesa's own leaks and memory errors to Mesa (by library
# name, tests/*_mesa.supp); FixedGL's stay fatal.
set(FIXEDGL_MESA_SANITIZER_ENV
    "ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0:suppressions=${PROJECT_SOURCE_DIR}/tests/asan_mesa.supp"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan_mesa.supp")
if(FIXEDGL_FUZZ)
  list(APPEND FIXEDGL_COMMON_FLAGS -fsanitize=fuzzer-no-link,address,undefined
       -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
endif()
if(FIXEDGL_TSAN)
  list(APPEND FIXEDGL_COMMON_FLAGS -fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

file(GLOB FIXEDGL_SOURCES CONFIGURE_DEPENDS
     src/api/*.cpp src/state/*.cpp src/tnl/*.cpp src/raster/*.cpp
     src/numerics/*.cpp src/winsys/*.cpp src/winsys/glx/*.cpp src/lists/*.cpp)
# The GLX layer, written once over the OSMesa API (winsys/glx/backend.h):
# built into libfixedgl with FixedGL's OSMesa, and into the Mesa shim below.
file(GLOB FIXEDGL_GLX_SOURCES CONFIGURE_DEPENDS src/winsys/glx/*.cpp)

set(FIXEDGL_MESA_OSMESA_LIBRARY /usr/lib/x86_64-linux-gnu/libOSMesa.so.8
    CACHE FILEPATH "Mesa's libOSMesa, the reference FixedGL is compared with")

# The library's code as objects: linked into libfixedgl.so, and into the unit
# tests, which reach internals the shared library does not export.
add_library(fixedgl_core OBJECT ${FIXEDGL_SOURCES})
target_include_directories(fixedgl_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(fixedgl_core PRIVATE ${FIXEDGL_COMMON_FLAGS})
# The library itself at -O3 in RelWithDebInfo too (the build the scripts
# use, -O2 by default): one thread, A/B in both orders, it measured 4-8%
# faster on the vertex- and setup-bound bench scenes. Not for the sanitizer
# builds, which check correctness and would only compile slower.
if(NOT FIXEDGL_SANITIZE AND NOT FIXEDGL_FUZZ AND NOT FIXEDGL_TSAN)
  target_compile_options(fixedgl_core PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
endif()
set_target_properties(fixedgl_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(fixedgl SHARED $<TARGET_OBJECTS:fixedgl_core>)
target_include_directories(fixedgl
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Only the GL/OSMesa API is exported (GLAPI marks it, the version script
# enforces it); -Bsymbolic keeps our own calls inside the library even when
# another libGL is loaded beside us. -z nodelete: dlclose() never unmaps the
# library, whose worker threads (FIXEDGL_THREADS) sleep inside its code.
set_target_properties(fixedgl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
target_link_options(fixedgl PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined -Wl,-z,nodelete
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/fixedgl.map)
set_property(TARGET fixedgl APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/fixedgl.map)
target_link_libraries(fixedgl PRIVATE m ${CMAKE_DL_LIBS} pthread)

# Drop-in names in the build folder: LD_LIBRARY_PATH=<build> puts FixedGL under
# an unchanged program that wants libGL.so.1 or libOSMesa.so.8.
foreach(alias libGL.so.1 libGL.so libOSMesa.so.8 libOSMesa.so)
  add_custom_command(TARGET fixedgl POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:fixedgl> ${alias}
    WORKING_DIRECTORY $<TARGET_FILE_DIR:fixedgl>)
endforeach()

# The reference for windowed programs: the same GLX layer over Mesa's
# libOSMesa.so.8 (not installed). build/mesa-glx/libGL.so.1 names it, so
# LD_LIBRARY_PATH=build/mesa-glx runs a program's GL on Mesa through the
# same windowing code FixedGL's runs through (scripts/run --mesa).
if(EXISTS ${FIXEDGL_MESA_OSMESA_LIBRARY})
  add_library(glx_over_mesa_osmesa SHARED ${FIXEDGL_GLX_SOURCES}
              src/winsys/glx/mesa_shim/backend_mesa.cpp)
  target_include_directories(glx_over_mesa_osmesa PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(glx_over_mesa_osmesa PRIVATE ${FIXEDGL_COMMON_FLAGS})
  target_compile_definitions(glx_over_mesa_osmesa PRIVATE
    FGL_GLX_VENDOR="FixedGL GLX over Mesa OSMesa")
  set_target_properties(glx_over_mesa_osmesa PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set(shim_map ${CMAKE_CURRENT_SOURCE_DIR}/src/winsys/glx/mesa_shim/shim.map)
  target_link_options(glx_over_mesa_osmesa PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined
    -Wl,--version-script=${shim_map})
  set_property(TARGET glx_over_mesa_osmesa APPEND PROPERTY LINK_DEPENDS ${shim_map})
  target_link_libraries(glx_over_mesa_osmesa PRIVATE ${FIXEDGL_MESA_OSMESA_LIBRARY}
                        ${CMAKE_DL_LIBS} pthread)
  add_custom_command(TARGET glx_over_mesa_osmesa POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory mesa-glx
    COMMAND ${CMAKE_COMMAND} -E create_symlink ../$<TARGET_FILE_NAME:glx_over_mesa_osmesa>
            mesa-glx/libGL.so.1
    WORKING_DIRECTORY $<TARGET_FILE_DIR:glx_over_mesa_osmesa>)
endif()

# --- install: headers, library, drop-in names, CMake package, pkg-config ---
install(TARGETS fixedgl EXPORT FixedGLTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/GL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(CODE "foreach(a libGL.so.1 libOSMesa.so.8)
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink libfixedgl.so
    \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/\${a})
endforeach()")
install(EXPORT FixedGLTargets NAMESPACE FixedGL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FixedGL)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/FixedGLConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/FixedGLConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FixedGL)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FixedGLConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/FixedGLConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/FixedGLConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/FixedGL)
configure_file(cmake/fixedgl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fixedgl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixedgl.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(FIXEDGL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# bench/ reuses the conformance harness, so either option brings in conformance/.
if(FIXEDGL_BUILD_TESTS OR FIXEDGL_BUILD_BENCH)
  enable_testing()
  add_subdirectory(conformance)
  add_subdirectory(bench)
endif()
if(FIXEDGL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
