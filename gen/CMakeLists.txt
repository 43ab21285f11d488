add_library(intusph_gen STATIC case_spec.cpp geometry.cpp sphysics_answers.cpp)
target_include_directories(intusph_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sph/physics)
target_link_libraries(intusph_gen PUBLIC intusph_io)

add_executable(intusph-gen main.cpp)
target_link_libraries(intusph-gen PRIVATE intusph_gen CLI11::CLI11)
