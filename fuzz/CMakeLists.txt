# The parsers' fuzz target (clang's libFuzzer). Configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPOISE_BUILD_FUZZ=ON
# and run build-fuzz/fuzz/poise_parsers_fuzz CORPUS_DIR -max_total_time=60
# (scripts/fuzz.sh does both). Only the parsing sources are compiled in, so the build is
# short.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "POISE_BUILD_FUZZ needs clang (libFuzzer): CXX=clang++")
endif()
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_executable(poise_parsers_fuzz
  parsers_fuzz.cc
  ${PROJECT_SOURCE_DIR}/src/poise/config/robot_config.cc
  ${PROJECT_SOURCE_DIR}/src/poise/control/preset.cc
  ${PROJECT_SOURCE_DIR}/src/poise/control/preset_fields.cc
  ${PROJECT_SOURCE_DIR}/src/poise/io/files.cc
  ${PROJECT_SOURCE_DIR}/src/poise/sim/push.cc
  ${PROJECT_SOURCE_DIR}/src/poise/sim/faults.cc
  ${PROJECT_SOURCE_DIR}/src/poise/serve/protocol.cc)
target_include_directories(poise_parsers_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(poise_parsers_fuzz PRIVATE ${fuzz_flags} -g -O1)
target_link_options(poise_parsers_fuzz PRIVATE ${fuzz_flags})
target_link_libraries(poise_parsers_fuzz PRIVATE Eigen3::Eigen yaml-cpp fmt::fmt mujoco::mujoco)
