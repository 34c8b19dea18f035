# libFuzzer targets (issue 18), built with -DROTORFLOW_FUZZ=ON and clang, e.g.
#   CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DROTORFLOW_FUZZ=ON \
#     -DROTORFLOW_ONLY="core/grid;core/liftingline" -DROTORFLOW_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_case_file fuzz_plot3d fuzz_c81
#   ctest --test-dir build-fuzz -L fuzz
# Each reader is fed arbitrary bytes; a rotorflow::Error (the input's fault,
# reported) is the expected outcome, anything else (a crash, a sanitizer
# report, another exception, a hang) is a finding. The ctest entries run each
# target for a fixed time from a corpus seeded with cases/ and tests/bad_input/.
set(fuzz_seconds 20 CACHE STRING "seconds each fuzz target runs under ctest")

function(rotorflow_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

rotorflow_fuzz_target(fuzz_case_file fuzz_case_file.cpp rf_framework)
set(seed_case_file ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/tests/bad_input)
if(TARGET rf_grid)
  rotorflow_fuzz_target(fuzz_plot3d fuzz_plot3d.cpp rf_grid)
  set(seed_plot3d ${PROJECT_SOURCE_DIR}/tests/bad_input/data ${ROTORFLOW_SHARED_DIR}/data/tmr)
endif()
if(TARGET rf_liftingline)
  rotorflow_fuzz_target(fuzz_c81 fuzz_c81.cpp rf_liftingline)
  set(seed_c81 ${ROTORFLOW_SHARED_DIR}/data/c81)
endif()

if(ROTORFLOW_BUILD_TESTS)
  foreach(t case_file plot3d c81)
    if(TARGET fuzz_${t})
      set(corpus ${PROJECT_BINARY_DIR}/fuzz-corpus/${t})
      file(MAKE_DIRECTORY ${corpus})
      set(seeds)
      foreach(d IN LISTS seed_${t})
        if(IS_DIRECTORY ${d})
          list(APPEND seeds ${d})
        endif()
      endforeach()
      add_test(NAME fuzz_${t} COMMAND fuzz_${t} -max_total_time=${fuzz_seconds} -rss_limit_mb=2048 -timeout=10
               -max_len=65536 ${corpus} ${seeds})
      set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 300)
    endif()
  endforeach()
endif()
