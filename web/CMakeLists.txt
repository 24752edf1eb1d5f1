# The ground station's web root, assembled in the build tree (build/web-root): the page's own files
# from web/ and uPlot from web/node_modules (installed by `npm ci`, scripts/install-deps.sh),
# vendored at build time rather than copied into the repository by hand.
set(SWIFTLET_WEB_ROOT ${CMAKE_BINARY_DIR}/web-root CACHE INTERNAL "the web root swiftlet gcs serves by default")
add_custom_target(web_root ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DDST=${SWIFTLET_WEB_ROOT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/assemble_web_root.cmake
  COMMENT "assembling the web root in ${SWIFTLET_WEB_ROOT}"
  VERBATIM)
