# Runs `vfcview gen-path` with good and bad arguments and checks exit codes, the one-line error
# and that a failed run leaves no output file. Invoked by ctest: cmake -DVFCVIEW=... -DOUT=... -P
set(bad_cases
    "bogus;-o;${OUT}/bad.csv"
    "general;--frames;1;-o;${OUT}/bad.csv"
    "general;--frames;ten;-o;${OUT}/bad.csv"
    "general;--seed;-1;-o;${OUT}/bad.csv"
    "general;--bounds;0,0,0,1,1;-o;${OUT}/bad.csv"
    "general;--bounds;0,0,0,1,1,1"
    "general;--bounds;0,0,0,1,1,1;-o;${OUT}/no/such/folder/bad.csv"
    "general;--bounds;0,0,0,1,1,1;--fly;-o;${OUT}/bad.csv")
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
foreach(args IN LISTS bad_cases)
    execute_process(COMMAND ${VFCVIEW} gen-path ${args} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
    string(STRIP "${err}" err)
    string(FIND "${err}" "\n" newline)
    if(NOT rc EQUAL 2 OR NOT newline EQUAL -1 OR NOT err MATCHES "^vfcview gen-path: ")
        message(FATAL_ERROR "gen-path ${args}: expected exit 2 and one line, got ${rc}: ${err}")
    endif()
endforeach()
if(EXISTS "${OUT}/bad.csv")
    message(FATAL_ERROR "a failed gen-path left ${OUT}/bad.csv behind")
endif()
foreach(kind general random rotation translation)
    execute_process(COMMAND ${VFCVIEW} gen-path ${kind} --bounds -10,0,-5,30,4,5 --frames 90 --seed 4
                            -o "${OUT}/${kind}.csv" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "gen-path ${kind}: exit ${rc}: ${err}")
    endif()
    file(STRINGS "${OUT}/${kind}.csv" lines)
    list(LENGTH lines count)
    list(GET lines 0 header)
    if(NOT count EQUAL 91 OR NOT header STREQUAL "t,px,py,pz,qx,qy,qz,qw")
        message(FATAL_ERROR "gen-path ${kind}: ${count} lines, header '${header}'")
    endif()
endforeach()
