# Bit-identical code paths: the model dump of the library as built against
# builds of its vectorised loops for one instruction set each (x86-64 GCC only,
# where the loops are compiled as function clones).
add_executable(evoprog_model_dump model_dump.cpp)
target_link_libraries(evoprog_model_dump PRIVATE evoprog evoprog_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # Every library source with EVOPROG_VECTOR_CLONES loops (those that include
  # src/core/vector_clones.hpp), so that a new one is compared too.
  file(GLOB_RECURSE EVOPROG_LIBRARY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
  set(EVOPROG_CLONED_SOURCES)
  foreach(f ${EVOPROG_LIBRARY_SOURCES})
    file(STRINGS ${f} uses REGEX "#include \"[./]*core/vector_clones.hpp\"")
    if(uses)
      list(APPEND EVOPROG_CLONED_SOURCES ${f})
    endif()
  endforeach()
  foreach(isa x86-64 x86-64-v3 x86-64-v4)
    add_library(evoprog_loops_${isa} OBJECT ${EVOPROG_CLONED_SOURCES})
    target_include_directories(evoprog_loops_${isa} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(evoprog_loops_${isa} PRIVATE nlohmann_json::nlohmann_json evoprog_warnings evoprog_fp)
    target_compile_definitions(evoprog_loops_${isa} PRIVATE EVOPROG_NO_CLONES)
    target_compile_options(evoprog_loops_${isa} PRIVATE -march=${isa})
    add_executable(evoprog_model_dump_${isa} model_dump.cpp $<TARGET_OBJECTS:evoprog_loops_${isa}>)
    target_link_libraries(evoprog_model_dump_${isa} PRIVATE evoprog evoprog_warnings)
  endforeach()
endif()
add_test(NAME codepaths.bits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh ${CMAKE_BINARY_DIR}/bin
                                     ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(codepaths.bits PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
