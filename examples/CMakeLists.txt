
# A twisted, clamped strip solved by the back ends named on the command line (docs/solvers.md: ceres-lm vs Newton).
add_executable(clamped_strip clamped_strip.cpp)
target_link_libraries(clamped_strip PRIVATE bendlab_solvers CLI11::CLI11)
