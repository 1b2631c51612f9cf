poise_test(api_test SOURCES controller_test.cc DEPS poise::api LABELS sim)
poise_test(api_alloc_test SOURCES compute_alloc_test.cc DEPS poise::api LABELS sim)
# the installed CMake package, used by a project of its own (not under the sanitizers: the
# consumer is built without their runtime)
if(NOT POISE_SANITIZE)
  add_test(NAME Install.AConsumerFindsBuildsAndRunsThePackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.AConsumerFindsBuildsAndRunsThePackage PROPERTIES LABELS sim TIMEOUT 300)
endif()
