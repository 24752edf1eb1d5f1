# The ground station (host): the link client now; video, HTTP/WebSocket and bridges later.
add_library(swiftlet_ground STATIC src/ground_link.cpp)
target_include_directories(swiftlet_ground PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swiftlet_ground PUBLIC swiftlet_core)
swiftlet_host_warnings(swiftlet_ground)
