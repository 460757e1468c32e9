# Fuzz harnesses, one per reader (docs/fuzzing.md). With VOXPLAN_BUILD_FUZZERS (clang only) each is
# a libFuzzer binary fuzz_<name>; with the tests, each is also a replay binary replay_<name> that
# ctest runs on the harness's seed corpus (corpus/<name>/) and on every input a fuzzer once failed
# on (regressions/<name>/), so a fixed finding stays fixed in the normal build.
set(harnesses scenario_json robot_model_json faults_json order_json plan_json goxel binvox vox
    mesh_off mesh_obj mesh_stl mesh_ply)
set(VOXPLAN_FUZZ_HARNESSES ${harnesses} PARENT_SCOPE)

# voxplan_fuzz_target(<target> <harness> [extra sources...])
function(voxplan_fuzz_target target harness)
  if(harness MATCHES "^mesh_(.+)$")
    add_executable(${target} mesh.cpp ${ARGN})
    target_compile_definitions(${target} PRIVATE VOXPLAN_FUZZ_MESH_EXTENSION=".${CMAKE_MATCH_1}")
  else()
    add_executable(${target} ${harness}.cpp ${ARGN})
  endif()
  target_link_libraries(${target} PRIVATE voxplan::io voxplan::planning)
  voxplan_warnings(${target})
endfunction()

if(VOXPLAN_BUILD_FUZZERS)
  add_custom_target(fuzzers)
endif()
foreach(harness ${harnesses})
  if(VOXPLAN_BUILD_FUZZERS)
    voxplan_fuzz_target(fuzz_${harness} ${harness})
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${harness})
  endif()
  if(VOXPLAN_BUILD_TESTS)
    voxplan_fuzz_target(replay_${harness} ${harness} replay_main.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
    endif()
    add_test(NAME Fuzz.${harness}.ReplaysCorpusAndRegressions COMMAND replay_${harness} ${inputs})
  endif()
endforeach()
