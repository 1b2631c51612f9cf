poise_layer(study
  SOURCES study.cc
  DEPS poise::sim yaml-cpp nlohmann_json::nlohmann_json)
# what poise wrote a journal: its version and, in a git checkout, the commit
find_package(Git QUIET)
set(POISE_COMMIT "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE POISE_COMMIT
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(POISE_COMMIT)
  set(POISE_VERSION_TEXT "${PROJECT_VERSION}+${POISE_COMMIT}")
else()
  set(POISE_VERSION_TEXT "${PROJECT_VERSION}")
endif()
target_compile_definitions(poise_study PRIVATE POISE_VERSION="${POISE_VERSION_TEXT}")
