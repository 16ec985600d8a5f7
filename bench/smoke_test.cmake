# Runs fixedgl_bench on one scene for one frame and checks what it wrote:
#   cmake -DBENCH=<fixedgl_bench> -DCSV=<path> -P smoke_test.cmake
# Fails when the bench exits non-zero, or the CSV lacks its header or the
# scene's row with numbers in the time and mismatch columns.
set(SCENE gears_display_lists)
file(REMOVE ${CSV})
execute_process(COMMAND ${BENCH} --frames 1 --filter ${SCENE} --csv ${CSV}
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
if(NOT header MATCHES "^scene,mode,run,.*,fixedgl_ms,osmesa_ms,speedup,mismatching_color_pixels,mismatching_depth_pixels")
  message(FATAL_ERROR "unexpected CSV header: ${header}")
endif()
list(GET lines 1 row)
# scene, mode, run, driver, threads x2, frames, then two positive times.
if(NOT row MATCHES "^${SCENE},exact,[a-z0-9]+,[a-z]+,[0-9]+,1,1,[0-9.e-]+,[0-9.e-]+,[0-9.e-]+,[0-9]+,[0-9]+,")
  message(FATAL_ERROR "unexpected CSV row: ${row}")
endif()
