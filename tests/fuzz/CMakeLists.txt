# Fuzz targets (clang's libFuzzer), built only with -DMESHPRO_FUZZ=ON and clang: scripts/fuzz.sh.
# ctest runs each for a fixed number of runs over its seed corpus; scripts/fuzz.sh --seconds N runs
# them for as long as wanted.
set(MESHPRO_FUZZ_RUNS 20000 CACHE STRING "iterations per fuzz target under ctest")
foreach(format off ray obj ply stl image)
  add_executable(fuzz_${format} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE MESHPRO_FUZZ_FORMAT="${format}")
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE meshpro_approx)
  add_test(NAME fuzz_${format}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_${format}> ${format}
                   ${PROJECT_SOURCE_DIR}/tests/data ${MESHPRO_FUZZ_RUNS})
endforeach()
add_executable(fuzz_arguments fuzz_arguments.cpp)
target_compile_options(fuzz_arguments PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_arguments PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_arguments PRIVATE meshpro_cli)
add_test(NAME fuzz_arguments
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_arguments> arguments
                 ${PROJECT_SOURCE_DIR}/tests/data ${MESHPRO_FUZZ_RUNS})
