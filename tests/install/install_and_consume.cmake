# ctest script: install the build tree into a scratch prefix, then configure, build and run a
# separate project that finds it with find_package(voxplan), and run the installed CLI (with shared
# libraries, it finds them through its RPATH). .ci/run runs it on a static and a shared build.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_and_consume.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${WORK_DIR}/prefix"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/install/consumer;-B;${WORK_DIR}/build;-G;Ninja;-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/build"
    "${WORK_DIR}/build/consumer"
    "${WORK_DIR}/prefix/bin/voxplan;--version")
  execute_process(COMMAND ${step} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "step failed (${result}): ${step}\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "consumer: ${out}")

# The installed CLI writes a viewer page from the installed viewer (share/voxplan/viewer), looked
# for beside the program before the build tree's.
if(EXISTS "${BUILD_DIR}/viewer/index.html")
  if(NOT EXISTS "${WORK_DIR}/prefix/share/voxplan/viewer/index.html")
    message(FATAL_ERROR "the viewer page is not installed under share/voxplan/viewer")
  endif()
  execute_process(COMMAND "${WORK_DIR}/prefix/bin/voxplan" plan "${SOURCE_DIR}/examples/four_pillars_3x3x6.json"
                          --teams 2 --no-baseline --quiet --html "${WORK_DIR}/view.html"
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0 OR NOT EXISTS "${WORK_DIR}/view.html")
    message(FATAL_ERROR "the installed CLI did not write a viewer page (${result}):\n${out}\n${err}")
  endif()
  message(STATUS "installed CLI wrote a viewer page")
endif()
