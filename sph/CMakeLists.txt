# intusph_io: the parameter schema, particle files (VTU, SPHysics formats) and error
# reporting shared by intusph-gen and intusph-sph. The physics never includes it.
add_library(intusph_io STATIC
  io/yaml_reader.cpp
  io/params.cpp
  io/particles.cpp
  io/vtu_io.cpp
  io/sphysics_format.cpp
  io/run_directory.cpp
  io/install_layout.cpp
  io/interrupt_cleanup.cpp
  io/parameter_schema.cpp)
target_include_directories(intusph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
# The build tree's bin folder (to tell a build-tree executable from an installed one), the
# version and the commit, for the installed-data lookup and summary.json.
target_compile_definitions(intusph_io PRIVATE
  INTUSPH_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  INTUSPH_VERSION="${PROJECT_VERSION}"
  INTUSPH_COMMIT="${INTUSPH_COMMIT}")
target_link_libraries(intusph_io PUBLIC ${INTUSPH_YAML} ${VTK_LIBRARIES} ZLIB::ZLIB Threads::Threads)
vtk_module_autoinit(TARGETS intusph_io MODULES ${VTK_LIBRARIES})

# intusph_solver: the SPH solver (physics modules in physics/, driver in solver/).
add_library(intusph_solver STATIC solver/solver.cpp solver/run_input.cpp io/run_outputs.cpp)
target_include_directories(intusph_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/physics ${CMAKE_CURRENT_SOURCE_DIR}/solver)
target_link_libraries(intusph_solver PUBLIC intusph_io Eigen3::Eigen OpenMP::OpenMP_CXX)

add_executable(intusph-sph solver/main.cpp solver/benchmark.cpp)
target_link_libraries(intusph-sph PRIVATE intusph_solver intusph_gen CLI11::CLI11)
