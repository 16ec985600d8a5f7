# Runs fixedgl_bench on one scene for one frame and checks what it wrote:
#   cmake -DBENCH=<fixedgl_bench> -DCSV=<path> [-DMODE=fast] -P smoke_test.cmake
# Fails when the bench exits non-zero, or the CSV lacks its header or the
# scene's row with numbers in the time and mismatch columns. With MODE=fast
# (FIXEDGL_PRECISION=fast) it also measures both libraries against refgl and
# fails when the fast mode's mean error exceeds OSMesa's by more than 0.05 of
# a colour step.
if(NOT MODE)
  set(MODE exact)
endif()
set(SCENE gears_display_lists)
set(ARGS --frames 1 --filter ${SCENE} --csv ${CSV})
if(MODE STREQUAL fast)
  set(SCENE sphere_20k_specular)
  set(ARGS --frames 1 --filter ${SCENE} --csv ${CSV} --exact-reference)
endif()
file(REMOVE ${CSV})
execute_process(COMMAND ${CMAKE_COMMAND} -E env FIXEDGL_PRECISION=${MODE} ${BENCH} ${ARGS}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fixedgl_bench exited with ${status}")
endif()
if(NOT EXISTS ${CSV})
  message(FATAL_ERROR "fixedgl_bench wrote no CSV")
endif()
file(STRINGS ${CSV} lines)
list(LENGTH lines count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "expected a header and one row, got ${count} lines")
endif()
list(GET lines 0 header)
if(NOT header MATCHES "^scene,mode,run,.*,fixedgl_ms,osmesa_ms,speedup,mismatching_color_pixels,mismatching_depth_pixels,fixedgl_error_mean,fixedgl_error_max,osmesa_error_mean,")
  message(FATAL_ERROR "unexpected CSV header: ${header}")
endif()
list(GET lines 1 row)
# scene, mode, run, driver, threads x2, frames, then two positive times.
if(NOT row MATCHES "^${SCENE},${MODE},[a-z0-9]+,[a-z]+,[0-9]+,[0-9]+,1,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9]+,[0-9]+,")
  message(FATAL_ERROR "unexpected CSV row: ${row}")
endif()
if(MODE STREQUAL fast)
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 12 fixedgl_error)
  list(GET cells 14 osmesa_error)
  if(fixedgl_error STREQUAL "" OR osmesa_error STREQUAL "")
    message(FATAL_ERROR "no error against refgl in: ${row}")
  endif()
  execute_process(COMMAND python3 -c "import sys; sys.exit(0 if ${fixedgl_error} <= ${osmesa_error} + 0.05 else 1)"
                  RESULT_VARIABLE within)
  if(NOT within EQUAL 0)
    message(FATAL_ERROR "fast mode's error ${fixedgl_error} exceeds OSMesa's ${osmesa_error} + 0.05")
  endif()
endif()
