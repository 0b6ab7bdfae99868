# CTest driver: an example rendered whole, then as TILES bands (render --tile I/N) merged
# with passforge merge: every channel of every part bit-identical (idiff -a, no tolerance)
# and the metadata equal but for the timestamp and render time (docs/farm.md).
# cmake -DPASSFORGE=<bin> -DSCENE=<json> -DTILES=<n> -DWORK=<dir> -P merge_identity.cmake
find_program(IDIFF idiff REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)

pf_frame_args("${SCENE}" one_frame)  # a shot renders its first frame
set(SMALL --resolution 48x36 --samples 2 --preview none --quiet ${one_frame})

pf_run_tool("${PASSFORGE}" render "${SCENE}" ${SMALL} -o "${WORK}/full.exr")
math(EXPR last "${TILES} - 1")
set(tiles)
foreach(i RANGE ${last})
  pf_run_tool("${PASSFORGE}" render "${SCENE}" ${SMALL} --tile ${i}/${TILES} -o "${WORK}/tile${i}.exr")
  list(APPEND tiles "${WORK}/tile${i}.exr")
endforeach()
pf_run_tool("${PASSFORGE}" merge ${tiles} -o "${WORK}/merged.exr" --quiet)
pf_run_tool("${IDIFF}" -a -q -fail 0 -warn 0 "${WORK}/full.exr" "${WORK}/merged.exr")

function(metadata path out)
  pf_run_tool("${PASSFORGE}" info "${path}")
  string(REGEX REPLACE "^[^\n]*\n" "" text "${PF_LAST_OUTPUT}")  # the file name line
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
