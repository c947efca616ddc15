cmake_minimum_required(VERSION 3.25)
project(macrocrash VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(MACROCRASH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MACROCRASH_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(MACROCRASH_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# GCC 12 reports -Wrestrict on plain std::string concatenation at -O2/-O3 (GCC bug 105329, a
# false positive in libstdc++'s inlined char_traits); it is not a warning about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(MACROCRASH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from a Debian package (scripts/setup.sh installs them); nothing is fetched.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)  # libnlopt-dev: the least-squares fit of `validate --calibrate`
find_package(Spectra 1.0 REQUIRED)  # libspectra-dev: the global estimate of the stable step

configure_file(src/macrocrash/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/macrocrash/core/version.hpp)

# The calibrated constants of the folding laws (`macrocrash validate --calibrate` writes the
# file; docs/derivations.md §12) are compiled in; editing the file re-runs the configuration.
set(MACROCRASH_FOLDING_CONSTANTS_FILE ${PROJECT_SOURCE_DIR}/data/folding_constants.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MACROCRASH_FOLDING_CONSTANTS_FILE})
file(READ ${MACROCRASH_FOLDING_CONSTANTS_FILE} folding_constants_json)
foreach(key stack_thicknesses_per_fold fold_energy_factor later_lobe_start_angle_deg fitted_on)
  string(JSON folding_${key} GET "${folding_constants_json}" ${key})
endforeach()
configure_file(src/macrocrash/section/folding_constants.hpp.in
               ${CMAKE_BINARY_DIR}/generated/macrocrash/section/folding_constants.hpp)

add_subdirectory(src/macrocrash)

if(MACROCRASH_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MACROCRASH_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
