# Black passes (docs/passes.md): a still leaves out the lighting passes it was asked for
# only through a group and that are 0 everywhere; a named pass and every pass of a shot
# are written. cmake -DPASSFORGE=<bin> -DSOURCE=<repo> -DWORK=<dir> -P black_passes_cli.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_support.cmake)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(CORNELL "${SOURCE}/examples/cornell.json")
set(SMALL --resolution 16x12 --samples 1 --preview none)

# layers_of(EXR OUT): the layer names `info --json` lists.
function(layers_of exr out)
  pf_run(0 "" info --json "${exr}")
  string(REGEX MATCHALL "\"name\": \"[a-z_A-Z]+\"" names "${PF_LAST_OUTPUT}")
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

# The Cornell box has no ambient, specular, glossy or background light.
pf_run(0 "left out black passes \\(nothing reached them; name one in outputs.passes to keep it\\): ambient, specular, glossy_reflection, glossy_refraction, background"
       render "${CORNELL}" ${SMALL} -o "${WORK}/still.exr")
layers_of("${WORK}/still.exr" still)
foreach(gone ambient specular glossy_reflection glossy_refraction background)
  if(still MATCHES "\"${gone}\"")
    message(FATAL_ERROR "black pass '${gone}' was written: ${still}")
  endif()
endforeach()
foreach(kept beauty diffuse indirect emission depth instance_id)
  if(NOT still MATCHES "\"${kept}\"")
    message(FATAL_ERROR "pass '${kept}' is missing: ${still}")
  endif()
endforeach()
# Beauty still sums exactly, and the recipe in the file names only what was written.
pf_run(0 "recombination \\(new\\): beauty - sum of 3 lighting passes: max 0"
       diff "${WORK}/still.exr" "${WORK}/still.exr" --verbose)
pf_run(0 "" comp "${WORK}/still.exr" -o "${WORK}/comp.exr" -q)
# (exit 3: the comp holds beauty alone, a layout difference; beauty itself is identical)
pf_run(3 "PASS beauty +beauty +identical" diff "${WORK}/still.exr" "${WORK}/comp.exr" --verbose)

# A pass named on its own is kept, black or not.
pf_run(0 "left out black passes .*: specular, glossy_reflection"
       render "${CORNELL}" ${SMALL} --set "outputs.passes=[\"beauty\",\"lighting\",\"ambient\"]"
       -o "${WORK}/named.exr")
layers_of("${WORK}/named.exr" named)
if(NOT named MATCHES "\"ambient\"" OR named MATCHES "\"specular\"")
  message(FATAL_ERROR "expected ambient (named) and no specular: ${named}")
endif()

# A sequence keeps one layout on every frame.
pf_run(0 "" render "${CORNELL}" ${SMALL} --frames 1-2 -o "${WORK}/seq.####.exr")
if(PF_LAST_OUTPUT MATCHES "left out")
  message(FATAL_ERROR "a sequence left passes out:\n${PF_LAST_OUTPUT}")
endif()
layers_of("${WORK}/seq.0002.exr" sequence)
foreach(kept ambient specular glossy_reflection glossy_refraction background)
  if(NOT sequence MATCHES "\"${kept}\"")
    message(FATAL_ERROR "a sequence frame lacks '${kept}': ${sequence}")
  endif()
endforeach()

# Tiles keep them and name the candidates; merge leaves out what is black over the frame,
# so the merged file equals the whole render.
pf_run(0 "" render "${CORNELL}" ${SMALL} --tile 0/2 -o "${WORK}/t0.exr")
pf_run(0 "" render "${CORNELL}" ${SMALL} --tile 1/2 -o "${WORK}/t1.exr")
pf_run(0 "passforge/dropIfBlack" info "${WORK}/t0.exr")
layers_of("${WORK}/t0.exr" tile)
if(NOT tile MATCHES "\"ambient\"")
  message(FATAL_ERROR "a tile left out a pass: ${tile}")
endif()
pf_run(0 "" merge "${WORK}/t0.exr" "${WORK}/t1.exr" -o "${WORK}/merged.exr")
pf_run(0 "result: pass" diff "${WORK}/still.exr" "${WORK}/merged.exr")
