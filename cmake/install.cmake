# Installation: the CLI, the static libraries with their headers (include/pendular/<layer>/),
# a CMake package (find_package(pendular) -> pendular::pendular and one target per layer) and
# the Python module (lib/python3/dist-packages, see docs/usage.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PENDULAR_LIBRARIES pendular_core pendular_neighbor pendular_contact pendular_capillary
                       pendular_model pendular_drivers pendular_analysis pendular_io
                       pendular_run)
# pendular::pendular: everything (the run layer pulls in the others).
add_library(pendular_all INTERFACE)
target_link_libraries(pendular_all INTERFACE ${PENDULAR_LIBRARIES})
set_target_properties(pendular_all PROPERTIES EXPORT_NAME pendular)
add_library(pendular::pendular ALIAS pendular_all)

install(TARGETS ${PENDULAR_LIBRARIES} pendular_all EXPORT pendularTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pendular)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pendular
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT pendularTargets NAMESPACE pendular::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pendular)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pendularConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/pendularConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pendular)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pendularConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pendularConfig.cmake
              ${PROJECT_BINARY_DIR}/pendularConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pendular)
# The figure scripts next to the module (the CLI's figures find them on PYTHONPATH).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/pendular_figures
        DESTINATION lib/python3/dist-packages PATTERN "__pycache__" EXCLUDE)
