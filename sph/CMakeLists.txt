# The libraries, from the bottom up. Every include names its folder from the project root
# ("sph/io/params.hpp"), so an include says where the file lives.
#
# intusph_core: errors, the parameter schema and params.yaml, strict YAML reading, the
# install layout, interrupt clean-up. No VTK: the analytic tool links only this.
add_library(intusph_core STATIC
  io/yaml_reader.cpp
  io/parameter_keys.cpp
  io/parameter_schema.cpp
  io/params.cpp
  io/install_layout.cpp
  io/input_record.cpp
  io/interrupt_cleanup.cpp
  io/run_lock.cpp
  ${INTUSPH_COMMIT_SOURCE})
add_dependencies(intusph_core intusph_build_commit)
target_include_directories(intusph_core PUBLIC ${PROJECT_SOURCE_DIR})
# The build tree's bin folder (to tell a build-tree executable from an installed one), the
# version, for the installed-data lookup and summary.json (the commit: build_commit.cpp).
target_compile_definitions(intusph_core PRIVATE
  INTUSPH_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  INTUSPH_VERSION="${PROJECT_VERSION}")
# OpenSSL's libcrypto: the SHA-256 of every input file in the provenance lines (input_record).
target_link_libraries(intusph_core PUBLIC ${INTUSPH_YAML} Threads::Threads OpenSSL::Crypto)

# intusph_io: particle files (VTU, the SPHysics formats) and staged run directories.
add_library(intusph_io STATIC
  io/particles.cpp
  io/vtu_io.cpp
  io/sphysics_format.cpp
  io/sphysics_params.cpp
  io/run_directory.cpp
  io/material_inputs.cpp)
target_link_libraries(intusph_io PUBLIC intusph_core intusph_materials ${VTK_LIBRARIES} ZLIB::ZLIB)
vtk_module_autoinit(TARGETS intusph_io MODULES ${VTK_LIBRARIES})

# intusph_physics: the SPH modules of physics/ (header-only: the dimension and the options
# are template arguments), on the core's parameter types.
add_library(intusph_physics INTERFACE)
target_link_libraries(intusph_physics INTERFACE intusph_core intusph_materials Eigen3::Eigen
                      OpenMP::OpenMP_CXX)

# intusph_solver: the driver of solver/ and its outputs (io/run_outputs: the writers take
# the solver's particle state, so they build here, above the physics).
# parallel/: MPI behind MpiWorld (only mpi_world.cpp includes <mpi.h>).
set(INTUSPH_SOLVER_SOURCES solver/solver.cpp solver/run_input.cpp solver/isa_dispatch.cpp
  io/run_outputs.cpp parallel/mpi_world.cpp)
add_library(intusph_solver STATIC ${INTUSPH_SOLVER_SOURCES})
target_link_libraries(intusph_solver PUBLIC intusph_io intusph_physics PRIVATE MPI::MPI_CXX)

# intusph-sph links the generator for its benchmark, which builds its dam breaks from cases.
add_executable(intusph-sph solver/main.cpp solver/benchmark.cpp)
target_link_libraries(intusph-sph PRIVATE intusph_solver intusph_gen CLI11::CLI11)

# Run-time ISA dispatch (solver/isa_dispatch.hpp): the solver again for the x86-64-v3 level
# (AVX2, FMA), as a separate executable intusph-sph execs where the CPU has it. Only the
# solver is rebuilt; the libraries below it hold no hot loop. (An x86-64-v4, AVX-512, build
# was measured 11 % slower than this one on the matched 3-D case here, so it is not made.)
option(INTUSPH_ISA_BUILDS "also build intusph-sph for x86-64-v3 (run-time dispatch)" ON)
set(INTUSPH_ISA_LEVELS "")
if(INTUSPH_ISA_BUILDS AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(level x86-64-v3)
    add_library(intusph_solver_${level} STATIC ${INTUSPH_SOLVER_SOURCES})
    target_compile_options(intusph_solver_${level} PRIVATE -march=${level})
    target_compile_definitions(intusph_solver_${level} PRIVATE INTUSPH_ISA="${level}")
    target_link_libraries(intusph_solver_${level} PUBLIC intusph_io intusph_physics
                          PRIVATE MPI::MPI_CXX)
    add_executable(intusph-sph-${level} solver/main.cpp solver/benchmark.cpp)
    target_compile_options(intusph-sph-${level} PRIVATE -march=${level})
    target_link_libraries(intusph-sph-${level} PRIVATE intusph_solver_${level} intusph_gen
                          CLI11::CLI11)
    list(APPEND INTUSPH_ISA_LEVELS intusph-sph-${level})
  endforeach()
endif()
set(INTUSPH_ISA_LEVELS ${INTUSPH_ISA_LEVELS} PARENT_SCOPE)
