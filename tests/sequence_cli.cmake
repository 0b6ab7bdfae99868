# CTest driver for sequence renders from the command line (docs/cli.md "Sequences"): frame
# placeholders, --skip-existing, per-frame scene files, errors naming the frame, and the
# Blender Vector recipe. Each CASE runs in its own folder.
# cmake -DPASSFORGE=<bin> -DSOURCE=<repo> -DWORK=<dir> -DCASE=<name> -P sequence_cli.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(SHOT "${SOURCE}/examples/turntable.json")
set(SMALL --resolution 16x16 --samples 1 --set options.final_gather.enabled=false)

include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)

function(expect_exists)
  foreach(path ${ARGN})
    if(NOT EXISTS "${path}")
      message(FATAL_ERROR "'${path}' was not written")
    endif()
  endforeach()
endfunction()

function(expect_absent)
  foreach(path ${ARGN})
    if(EXISTS "${path}")
      message(FATAL_ERROR "'${path}' was written")
    endif()
  endforeach()
endfunction()

if(CASE STREQUAL "frames_and_patterns")
  # #### pads to 4, %04d and $F4 the same; previews follow the EXR name; metadata per frame.
  pf_run(0 "frame 1003" render "${SHOT}" ${SMALL} --frames 1001-1005x2 -o "${WORK}/a.####.exr")
  expect_exists("${WORK}/a.1001.exr" "${WORK}/a.1003.exr" "${WORK}/a.1005.exr"
                "${WORK}/a.1001.png" "${WORK}/a.1005.png")
  expect_absent("${WORK}/a.1002.exr")
  pf_run(0 "" render "${SHOT}" ${SMALL} --quiet --frame 7 -o "${WORK}/b.%04d.exr")
  expect_exists("${WORK}/b.0007.exr")
  pf_run(0 "" render "${SHOT}" ${SMALL} --quiet --frames 1-2 -o "${WORK}/c.$F4.exr"
      --preview none)
  expect_exists("${WORK}/c.0001.exr" "${WORK}/c.0002.exr")
  expect_absent("${WORK}/c.0001.png")
  pf_run(0 "passforge/frame +int +1003.*framesPerSecond +rational +24/1|framesPerSecond +rational +24/1.*passforge/frame +int +1003"
      info "${WORK}/a.1003.exr")
  pf_run(0 "passforge/sceneHash +string +[0-9a-f]+" info "${WORK}/a.1003.exr")
elseif(CASE STREQUAL "several_frames_need_a_placeholder")
  pf_run(2 "put the frame in the name, e.g. -o shot.####.exr" render "${SHOT}" ${SMALL}
      --frames 1001-1002 -o "${WORK}/one.exr")
  expect_absent("${WORK}/one.exr")
  pf_run(2 "put the frame in the name, e.g. --preview shot.####.png" render "${SHOT}" ${SMALL}
      --frames 1001-1002 -o "${WORK}/s.####.exr" --preview "${WORK}/p.png")
  expect_absent("${WORK}/s.1001.exr")
  pf_run(2 "--frames '1001-99' .*ends before it starts" render "${SHOT}" ${SMALL} --frames 1001-99
      -o "${WORK}/s.####.exr")
  pf_run(2 "give --frame or --frames, not both" render "${SHOT}" ${SMALL} --frames 1-2 --frame 3
      -o "${WORK}/s.####.exr")
elseif(CASE STREQUAL "skip_existing")
  pf_run(0 "" render "${SHOT}" ${SMALL} --quiet --frames 1001-1003 -o "${WORK}/s.####.exr")
  file(TIMESTAMP "${WORK}/s.1001.exr" before "%s")
  # A damaged frame is rendered again; complete ones are left alone.
  file(READ "${WORK}/s.1002.exr" head LIMIT 300 HEX)
  file(WRITE "${WORK}/s.1002.exr" "truncated")
  pf_run(0 "frame 1001: .*s.1001.exr is complete, skipped.*frame 1002.*wrote .*s.1002.exr.*frame 1003: .*skipped"
      render "${SHOT}" ${SMALL} --frames 1001-1003 -o "${WORK}/s.####.exr" --skip-existing)
  file(SIZE "${WORK}/s.1002.exr" size)
  if(size LESS 1000)
    message(FATAL_ERROR "the damaged frame was not rendered again (${size} bytes)")
  endif()
elseif(CASE STREQUAL "scene_per_frame")
  # One exported scene per frame; a missing one stops the sequence, naming its frame, before
  # any frame is rendered.
  file(READ "${SOURCE}/examples/cornell.json" cornell)
  string(REPLACE "../../shared" "${SOURCE}/../shared" cornell "${cornell}")
  foreach(f 1 2)
    string(REPLACE "\"fov\": 38" "\"fov\": 3${f}" scene "${cornell}")
    file(WRITE "${WORK}/export.000${f}.json" "${scene}")
  endforeach()
  pf_run(2 "give --frames or --frame" render "${WORK}/export.####.json" ${SMALL}
      -o "${WORK}/r.####.exr")
  pf_run(0 "" render "${WORK}/export.####.json" ${SMALL} --quiet --frames 1-2 -o "${WORK}/r.####.exr")
  expect_exists("${WORK}/r.0001.exr" "${WORK}/r.0002.exr")
  pf_run(0 "passforge/camera/fov +float +32" info "${WORK}/r.0002.exr")
  # Every frame's file is checked before the first render: none is rendered (issue #31).
  pf_run(2 "frame 3: .*export.0003.json: cannot read the scene file" render
      "${WORK}/export.####.json" ${SMALL} --quiet --frames 1-3 -o "${WORK}/q.####.exr")
  expect_absent("${WORK}/q.0001.exr" "${WORK}/q.0002.exr" "${WORK}/q.0003.exr")
elseif(CASE STREQUAL "frame_error_names_the_frame")
  # A smooth curve within the limit at its keys overshoots it from frame 5 (180.0 there):
  # frames 3 and 4 are written, then the error names frame 5.
  file(WRITE "${WORK}/overshoot.json" [=[{
  "options": {"width": 8, "height": 8, "samples": 1},
  "camera": {"fov": {"keys": [[0, 170], [10, 179], [20, 100]], "interpolation": "smooth"}}
}]=])
  pf_run(2 "frame 5: .*overshoot.json:3:[0-9]+: at /camera/fov: fov must be between 0 and 180 degrees, got 180 \\(at frame 5\\)"
      render "${WORK}/overshoot.json" --quiet --frames 3-6 -o "${WORK}/o.####.exr")
  expect_exists("${WORK}/o.0003.exr" "${WORK}/o.0004.exr")
  expect_absent("${WORK}/o.0005.exr" "${WORK}/o.0006.exr")
elseif(CASE STREQUAL "blender_vector_recipe")
  pf_run(0 "" render "${SHOT}" ${SMALL} --quiet --frame 1010 -o "${WORK}/m.exr"
      --set "outputs.passes=[\"beauty\",\"lighting\",\"motion\",\"motion_back\"]")
  pf_run(0 "X,Y,Z,W|Vector" comp "${WORK}/m.exr" --recipe "${SOURCE}/examples/recipes/blender-vector.json"
      -o "${WORK}/vector.exr")
  pf_run(0 "Vector +data +0 +X Y Z W" info "${WORK}/vector.exr")
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
