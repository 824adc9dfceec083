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
# A start is mostly the dynamic loader mapping and relocating libraries. So
# the command line has kleg's own layers linked in, with kleg-ipm, the
# default solver, and yaml-cpp, zlib and expat from their static archives
# where those are installed. The shared layers stay for the Python module,
# the installed package and the modules opened when first used (each brings
# the layers it links: docs/architecture.md, "What a start costs"). Under
# the sanitizers the command line links the shared layers.
set(kleg_cli_archives ZLIB::ZLIB EXPAT::EXPAT)
if(NOT KLEG_SANITIZE)
  set(kleg_cli_layers kleg_core kleg_phases kleg_solver kleg_solvers kleg_replan)
  if(TARGET kleg_solver_kleg_ipm)
    list(APPEND kleg_cli_layers kleg_solver_kleg_ipm)
    target_compile_definitions(kleg_cli PRIVATE
      KLEG_LINKED_IPM_LIBRARY="$<TARGET_SONAME_FILE_NAME:kleg_solver_kleg_ipm>")
  endif()
  foreach(layer ${kleg_cli_layers})
    target_sources(kleg_cli PRIVATE $<TARGET_OBJECTS:${layer}>)
  endforeach()
  # The shared layers on the link line (kleg_session's) then define nothing
  # the objects do not, and as needed none is recorded.
  target_link_options(kleg_cli PRIVATE -Wl,--as-needed)
  set(kleg_cli_archives)
  foreach(library yaml-cpp:yaml-cpp z:ZLIB::ZLIB expat:EXPAT::EXPAT)
    string(REPLACE ":" ";" library ${library})
    list(GET library 0 name)
    list(GET library 1 shared)
    find_library(KLEG_STATIC_${name} NAMES lib${name}.a)
    if(KLEG_STATIC_${name})
      list(APPEND kleg_cli_archives ${KLEG_STATIC_${name}})
    else()
      list(APPEND kleg_cli_archives ${shared})
    endif()
  endforeach()
  list(APPEND kleg_cli_archives ${CMAKE_DL_LIBS})
  # The C++ runtime too: mapping libstdc++.so and binding its symbols was a
  # quarter of `kleg --version`. A module the program opens (a solver, OMPL,
  # the robot layer) brings the shared runtime with it, as it brings kleg's
  # shared layers: types still match by name across the two. The unwinder
  # stays shared (libgcc_s): with libgcc's archive in the program, an
  # exception the robot module throws ends the process (std::terminate).
  target_link_options(kleg_cli PRIVATE -static-libstdc++)
endif()
target_link_libraries(kleg_cli PRIVATE kleg_session kleg_phases kleg_solvers kleg_replan kleg_schema CLI11::CLI11 nlohmann_json::nlohmann_json
  ${kleg_cli_archives})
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
