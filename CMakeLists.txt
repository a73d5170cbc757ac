cmake_minimum_required(VERSION 3.25)
project(granpress VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANPRESS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GRANPRESS_BENCH "Build the benchmarks in bench/" ON)
option(GRANPRESS_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

# Every dependency is a Debian 12 package; a missing one stops configuration with its name.
# scripts/setup.sh installs them all.
macro(granpress_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "granpress needs ${package}: install the Debian package '${debian_package}' "
                        "(as root: bash scripts/setup.sh, or apt-get install ${debian_package})")
  endif()
endmacro()

granpress_require(SUNDIALS libsundials-dev)
granpress_require(Eigen3 libeigen3-dev)
granpress_require(Boost libboost-dev 1.74)
granpress_require(GSL libgsl-dev)
granpress_require(tomlplusplus libtomlplusplus-dev)
granpress_require(CLI11 libcli11-dev)
granpress_require(fmt libfmt-dev)
granpress_require(nlohmann_json nlohmann-json3-dev)
granpress_require(OpenMP libgomp1)
granpress_require(Catch2 catch2)
if(GRANPRESS_BENCH)
  granpress_require(benchmark libbenchmark-dev)
endif()
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found (Debian package 'gnuplot-nox'): --plot will fail with a message")
endif()

set(granpress_warnings -Wall -Wextra -Wpedantic)
# sqrt without the errno path: nothing reads errno, and the root becomes one instruction that the
# compiler may also vectorise. The same results (IEEE sqrt is correctly rounded either way).
add_compile_options(-fno-math-errno)
# No multiply–add contraction: every result is the same doubles on every x86-64 (FMA or not), and each
# lane of the DEM pair loop gives exactly the scalar law's doubles (core/lanes.hpp).
add_compile_options(-ffp-contract=off)
# The host's vector width for the lanes of the DEM pair loop and the medium's cohort-wise march
# (8 doubles with AVX-512, 4 with AVX2; SSE2's 2 without this). A binary built so runs only on CPUs with
# the builder's instruction set: -DGRANPRESS_NATIVE=OFF for one to copy to other machines. The DEM's
# results are the same either way; the medium's cohort-wise bed sums run one partial sum per lane, so
# its curves differ in the last bits between vector widths (against one sum over the cohorts in order:
# at most 1.4e-13 relative, at the unloading end where the pressure is 1e-4 of its peak).
option(GRANPRESS_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
if(GRANPRESS_NATIVE)
  add_compile_options(-march=native)
endif()
if(GRANPRESS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports false positives inside libstdc++'s <regex> (used by CLI11) under ASan.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
  # The DEM pair loop one pair at a time: its lanes (core/lanes.hpp) at the sanitizers' -O1 live in
  # stack memory, whose every access is checked as a region (a die-tiny run took 3.5 min instead of
  # seconds). The same template code runs at width 1; the lanes of the laws are tested on their own
  # (tests/dem/contact_kernel_lanes_test.cpp).
  add_compile_definitions(GRANPRESS_PAIR_LANES=0)
endif()
if(GRANPRESS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation for libFuzzer
endif()

# The library: one glob per layer, so that adding a file to a layer needs no edit here.
set(granpress_layers core material contact medium dem analysis io)
set(granpress_sources)
foreach(layer IN LISTS granpress_layers)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/granpress/${layer}/*.cpp)
  list(APPEND granpress_sources ${layer_sources})
endforeach()
add_library(granpress_lib STATIC ${granpress_sources})
set_target_properties(granpress_lib PROPERTIES OUTPUT_NAME granpress)
target_include_directories(granpress_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(granpress_lib PRIVATE ${granpress_warnings})
target_link_libraries(granpress_lib PUBLIC
  SUNDIALS::cvode SUNDIALS::nvecserial Eigen3::Eigen Boost::headers GSL::gsl
  tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_compile_definitions(granpress_lib PUBLIC
  GRANPRESS_VERSION="${PROJECT_VERSION}" GRANPRESS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/granpress/cli/*.cpp)
add_executable(granpress ${cli_sources})
target_compile_options(granpress PRIVATE ${granpress_warnings})
target_link_libraries(granpress PRIVATE granpress_lib CLI11::CLI11)
# The commands parse arguments and write files; the physics they call is in the library, built
# optimised. At -O3 their CLI11 and JSON templates took half the build of the project.
set(granpress_light_optimisation $<$<NOT:$<CONFIG:Debug>>:-O1>)
target_compile_options(granpress PRIVATE ${granpress_light_optimisation})

# Tests mirror src/: tests/<layer>/*.cpp, one Catch2 executable. Cases tagged [slow] are
# registered under the ctest label "slow" and left out of the default run (ctest -LE slow).
enable_testing()
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
list(FILTER test_sources EXCLUDE REGEX "/tests/fuzz/")
add_executable(granpress_tests ${test_sources})
target_compile_options(granpress_tests PRIVATE ${granpress_warnings})
target_link_libraries(granpress_tests PRIVATE granpress_lib Catch2::Catch2)
# Likewise the tests: their time is spent in the library's kernels, not in their own code.
target_compile_options(granpress_tests PRIVATE ${granpress_light_optimisation})
# Catch2 v2 is one large header that every test file parses: once, precompiled (tests/main.cpp, which
# defines the runner before including it, takes it as it is).
target_precompile_headers(granpress_tests PRIVATE <catch2/catch.hpp>)
set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_definitions(granpress_tests PRIVATE
  GRANPRESS_BINARY="$<TARGET_FILE:granpress>")
add_dependencies(granpress_tests granpress)
include(Catch)
# A name the discovery mangles (a ';' cuts it) would match no case and pass with nothing run:
# such a ctest test fails instead.
# ctest -j2 runs two-thread DEM cases side by side on two cores: OpenMP's default spin-waiting at
# the per-step barriers then makes them several times slower than one thread; tests wait passively.
set(no_case_ran "No test cases matched|No tests ran")
catch_discover_tests(granpress_tests TEST_SPEC "~[slow]~[long]" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES FAIL_REGULAR_EXPRESSION "${no_case_ran}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
# [long]: the longest cases of the default suite (whole DEM runs, several of them per case). The
# sanitizer run (scripts/sanitize.sh) leaves them out: shorter cases (die-tiny runs, resume, round
# trips) run the same engine code there at a fraction of the cost.
catch_discover_tests(granpress_tests TEST_SPEC "[long]~[slow]" WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS long FAIL_REGULAR_EXPRESSION "${no_case_ran}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
catch_discover_tests(granpress_tests TEST_SPEC "[slow]" TEST_PREFIX "slow: " WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  PROPERTIES LABELS slow FAIL_REGULAR_EXPRESSION "${no_case_ran}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
# The DEM snapshots read by VTK itself (Debian's python3-vtk9: the system Python, not a venv's);
# skipped, not failed, where it is absent.
find_program(GRANPRESS_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GRANPRESS_SYSTEM_PYTHON)
  add_test(NAME "VTU snapshots load in VTK (optional: python3-vtk9)"
    COMMAND ${GRANPRESS_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/io/vtu_load_test.py $<TARGET_FILE:granpress>
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties("VTU snapshots load in VTK (optional: python3-vtk9)" PROPERTIES SKIP_RETURN_CODE 77 LABELS optional)
endif()

if(GRANPRESS_BENCH)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  foreach(source IN LISTS bench_sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE ${granpress_warnings})
    target_link_libraries(${name} PRIVATE granpress_lib benchmark::benchmark)
  endforeach()
endif()

# Fuzz targets (issue 7): configure a separate build with clang and -DGRANPRESS_FUZZ=ON.
if(GRANPRESS_FUZZ)
  # Only the input readers the targets exercise: a fraction of the library to compile in CI.
  set(input_sources core/quantity.cpp core/memory_budget.cpp core/weighted_gauss.cpp material/size_distribution.cpp io/card.cpp
    io/csv.cpp io/atomic_file.cpp io/material_card.cpp io/scenario_card.cpp io/medium_card.cpp io/packing.cpp)
  list(TRANSFORM input_sources PREPEND ${CMAKE_SOURCE_DIR}/src/granpress/)
  add_library(granpress_inputs STATIC ${input_sources})
  target_include_directories(granpress_inputs PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(granpress_inputs PUBLIC Eigen3::Eigen Boost::headers tomlplusplus::tomlplusplus fmt::fmt)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/*.cpp)
  foreach(source IN LISTS fuzz_sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE granpress_inputs)
  endforeach()
endif()
