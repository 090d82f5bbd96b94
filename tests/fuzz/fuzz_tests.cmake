# ctest's fuzz.<name> tests (included by tests/CMakeLists.txt in the release, debug and
# asan trees): each runs the fuzz tree's fuzz_<name> over tests/fuzz/corpus/<name>/ for
# COOPSIM_FUZZ_SECONDS (20 s by default), skipped with the reason when the fuzz tree
# was not built. The fuzz tree is a separate clang build (preset fuzz, build/fuzz) that
# the fuzz.build test configures and builds first (a ctest fixture: the test command
# builds it, the main job's command does not).
include(${CMAKE_CURRENT_LIST_DIR}/targets.cmake)
set(COOPSIM_FUZZ_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/fuzz
    CACHE PATH "The fuzz preset's build tree, whose fuzzers ctest runs")
add_test(NAME fuzz.build COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/build_fuzz_tree.sh
                                 ${PROJECT_SOURCE_DIR})
# A clean tree takes ~1 minute on 2 cores; it uses both (-j2), so it runs alone.
set_tests_properties(fuzz.build PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS fuzz
                     PROCESSORS 2 FIXTURES_SETUP fuzz_tree)
foreach(name ${COOPSIM_FUZZ_TARGETS})
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_fuzzer.sh ${COOPSIM_FUZZ_BUILD_DIR} ${name}
                   ${PROJECT_SOURCE_DIR})
  # Timeout: the fuzzing time plus the corpus run and libFuzzer's start and report.
  set_tests_properties(fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS fuzz
                       FIXTURES_REQUIRED fuzz_tree)
endforeach()
