# The Python module `phplan`: the package python/phplan/ (pure Python: dicts, paths) around the
# compiled phplan._phplan. In the build tree it is importable with PYTHONPATH=<build>/python;
# `cmake --install` puts it in PHPLAN_PYTHON_INSTALL_DIR under the prefix.
get_filename_component(site_packages ${Python3_SITEARCH} NAME)  # Debian: dist-packages
set(PHPLAN_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site_packages}
    CACHE STRING "Where cmake --install puts the Python package phplan (relative to the prefix)")
set(PHPLAN_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "The build tree's PYTHONPATH entry")

pybind11_add_module(_phplan MODULE phplan_module.cpp)
target_link_libraries(_phplan PRIVATE phplan_planner)
set_target_properties(_phplan PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PHPLAN_PYTHON_BUILD_DIR}/phplan)
configure_file(phplan/__init__.py ${PHPLAN_PYTHON_BUILD_DIR}/phplan/__init__.py COPYONLY)

install(TARGETS _phplan LIBRARY DESTINATION ${PHPLAN_PYTHON_INSTALL_DIR}/phplan)
install(FILES phplan/__init__.py DESTINATION ${PHPLAN_PYTHON_INSTALL_DIR}/phplan)
