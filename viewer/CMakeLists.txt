# The plan viewer page (docs/viewer.md): src/ bundled with esbuild into one HTML file, which the CLI
# fills with a plan (voxplan plan --html, voxplan view). Needs Node.js and the packages of
# package-lock.json (scripts/install-deps.sh runs `npm ci` here).
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three/package.json)
  message(STATUS "voxplan: the viewer page is not built (needs node and `npm ci` in viewer/)")
  set(VOXPLAN_VIEWER_BUILT OFF PARENT_SCOPE)
  return()
endif()
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${VOXPLAN_VIEWER_PAGE}
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${VOXPLAN_VIEWER_PAGE}
  DEPENDS ${viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Bundling the viewer page"
  VERBATIM)
add_custom_target(voxplan_viewer ALL DEPENDS ${VOXPLAN_VIEWER_PAGE})
install(FILES ${VOXPLAN_VIEWER_PAGE} DESTINATION ${CMAKE_INSTALL_DATADIR}/voxplan/viewer)
set(VOXPLAN_VIEWER_BUILT ON PARENT_SCOPE)
