# ctest's fuzz.<name> tests (included by tests/CMakeLists.txt in the release, debug and
# asan trees): each runs the fuzz tree's fuzz_<name> over tests/fuzz/corpus/<name>/ for
# COOPSIM_FUZZ_SECONDS (20 s by default), skipped with the reason when the fuzz tree
# was not built. The fuzz tree is a separate clang build (preset fuzz, build/fuzz) that
# scripts/install.sh configures and builds after this one.
include(${CMAKE_CURRENT_LIST_DIR}/targets.cmake)
set(COOPSIM_FUZZ_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/fuzz
    CACHE PATH "The fuzz preset's build tree, whose fuzzers ctest runs")
foreach(name ${COOPSIM_FUZZ_TARGETS})
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_fuzzer.sh ${COOPSIM_FUZZ_BUILD_DIR} ${name}
                   ${PROJECT_SOURCE_DIR})
  # Timeout: the fuzzing time plus the corpus run and libFuzzer's start and report.
  set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS fuzz)
endforeach()
