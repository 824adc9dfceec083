# kleg._core, the Python module, and the kleg package beside it in
# <build>/python (PYTHONPATH for the tests), built from the same libraries as
# the command line. pip install . (pyproject.toml) builds this folder with
# scikit-build-core and installs the module, the package and the libraries.
if(NOT SKBUILD AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE ${PROJECT_SOURCE_DIR}/.venv/bin/python)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(kleg_python_core NB_STATIC kleg_bindings.cpp)
set_target_properties(kleg_python_core PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/kleg)
target_link_libraries(kleg_python_core PRIVATE kleg_session kleg_phases kleg_solvers kleg_replan kleg_schema)

# The pure-Python package, copied beside the module.
file(GLOB kleg_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kleg/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/kleg/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/kleg/py.typed)
set(kleg_python_copies)
foreach(source ${kleg_python_sources})
  get_filename_component(name ${source} NAME)
  set(copy ${PROJECT_BINARY_DIR}/python/kleg/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy} DEPENDS ${source})
  list(APPEND kleg_python_copies ${copy})
endforeach()
add_custom_target(kleg_python ALL DEPENDS kleg_python_core ${kleg_python_copies})
set(KLEG_PYTHON_INTERPRETER ${Python_EXECUTABLE} CACHE INTERNAL "The Python the kleg module is built for")
if(NOT SKBUILD)
  # kleg sweep runs the package with it; the wheel's kleg command names its
  # own Python instead (kleg/_cli.py), the build's being a temporary one.
  target_compile_definitions(kleg_cli PRIVATE KLEG_PYTHON_INTERPRETER="${Python_EXECUTABLE}"
    KLEG_PYTHON_PATH="${PROJECT_BINARY_DIR}/python")
endif()

if(SKBUILD)
  # The wheel: the module, the package and the libraries it loads, beside it;
  # the kleg binary in kleg/bin, the viewer's template in kleg/share and the
  # plotting script in kleg/plot, which kleg/_cli.py points the binary at.
  get_property(kleg_solver_targets GLOBAL PROPERTY KLEG_SOLVER_TARGETS)
  set_target_properties(kleg_python_core kleg_core kleg_ompl kleg_phases kleg_solver kleg_solvers kleg_replan
    ${kleg_solver_targets} PROPERTIES INSTALL_RPATH "$ORIGIN")
  set_target_properties(kleg_cli PROPERTIES INSTALL_RPATH "$ORIGIN/..")
  # Its install prefix is a new temporary folder every build: the installed
  # plotting script's and template's paths, compiled into these two, would
  # rebuild them each time, and the wheel's kleg command names both itself.
  foreach(target kleg_session kleg_cli)
    get_target_property(definitions ${target} COMPILE_DEFINITIONS)
    list(FILTER definitions EXCLUDE REGEX "^KLEG_(PLOT_SCRIPT|VIEWER_TEMPLATE)_INSTALLED=")
    set_target_properties(${target} PROPERTIES COMPILE_DEFINITIONS "${definitions}")
  endforeach()
  add_dependencies(kleg_python kleg_cli)  # the one target pyproject.toml builds
  install(TARGETS kleg_python_core LIBRARY DESTINATION kleg COMPONENT python)
  install(TARGETS kleg_core kleg_ompl kleg_phases kleg_solver kleg_solvers kleg_replan ${kleg_solver_targets}
    LIBRARY DESTINATION kleg COMPONENT python)
  install(TARGETS kleg_cli RUNTIME DESTINATION kleg/bin COMPONENT python)
  install(FILES ${kleg_python_sources} DESTINATION kleg COMPONENT python)
  if(TARGET kleg_viewer)
    add_dependencies(kleg_python kleg_viewer)
    install(FILES ${KLEG_VIEWER_TEMPLATE} DESTINATION kleg/share COMPONENT python)
  endif()
  # kleg_plot.py and whatever package folder beside it the script imports.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/plot/ DESTINATION kleg/plot COMPONENT python
    PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
endif()
