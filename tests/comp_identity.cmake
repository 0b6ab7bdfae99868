# CTest driver: render one example scene small, then check that `passforge comp` with the
# file's own recipe rebuilds beauty (R,G,B,A) exactly, that a one-stop gain on diffuse adds
# exactly one more diffuse, and that `passforge sheet` works on it.
# cmake -DPASSFORGE=<bin> -DSCENE=<json> -DWORK=<dir> -P comp_identity.cmake
find_program(OIIOTOOL oiiotool REQUIRED)
find_program(IDIFF idiff REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)
pf_frame_args("${SCENE}" one_frame)  # a shot renders its first frame
pf_run_tool("${PASSFORGE}" render "${SCENE}" -o "${WORK}/render.exr" --preview none
    --resolution 96x72 --samples 2 --quiet ${one_frame})
pf_run_tool("${PASSFORGE}" comp "${WORK}/render.exr" -o "${WORK}/comp.exr" --quiet)
pf_run_tool("${OIIOTOOL}" "${WORK}/render.exr" --ch R,G,B,A -o "${WORK}/beauty.exr")
# Float passes: the recipe sums in the renderer's order, so the result is exact.
pf_run_tool("${IDIFF}" -q -fail 0 -warn 0 "${WORK}/comp.exr" "${WORK}/beauty.exr")

pf_run_tool("${PASSFORGE}" comp "${WORK}/render.exr" -o "${WORK}/gain.exr" --gain diffuse=1 --quiet)
pf_run_tool("${OIIOTOOL}" "${WORK}/render.exr" --ch R,G,B,A
    "${WORK}/render.exr" --ch R=diffuse.R,G=diffuse.G,B=diffuse.B,A=0 --add
    -o "${WORK}/expected_gain.exr")
pf_run_tool("${IDIFF}" -q -fail 1e-5 -warn 1e-5 "${WORK}/gain.exr" "${WORK}/expected_gain.exr")

pf_run_tool("${PASSFORGE}" sheet "${WORK}/render.exr" -o "${WORK}/sheet.png" --quiet)
if(NOT EXISTS "${WORK}/sheet.png")
  message(FATAL_ERROR "no sheet written")
endif()
file(REMOVE_RECURSE "${WORK}")
