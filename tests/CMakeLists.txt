include(GoogleTest)

# poise_test(<name> SOURCES ... DEPS ... [LABELS ...])
# Builds one GoogleTest executable and registers each of its tests with CTest.
function(poise_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${POISE_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    POISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POISE_SHARED_DIR="${POISE_SHARED_DIR}")
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  set(labels unit)
  if(T_LABELS)
    set(labels ${T_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(layer io math qp control config mujoco urdf sim study api serve viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The Python module's tests (pytest on POISE_PYTHON; not under the sanitizers, whose runtime
# the interpreter does not load)
if(POISE_BUILD_PYTHON AND NOT POISE_SANITIZE)
  add_test(NAME Python.pytest
           COMMAND ${POISE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.pytest PROPERTIES LABELS sim TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;POISE_SOURCE_DIR=${PROJECT_SOURCE_DIR};POISE_BINARY=$<TARGET_FILE:poise>;POISE_PYTHON=${POISE_PYTHON};MPLCONFIGDIR=${PROJECT_BINARY_DIR}/mpl")
endif()
