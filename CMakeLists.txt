cmake_minimum_required(VERSION 3.22)
project(intusph VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole toolkit; every executable lands in build/bin. `cmake --install`
# puts the executables in PREFIX/bin and the data in PREFIX/share/intusph; `cpack -G DEB`
# packages the same layout under /usr.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
  # Value-safe floating point (no -ffast-math): sqrt need not set errno, and arithmetic may
  # be done ahead of a branch (intusph never reads errno or traps on FP exceptions). Without
  # these the compiler keeps the pair loops scalar: a sqrt is a possible library call, and a
  # multiply after a max() cannot be if-converted. Results are the same to the bit.
  add_compile_options(-fno-math-errno -fno-trapping-math)
endif()

# Sanitizers (-DINTUSPH_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for the
# whole build and test suite) and the libFuzzer harnesses (-DINTUSPH_FUZZ=ON, clang only).
option(INTUSPH_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INTUSPH_FUZZ "build the libFuzzer harnesses of tests/fuzz (clang; implies sanitizers)" OFF)
if(INTUSPH_SANITIZE OR INTUSPH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(INTUSPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INTUSPH_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)
find_package(Catch2 3 REQUIRED)
find_package(ZLIB REQUIRED) # CRC-32 of the checkpoint
find_package(OpenSSL REQUIRED COMPONENTS Crypto) # SHA-256 of the input files (provenance)
find_package(Threads REQUIRED) # the interrupt watcher (interrupt_cleanup.hpp)
find_package(MPI REQUIRED COMPONENTS CXX) # distributed runs (sph/parallel); Open MPI on Debian
find_package(Python3 COMPONENTS Interpreter)

# yaml-cpp 0.7 on Debian exports the plain target name.
if(TARGET yaml-cpp::yaml-cpp)
  set(INTUSPH_YAML yaml-cpp::yaml-cpp)
else()
  set(INTUSPH_YAML yaml-cpp)
endif()

# The commit this build comes from, for summary.json ("unknown" outside a git checkout):
# asked of git at every build, not at configure time (cmake/build_commit.cmake).
set(INTUSPH_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(intusph_build_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${INTUSPH_COMMIT_SOURCE}
                          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
                  BYPRODUCTS ${INTUSPH_COMMIT_SOURCE}
                  COMMENT "intusph: the build's commit")

add_subdirectory(sph)
add_subdirectory(materials)
add_subdirectory(gen)
add_subdirectory(analytic)
add_subdirectory(postprocess)

# ---- install: executables, the analytic material data, the shipped cases and the reference
# data (the validation report runs on them), found at run time relative to PREFIX/bin.
install(TARGETS intusph-gen intusph-sph intusph-analytic ${INTUSPH_ISA_LEVELS}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(INTUSPH_SHARE_DESTINATION ${CMAKE_INSTALL_DATADIR}/intusph)
install(DIRECTORY analytic/data/ DESTINATION ${INTUSPH_SHARE_DESTINATION}/analytic)
install(DIRECTORY cases/ DESTINATION ${INTUSPH_SHARE_DESTINATION}/cases
        PATTERN "run" EXCLUDE)
install(DIRECTORY tests/reference/ DESTINATION ${INTUSPH_SHARE_DESTINATION}/reference)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# ---- Debian package (cpack -G DEB in build/): the same layout under /usr.
set(CPACK_PACKAGE_NAME intusph)
set(CPACK_PACKAGE_VENDOR "intusph developers")
set(CPACK_PACKAGE_CONTACT "intusph developers <intusph@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "intumescent coating expansion: multiphase SPH solver and analytic expansion/steel model")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Shared libraries (VTK, yaml-cpp, the OpenMP runtime, libstdc++) from dpkg-shlibdeps; the
# post-processor's Python modules by name.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-matplotlib, python3-vtk9")
include(CPack)

enable_testing()
add_subdirectory(tests)
if(INTUSPH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
