# poise_bench(<name> SOURCES ... DEPS ...): one Google Benchmark executable.
function(poise_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_compile_options(${name} PRIVATE ${POISE_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POISE_SHARED_DIR="${POISE_SHARED_DIR}")
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark)
endfunction()

foreach(layer qp control serve)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
