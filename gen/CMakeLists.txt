# intusph_gen: case schema, particle placement (it uses the physics' EoS for B and the
# hydrostatic density), SPHysicsGen answer-file import.
add_library(intusph_gen STATIC case_spec.cpp geometry.cpp sphysics_answers.cpp)
target_link_libraries(intusph_gen PUBLIC intusph_io intusph_physics)

add_executable(intusph-gen main.cpp)
target_link_libraries(intusph-gen PRIVATE intusph_gen CLI11::CLI11)
