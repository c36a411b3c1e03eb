# The gen-path subcommand end to end: exit codes, one-line errors, files written.
vfc_cli_test(arguments
             COMMAND ${CMAKE_COMMAND} -DVFCVIEW=$<TARGET_FILE:vfcview> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/work
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_path_cli.cmake)
