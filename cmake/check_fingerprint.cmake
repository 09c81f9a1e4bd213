# ctest driver of the pinned determinism test: runs PROGRAM and compares the last line
# of its output with the value of KEY in GOLDEN (tests/golden/fingerprints.txt).
#   cmake -DPROGRAM=... -DGOLDEN=... -DKEY=result_fingerprint -P check_fingerprint.cmake
file(STRINGS "${GOLDEN}" golden_lines REGEX "^${KEY}: ")
list(LENGTH golden_lines n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "${GOLDEN}: expected one line '${KEY}: ...', found ${n}")
endif()
string(REGEX REPLACE "^${KEY}: " "" expected "${golden_lines}")
execute_process(COMMAND "${PROGRAM}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with ${rc}")
endif()
string(STRIP "${out}" out)
string(REGEX REPLACE ".*\n" "" last "${out}")
if(NOT last STREQUAL expected)
  message(FATAL_ERROR "${KEY}: got '${last}', the golden value in ${GOLDEN} is '${expected}'.\n"
                      "The optimiser's results changed bit for bit. If intended, update the golden value "
                      "in a commit of its own that says why.")
endif()
message(STATUS "${KEY}: ${last} (as pinned)")
