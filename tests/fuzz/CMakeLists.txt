# Fuzzing (issue 10). The entry points (fuzz_meshio.cpp, fuzz_aero.cpp, fuzz_pipeline.cpp) are
# used twice:
#  - always, by test_fuzz_regressions (label unit): every kept input under tests/data/fuzz/
#    (fixed crashes and hand-written hostile seeds) replayed with the ordinary compiler;
#  - with -DWVBI_FUZZ=ON (clang only), by libFuzzer executables fuzz_<target> under ASan +
#    UBSan, each registered as a CTest test `fuzz_<target>` (label fuzz) that runs
#    WVBI_FUZZ_BUDGET from the seed corpus below and fails on any finding. The CI's sanitizer
#    stage (preset ci-asan) is such a tree: it runs the unit tests and these fuzz tests (a fixed
#    number of runs per target) on the same compiled libraries. Preset `fuzz` is for long campaigns.
# Target -> the harness library that holds its entry (so that fuzz_inp needs only meshio).
set(fuzz_targets inp frd csv_modes aero_csv openfoam pipeline)
set(fuzz_group_inp meshio)
set(fuzz_group_frd meshio)
set(fuzz_group_csv_modes meshio)
set(fuzz_group_aero_csv aero)
set(fuzz_group_openfoam aero)
set(fuzz_group_pipeline pipeline)

add_library(wvbi_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(wvbi_fuzz_support PUBLIC meshio)
target_include_directories(wvbi_fuzz_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(wvbi_fuzz_support PRIVATE WVBI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wvbi_target_defaults(wvbi_fuzz_support)
set(fuzz_groups meshio aero pipeline)
set(fuzz_group_libs meshio wvbi_aero workflows)
foreach(group lib IN ZIP_LISTS fuzz_groups fuzz_group_libs)
  add_library(wvbi_fuzz_${group} STATIC fuzz_${group}.cpp)
  target_link_libraries(wvbi_fuzz_${group} PUBLIC wvbi_fuzz_support ${lib})
  wvbi_target_defaults(wvbi_fuzz_${group})
endforeach()

wvbi_add_test(test_fuzz_regressions LABELS unit SOURCES test_fuzz_regressions.cpp
  LIBS wvbi_fuzz_meshio wvbi_fuzz_aero wvbi_fuzz_pipeline)

if(WVBI_FUZZ)
  # Seed corpora: the project's own inputs of each format, plus tests/data/fuzz/<target>/.
  set(S "${PROJECT_SOURCE_DIR}")
  set(seeds_inp "${S}/tests/data/inp/*.inp" "${S}/tests/data/inp/malformed/*.inp"
                "${S}/tests/data/inp/include/*.inp" "${S}/tests/data/frd/*.inp"
                "${S}/examples/beam/*.inp" "${S}/examples/deck/*.inp")
  set(seeds_frd "${S}/tests/data/frd/*.frd")
  set(seeds_csv_modes)
  set(seeds_aero_csv "${S}/examples/aero/tables/*.csv")
  set(seeds_openfoam "${S}/tests/data/openfoam/v1912/alpha_0/postProcessing/*/0/*.dat"
                     "${S}/tests/data/openfoam/legacy/alpha_3/postProcessing/*/*/*.dat")
  set(seeds_pipeline "${S}/examples/pipeline/*.yaml")

  # WVBI_FUZZ_BUDGET=ci (preset ci-asan): a fixed number of executions per target from a fixed
  # libFuzzer seed, about 10 s each on the 2-core CI machine, so that the CI smoke replays the
  # same inputs every time (scripts/fuzz-run.sh). Otherwise WVBI_FUZZ_BUDGET seconds, random seed.
  set(ci_runs_inp 4000)
  set(ci_runs_frd 40000)
  set(ci_runs_csv_modes 100000)
  set(ci_runs_aero_csv 4000)
  set(ci_runs_openfoam 3000)
  set(ci_runs_pipeline 2000)
  foreach(t IN LISTS fuzz_targets)
    if(WVBI_FUZZ_BUDGET STREQUAL "ci")
      set(budget_${t} ${ci_runs_${t}})
    elseif(WVBI_FUZZ_BUDGET MATCHES "^[0-9]+s$")
      set(budget_${t} ${WVBI_FUZZ_BUDGET})
    else()
      message(FATAL_ERROR "WVBI_FUZZ_BUDGET must be Ns (seconds) or ci, not '${WVBI_FUZZ_BUDGET}'")
    endif()
  endforeach()

  add_custom_target(wvbi_fuzz_targets)
  foreach(t IN LISTS fuzz_targets)
    add_executable(fuzz_${t} fuzz_main.cpp)
    target_link_libraries(fuzz_${t} PRIVATE wvbi_fuzz_${fuzz_group_${t}})
    target_compile_definitions(fuzz_${t} PRIVATE WVBI_FUZZ_ENTRY=fuzz_${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    wvbi_target_defaults(fuzz_${t})
    add_dependencies(wvbi_fuzz_targets fuzz_${t})
    file(GLOB_RECURSE kept LIST_DIRECTORIES false "${S}/tests/data/fuzz/${t}/*")
    set(seeds)
    foreach(pattern IN LISTS seeds_${t})
      file(GLOB found LIST_DIRECTORIES false ${pattern})
      list(APPEND seeds ${found})
    endforeach()
    list(APPEND seeds ${kept})
    add_test(NAME fuzz_${t}
      COMMAND "${S}/scripts/fuzz-run.sh" "$<TARGET_FILE:fuzz_${t}>" ${budget_${t}}
              "${CMAKE_CURRENT_BINARY_DIR}/corpus/${t}" ${seeds})
    set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 600)
  endforeach()
endif()
