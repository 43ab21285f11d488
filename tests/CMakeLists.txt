include(Catch)

add_executable(intusph_tests
  test_fortran_format.cpp
  test_io.cpp
  test_generator.cpp
  test_sphysics_reference.cpp
  test_sphysics_defects.cpp
  test_bad_input.cpp
  test_solver.cpp
  test_kernels.cpp
  test_analytic.cpp
  test_expansion.cpp
  test_bubble_growth.cpp
  test_multiphase.cpp
  test_schema.cpp
  test_thermal_melt.cpp
  test_coating.cpp
  test_support.cpp)
target_link_libraries(intusph_tests PRIVATE intusph_gen intusph_solver intusph_analytic Catch2::Catch2WithMain)
target_compile_definitions(intusph_tests PRIVATE
  INTUSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INTUSPH_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  INTUSPH_GEN_EXE="$<TARGET_FILE:intusph-gen>"
  INTUSPH_SPH_EXE="$<TARGET_FILE:intusph-sph>"
  INTUSPH_ANALYTIC_EXE="$<TARGET_FILE:intusph-analytic>"
  INTUSPH_PYTHON="${INTUSPH_PYTHON}")
add_dependencies(intusph_tests intusph-gen intusph-sph intusph-analytic)
# The Catch tag [quick] becomes the ctest label `quick`: ctest -L quick runs the fast subset
# (about 80 tests, each under 1.5 s). Catch2 3.7's discovery cannot export every tag (that
# came in 3.8), so the tests are discovered in two disjoint halves, the quick half labelled;
# inside the test binary any tag still selects (intusph_tests "[schema]").
catch_discover_tests(intusph_tests TEST_SPEC "[quick]" WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                     PROPERTIES LABELS quick)
catch_discover_tests(intusph_tests TEST_SPEC "~[quick]" WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# The float candidate scan against the double one (tests/float_scan_check.cpp), built for the
# ISA level whose solver runs it; skipped (exit 77) on a CPU without AVX2 and FMA.
if(TARGET intusph_solver_x86-64-v3)
  add_executable(float_scan_check float_scan_check.cpp)
  target_compile_options(float_scan_check PRIVATE -march=x86-64-v3)
  target_link_libraries(float_scan_check PRIVATE intusph_physics)
  add_test(NAME float_scan_lists_the_double_scans_pairs COMMAND float_scan_check)
  set_tests_properties(float_scan_lists_the_double_scans_pairs PROPERTIES SKIP_RETURN_CODE 77
                       LABELS quick)
endif()

# intusph-post (Python) on small runs; needs the interpreter with numpy, matplotlib and vtk.
add_test(NAME intusph_post_subcommands
         COMMAND ${INTUSPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_post.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# The hostile-input corpus: about 2,000 bad inputs and faults against the four tools, each
# checked against the README's error policy (tests/hostile/run_corpus.py says what it builds).
add_test(NAME hostile_input_corpus
         COMMAND ${INTUSPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_corpus.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile_input_corpus PROPERTIES LABELS "hostile;bad-input" TIMEOUT 1200)

# The SPHysics reference matrix: one test per cell (README in the folder says how the data
# were made with the original code).
file(GLOB matrix_cells LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/reference/sphysics2d-matrix/c*)
foreach(cell ${matrix_cells})
  get_filename_component(cell_name ${cell} NAME)
  add_test(NAME sphysics_matrix_${cell_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sphysics_matrix.sh ${cell} ${CMAKE_BINARY_DIR}/bin
                   ${CMAKE_BINARY_DIR}/matrix/${cell_name})
  set_tests_properties(sphysics_matrix_${cell_name} PROPERTIES LABELS "sphysics;matrix")
endforeach()

# `cmake --install` into a temporary prefix, then the installed toolkit run from outside the
# source tree (tests/install_test.sh).
add_test(NAME install_into_a_temporary_prefix
         COMMAND bash -c "rm -rf '${CMAKE_BINARY_DIR}/install-test' && ${CMAKE_COMMAND} --install '${CMAKE_BINARY_DIR}' --prefix '${CMAKE_BINARY_DIR}/install-test/prefix' > /dev/null && bash '${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh' '${CMAKE_BINARY_DIR}/install-test/prefix' '${CMAKE_BINARY_DIR}/install-test/work'")
set_tests_properties(install_into_a_temporary_prefix PROPERTIES LABELS "install")

# The fast-path benchmark script runs end to end (--quick: a few steps per case): one row per
# case and precision, bytes per particle a number. It times nothing it asserts.
add_test(NAME benchmark_script_prints_its_table
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(benchmark_script_prints_its_table PROPERTIES LABELS "benchmark" TIMEOUT 600)

# Distributed runs (issue 17): 1 rank against 2 and 3 ranks (mpirun --oversubscribe), bit for
# bit, on the 2-D dam break, a 3-D static drop and a 2-D bubble growing by gas insertion; a
# restart across rank counts; the merge; the bad-input cases (tests/mpi/mpi_test.sh).
add_test(NAME mpi_ranks_match_one_process
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(mpi_ranks_match_one_process PROPERTIES LABELS "mpi" TIMEOUT 900
                     ENVIRONMENT "PYTHON=${INTUSPH_PYTHON}")
# Every option that changes a neighbour pass, in a pairwise design of nine small cells, on
# 2 and 3 ranks against one process, bit for bit (tests/mpi/option_matrix.sh; about 80 s).
add_test(NAME mpi_option_matrix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/option_matrix.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(mpi_option_matrix PROPERTIES LABELS "mpi" TIMEOUT 900
                     ENVIRONMENT "PYTHON=${INTUSPH_PYTHON}")

# intusph's outputs in real ParaView (Debian's pvpython under Xvfb): a one-process and a
# 2-rank .pvtu run read and rendered by postprocess/paraview/intusph_view.py, and checked
# against the runs (tests/paraview/paraview_test.sh; about 20 s).
add_test(NAME paraview_opens_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(paraview_opens_runs PROPERTIES LABELS "paraview" TIMEOUT 600
                     ENVIRONMENT "PYTHON=${INTUSPH_PYTHON}")

# The documentation (docs/, Sphinx + MyST) builds with warnings as errors (a broken link, a
# missing image, a page outside every toctree fail it), the README stays at most 200 lines,
# and every shell block marked runnable in the README and docs/ runs as written
# (tests/docs_commands.py).
add_test(NAME docs_build_without_warnings
         COMMAND bash -c "test $(wc -l < '${PROJECT_SOURCE_DIR}/README.md') -le 200 || { echo 'README.md: more than 200 lines'; exit 1; }; bash '${PROJECT_SOURCE_DIR}/docs/build' '${CMAKE_BINARY_DIR}/bin' '${CMAKE_BINARY_DIR}/docs/html'")
set_tests_properties(docs_build_without_warnings PROPERTIES LABELS "docs")
add_test(NAME docs_runnable_commands
         COMMAND ${INTUSPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_runnable_commands PROPERTIES LABELS "docs")

# `pip install ./postprocess` offline into a venv over Debian's packages, then the Python API
# on a dam-break run from another folder (tests/python_package_test.sh; about 10 s).
add_test(NAME python_package_installs_offline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_package_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(python_package_installs_offline PROPERTIES LABELS "python")
