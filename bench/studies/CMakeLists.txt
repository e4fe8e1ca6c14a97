# Studies: plain programs (no Google Benchmark) that regenerate the tables and plots of docs/results/. Built by
# default, unlike the micro-benchmarks of bench/, because the documents they regenerate are checked in.
# The linear shell obstacle course (plates, Scordelis-Lo, pinched cylinder, pinched hemisphere).
add_executable(shell_course shell_course.cpp)
target_link_libraries(shell_course PRIVATE bendlab_scene)
# Sze, Liu & Lo (2004) cantilever strip under an end shear force (geometrically nonlinear, load stepping).
add_executable(sze_cantilever sze_cantilever.cpp)
target_link_libraries(sze_cantilever PRIVATE bendlab_scene CLI11::CLI11)
