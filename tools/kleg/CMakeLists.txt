find_package(CLI11 REQUIRED)
# The viewer page carries a robot's URDF and meshes gzip-compressed (zlib),
# the meshes found through the URDF's <visual> elements (expat).
find_package(ZLIB REQUIRED)
find_package(EXPAT REQUIRED)
add_executable(kleg_cli main.cpp command_options.cpp help_command.cpp plan_command.cpp compare_command.cpp mpc_command.cpp
  check_command.cpp inspect_command.cpp list_command.cpp view_command.cpp viewer_page.cpp viewed_simulation.cpp robot_files.cpp
  simulate_command.cpp sweep_command.cpp)
set_target_properties(kleg_cli PROPERTIES OUTPUT_NAME kleg RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_options(kleg_cli PRIVATE -Wall -Wextra)
# Under the sanitizers the commands, as the tests, are built without
# optimization: they parse options and call the libraries, which keep -O1,
# and CLI11's templates compile in half the time unoptimized.
if(KLEG_SANITIZE)
  target_compile_options(kleg_cli PRIVATE -O0)
  # LeakSanitizer's check at exit faults on the dynamic TLS of a library
  # opened after start (kleg-ipm's KKT cache is thread_local): under the
  # sanitizers the command line links the libraries it would open, and
  # opening one finds it loaded.
  get_property(kleg_opened_libraries GLOBAL PROPERTY KLEG_SOLVER_TARGETS)
  target_link_options(kleg_cli PRIVATE -Wl,--no-as-needed)
  target_link_libraries(kleg_cli PRIVATE ${kleg_opened_libraries} kleg_ompl)
endif()
target_link_libraries(kleg_cli PRIVATE kleg_session kleg_phases kleg_solvers kleg_replan kleg_schema CLI11::CLI11 nlohmann_json::nlohmann_json
  ZLIB::ZLIB EXPAT::EXPAT)
target_compile_definitions(kleg_cli PRIVATE
  KLEG_VERSION="${PROJECT_VERSION}"
  KLEG_VIEWER_TEMPLATE_BUILT="${KLEG_VIEWER_TEMPLATE}"
  KLEG_VIEWER_TEMPLATE_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/kleg/kleg_viewer.html"
  # package:// meshes are looked for in .venv's robot packages too (tools/install-deps.sh).
  KLEG_CMEEL_SHARE="$<$<BOOL:${KLEG_PINOCCHIO_PREFIX}>:${KLEG_PINOCCHIO_PREFIX}/share>")
# kleg simulate runs where MuJoCo was found (tools/simulate); elsewhere it
# says what it needs.
if(TARGET kleg_simulate)
  target_link_libraries(kleg_cli PRIVATE kleg_simulate_module)
  target_compile_definitions(kleg_cli PRIVATE KLEG_WITH_SIMULATE)
endif()
install(TARGETS kleg_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot/kleg_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/kleg OPTIONAL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/plot/kleg_figures DESTINATION ${CMAKE_INSTALL_DATADIR}/kleg
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
