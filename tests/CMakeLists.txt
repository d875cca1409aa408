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
