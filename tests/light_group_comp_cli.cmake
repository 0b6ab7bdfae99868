# Light-group regrading in comp (docs/compositing.md): --gain GROUP=... on the file's own
# recipe is bit-exact at gain 1, and the documented remix recipe, at stops 0, rebuilds beauty
# to float rounding (the rim group included).
# cmake -DPASSFORGE=<bin> -DSOURCE=<repo> -DWORK=<dir> -P light_group_comp_cli.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(IN "${WORK}/gallery.exr")
pf_run(0 "" render "${SOURCE}/examples/shader-gallery.json" --resolution 64x48 --samples 2
       --preview none -q --set "outputs.passes=[\"beauty\",\"lighting\",\"light_groups\"]" -o "${IN}")
pf_run(0 "" comp "${IN}" -q -o "${WORK}/rebuilt.exr")

# Gain 1 on every group: the file's own recipe, bit for bit.
pf_run(0 "" comp "${IN}" --gain key=0 --gain fill=1,1,1 --gain diffuse_rim=0 -q -o "${WORK}/same.exr")
pf_run(0 "PASS beauty +beauty +identical" diff "${WORK}/rebuilt.exr" "${WORK}/same.exr" --verbose)
# A real regrade changes the picture.
pf_run(0 "" comp "${IN}" --gain key=1,0.9,0.8 -q -o "${WORK}/warm.exr")
pf_run(2 "FAIL beauty" diff "${WORK}/rebuilt.exr" "${WORK}/warm.exr")
# A group no pass has is refused, naming what the recipe reads.
pf_run(2 "--gain sun=1: the recipe reads no layer named \"sun\", and no layer it reads has a light group of that name"
       comp "${IN}" --gain sun=1 -o "${WORK}/x.exr")

# The documented remix (every group listed) at stops 0 and gain 1: beauty to float rounding.
file(WRITE "${WORK}/remix.json" [=[
{"operations": [
  {"op": "remix", "out": "diffuse",
   "terms": [{"in": "diffuse_key", "stops": 0},
             {"in": "diffuse_fill", "gain": [1.0, 1.0, 1.0]},
             "diffuse_rim"]},
  {"op": "plus", "inputs": ["ambient", "diffuse", "specular", "background"], "out": "rgb"},
  {"op": "copy_alpha", "in": "rgb", "out": "comp"}]}
]=])
pf_run(0 "" comp "${IN}" --recipe "${WORK}/remix.json" -q -o "${WORK}/remix.exr")
file(WRITE "${WORK}/tight.json" [=[
{"classes": {"beauty": {"fail": 1e-5, "failRelative": 1e-5, "failPercent": 0, "warn": 1e-5, "warnRelative": 1e-5, "warnPercent": 0}}}
]=])
pf_run(0 "PASS beauty" diff "${WORK}/rebuilt.exr" "${WORK}/remix.exr" --config "${WORK}/tight.json")
