# intusph-analytic: Chapters 2-4 and Appendix B of the thesis.
add_library(intusph_analytic STATIC bubble_growth.cpp coating.cpp coated_steel.cpp expansion.cpp
                                   fire_curves.cpp reconstruct.cpp specimens.cpp steel.cpp studies.cpp
                                   xy_table.cpp)
target_compile_definitions(intusph_analytic PUBLIC
                           INTUSPH_ANALYTIC_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The analytic model needs only the core (errors, YAML, install layout), not VTK.
target_link_libraries(intusph_analytic PUBLIC intusph_core Eigen3::Eigen)

add_executable(intusph-analytic main.cpp cli/command.cpp cli/bubble_commands.cpp
                                cli/fire_steel_commands.cpp cli/expansion_commands.cpp
                                cli/study_commands.cpp)
target_link_libraries(intusph-analytic PRIVATE intusph_analytic CLI11::CLI11)
