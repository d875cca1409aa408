# Golden comparisons: one CTest per reviewed reference golden/<figure>.golden
# whose driver exists. The driver runs its quick preset into a fresh folder
# and golden_compare checks every stored value against its stored tolerance.
file(GLOB CDRHEO_GOLDEN_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/golden/*.golden)
foreach(ref ${CDRHEO_GOLDEN_FILES})
  get_filename_component(name ${ref} NAME_WE)  # e.g. fig04_scaledledata
  if(TARGET ${name})
    add_test(NAME golden_${name}
             COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:${name}> -DOUTDIR=${CMAKE_BINARY_DIR}/golden_out/${name}
                     -DREFERENCE=${ref} -DCOMPARE=$<TARGET_FILE:golden_compare>
                     -P ${CMAKE_SOURCE_DIR}/tests/golden/run_golden.cmake)
    set_tests_properties(golden_${name} PROPERTIES LABELS golden TIMEOUT 600)
  endif()
endforeach()
# Figures 9 and 10 reuse cached sweep points (build/tests/out/cache): the
# mu = 0 shear sweep of figure 6 and figure 9's mu = 0 incline sweep. Run
# after those (ordering only), so ctest -j does not compute a point twice.
if(TEST golden_fig09_matchincdensity AND TEST golden_fig06_scaledlevspacking)
  set_tests_properties(golden_fig09_matchincdensity PROPERTIES DEPENDS golden_fig06_scaledlevspacking)
endif()
if(TEST golden_fig10_lemoney AND TEST golden_fig09_matchincdensity)
  set_tests_properties(golden_fig10_lemoney PROPERTIES DEPENDS "golden_fig09_matchincdensity;golden_fig13_alphavspacking")
endif()
# Figure 14 reuses all of figure 10's points (both shear and incline sweeps).
if(TEST golden_fig14_money AND TEST golden_fig10_lemoney)
  set_tests_properties(golden_fig14_money PROPERTIES DEPENDS golden_fig10_lemoney)
endif()
# Each computes several incline runs (about 2 min on two idle cores): room for a loaded machine.
foreach(name fig09_matchincdensity fig10_lemoney fig14_money)
  if(TEST golden_${name})
    set_tests_properties(golden_${name} PROPERTIES TIMEOUT 1500)
  endif()
endforeach()

# ---- Command-line tests (label cli) -----------------------------------------
# cli_bad_input runs every case of tests/cli/bad_input.table (command line ->
# expected exit code and message) through tests/cli/run_bad_input.sh;
# cli_harness_selftest runs the same harness on harness_selftest.table, whose
# wrong_* cases have wrong expectations, and passes only if the harness
# reports exactly those, so cli_bad_input cannot pass vacuously.
find_program(CDRHEO_BASH bash)
set(CDRHEO_CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli)
if(CDRHEO_BASH AND TARGET fig05_soverpandeoversqrtTvsshear AND TARGET shear_bench)
  add_test(NAME cli_bad_input
           COMMAND ${CDRHEO_BASH} ${CDRHEO_CLI_DIR}/run_bad_input.sh
                   --table ${CDRHEO_CLI_DIR}/bad_input.table --timeout 60
                   --bin $<TARGET_FILE_DIR:fig05_soverpandeoversqrtTvsshear>
                   --bin $<TARGET_FILE_DIR:shear_bench>)
  set_tests_properties(cli_bad_input PROPERTIES LABELS cli TIMEOUT 900)
endif()
if(CDRHEO_BASH AND TARGET fig05_soverpandeoversqrtTvsshear)
  add_test(NAME cli_harness_selftest
           COMMAND ${CDRHEO_BASH} ${CDRHEO_CLI_DIR}/run_bad_input.sh
                   --table ${CDRHEO_CLI_DIR}/harness_selftest.table --timeout 60
                   --bin $<TARGET_FILE_DIR:fig05_soverpandeoversqrtTvsshear>
                   --expect-failures wrong_)
  set_tests_properties(cli_harness_selftest PROPERTIES LABELS cli TIMEOUT 300)
endif()
# ---- end of command-line tests -----------------------------------------------

# Fast subset of the stability stress table (`make stress` runs the full one).
if(TARGET shear_bench)
  add_test(NAME stress_fast COMMAND bash ${CMAKE_SOURCE_DIR}/bench/stress.sh ${CMAKE_BINARY_DIR} --fast)
  set_tests_properties(stress_fast PROPERTIES LABELS stress TIMEOUT 600)
endif()
