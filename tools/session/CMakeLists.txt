# kleg_session: what the command line and the Python module share, so that
# both read, prepare, solve and draw a scenario exactly alike. It sits above
# every other layer and is not installed: it is the front ends' own.
add_library(kleg_session STATIC deadline.cpp prepared_problem.cpp solves.cpp figures.cpp nearest_name.cpp)
kleg_layer(kleg_session tools/session INTERNAL)
target_link_libraries(kleg_session PUBLIC kleg_core kleg_phases kleg_solvers)
target_compile_definitions(kleg_session PRIVATE
  KLEG_PLOT_SCRIPT_SOURCE="${PROJECT_SOURCE_DIR}/tools/plot/kleg_plot.py"
  KLEG_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/kleg/kleg_plot.py")
if(TARGET kleg_robot)
  # robot.urdf: the robot layer's derivation, installed by loadScenario; the
  # layer opens when a scenario first reads a URDF (tools/robot/robot_module.h).
  target_link_libraries(kleg_session PUBLIC kleg_robot_module)
  target_compile_definitions(kleg_session PRIVATE KLEG_WITH_URDF_ROBOTS)
endif()
