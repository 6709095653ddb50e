# The bad-input corpus: every NAME.expect here is one way a case file or a command line can be
# wrong (the case is NAME.toml unless the entry says otherwise). Each is run through
# `nappe run` and `nappe check` (or the subcommands its `commands:` line names) by
# run_bad_input.cmake, which asserts exit code 2 and one clear `nappe: error:` line.
file(GLOB _nbi_entries CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.expect)
foreach(_nbi_entry ${_nbi_entries})
  get_filename_component(_nbi_name ${_nbi_entry} NAME_WE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_nbi_entry})
  file(READ ${_nbi_entry} _nbi_spec)
  set(_nbi_commands run check)
  if(_nbi_spec MATCHES "(^|\n)commands:[ ]*([^\n]*)")
    separate_arguments(_nbi_commands UNIX_COMMAND "${CMAKE_MATCH_2}")
  endif()
  foreach(_nbi_cmd ${_nbi_commands})
    set(_nbi_test bad_input.${_nbi_name}.${_nbi_cmd})
    add_test(NAME ${_nbi_test}
             COMMAND ${CMAKE_COMMAND} -DNAPPE=$<TARGET_FILE:nappe> -DENTRY=${_nbi_entry} -DSUBCOMMAND=${_nbi_cmd}
                     -DSCRATCH=${CMAKE_BINARY_DIR}/runs-ctest/bad_input/${_nbi_name}
                     -P ${CMAKE_CURRENT_LIST_DIR}/run_bad_input.cmake)
    set_tests_properties(${_nbi_test} PROPERTIES LABELS "fast;reliability;bad_input" TIMEOUT 90)
  endforeach()
endforeach()
