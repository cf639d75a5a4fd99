# The Python module `pendular` (pybind11), built against Debian's /usr/bin/python3 into
# build/python/: `PYTHONPATH=build/python /usr/bin/python3 -c 'import pendular'`.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(pendular_python MODULE NO_EXTRAS pendular_module.cpp)
set_target_properties(pendular_python PROPERTIES OUTPUT_NAME pendular
                                                 LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(pendular_python PRIVATE pendular_run pendular_capillary pendular_model)
pendular_warnings(pendular_python)
install(TARGETS pendular_python LIBRARY DESTINATION lib/python3/dist-packages)
target_compile_definitions(pendular_python PRIVATE PENDULAR_VERSION_STRING="${PROJECT_VERSION}")
