cmake_minimum_required(VERSION 3.20)
project(bendlab VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Build type and language
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # AD code at -O0 is over 10x slower than optimised (docs/design.md, "Build facts"): Release unless asked otherwise.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BENDLAB_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BENDLAB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(BENDLAB_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
option(BENDLAB_USE_CCACHE "Use ccache when it is installed" ON)
option(BENDLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies sanitizers)" OFF)

if(BENDLAB_USE_CCACHE)
  find_program(BENDLAB_CCACHE ccache)
  if(BENDLAB_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${BENDLAB_CCACHE})
  endif()
endif()

if(BENDLAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BENDLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(BENDLAB_SANITIZE OR BENDLAB_FUZZ)
  # -fno-sanitize-recover=all: the first UBSan report aborts the program, so a test or a fuzz run cannot pass
  # with a report buried in its output. Frame pointers give ASan's stack traces at -O1/-O2.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Dependencies (all Debian packages; scripts/setup installs them)
# ---------------------------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)              # Jets everywhere (header-only); the solver library in src/solvers
find_package(OpenMP REQUIRED)
find_package(tinyobjloader REQUIRED)      # OBJ reading
find_package(nlohmann_json 3 REQUIRED)    # --json output of the tool
find_package(CLI11 REQUIRED)              # command-line parsing of the tool

# Headers are included as <bendlab/...>: the build tree exposes src/ under that name.
set(BENDLAB_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${BENDLAB_INCLUDE_ROOT})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src ${BENDLAB_INCLUDE_ROOT}/bendlab SYMBOLIC)

# Common compile settings of every bendlab target.
add_library(bendlab_options INTERFACE)
target_include_directories(bendlab_options INTERFACE $<BUILD_INTERFACE:${BENDLAB_INCLUDE_ROOT}>
                                                    $<INSTALL_INTERFACE:include>)
target_compile_options(bendlab_options INTERFACE -Wall -Wextra -Wno-unused-parameter)
target_link_libraries(bendlab_options INTERFACE Eigen3::Eigen)
if(BENDLAB_SANITIZE OR BENDLAB_FUZZ)
  # A sanitized install's static libraries call the sanitizer runtimes: its users must link them too.
  target_link_options(bendlab_options INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

add_subdirectory(src)
add_subdirectory(apps)
add_subdirectory(examples)
add_subdirectory(bench/studies)

if(BENDLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BENDLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(BENDLAB_FUZZ)
  # libFuzzer is guided by coverage: the libraries the fuzz targets parse with (the OBJ reader, the scene parser
  # and builder) get coverage instrumentation too, or the fuzzer sees only its own harness. The energies and
  # solvers are left out: instrumenting them would slow the sanitized test suite and they parse no input.
  foreach(parsing_library bendlab_mesh bendlab_scene)
    target_compile_options(${parsing_library} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_subdirectory(tests/fuzz)
endif()

# ---------------------------------------------------------------------------
# Installation: `cmake --install build --prefix P` puts the libraries, the headers (P/include/bendlab/...), the
# tool and a CMake package (find_package(bendlab), examples/custom_energy) under P.
# ---------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS bendlab_options bendlab_mesh bendlab_energies bendlab_solvers bendlab_scene
        EXPORT bendlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bendlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bendlab FILES_MATCHING PATTERN "*.hpp")
install(EXPORT bendlabTargets NAMESPACE bendlab:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bendlab)
configure_package_config_file(cmake/bendlabConfig.cmake.in ${CMAKE_BINARY_DIR}/bendlabConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bendlab)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/bendlabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/bendlabConfig.cmake ${CMAKE_BINARY_DIR}/bendlabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bendlab)
