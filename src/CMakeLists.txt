# The evoprog library: everything but the command line.
file(GLOB_RECURSE EVOPROG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The pagmo2 peers compile apart (their own include paths), so that the rest
# of the library compiles the same with or without pagmo2.
set(EVOPROG_PAGMO_SOURCES ${EVOPROG_SOURCES})
list(FILTER EVOPROG_PAGMO_SOURCES INCLUDE REGEX "/peers/pagmo_[^/]*\\.cpp$")
list(FILTER EVOPROG_SOURCES EXCLUDE REGEX "/peers/pagmo_[^/]*\\.cpp$")
if(NOT EVOPROG_HAVE_OMPL)
  list(FILTER EVOPROG_SOURCES EXCLUDE REGEX "/peers/ompl_[^/]*\\.cpp$")
endif()
add_library(evoprog ${EVOPROG_SOURCES})
add_library(evoprog::evoprog ALIAS evoprog)
target_include_directories(evoprog PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(evoprog PUBLIC EVOPROG_VERSION="${PROJECT_VERSION}")
# The paper's maps of the bench suites when no data folder is given (bench::default_data_dir).
set_source_files_properties(bench/suite.cpp PROPERTIES COMPILE_DEFINITIONS EVOPROG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(evoprog
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:evoprog_warnings> $<BUILD_INTERFACE:evoprog_fp> fmt::fmt GDAL::GDAL PkgConfig::CAIRO
          TBB::tbb)
if(EVOPROG_PAGMO AND Pagmo_FOUND)
  add_library(evoprog_pagmo OBJECT ${EVOPROG_PAGMO_SOURCES})
  target_include_directories(evoprog_pagmo PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(evoprog_pagmo PRIVATE Pagmo::pagmo nlohmann_json::nlohmann_json fmt::fmt evoprog_warnings
                                              evoprog_fp)
  target_sources(evoprog PRIVATE $<TARGET_OBJECTS:evoprog_pagmo>)
  target_link_libraries(evoprog PRIVATE $<LINK_ONLY:Pagmo::pagmo>)
  # The registry lists the pagmo-* peers (src/registry/planners.cpp).
  set_source_files_properties(registry/planners.cpp PROPERTIES COMPILE_DEFINITIONS EVOPROG_HAVE_PAGMO=1)
endif()
if(EVOPROG_MPI AND MPI_C_FOUND)
  target_compile_definitions(evoprog PRIVATE EVOPROG_HAVE_MPI)
  target_link_libraries(evoprog PRIVATE MPI::MPI_C)
endif()
if(EVOPROG_HAVE_OMPL)
  target_compile_definitions(evoprog PRIVATE EVOPROG_HAVE_OMPL=1)
  target_include_directories(evoprog SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Debian's OMPL config also names Boost's and ODE's development libraries,
  # which libompl.so links itself: only libompl is linked here.
  set(EVOPROG_OMPL_LIBS ${OMPL_LIBRARIES})
  list(FILTER EVOPROG_OMPL_LIBS INCLUDE REGEX "libompl")
  target_link_libraries(evoprog PRIVATE ${EVOPROG_OMPL_LIBS})
endif()

# The 3-D view (docs/view.md): three.js and OrbitControls from Debian's
# libjs-three and the page template, compiled in so that the binary needs
# neither /usr/share nor the source tree at run time.
find_file(EVOPROG_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(EVOPROG_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
          REQUIRED)
set(EVOPROG_VIEW_TEMPLATE ${CMAKE_CURRENT_SOURCE_DIR}/report/view_template.html)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp
          -DNAMES=kViewThreeJs|kViewOrbitJs|kViewTemplate
          -DFILES=${EVOPROG_THREE_JS}|${EVOPROG_ORBIT_JS}|${EVOPROG_VIEW_TEMPLATE}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${EVOPROG_THREE_JS} ${EVOPROG_ORBIT_JS} ${EVOPROG_VIEW_TEMPLATE} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding three.js and the view template"
  VERBATIM)
target_sources(evoprog PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
