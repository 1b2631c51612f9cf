# The Python module `poise` (pybind11, Debian's pybind11-dev), built for the interpreter
# POISE_PYTHON (Debian's /usr/bin/python3, which sees python3-numpy and python3-pytest: a
# python3 earlier on PATH may be another one). It lands in build/python: PYTHONPATH=build/python.
set(PYTHON_EXECUTABLE "${POISE_PYTHON}")
set(PYBIND11_PYTHON_VERSION 3)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(poise_python poise_module.cc)
set_target_properties(poise_python PROPERTIES OUTPUT_NAME poise
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_options(poise_python PRIVATE ${POISE_WARNINGS})
target_link_libraries(poise_python PRIVATE poise::api)
