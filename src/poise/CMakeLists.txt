# One static library per layer; a layer links only the layers above it.
function(poise_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(poise_${name} STATIC ${L_SOURCES})
  target_include_directories(poise_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # installed and exported as poise::<layer>
  set_target_properties(poise_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_options(poise_${name} PRIVATE ${POISE_WARNINGS})
  target_link_libraries(poise_${name} PUBLIC ${L_DEPS})
  add_library(poise::${name} ALIAS poise_${name})
endfunction()

foreach(layer io math qp control config mujoco urdf sim study api serve viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The library as an installed CMake package: `cmake --install build --prefix P` puts the
# layers' static libraries (all but the viewer's), their headers and poiseConfig.cmake under
# P; a project then finds it with find_package(poise) and links poise::poise (the facade,
# poise/api/controller.h, and what it needs).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
add_library(poise_poise INTERFACE)
target_link_libraries(poise_poise INTERFACE poise::api)
set_target_properties(poise_poise PROPERTIES EXPORT_NAME poise)
add_library(poise::poise ALIAS poise_poise)
set(POISE_INSTALLED_LAYERS poise_io poise_math poise_qp poise_control poise_config poise_mujoco
    poise_sim poise_api poise_poise)
install(TARGETS ${POISE_INSTALLED_LAYERS} EXPORT poiseTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poise
        FILES_MATCHING PATTERN "*.h" PATTERN "viewer" EXCLUDE)
set(POISE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/poise)
install(EXPORT poiseTargets NAMESPACE poise:: DESTINATION ${POISE_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/poiseConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/poiseConfig.cmake
                              INSTALL_DESTINATION ${POISE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/poiseConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/poiseConfig.cmake ${PROJECT_BINARY_DIR}/poiseConfigVersion.cmake
        DESTINATION ${POISE_CMAKE_DIR})
