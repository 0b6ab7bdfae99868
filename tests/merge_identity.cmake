# CTest driver: an example rendered whole, then as TILES bands (render --tile I/N) merged
# with passforge merge: every channel of every part bit-identical (idiff -a, no tolerance)
# and the metadata equal but for the timestamp and render time (docs/farm.md).
# cmake -DPASSFORGE=<bin> -DSCENE=<json> -DTILES=<n> -DWORK=<dir> -P merge_identity.cmake
find_program(IDIFF idiff REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# A shot renders its first frame.
file(READ "${SCENE}" scene_text)
set(one_frame)
if(scene_text MATCHES "\"frames\": *{\"start\": *([0-9]+)")
  set(one_frame --frame ${CMAKE_MATCH_1})
endif()
set(SMALL --resolution 48x36 --samples 2 --preview none --quiet ${one_frame})

run("${PASSFORGE}" render "${SCENE}" ${SMALL} -o "${WORK}/full.exr")
math(EXPR last "${TILES} - 1")
set(tiles)
foreach(i RANGE ${last})
  run("${PASSFORGE}" render "${SCENE}" ${SMALL} --tile ${i}/${TILES} -o "${WORK}/tile${i}.exr")
  list(APPEND tiles "${WORK}/tile${i}.exr")
endforeach()
run("${PASSFORGE}" merge ${tiles} -o "${WORK}/merged.exr" --quiet)
run("${IDIFF}" -a -q -fail 0 -warn 0 "${WORK}/full.exr" "${WORK}/merged.exr")

function(metadata path out)
  run("${PASSFORGE}" info "${path}")
  string(REGEX REPLACE "^[^\n]*\n" "" text "${last_output}")  # the file name line
  string(REGEX REPLACE "\n *(DateTime|passforge/renderSeconds) [^\n]*" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
metadata("${WORK}/full.exr" full)
metadata("${WORK}/merged.exr" merged)
if(NOT full STREQUAL merged)
  file(WRITE "${WORK}/full.txt" "${full}")
  file(WRITE "${WORK}/merged.txt" "${merged}")
  message(FATAL_ERROR "metadata differ: diff ${WORK}/full.txt ${WORK}/merged.txt")
endif()
