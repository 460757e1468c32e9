include(GoogleTest)

# voxplan_add_test(<name> <source>... LIBS <target>...): one GoogleTest executable, tests discovered.
function(voxplan_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VOXPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VOXPLAN_BINARY="$<TARGET_FILE:voxplan>")
  voxplan_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

voxplan_add_test(test_geometry
  geometry/test_lattice.cpp geometry/test_configuration.cpp geometry/test_connectivity.cpp
  geometry/test_shape_analysis.cpp geometry/test_solid_voxelizer.cpp geometry/test_mesh_transform.cpp
  LIBS voxplan::geometry)
voxplan_add_test(test_graphs
  graphs/test_slice_graph.cpp graphs/test_ground_reachability.cpp graphs/test_pillar_contraction.cpp
  graphs/test_node_order.cpp graphs/test_workload.cpp graphs/test_order_verifier.cpp
  graphs/test_build_order_properties.cpp
  LIBS voxplan::graphs)
voxplan_add_test(test_planning
  planning/model/test_pose_graph.cpp planning/model/test_pose_runs.cpp planning/site/test_scenario.cpp planning/site/test_lattice_distance.cpp
  planning/search/test_reservation_table.cpp planning/search/test_multi_label_astar.cpp
  planning/search/test_reachability.cpp
  planning/construction/test_team_assignment.cpp planning/construction/test_construction.cpp
  planning/construction/test_sweep.cpp planning/construction/test_faults.cpp
  planning/deliveries/test_deliveries.cpp
  planning/verify/test_plan_verifier.cpp
  LIBS voxplan::planning)
# Real meshes: a few of CGAL's sample meshes from Debian's libcgal-demo, extracted at configure time.
set(VOXPLAN_CGAL_DATA ${CMAKE_CURRENT_BINARY_DIR}/data/cgal)
set(cgal_data_archive /usr/share/doc/libcgal-dev/data.tar.gz)
set(cgal_meshes cube.off knot1.off bunny00.off armadillo.off cheese.off cube-ouvert.off blobby_3cc.off elephant-with-holes.off)
if(EXISTS ${cgal_data_archive} AND NOT EXISTS ${VOXPLAN_CGAL_DATA}/armadillo.off)
  file(MAKE_DIRECTORY ${VOXPLAN_CGAL_DATA})
  list(TRANSFORM cgal_meshes PREPEND data/meshes/ OUTPUT_VARIABLE cgal_members)
  execute_process(COMMAND tar xzf ${cgal_data_archive} -C ${VOXPLAN_CGAL_DATA} --strip-components=2 ${cgal_members})
endif()

voxplan_add_test(test_io
  io/test_scenario_json.cpp io/test_order_json.cpp io/test_graphviz.cpp io/test_voxel_formats.cpp
  io/test_mesh_io.cpp io/test_robot_model_json.cpp io/test_faults_json.cpp io/test_plan_json.cpp io/test_plan_view.cpp io/test_mesh_target.cpp io/test_voxel_mesh.cpp
  LIBS voxplan::io)
target_compile_definitions(test_io PRIVATE VOXPLAN_CGAL_DATA="${VOXPLAN_CGAL_DATA}")
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)  # test_plan_view reads the view
voxplan_add_test(test_real_targets planning/construction/test_real_targets.cpp LIBS voxplan::io)
target_compile_definitions(test_real_targets PRIVATE VOXPLAN_CGAL_DATA="${VOXPLAN_CGAL_DATA}")
voxplan_add_test(test_apps apps/test_cli.cpp LIBS voxplan::io)
add_dependencies(test_apps voxplan)
target_compile_definitions(test_apps PRIVATE VOXPLAN_CGAL_DATA_FOR_CLI="${VOXPLAN_CGAL_DATA}")
if(VOXPLAN_VIEWER_BUILT)
  target_compile_definitions(test_apps PRIVATE VOXPLAN_VIEWER_BUILT=1)
endif()

# A separate project can find_package(voxplan) from an installed tree and link it. (Not in sanitizer
# builds: the installed static libraries would need the sanitizer runtime in the consumer too.)
if(NOT VOXPLAN_SANITIZE)
add_test(NAME Install.FindPackageFromAnotherProject
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_consume.cmake)
endif()

# The viewer in a real browser: a page written by `voxplan plan --html`, opened from file:// in
# Debian's headless Chromium through playwright-core (viewer/node_modules), checked against the plan.
find_program(VOXPLAN_CHROMIUM chromium)
if(VOXPLAN_VIEWER_BUILT AND VOXPLAN_CHROMIUM)
  add_test(NAME Viewer.BrowserShowsThePlan
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer.mjs $<TARGET_FILE:voxplan>
                   ${PROJECT_SOURCE_DIR}/examples/block_6x6x6.json ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  set_tests_properties(Viewer.BrowserShowsThePlan PROPERTIES ENVIRONMENT "VOXPLAN_CHROMIUM=${VOXPLAN_CHROMIUM}"
                       TIMEOUT 300)
  if(NOT VOXPLAN_SANITIZE)  # a 10^5-voxel plan: too slow under the sanitizers
    add_test(NAME Viewer.LargePageLoadsAndReportsItsFrameTime
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_large_page.mjs $<TARGET_FILE:voxplan>
                     ${CMAKE_CURRENT_BINARY_DIR}/viewer_large)
    set_tests_properties(Viewer.LargePageLoadsAndReportsItsFrameTime PROPERTIES
                         ENVIRONMENT "VOXPLAN_CHROMIUM=${VOXPLAN_CHROMIUM}" TIMEOUT 900)
  endif()
else()
  message(STATUS "voxplan: no browser test of the viewer (needs the viewer built and chromium)")
endif()

# The Python module with pytest, under Debian's /usr/bin/python3 (numpy and pytest from Debian).
if(VOXPLAN_PYTHON_BUILT)
  add_test(NAME Python.Module
           COMMAND ${VOXPLAN_PYTHON_EXECUTABLE} -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Module PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VOXPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};VOXPLAN_BINARY=$<TARGET_FILE:voxplan>;VOXPLAN_CGAL_DATA=${VOXPLAN_CGAL_DATA}"
                       TIMEOUT 600)
endif()

# The C API from a program compiled as C: the plan it makes is the CLI's, byte for byte.
if(VOXPLAN_BUILD_C_API)
  enable_language(C)
  add_executable(test_c_api c_api/test_c_api.c)
  set_target_properties(test_c_api PROPERTIES LINKER_LANGUAGE C C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_definitions(test_c_api PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(test_c_api PRIVATE voxplan_c)
  set(c_api_plan ${CMAKE_CURRENT_BINARY_DIR}/c_api_block.plan.json)
  add_test(NAME CApi.CliPlan
           COMMAND voxplan plan ${PROJECT_SOURCE_DIR}/examples/block_6x6x6.json --teams 4
                   --no-baseline --quiet --plan ${c_api_plan})
  set_tests_properties(CApi.CliPlan PROPERTIES FIXTURES_SETUP c_api_plan)
  add_test(NAME CApi.FromC COMMAND test_c_api ${PROJECT_SOURCE_DIR}/examples ${c_api_plan})
  set_tests_properties(CApi.FromC PROPERTIES FIXTURES_REQUIRED c_api_plan)
endif()

# The FreeCAD macro in FreeCAD 0.20 itself (headless freecadcmd, Debian's freecad-python3), with
# the Python module from this build.
find_program(VOXPLAN_FREECADCMD freecadcmd)
if(VOXPLAN_PYTHON_BUILT AND VOXPLAN_FREECADCMD AND EXISTS ${VOXPLAN_CGAL_DATA}/bunny00.off)
  add_test(NAME FreeCad.MacroBuildsVoxelsInTheDocument
           COMMAND ${VOXPLAN_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/freecad/test_freecad_macro.py)
  set_tests_properties(FreeCad.MacroBuildsVoxelsInTheDocument PROPERTIES
                       ENVIRONMENT "VOXPLAN_MODULE_DIR=${PROJECT_BINARY_DIR}/python;VOXPLAN_MACRO_DIR=${PROJECT_SOURCE_DIR}/bindings/freecad;VOXPLAN_MESH=${VOXPLAN_CGAL_DATA}/bunny00.off;VOXPLAN_FREECAD_WORK=${CMAKE_CURRENT_BINARY_DIR}/freecad"
                       TIMEOUT 600)
else()
  message(STATUS "voxplan: no FreeCAD test (needs the Python module, freecadcmd and libcgal-demo)")
endif()
