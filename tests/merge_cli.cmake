# CTest driver: passforge merge refuses tiles that do not make one frame, with exit 2 and a
# message naming the file and its rows, and writes nothing.
# cmake -DPASSFORGE=<bin> -DSOURCE=<repo> -DWORK=<dir> -DCASE=<name> -P merge_cli.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(SCENE "${SOURCE}/examples/cornell.json")
set(SMALL --resolution 16x12 --samples 1 --quiet --preview none)

include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)

foreach(i 0 1 2)
  pf_run(0 "" render "${SCENE}" ${SMALL} --tile ${i}/3 -o "${WORK}/t${i}.exr")
endforeach()
set(OUT "${WORK}/frame.exr")

if(CASE STREQUAL "missing_tile")
  pf_run(2 "the tiles do not cover the frame: rows 4-7 are missing \\(tile 1 of 3\\)"
      merge "${WORK}/t0.exr" "${WORK}/t2.exr" -o "${OUT}")
elseif(CASE STREQUAL "overlapping_tile")
  pf_run(2 "t1.exr \\(rows 4-7, columns 0-15\\) overlaps .*t1.exr"
      merge "${WORK}/t0.exr" "${WORK}/t1.exr" "${WORK}/t1.exr" "${WORK}/t2.exr" -o "${OUT}")
elseif(CASE STREQUAL "foreign_tile")
  pf_run(0 "" render "${SCENE}" --resolution 16x12 --samples 2 --quiet --preview none --tile 1/3
      -o "${WORK}/other.exr")
  pf_run(2 "other.exr \\(rows 4-7, columns 0-15\\) is not a tile of the same render as .*t0.exr: its scene \\(passforge/sceneHash\\)"
      merge "${WORK}/t0.exr" "${WORK}/other.exr" "${WORK}/t2.exr" -o "${OUT}")
elseif(CASE STREQUAL "not_a_tile")
  pf_run(0 "" render "${SCENE}" ${SMALL} -o "${WORK}/whole.exr")
  pf_run(2 "whole.exr: not a passforge tile" merge "${WORK}/whole.exr" -o "${OUT}")
elseif(CASE STREQUAL "output_is_a_tile")
  pf_run(2 "is one of the tiles" merge "${WORK}/t0.exr" "${WORK}/t1.exr" "${WORK}/t2.exr"
      -o "${WORK}/t2.exr")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "${OUT} was written")
endif()
