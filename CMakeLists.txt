cmake_minimum_required(VERSION 3.25)
project(hxtube VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# Unity builds (batches of 8 sources): one object per source instantiates the same Eigen, json,
# fmt and CLI11 templates again in every file, most of the build's time. On by default so that
# two files' file-local names that would clash in a batch show at once;
# -DCMAKE_UNITY_BUILD=OFF for one object per source.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
# The Python module (python/) links the same objects as the command line. -fPIC for every
# target alike (not POSITION_INDEPENDENT_CODE, which gives executables -fPIE): the executables
# reuse hxtube_io's precompiled header, which needs the same setting.
add_compile_options(-fPIC)

# AddressSanitizer and UndefinedBehaviorSanitizer for the whole build (tools/run_tests.sh runs
# the suite a second time with them). UBSan's checks of arithmetic and control flow, not the
# pointer checks (alignment, null, object-size, pointer-overflow, vptr), which ASan or a crash
# already catch and which double the compile time (docs/RELIABILITY.md, "Sanitizers and fuzzing").
set(HXTUBE_UBSAN_CHECKS signed-integer-overflow,shift,bounds,float-cast-overflow,integer-divide-by-zero,vla-bound,return,unreachable,bool,enum,builtin)
option(HXTUBE_SANITIZE "Build with -fsanitize=address and UBSan's arithmetic checks" OFF)
if(HXTUBE_SANITIZE)
  # -g1: line tables for the reports; -O1: half the compile time of -O2, still fast enough to run.
  add_compile_options(-fsanitize=address,${HXTUBE_UBSAN_CHECKS} -fno-omit-frame-pointer -fno-sanitize-recover=all -g1 -O1)
  add_link_options(-fsanitize=address,${HXTUBE_UBSAN_CHECKS})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# The physics kernel: no I/O, no MPI, no JSON.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS engine/src/*/*.cpp)
add_library(hxtube_engine STATIC ${ENGINE_SOURCES})
target_include_directories(hxtube_engine PUBLIC engine/include)
target_link_libraries(hxtube_engine PUBLIC Eigen3::Eigen)
# Eigen, nlohmann-json and fmt are most of every translation unit's compile time: parsed once
# per target, the targets around the kernel sharing one (the test suite builds three times).
target_precompile_headers(hxtube_engine PRIVATE <Eigen/Dense>)

# The shipped configs are compiled in (the built-in sweep, the benchmarks' paper cases), so there
# is one source for each.
file(GLOB HXTUBE_CONFIG_FILES CONFIGURE_DEPENDS configs/*.json configs/bench/*.json)
set(HXTUBE_EMBEDDED_CONFIGS "")
foreach(f ${HXTUBE_CONFIG_FILES})
  file(RELATIVE_PATH name ${CMAKE_SOURCE_DIR}/configs ${f})
  file(READ ${f} text)
  string(APPEND HXTUBE_EMBEDDED_CONFIGS "    {\"${name}\", R\"hxtube_embed(${text})hxtube_embed\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HXTUBE_CONFIG_FILES} io/embedded.hpp.in)
configure_file(io/embedded.hpp.in ${CMAKE_BINARY_DIR}/generated/embedded.hpp @ONLY)

# Configuration, HDF5 files, sweeps: everything around the kernel. An object library, so that
# every self-registration (analyses, tube models, loads: io/registry.hpp) is linked in although
# nothing names it.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS io/*.cpp sweeps/*/*.cpp)
add_library(hxtube_io OBJECT ${IO_SOURCES})
# Its SweepPoints::Source holds file-local types, which GCC warns about in an included file.
set_source_files_properties(sweeps/run/sweep_config.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(hxtube_io PUBLIC io sweeps ${CMAKE_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_link_libraries(hxtube_io PUBLIC hxtube_engine nlohmann_json::nlohmann_json fmt::fmt
                      ${HDF5_C_LIBRARIES} ${HDF5_C_HL_LIBRARIES} OpenMP::OpenMP_CXX MPI::MPI_CXX PkgConfig::MUPARSER)
target_precompile_headers(hxtube_io PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <fmt/format.h>)
# The commit the build was configured at, for the provenance of every output file.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE HXTUBE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HXTUBE_GIT_COMMIT)
  set(HXTUBE_GIT_COMMIT "unknown")
endif()
target_compile_definitions(hxtube_io PUBLIC HXTUBE_VERSION="${PROJECT_VERSION}" HXTUBE_GIT_COMMIT="${HXTUBE_GIT_COMMIT}")

# Benchmarks (timings, not pass/fail): outside the engine, used by the CLI only.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_library(hxtube_bench STATIC ${BENCH_SOURCES})
target_include_directories(hxtube_bench PUBLIC bench)
target_link_libraries(hxtube_bench PUBLIC hxtube_io)
target_precompile_headers(hxtube_bench REUSE_FROM hxtube_io)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(hxtube ${CLI_SOURCES})
target_link_libraries(hxtube PRIVATE hxtube_io hxtube_bench CLI11::CLI11)
target_precompile_headers(hxtube REUSE_FROM hxtube_io)

# The Python package (python/): its pure-Python modules and the pybind11 module _core, put
# together in build/python (PYTHONPATH=build/python, or pip install ./build/python). Debian's
# interpreter, whose h5py, pandas and xarray the package uses, unless told otherwise. Not
# under the sanitizers, whose runtime the interpreter would have to preload.
option(HXTUBE_PYTHON "Build the Python package (pybind11)" ON)
if(HXTUBE_PYTHON AND NOT HXTUBE_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  # NO_EXTRAS: no link-time optimisation, whose serial LTRANS step buys nothing for a module that
  # only calls into the library.
  pybind11_add_module(hxtube_python NO_EXTRAS python/src/core_module.cpp)
  set_target_properties(hxtube_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/hxtube)
  target_link_libraries(hxtube_python PRIVATE hxtube_io)
  file(GLOB PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/python python/hxtube/*.py python/pyproject.toml)
  foreach(f ${PYTHON_FILES})
    configure_file(python/${f} ${CMAKE_BINARY_DIR}/python/${f} COPYONLY)
  endforeach()
endif()

enable_testing()
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp)
add_executable(hxtube_tests tests/main.cpp ${TEST_SOURCES})
target_link_libraries(hxtube_tests PRIVATE hxtube_io doctest::doctest)
target_compile_definitions(hxtube_tests PRIVATE HXTUBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           HXTUBE_BINARY="$<TARGET_FILE:hxtube>")
add_dependencies(hxtube_tests hxtube)
target_precompile_headers(hxtube_tests REUSE_FROM hxtube_io)
# One ctest entry per test file (doctest's --source-file filter): test-case names may contain
# commas and semicolons, which a name filter would split.
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND hxtube_tests --source-file=*${name}.cpp)
endforeach()
# The longest first under ctest -j, which a fresh build (CI's) has no timings to order by:
# about their seconds on 2 cores, plain and sanitized together.
foreach(cost stress_test:140 reliability_test:110 scheme_comparison_test:70 frequency_response_test:60
             regression_test:50 sweep_test:40 periodic_orbit_test:36 random_response_test:33)
  string(REPLACE ":" ";" pair ${cost})
  list(GET pair 0 test_name)
  list(GET pair 1 seconds)
  set_tests_properties(${test_name} PROPERTIES COST ${seconds})
endforeach()

# Test-only plug-ins (an analysis, a metric column, a tube model, a load) registered from their
# test files: in their own executable, so that the other tests and the shipped binary see only
# the built-in ones.
file(GLOB PLUGIN_TEST_SOURCES CONFIGURE_DEPENDS tests/plugins/*_test.cpp)
add_executable(hxtube_plugin_tests tests/main.cpp ${PLUGIN_TEST_SOURCES})
target_include_directories(hxtube_plugin_tests PRIVATE tests)
target_link_libraries(hxtube_plugin_tests PRIVATE hxtube_io doctest::doctest)
target_compile_definitions(hxtube_plugin_tests PRIVATE HXTUBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           HXTUBE_BINARY="$<TARGET_FILE:hxtube>")
target_precompile_headers(hxtube_plugin_tests REUSE_FROM hxtube_io)
add_test(NAME extension_seams_test COMMAND hxtube_plugin_tests)

# The Python package (pytest), and the Slurm script under a stand-in srun and scontrol.
if(TARGET hxtube_python)
  add_test(NAME python_test COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python_test PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HXTUBE_BINARY=$<TARGET_FILE:hxtube>")
endif()
add_test(NAME slurm_script_test COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm_script_test.sh $<TARGET_FILE:hxtube>)
# The reference pages generated from the sources are the checked-in ones (docs/reference/).
add_test(NAME docs_reference_test COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/validation_index.py --check)
add_test(NAME docs_cli_reference_test COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/reference_docs.py --check
         --binary $<TARGET_FILE:hxtube>)
# Every relative link in README.md and docs/ leads to a file, every section a page is cited for
# is in it, and every number VALIDATION.md quotes is in the page it cites.
add_test(NAME docs_links_test COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_doc_links.py)

# libFuzzer target for the config parsers (needs clang): docs/RELIABILITY.md.
option(HXTUBE_FUZZ "Build the libFuzzer config-parser target (clang only)" OFF)
if(HXTUBE_FUZZ)
  # The engine files the parsers reach (the link map of run_config's symbols): the rest of the
  # kernel, which the parsers never run, would only lengthen the fuzz build.
  set(FUZZ_ENGINE_SOURCES core/step_status physics/beam_fe physics/contact physics/squeeze_film physics/support
      physics/centreline physics/support_geometry loads/cross_flow_spectrum loads/flow loads/fluidelastic_load loads/fluidelastic_matrices
      loads/harmonic_load loads/load loads/modal_random_load loads/motion_history
      loads/random_force loads/random_load time/scheme tubes/fe_tube tubes/fe_tube_model tubes/run_spec
      tubes/tube_2dof_model tubes/tube_6dof tubes/tube_6dof_model tubes/tube_model)
  list(TRANSFORM FUZZ_ENGINE_SOURCES REPLACE "(.+)" "engine/src/\\1.cpp")
  # Every reader of the config language (the run config's, its tube models' and loads').
  file(GLOB FUZZ_IO_SOURCES io/*_reader.cpp)
  add_executable(config_fuzzer tests/fuzz/config_fuzzer.cpp ${FUZZ_IO_SOURCES} io/config_declarations.cpp io/run_config.cpp
                 ${FUZZ_ENGINE_SOURCES})
  target_include_directories(config_fuzzer PRIVATE engine/include io)
  target_link_libraries(config_fuzzer PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_options(config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_precompile_headers(config_fuzzer PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <fmt/format.h>)
endif()
