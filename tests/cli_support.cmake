# Helpers shared by the CTest CLI drivers (include() them; PASSFORGE is the binary).

# pf_run(CODE REGEX args...): passforge exits CODE and its stdout + stderr match REGEX
# (in PF_LAST_OUTPUT afterwards).
function(pf_run code regex)
  execute_process(COMMAND "${PASSFORGE}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_VARIABLE out TIMEOUT 120)
  if(NOT rc STREQUAL "${code}")
    message(FATAL_ERROR "expected exit ${code}, got ${rc}: passforge ${ARGN}\n${out}${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "output does not match '${regex}':\n${out}${err}")
  endif()
  set(PF_LAST_OUTPUT "${out}${err}" PARENT_SCOPE)
endfunction()

# pf_run_tool(command args...): any program, which must exit 0.
function(pf_run_tool)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(PF_LAST_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

# pf_frame_args(SCENE OUT): `--frame START` for a shot (options.frames with a start), so a
# shot renders one frame where a still would; empty for a still.
function(pf_frame_args scene out)
  file(READ "${scene}" text)
  set(args)
  if(text MATCHES "\"frames\": *{\"start\": *([0-9]+)")
    set(args --frame ${CMAKE_MATCH_1})
  endif()
  set(${out} ${args} PARENT_SCOPE)
endfunction()
