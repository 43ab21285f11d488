# intusph_io: the parameter schema, particle files (VTU, SPHysics formats) and error
# reporting shared by intusph-gen and intusph-sph. The physics never includes it.
add_library(intusph_io STATIC
  io/yaml_reader.cpp
  io/params.cpp
  io/particles.cpp
  io/vtu_io.cpp
  io/sphysics_format.cpp
  io/run_directory.cpp)
target_include_directories(intusph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(intusph_io PUBLIC ${INTUSPH_YAML} ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS intusph_io MODULES ${VTK_LIBRARIES})
