# CTest driver: render one example scene small, then check that `passforge comp` with the
# file's own recipe rebuilds beauty (R,G,B,A) exactly, that a one-stop gain on diffuse adds
# exactly one more diffuse, and that `passforge sheet` works on it.
# cmake -DPASSFORGE=<bin> -DSCENE=<json> -DWORK=<dir> -P comp_identity.cmake
find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IDIFF idiff REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

# A shot (options.frames with an end) renders its first frame here.
file(READ "${SCENE}" scene_text)
set(one_frame)
if(scene_text MATCHES "\"frames\": *{\"start\": *([0-9]+)")
  set(one_frame --frame ${CMAKE_MATCH_1})
endif()
run("${PASSFORGE}" render "${SCENE}" -o "${WORK}/render.exr" --preview none
    --resolution 96x72 --samples 2 --quiet ${one_frame})
run("${PASSFORGE}" comp "${WORK}/render.exr" -o "${WORK}/comp.exr" --quiet)
run("${OIIOTOOL}" "${WORK}/render.exr" --ch R,G,B,A -o "${WORK}/beauty.exr")
# Float passes: the recipe sums in the renderer's order, so the result is exact.
run("${IDIFF}" -q -fail 0 -warn 0 "${WORK}/comp.exr" "${WORK}/beauty.exr")

run("${PASSFORGE}" comp "${WORK}/render.exr" -o "${WORK}/gain.exr" --gain diffuse=1 --quiet)
run("${OIIOTOOL}" "${WORK}/render.exr" --ch R,G,B,A
    "${WORK}/render.exr" --ch R=diffuse.R,G=diffuse.G,B=diffuse.B,A=0 --add
    -o "${WORK}/expected_gain.exr")
run("${IDIFF}" -q -fail 1e-5 -warn 1e-5 "${WORK}/gain.exr" "${WORK}/expected_gain.exr")

run("${PASSFORGE}" sheet "${WORK}/render.exr" -o "${WORK}/sheet.png" --quiet)
if(NOT EXISTS "${WORK}/sheet.png")
  message(FATAL_ERROR "no sheet written")
endif()
file(REMOVE_RECURSE "${WORK}")
