# The Python module: python/kinegen (the package) around _kinegen (pybind11),
# importable from the build tree with PYTHONPATH=<build>/python and installed
# into the prefix's Python directory (docs/python.md).
find_package(pybind11 2.10 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation (it made the module's link a 20 s serial step of the build; the
# bindings only convert arguments and call the libraries).
pybind11_add_module(_kinegen NO_EXTRAS src/module.cpp src/calibration.cpp src/measurements.cpp src/loop.cpp src/tool_points.cpp
  src/cross_validation.cpp src/tree.cpp src/validation.cpp)
target_link_libraries(_kinegen PRIVATE kinegen_registry kinegen_ik kinegen_calibration kinegen_identification kinegen_report)
kinegen_build_flags(_kinegen python)
set(KINEGEN_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python/kinegen)
set_target_properties(_kinegen PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KINEGEN_PYTHON_BUILD_DIR})
configure_file(kinegen/__init__.py ${KINEGEN_PYTHON_BUILD_DIR}/__init__.py COPYONLY)

set(KINEGEN_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the kinegen Python package, relative to the prefix (Debian's layout)")
install(TARGETS _kinegen LIBRARY DESTINATION ${KINEGEN_PYTHON_INSTALL_DIR}/kinegen COMPONENT python)
install(FILES kinegen/__init__.py DESTINATION ${KINEGEN_PYTHON_INSTALL_DIR}/kinegen COMPONENT python)

if(KINEGEN_BUILD_TESTS)
  add_test(NAME Python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES LABELS unit
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KINEGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR};KINEGEN_CLI=$<TARGET_FILE:kinegen>")
endif()
