# Unit tests (GoogleTest), in these executables:
#
#  fixedgl_internal_tests  the rasterizer and the clipper through their C++
#                          API, linked with the library's objects; expectations
#                          come from the GL spec's rules, computed in the test.
#  fixedgl_thread_tests    contexts on several threads at once and leak-free
#                          create/draw/destroy cycles, through the public API
#                          of the library's objects (no Mesa in the process);
#                          scripts/test also runs it under ThreadSanitizer.
#  fixedgl_oom_tests       GL_OUT_OF_MEMORY instead of a crash, in a child
#                          process with a limited address space.
#  fixedgl_vs_mesa_tests   GL calls on FixedGL and on Mesa's OSMesa side by side
#                          (dlopen()ed through conformance/gl_dispatch.cpp);
#                          Mesa's answer in the same run is the expectation.
#                          Deliberately NOT linked with fixedgl_core: the
#                          executable must not define gl* symbols that either
#                          dlopen()ed library could bind to.
#
# ctest names are "unit.<Suite>.<Test>", so `ctest -R unit` runs them all.
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

add_executable(fixedgl_internal_tests
  raster_rules_test.cpp
  clip_test.cpp
  depth_bounds_test.cpp)
target_include_directories(fixedgl_internal_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(fixedgl_internal_tests PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_internal_tests PRIVATE
  fixedgl_core GTest::gtest_main Threads::Threads m ${CMAKE_DL_LIBS})

# A program drawing from an atexit handler, after thread_local storage is gone.
add_executable(fixedgl_atexit_draw_test atexit_draw_test.cpp)
target_compile_options(fixedgl_atexit_draw_test PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_atexit_draw_test PRIVATE fixedgl_core Threads::Threads m ${CMAKE_DL_LIBS})
add_test(NAME unit.atexit_draw COMMAND fixedgl_atexit_draw_test)

add_executable(fixedgl_thread_tests thread_test.cpp)
target_compile_options(fixedgl_thread_tests PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_thread_tests PRIVATE
  fixedgl_core GTest::gtest_main Threads::Threads m ${CMAKE_DL_LIBS})

add_executable(fixedgl_vs_mesa_tests
  accum_test.cpp
  pixel_map_test.cpp
  list_attribs_test.cpp
  matrix_test.cpp
  api_errors_test.cpp
  texture_test.cpp
  texture3d_test.cpp
  depth_texture_test.cpp
  multitexture_test.cpp
  api_state_test.cpp
  fuzz_findings_test.cpp
  occlusion_query_test.cpp
  selection_feedback_test.cpp
  share_group_test.cpp
  support/dual_gl.cpp
  ${PROJECT_SOURCE_DIR}/conformance/gl_dispatch.cpp)
target_include_directories(fixedgl_vs_mesa_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/conformance)
target_compile_options(fixedgl_vs_mesa_tests PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_compile_definitions(fixedgl_vs_mesa_tests PRIVATE
  FIXEDGL_LIBRARY_PATH="$<TARGET_FILE:fixedgl>"
  MESA_OSMESA_LIBRARY_PATH="${FIXEDGL_MESA_OSMESA_LIBRARY}")
target_link_libraries(fixedgl_vs_mesa_tests PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
add_dependencies(fixedgl_vs_mesa_tests fixedgl)

# GL_OUT_OF_MEMORY under an address-space limit (in a forked child).
add_executable(fixedgl_oom_tests oom_test.cpp)
target_compile_options(fixedgl_oom_tests PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(fixedgl_oom_tests PRIVATE
  fixedgl_core GTest::gtest_main Threads::Threads m ${CMAKE_DL_LIBS})

gtest_discover_tests(fixedgl_internal_tests TEST_PREFIX "unit.")
gtest_discover_tests(fixedgl_oom_tests TEST_PREFIX "unit.")
gtest_discover_tests(fixedgl_thread_tests TEST_PREFIX "unit.")
# Mesa's llvmpipe keeps LLVM allocations for the life of the process; under
# the sanitizers those are suppressed by library name (FixedGL's are not).
gtest_discover_tests(fixedgl_vs_mesa_tests TEST_PREFIX "unit."
  PROPERTIES ENVIRONMENT "${FIXEDGL_MESA_SANITIZER_ENV}")

# The drop-in test: an unchanged OSMesa program linked with Mesa's
# libOSMesa.so.8, run on Mesa and on FixedGL (LD_LIBRARY_PATH, LD_PRELOAD).
# Built against the system's GL headers, not FixedGL's.
add_executable(dropin_osmesa_program dropin/osmesa_program.c)
target_include_directories(dropin_osmesa_program PRIVATE /usr/include)
target_link_libraries(dropin_osmesa_program PRIVATE ${FIXEDGL_MESA_OSMESA_LIBRARY} m)
add_test(NAME dropin.osmesa_program
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dropin/run_dropin.sh
          $<TARGET_FILE:dropin_osmesa_program> $<TARGET_FILE_DIR:fixedgl> $<TARGET_FILE:fixedgl>)
set_tests_properties(dropin.osmesa_program PROPERTIES ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
add_dependencies(dropin_osmesa_program fixedgl)

# Self-checks of refgl, the conformance runner's double-precision reference
# (--exact-reference): pixels whose exact values follow from the GL 1.x
# equations by hand. Needs neither FixedGL nor Mesa.
add_executable(refgl_tests
  refgl_test.cpp
  ${PROJECT_SOURCE_DIR}/conformance/reference/refgl.cpp)
target_include_directories(refgl_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/conformance)
target_compile_options(refgl_tests PRIVATE ${FIXEDGL_COMMON_FLAGS})
target_link_libraries(refgl_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(refgl_tests TEST_PREFIX "unit.")

# --- GLX: real X programs under Xvfb (tests/glx) ---
# Each runs in its own Xvfb (glx/xvfb_run.sh) with FixedGL put in place by
# linking or LD_LIBRARY_PATH, and the reference, Mesa's OSMesa behind the same
# GLX layer, by LD_LIBRARY_PATH=build/mesa-glx.
find_package(X11)
set(glx_asan_env "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")

# libfixedgl must not need X: headless OSMesa programs run without it.
add_test(NAME glx.no_libx11_needed
  COMMAND sh -c "! readelf -d \"$1\" | grep -q 'NEEDED.*libX' && echo 'no NEEDED libX*'"
          sh $<TARGET_FILE:fixedgl>)

add_executable(ppm_diff glx/ppm_diff.cpp)
target_compile_options(ppm_diff PRIVATE ${FIXEDGL_COMMON_FLAGS})

if(X11_FOUND AND TARGET glx_over_mesa_osmesa)
  # The GLX unit test: an X program linked with FixedGL's libGL.
  add_executable(glx_test glx/glx_test.c)
  target_compile_options(glx_test PRIVATE ${FIXEDGL_COMMON_FLAGS})
  target_link_libraries(glx_test PRIVATE fixedgl X11::X11 Threads::Threads ${CMAKE_DL_LIBS})
  add_test(NAME glx.unit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb_run.sh
           $<TARGET_FILE:glx_test>)
  set_tests_properties(glx.unit PROPERTIES ENVIRONMENT "${glx_asan_env}")
  add_test(NAME glx.getprocaddress_every_export
    COMMAND sh -c "nm -D --defined-only \"$1\" | awk '{print $3}' | \"$2\" --every-export-from-stdin"
            sh $<TARGET_FILE:fixedgl> $<TARGET_FILE:glx_test>)
  set_tests_properties(glx.getprocaddress_every_export PROPERTIES ENVIRONMENT "${glx_asan_env}")

  # A freeglut program built as any would be (system headers, -lglut -lGL).
  find_library(GLUT_LIBRARY_SO glut)
  find_library(SYSTEM_GL_LIBRARY GL)
  if(GLUT_LIBRARY_SO AND SYSTEM_GL_LIBRARY)
    add_executable(glut_shapes glx/glut_shapes.c)
    target_link_libraries(glut_shapes PRIVATE ${GLUT_LIBRARY_SO} ${SYSTEM_GL_LIBRARY})
    add_test(NAME glx.freeglut_vs_mesa
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb_run.sh
              ${CMAKE_CURRENT_SOURCE_DIR}/glx/compare_glut.sh $<TARGET_FILE_DIR:fixedgl>
              $<TARGET_FILE:glut_shapes> $<TARGET_FILE:ppm_diff>)
    set_tests_properties(glx.freeglut_vs_mesa PROPERTIES ENVIRONMENT "${glx_asan_env}")
    add_dependencies(glut_shapes fixedgl glx_over_mesa_osmesa)

    # A GLX program of our own, linked as any would be, compared with Mesa
    # case by case: front and back buffers, shared lists, glXUseXFont.
    add_executable(glx_compare glx/glx_compare.c)
    target_link_libraries(glx_compare PRIVATE ${SYSTEM_GL_LIBRARY} X11::X11 Threads::Threads)
    add_dependencies(glx_compare fixedgl glx_over_mesa_osmesa)
    foreach(glx_case buffers shared-lists xfont accum swap-thread)
      add_test(NAME glx.${glx_case}_vs_mesa
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb_run.sh
                ${CMAKE_CURRENT_SOURCE_DIR}/glx/compare_glx.sh $<TARGET_FILE_DIR:fixedgl>
                $<TARGET_FILE:glx_compare> $<TARGET_FILE:ppm_diff> ${glx_case})
      set_tests_properties(glx.${glx_case}_vs_mesa PROPERTIES ENVIRONMENT "${glx_asan_env}")
    endforeach()
  endif()

  find_program(GLXGEARS glxgears)
  find_program(APITRACE apitrace)
  find_program(GLRETRACE glretrace)
  if(GLXGEARS AND APITRACE AND GLRETRACE)
    add_test(NAME glx.glxgears_retrace_vs_mesa
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb_run.sh
              ${CMAKE_CURRENT_SOURCE_DIR}/glx/compare_gears_trace.sh
              $<TARGET_FILE_DIR:fixedgl> $<TARGET_FILE:ppm_diff>)
    set_tests_properties(glx.glxgears_retrace_vs_mesa PROPERTIES ENVIRONMENT "${glx_asan_env}")
  endif()

  # piglit's GL 1.x groups and its glx group on FixedGL and on the Mesa shim,
  # in one run, FixedGL's results
  # held to tests/piglit/expected.txt (run_piglit.py). Release builds only:
  # the piglit programs are not instrumented, and one run takes minutes.
  set(PIGLIT_BIN /usr/lib/x86_64-linux-gnu/piglit/bin)
  find_package(Python3 COMPONENTS Interpreter)
  if(EXISTS ${PIGLIT_BIN} AND Python3_FOUND AND NOT FIXEDGL_SANITIZE)
    add_test(NAME glx.piglit_vs_mesa
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glx/xvfb_run.sh
              ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/piglit/run_piglit.py
              --fixedgl $<TARGET_FILE_DIR:fixedgl>
              --mesa $<TARGET_FILE_DIR:fixedgl>/mesa-glx
              --expect ${CMAKE_CURRENT_SOURCE_DIR}/piglit/expected.txt)
    set_tests_properties(glx.piglit_vs_mesa PROPERTIES TIMEOUT 1500)
  endif()
endif()
