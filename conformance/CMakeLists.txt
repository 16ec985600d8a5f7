# fixedgl_conformance: renders the scene corpus through FixedGL and Mesa's
# OSMesa and compares them bit for bit. It dlopen()s both libraries (they
# export the same names), so it must not link against fixedgl.

# Debian 12's OpenImageIO CMake package references tools (iconvert, ...) of a
# package that is usually not installed and then fails hard, so pkg-config
# comes first and the CMake package is only the fallback.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FIXEDGL_OIIO IMPORTED_TARGET OpenImageIO)
endif()
if(TARGET PkgConfig::FIXEDGL_OIIO)
  set(FIXEDGL_OIIO_TARGET PkgConfig::FIXEDGL_OIIO)
else()
  find_package(OpenImageIO CONFIG REQUIRED)
  set(FIXEDGL_OIIO_TARGET OpenImageIO::OpenImageIO)
endif()

# The harness: everything a program needs to render scenes through both
# libraries and compare them (and through refgl, the double-precision
# reference), with the scene helpers bench/ shares (scene_util, gears). The runner and bench/ link it, so it is
# compiled once.
add_library(fixedgl_harness STATIC
  gl_dispatch.cpp
  render.cpp
  compare.cpp
  images.cpp
  scene_util.cpp
  gears.cpp
  reference/refgl.cpp
  reference/exact_compare.cpp)
target_include_directories(fixedgl_harness PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fixedgl_harness PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_harness PUBLIC ${FIXEDGL_OIIO_TARGET} ${CMAKE_DL_LIBS})

add_executable(fixedgl_conformance
  runner.cpp
  scenes.cpp
  scenes_raster.cpp
  scenes_accum.cpp
  scenes_list_attribs.cpp
  scenes_transform.cpp
  scenes_random.cpp
  scenes_batching.cpp
  scenes_arrays.cpp
  scenes_lighting.cpp
  scenes_stress.cpp
  scenes_stress_suite.cpp
  scenes_lists.cpp
  scenes_fragment.cpp
  scenes_lines.cpp
  scenes_bitmap.cpp
  scenes_clip_planes.cpp
  scenes_polygon_mode.cpp
  scenes_fog.cpp
  scenes_texture.cpp
  scenes_texture3d.cpp
  scenes_multitexture.cpp
  scenes_depthtex.cpp
  scenes_pixels.cpp
  scenes_gl14.cpp
  scenes_eval.cpp)
target_compile_options(fixedgl_conformance PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_conformance PRIVATE fixedgl_harness)

# The default --fixedgl is the library built alongside; without the fixedgl
# target (this directory built on its own) --fixedgl must be given.
if(TARGET fixedgl)
  add_dependencies(fixedgl_conformance fixedgl)
  target_compile_definitions(fixedgl_conformance PRIVATE
    FIXEDGL_DEFAULT_LIBRARY="$<TARGET_FILE:fixedgl>")
endif()

# Twice: with three worker threads (more than CI's cores, so tiles change
# hands) and with one, so every thread count is held to Mesa's images. The
# one-thread run also turns the sixteen-lane fill kernels off, so that on an
# AVX-512 machine the eight-lane ones are held to the same images.
add_test(NAME conformance
         COMMAND fixedgl_conformance --out ${CMAKE_BINARY_DIR}/conformance-out)
set_tests_properties(conformance PROPERTIES
                     ENVIRONMENT "${FIXEDGL_MESA_SANITIZER_ENV};FIXEDGL_THREADS=3")
add_test(NAME conformance_one_thread
         COMMAND fixedgl_conformance --out ${CMAKE_BINARY_DIR}/conformance-one-thread-out)
set_tests_properties(conformance_one_thread PROPERTIES
                     ENVIRONMENT "${FIXEDGL_MESA_SANITIZER_ENV};FIXEDGL_THREADS=1;FIXEDGL_AVX512=0")

# The numerical stress suite against refgl, the double-precision reference:
# fails when FixedGL is farther from the exact image than OSMesa is (mean or
# maximum error, coverage, or any pixel where OSMesa is sound: a NaN reaching
# a pixel), besides the bit-exact comparison every scene gets. About 9 s of
# CPU in a release build and 27 s under ASan/UBSan (the million-vertex strips
# and polygons dominate); the timeout catches a hang. Mesa runs in the same
# process, hence the sanitizer environment.
add_test(NAME stress
         COMMAND fixedgl_conformance --stress --filter stress_
                 --out ${CMAKE_BINARY_DIR}/stress-out)
set_tests_properties(stress PROPERTIES TIMEOUT 300 ENVIRONMENT "${FIXEDGL_MESA_SANITIZER_ENV}")
