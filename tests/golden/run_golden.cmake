# Runs one golden case (cmake -P): the figure driver on the golden study
# (tests/golden/study.toml), then golden_compare of its candidate against the
# reviewed reference.
#   cmake -DDRIVER=<figure exe> -DOUTDIR=<dir> -DREFERENCE=<file.golden>
#         -DCOMPARE=<golden_compare exe> -DSTUDY=<study.toml> -P run_golden.cmake
foreach(var DRIVER OUTDIR REFERENCE COMPARE STUDY)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_golden.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT EXISTS "${REFERENCE}")
  message(FATAL_ERROR "run_golden.cmake: reference ${REFERENCE} does not exist (run `make golden` to create it, then review it)")
endif()

# A fresh directory, so a stale candidate from an earlier run can never pass.
file(REMOVE_RECURSE "${OUTDIR}")
file(MAKE_DIRECTORY "${OUTDIR}")

execute_process(COMMAND "${DRIVER}" --study "${STUDY}" --out "${OUTDIR}" --no-plot --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${DRIVER} failed (exit ${rc}):\n${out}")
endif()

set(candidate "${OUTDIR}/golden_candidate.golden")
if(NOT EXISTS "${candidate}")
  message(FATAL_ERROR "${DRIVER} wrote no ${candidate}")
endif()

execute_process(COMMAND "${COMPARE}" "${REFERENCE}" "${candidate}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden comparison failed (exit ${rc}):\n${out}")
endif()
message(STATUS "${out}")
