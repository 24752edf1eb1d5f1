# cmake -DSRC=web -DDST=build/web -P assemble_web_root.cmake
# Copies the page (index.html, style.css, js/) and uPlot's browser build into DST. Without
# node_modules the page still works, with a note where the plots would be.
file(REMOVE_RECURSE ${DST}/js)
file(COPY ${SRC}/index.html ${SRC}/style.css ${SRC}/js DESTINATION ${DST})
set(_uplot ${SRC}/node_modules/uplot/dist)
if(EXISTS ${_uplot}/uPlot.iife.min.js)
  file(COPY ${_uplot}/uPlot.iife.min.js ${_uplot}/uPlot.min.css ${SRC}/node_modules/uplot/LICENSE
       DESTINATION ${DST}/vendor/uplot)
else()
  message(WARNING "uPlot missing (run scripts/install-deps.sh, which runs npm ci in web/): the page will have no plots")
endif()
