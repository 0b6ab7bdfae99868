# CTest driver for the hostile-input cases of the command line (docs/reliability.md): each
# CASE runs passforge once on a bad input or output and checks the exit code, the message,
# and that no file was written or the old one is byte-identical.
# cmake -DPASSFORGE=<bin> -DSOURCE=<repo> -DWORK=<dir> -DCASE=<name> -P hostile_cli.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(CORNELL "${SOURCE}/examples/cornell.json")
set(SMALL --resolution 16x12 --samples 1 --quiet)

# run(CODE REGEX args...): passforge exits CODE and its stderr matches REGEX.
function(run code regex)
  execute_process(COMMAND "${PASSFORGE}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_VARIABLE out TIMEOUT 60)
  if(NOT rc STREQUAL "${code}")
    message(FATAL_ERROR "expected exit ${code}, got ${rc}: passforge ${ARGN}\n${out}${err}")
  endif()
  if(NOT err MATCHES "${regex}")
    message(FATAL_ERROR "stderr does not match '${regex}':\n${err}")
  endif()
endfunction()

function(expect_absent path)
  if(EXISTS "${path}" OR IS_SYMLINK "${path}")
    message(FATAL_ERROR "'${path}' was written")
  endif()
endfunction()

function(expect_content path text)
  file(READ "${path}" content)
  if(NOT content STREQUAL "${text}")
    message(FATAL_ERROR "'${path}' changed: now '${content}'")
  endif()
endfunction()

function(expect_exr path)
  file(READ "${path}" magic LIMIT 4 HEX)
  if(NOT magic STREQUAL "762f3101")
    message(FATAL_ERROR "'${path}' is not an OpenEXR file (starts ${magic})")
  endif()
endfunction()

function(expect_no_temp_files)
  file(GLOB leftovers LIST_DIRECTORIES true "${WORK}/.*tmp-*")
  if(leftovers)
    message(FATAL_ERROR "temporary files left behind: ${leftovers}")
  endif()
endfunction()

function(write_nested path depth)  # `depth` [ then as many ]
  string(REPEAT "[" ${depth} open)
  string(REPEAT "]" ${depth} close)
  file(WRITE "${path}" "${open}${close}")
endfunction()

function(make_good_exr)
  execute_process(COMMAND "${PASSFORGE}" render "${CORNELL}" ${SMALL} --preview none
                  -o "${WORK}/good.exr" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the input render failed (${rc})")
  endif()
endfunction()

function(sh command)
  execute_process(COMMAND sh -c "${command}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "setup failed: ${command}")
  endif()
endfunction()

set(W "${WORK}")
set(NEST "nesting deeper than 256 levels of arrays and objects")
set(OUT "${W}/out.exr")

# --- Issue #31, round two: names, parsing, exit codes, friction --------------------------
# A small self-contained scene; @GROUP@ and @PASSES@ are filled in per case.
set(TINY_SCENE [=[{
  "options": {"width": 8, "height": 6, "samples": 1},
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 40},
  "lights": [{"name": "key", "type": "point", "position": [0, 5, 5]@GROUP@}],
  "objects": [{"name": "ball", "type": "sphere", "radius": 1}],
  "instances": [{"name": "b", "object": "ball"}],
  "outputs": {"exr": "out.exr", "passes": [@PASSES@]}
}
]=])
function(write_tiny_scene path group passes)
  string(REPLACE "@GROUP@" "${group}" text "${TINY_SCENE}")
  string(REPLACE "@PASSES@" "${passes}" text "${text}")
  file(WRITE "${path}" "${text}")
endfunction()


# --- JSON readers ----------------------------------------------------------------------
if(CASE STREQUAL "scene_nested_100000_deep")
  write_nested("${W}/deep.json" 100000)
  run(2 "deep.json:1:257: ${NEST}" render "${W}/deep.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "set_value_nested_60000_deep")
  string(REPEAT "[" 60000 open)
  run(2 "--set options.width=\\[+\\.\\.\\.: ${NEST} \\(the key's levels included\\)"
      render "${CORNELL}" ${SMALL} -o "${OUT}" --set "options.width=${open}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "recipe_nested_100000_deep")
  make_good_exr()
  write_nested("${W}/deep.json" 100000)
  run(2 "deep.json:1:257: invalid JSON: ${NEST}" comp "${W}/good.exr" --recipe "${W}/deep.json"
      -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "thresholds_nested_100000_deep")
  make_good_exr()
  write_nested("${W}/deep.json" 100000)
  run(5 "deep.json:1:257: invalid JSON: ${NEST}" diff "${W}/good.exr" "${W}/good.exr"
      --config "${W}/deep.json" --json "${W}/report.json")
  expect_absent("${W}/report.json")
elseif(CASE STREQUAL "recipe_number_overflow")
  make_good_exr()
  file(WRITE "${W}/r.json" "{\"operations\": [\n  {\"op\": \"gain\", \"in\": \"diffuse\", \"gain\": 1e999}]}")
  run(2 "r.json:2:43: at /operations/0/gain: invalid JSON: number 1e999 is out of range"
      comp "${W}/good.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "thresholds_number_overflow")
  make_good_exr()
  file(WRITE "${W}/t.json" "{\"classes\": {\"lighting\": {\"fail\": {\"maxAbs\": -1e999}}}}")
  run(5 "t.json:1:46: at /classes/lighting/fail/maxAbs: invalid JSON: number -1e999 is out of range"
      diff "${W}/good.exr" "${W}/good.exr" --config "${W}/t.json" --json "${W}/report.json")
  expect_absent("${W}/report.json")
elseif(CASE STREQUAL "recipe_dev_zero")
  make_good_exr()
  run(2 "/dev/zero: cannot read the recipe file: it is a character device, not a regular file"
      comp "${W}/good.exr" --recipe /dev/zero -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "recipe_fifo")
  make_good_exr()
  sh("mkfifo '${W}/fifo.json'")
  run(2 "fifo.json: cannot read the recipe file: it is a FIFO \\(named pipe\\)"
      comp "${W}/good.exr" --recipe "${W}/fifo.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "recipe_too_large")
  make_good_exr()
  sh("truncate -s 17M '${W}/big.json'")  # sparse: no disk used
  run(2 "big.json: cannot read the recipe file: it is 17825792 bytes, more than the 16 MiB limit"
      comp "${W}/good.exr" --recipe "${W}/big.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "thresholds_dev_zero")
  make_good_exr()
  run(5 "/dev/zero: cannot read the thresholds file: it is a character device"
      diff "${W}/good.exr" "${W}/good.exr" --config /dev/zero --json "${W}/report.json")
  expect_absent("${W}/report.json")
elseif(CASE STREQUAL "scene_dev_zero")
  run(2 "/dev/zero: cannot read the scene file: it is a character device" render /dev/zero
      -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "scene_fifo")
  sh("mkfifo '${W}/fifo.json'")
  run(2 "fifo.json: cannot read the scene file: it is a FIFO" render "${W}/fifo.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "scene_too_large")
  sh("truncate -s 257M '${W}/big.json'")
  run(2 "big.json: cannot read the scene file: it is 269484032 bytes, more than the 256 MiB limit"
      bake "${W}/big.json" --instance x -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "render_memory_estimate_refuses_at_once")
  # 16384x16384 needs ~37 GiB of film; under a 1 GB address-space limit the estimate made
  # before rendering refuses it at once (it used to allocate, climb, then bad_alloc).
  execute_process(COMMAND sh -c "ulimit -v 1000000 && exec \"$0\" render \"$1\" --resolution 16384x16384 --samples 1 --preview none -o \"$2\""
                          "${PASSFORGE}" "${CORNELL}" "${OUT}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "passforge: error: the render needs about [0-9.]+ GiB for its passes \\(16384x16384 pixels x [0-9]+ channels x 4 bytes\\), more than the [0-9.]+ GiB this process can get .*--limit render_memory=<GiB>")
    message(FATAL_ERROR "expected exit 2 and the estimate, got ${rc}:\n${err}")
  endif()
  if(out MATCHES "render +[0-9]")
    message(FATAL_ERROR "it rendered before refusing:\n${out}")
  endif()
  expect_absent("${OUT}")
  # A stated limit is named as such.
  run(2 "more than the render_memory limit of 0.01 GiB" render "${CORNELL}" --resolution 512x512
      --samples 1 --preview none --limit render_memory=0.01 -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "render_out_of_memory_exits_1")
  # Past the estimate (the limit raised over what there is), an allocation that fails still
  # ends in a message and exit 1, never a crash.
  execute_process(COMMAND sh -c "ulimit -v 1000000 && exec \"$0\" --limit render_memory=100 render \"$1\" --quiet --resolution 16384x16384 --samples 1 --preview none -o \"$2\""
                          "${PASSFORGE}" "${CORNELL}" "${OUT}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "passforge: error: out of memory while running 'render': an allocation failed")
    message(FATAL_ERROR "expected exit 1 and the out-of-memory message, got ${rc}:\n${err}")
  endif()
  expect_absent("${OUT}")

# --- outputs checked before rendering ----------------------------------------------------
elseif(CASE STREQUAL "render_preview_bmp_keeps_the_old_exr")
  file(WRITE "${OUT}" "old render")
  run(2 "x.bmp': unsupported display image extension '.bmp'" render "${CORNELL}" ${SMALL}
      -o "${OUT}" --preview "${W}/x.bmp")
  expect_content("${OUT}" "old render")
  expect_absent("${W}/x.bmp")
elseif(CASE STREQUAL "render_preview_without_beauty_keeps_the_old_files")
  file(WRITE "${OUT}" "old render")
  file(WRITE "${W}/out.png" "old preview")
  run(2 "the preview '[^']*out.png' shows the beauty pass, which outputs.passes does not write"
      render "${CORNELL}" ${SMALL} -o "${OUT}" --set "outputs.passes=[\"diffuse\",\"depth\"]")
  expect_content("${OUT}" "old render")
  expect_content("${W}/out.png" "old preview")
elseif(CASE STREQUAL "render_exr_named_png")
  run(2 "the EXR output \\(-o or outputs.exr\\) '[^']*beauty.png' must end in .exr"
      render "${CORNELL}" ${SMALL} -o "${W}/beauty.png")
  expect_absent("${W}/beauty.png")
elseif(CASE STREQUAL "render_output_fifo")
  sh("mkfifo '${OUT}'")
  run(2 "output '[^']*out.exr' is a FIFO \\(named pipe\\), not a regular file" render "${CORNELL}"
      ${SMALL} --preview none -o "${OUT}")
  if(IS_DIRECTORY "${OUT}" OR NOT EXISTS "${OUT}")
    message(FATAL_ERROR "the FIFO was replaced")
  endif()
  sh("test -p '${OUT}'")
elseif(CASE STREQUAL "render_output_directory")
  file(MAKE_DIRECTORY "${OUT}")
  run(2 "output '[^']*out.exr' is a directory" render "${CORNELL}" ${SMALL} --preview none
      -o "${OUT}")
  if(NOT IS_DIRECTORY "${OUT}")
    message(FATAL_ERROR "the directory was replaced")
  endif()
elseif(CASE STREQUAL "render_writes_through_a_symlink")
  file(MAKE_DIRECTORY "${W}/v")
  file(WRITE "${W}/v/001.exr" "old render")
  file(CREATE_LINK "v/001.exr" "${W}/latest.exr" SYMBOLIC)
  run(0 ".*" render "${CORNELL}" ${SMALL} --preview none -o "${W}/latest.exr")
  if(NOT IS_SYMLINK "${W}/latest.exr")
    message(FATAL_ERROR "the link was replaced by a file")
  endif()
  expect_exr("${W}/v/001.exr")
elseif(CASE STREQUAL "comp_output_is_the_input")
  make_good_exr()
  file(SHA256 "${W}/good.exr" before)
  run(2 "the output '[^']*good.exr' is the input '[^']*good.exr': comp would replace a file it reads \\(choose another -o, or give --force"
      comp "${W}/good.exr" -o "${W}/good.exr")
  file(SHA256 "${W}/good.exr" after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the input was replaced")
  endif()
  # Also through a link to it.
  file(CREATE_LINK "good.exr" "${W}/alias.exr" SYMBOLIC)
  run(2 "the output '[^']*alias.exr' is the input" comp "${W}/good.exr" -o "${W}/alias.exr")
elseif(CASE STREQUAL "comp_output_is_the_input_with_force")
  make_good_exr()
  file(SHA256 "${W}/good.exr" before)
  run(0 ".*" comp "${W}/good.exr" -o "${W}/good.exr" --force -q)
  file(SHA256 "${W}/good.exr" after)
  if(before STREQUAL after)
    message(FATAL_ERROR "--force did not replace the input")
  endif()
  expect_exr("${W}/good.exr")
elseif(CASE STREQUAL "comp_output_fifo")
  make_good_exr()
  sh("mkfifo '${W}/fifo.png'")
  run(2 "output '[^']*fifo.png' is a FIFO" comp "${W}/good.exr" -o "${W}/fifo.png")
  sh("test -p '${W}/fifo.png'")
elseif(CASE STREQUAL "diff_outputs_checked_before_comparing")
  make_good_exr()
  sh("mkfifo '${W}/report.json'")
  run(5 "output '[^']*report.json' is a FIFO" diff "${W}/good.exr" "${W}/good.exr"
      --json "${W}/report.json")
  run(5 "--diff-exr '[^']*difference.png' must end in .exr" diff "${W}/good.exr" "${W}/good.exr"
      --diff-exr "${W}/difference.png")
  expect_absent("${W}/difference.png")
elseif(CASE STREQUAL "diff_outputs_that_are_inputs")
  # --diff-exr REF.exr would have replaced the reference with the difference image.
  make_good_exr()
  file(COPY_FILE "${W}/good.exr" "${W}/ref.exr")
  file(SHA256 "${W}/ref.exr" before)
  run(5 "--diff-exr '[^']*ref.exr' is the reference '[^']*ref.exr': diff would replace a file it compares"
      diff "${W}/ref.exr" "${W}/good.exr" --diff-exr "${W}/ref.exr")
  run(5 "--json '[^']*good.exr' is the new render" diff "${W}/ref.exr" "${W}/good.exr"
      --json "${W}/good.exr")
  file(CREATE_LINK "ref.exr" "${W}/latest.exr" SYMBOLIC)
  run(5 "--diff-exr '[^']*latest.exr' is the reference" diff "${W}/ref.exr" "${W}/good.exr"
      --diff-exr "${W}/latest.exr")
  file(SHA256 "${W}/ref.exr" after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the reference was replaced")
  endif()
  expect_exr("${W}/good.exr")
  expect_no_temp_files()
elseif(CASE STREQUAL "bake_output_not_exr")
  run(2 "the bake output \\(-o\\) '[^']*floor.png' must end in .exr"
      bake "${SOURCE}/examples/bake-bent-normals.json" --instance floor --resolution 8
      -o "${W}/floor.png")
  expect_absent("${W}/floor.png")
# --- glTF (issue #31, round two): errors name the glTF value, in the user's file -------
elseif(CASE MATCHES "^gltf_")
  # One triangle, its buffer a data URI; each case sets values with string(JSON SET), which
  # writes the file indented, so line numbers mean something.
  set(GLTF [=[{"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36,
      "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"name": "tri", "mesh": 0}],
    "scenes": [{"nodes": [0]}], "scene": 0}]=])
  # gltf_refused(NAME REGEX [KEY... VALUE]): NAME.gltf, with KEY... set to the JSON VALUE, is
  # refused with exit 2, a message matching REGEX, and no output.
  function(gltf_refused name regex)
    set(doc "${GLTF}")
    if(ARGN)
      string(JSON doc SET "${GLTF}" ${ARGN})
    endif()
    file(WRITE "${W}/${name}.gltf" "${doc}")
    run(2 "${regex}" render "${W}/${name}.gltf" ${SMALL} -o "${OUT}")
    expect_absent("${OUT}")
  endfunction()
  set(AT "/[a-z0-9-]+\\.gltf:[0-9]+:[0-9]+: at")  # /file:line:column: at
  if(CASE STREQUAL "gltf_base_color_of_strings")
    string(JSON m SET "{}" pbrMetallicRoughness [=[{"baseColorFactor": ["a", null, {}, []]}]=])
    string(JSON GLTF SET "${GLTF}" materials "[${m}]")
    string(JSON GLTF SET "${GLTF}" meshes 0 primitives 0 material 0)
    gltf_refused(basecolor "${AT} /materials/0/pbrMetallicRoughness/baseColorFactor/0: invalid glTF: expected a number, got \"a\"\n")
  elseif(CASE STREQUAL "gltf_negative_byte_offsets")
    gltf_refused(view "${AT} /bufferViews/0/byteOffset: invalid glTF: -4 is negative"
                 bufferViews 0 byteOffset -4)
    gltf_refused(accessor "${AT} /accessors/0/byteOffset: invalid glTF: -4 is negative"
                 accessors 0 byteOffset -4)
  elseif(CASE STREQUAL "gltf_scene_index_out_of_range")
    gltf_refused(scene "${AT} /scene: invalid glTF: index 7 is not in `scenes`, which has 1 item"
                 scene 7)
  elseif(CASE STREQUAL "gltf_version_not_2")
    gltf_refused(v7 "${AT} /asset/version: invalid glTF: glTF version \"7.0\" is not 2.x"
                 asset version [=["7.0"]=])
    gltf_refused(min3 "${AT} /asset/minVersion: invalid glTF: minimum glTF version \"3.0\" is not 2.x"
                 asset minVersion [=["3.0"]=])
  elseif(CASE STREQUAL "gltf_absurd_aspect_ratio_renders_small_with_a_warning")
    # Was a 640 x 16384 frame (12 s, 1.6 GB); now 1 x 640 and a warning naming the value.
    string(JSON GLTF SET "${GLTF}" cameras
           [=[[{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1, "aspectRatio": 1e-9}}]]=])
    string(JSON GLTF SET "${GLTF}" nodes 1 [=[{"camera": 0, "translation": [0.3, 0.3, 3]}]=])
    string(JSON GLTF SET "${GLTF}" scenes 0 nodes 1 1)
    file(WRITE "${W}/aspect.gltf" "${GLTF}")
    run(0 "warning: [^ ]*${AT} /cameras/0/perspective/aspectRatio: the camera's aspect ratio 1e-09 is outside \\[1/64, 64\\]; the frame is 1 x 640 pixels"
        render "${W}/aspect.gltf" --samples 1 --quiet --preview none -o "${OUT}")
    expect_exr("${OUT}")
    execute_process(COMMAND "${PASSFORGE}" info "${OUT}" OUTPUT_VARIABLE info RESULT_VARIABLE rc)
    if(NOT info MATCHES "1 ?x ?640")
      message(FATAL_ERROR "the frame is not 1 x 640:\n${info}")
    endif()
  elseif(CASE STREQUAL "gltf_errors_point_into_the_gltf")
    # A one-line file: the camera node's zero scale, by its column (was `:4:3: at /camera/matrix`
    # of the generated scene).
    string(JSON GLTF SET "${GLTF}" cameras [=[[{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1}}]]=])
    string(JSON GLTF SET "${GLTF}" nodes 1 [=[{"camera": 0, "scale": [0, 1, 1]}]=])
    string(JSON GLTF SET "${GLTF}" scenes 0 nodes 1 1)
    string(REGEX REPLACE "[\n ]+" " " oneLine "${GLTF}")
    file(WRITE "${W}/cam-scale-zero.gltf" "${oneLine}")
    run(2 "cam-scale-zero.gltf:1:[0-9][0-9][0-9]+: at /nodes/1/scale/0: invalid glTF: the transform is singular"
        render "${W}/cam-scale-zero.gltf" ${SMALL} -o "${OUT}")
    expect_absent("${OUT}")
    # A mesh node's scale (was `/instances/0/transform/matrix/0`).
    gltf_refused(node-scale "${AT} /nodes/0/scale/1: invalid glTF: the transform is singular \\(a zero scale\\?\\), so the mesh of node 0 cannot be placed"
                 nodes 0 scale "[1, 0, 1]")
    # A value the scene parser refuses in the document made of the file: moved to the glTF
    # value it was made of (twice ymag, 6e38, is past float range).
    string(JSON GLTF SET "${GLTF}" nodes 1 [=[{"camera": 0}]=])
    gltf_refused(ortho "${AT} /cameras/0/orthographic/ymag: .*\\(the scene made of the file: /camera/ortho_height\\)"
                 cameras 0 [=[{"type": "orthographic",
                               "orthographic": {"xmag": 3e38, "ymag": 3e38, "znear": 0, "zfar": 10}}]=])
  elseif(CASE STREQUAL "gltf_data_uri_5mib_message_is_short")
    # byteLength disagrees with a 5 MiB data URI: the whole URI was printed (7 MB of stderr).
    string(REPEAT "AAAA" 1310720 payload)
    string(JSON GLTF SET "${GLTF}" buffers 0 uri "\"data:application/octet-stream;base64,${payload}\"")
    string(JSON GLTF SET "${GLTF}" buffers 0 byteLength 100)
    file(WRITE "${W}/uri.gltf" "${GLTF}")
    run(2 "${AT} /buffers/0/byteLength: invalid glTF: byteLength 100 differs from the 3932160 bytes of the buffer's data URI"
        render "${W}/uri.gltf" ${SMALL} -o "${OUT}")
    execute_process(COMMAND "${PASSFORGE}" render "${W}/uri.gltf" ${SMALL} -o "${OUT}"
                    ERROR_VARIABLE err OUTPUT_QUIET)
    string(LENGTH "${err}" bytes)
    if(bytes GREATER 1000)
      message(FATAL_ERROR "the message is ${bytes} bytes long")
    endif()
    expect_absent("${OUT}")
  else()
    message(FATAL_ERROR "unknown CASE '${CASE}'")
  endif()
# --- issue #31, round two: comp, many layers, foreign EXRs, text -------------------------
elseif(CASE STREQUAL "comp_recipe_operations_over_the_limit")
  # 100 001 operations (5.4 MB): refused where the first one over the limit is, before any
  # is parsed, naming the limit and how to raise it.
  make_good_exr()
  string(REPEAT "{\"op\": \"gain\", \"in\": \"diffuse\", \"gain\": 1},\n" 100000 ops)
  file(WRITE "${W}/r.json" "{\"operations\": [\n${ops}{\"op\": \"gain\", \"in\": \"diffuse\", \"gain\": 1}]}")
  run(2 "r.json:100002:1: at /operations/100000: the recipe has 100001 operations, more than the recipe_operations limit of 100000; raise it with --limit recipe_operations=<operations> \\(or PASSFORGE_LIMIT_RECIPE_OPERATIONS\\)"
      comp "${W}/good.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
  run(2 "r.json:4:1: at /operations/2: the recipe has 100001 operations, more than the recipe_operations limit of 2;"
      --limit recipe_operations=2 comp "${W}/good.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "comp_20000_operations_in_bounded_memory")
  # Every result used to keep its own strip buffer: 20 000 operations on 256x256 needed
  # ~3 GB. Dead results give their buffer away now: 1.5 GB of address space is plenty.
  execute_process(COMMAND "${PASSFORGE}" render "${CORNELL}" --resolution 256x256 --samples 1
                  --quiet --preview none -o "${W}/good.exr" RESULT_VARIABLE rc)
  string(REPEAT "{\"op\": \"gain\", \"in\": \"diffuse\", \"gain\": 1.0001},\n" 19999 ops)
  file(WRITE "${W}/r.json" "{\"operations\": [\n${ops}{\"op\": \"copy_alpha\", \"in\": \"diffuse\", \"out\": \"comp\"}]}")
  execute_process(COMMAND sh -c "ulimit -v 1500000 && exec \"$0\" comp \"$1\" --recipe \"$2\" -o \"$3\" -q"
                          "${PASSFORGE}" "${W}/good.exr" "${W}/r.json" "${OUT}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "20 000 operations under 1.5 GB of address space: exit ${rc}\n${err}")
  endif()
  expect_exr("${OUT}")
elseif(CASE STREQUAL "comp_long_attribute_names")
  # Blender's Cycles writes attributes such as cycles.ViewLayer.synchronization_time (37
  # bytes): legal since OpenEXR 2 with the long-names flag. comp used to do all the work
  # and then fail writing the header (exit 1); the names are carried through now.
  # No Exif:/oiio: attributes (oiiotool's own), which made comp write through OpenImageIO.
  sh("oiiotool --nosoftwareattrib --create 8x6 4 --chnames R,G,B,A --fill:color=0.5,0.25,0.125,1 0,0,8,6 --attrib cycles.ViewLayer.synchronization_time 00:00.01 --attrib:type=float cycles.ViewLayer.render_time_of_this_frame 1.5 -d half -o '${W}/blender.exr'")
  file(WRITE "${W}/blender.json" "{\"operations\": [{\"op\": \"plus\", \"inputs\": [\"beauty\"], \"out\": \"comp\"}]}")
  run(0 ".*" comp "${W}/blender.exr" --recipe "${W}/blender.json" -o "${OUT}" -q)
  expect_exr("${OUT}")
  file(READ "${OUT}" version OFFSET 4 LIMIT 4 HEX)
  if(NOT version STREQUAL "02040000")  # version 2, long-names flag (0x400)
    message(FATAL_ERROR "version field ${version}: the long-names flag is not set")
  endif()
  execute_process(COMMAND "${PASSFORGE}" info "${OUT}" OUTPUT_VARIABLE info RESULT_VARIABLE rc)
  if(NOT info MATCHES "cycles.ViewLayer.synchronization_time +string +00:00.01" OR
     NOT info MATCHES "cycles.ViewLayer.render_time_of_this_frame +float +1.5")
    message(FATAL_ERROR "the long attributes were not carried through:\n${info}")
  endif()
  # A header of short names keeps the plain version field (readers before 1.7 read it).
  sh("oiiotool --nosoftwareattrib --create 8x6 4 --chnames R,G,B,A -d half -o '${W}/short.exr'")
  run(0 ".*" comp "${W}/short.exr" --recipe "${W}/blender.json" -o "${W}/short-out.exr" -q)
  file(READ "${W}/short-out.exr" version OFFSET 4 LIMIT 4 HEX)
  if(NOT version STREQUAL "02000000")
    message(FATAL_ERROR "version field ${version} for short names")
  endif()
elseif(CASE STREQUAL "text_output_escapes_control_characters")
  # Layer names and header strings with ESC, BEL, CR and bytes that are not UTF-8 are shown
  # escaped by info, diff and comp's messages; they used to reach the terminal as they are.
  string(ASCII 27 esc)
  string(ASCII 7 bel)
  string(ASCII 13 cr)
  string(ASCII 233 latin1)  # é in Latin-1: not UTF-8
  set(title "${esc}]0;pwned${bel}")
  execute_process(COMMAND oiiotool --create 4x4 6
                  --chnames "R,G,B,x${esc}[2J.R,caf${latin1}.R,caf${latin1}.G"
                  --attrib comment "${title}line${cr}over" -d half -o "${W}/odd.exr"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "oiiotool could not write the test file")
  endif()
  foreach(command "info;${W}/odd.exr" "diff;${W}/odd.exr;${W}/odd.exr")
    execute_process(COMMAND "${PASSFORGE}" ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err TIMEOUT 60)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "passforge ${command}: exit ${rc}\n${out}${err}")
    endif()
    foreach(raw "${esc}" "${bel}" "${cr}" "${latin1}")
      string(FIND "${out}${err}" "${raw}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "passforge ${command} printed a raw control character or byte:\n${out}")
      endif()
    endforeach()
    if(NOT out MATCHES "x\\\\x1b\\[2J" OR NOT out MATCHES "caf\\\\xe9")
      message(FATAL_ERROR "passforge ${command}: the names are not shown escaped:\n${out}")
    endif()
  endforeach()
  execute_process(COMMAND "${PASSFORGE}" info "${W}/odd.exr" OUTPUT_VARIABLE out)
  if(NOT out MATCHES "\\\\x1b\\]0;pwned\\\\x07line\\\\x0dover")
    message(FATAL_ERROR "info: the comment is not shown escaped:\n${out}")
  endif()
  # An error message that lists the file's layers (comp, a layer the file lacks).
  file(WRITE "${W}/r.json" "{\"operations\": [{\"op\": \"plus\", \"inputs\": [\"nope\"], \"out\": \"x\"}]}")
  run(2 "no layer or result named \"nope\" in '[^']*odd.exr'; the file has: beauty \\(R,G,B\\), caf\\\\xe9 \\(R,G\\), x\\\\x1b\\[2J \\(R\\)"
      comp "${W}/odd.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "diff_layer_name_not_utf8")
  # diff of a file with itself whose layer name is Latin-1: compared (exit 0), the name
  # shown escaped (was: printed raw, and with --diff-exr exit 4 with nlohmann's
  # "[json.exception.type_error.316] ..." from the difference image's passes attribute).
  string(ASCII 233 latin1)
  execute_process(COMMAND oiiotool --create 4x4 6 --chnames "R,G,B,caf${latin1}.R,caf${latin1}.G,caf${latin1}.B"
                  -d half -o "${W}/latin1.exr" RESULT_VARIABLE rc)
  foreach(report "" "--json;${W}/report.json" "--html;${W}/html" "--diff-exr;${W}/difference.exr")
    execute_process(COMMAND "${PASSFORGE}" diff "${W}/latin1.exr" "${W}/latin1.exr" ${report}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "PASS caf\\\\xe9 " OR err MATCHES "json.exception")
      message(FATAL_ERROR "diff ${report}: exit ${rc}\n${out}${err}")
    endif()
  endforeach()
  file(READ "${W}/report.json" json)
  # JSON text is UTF-8: the invalid byte is written as U+FFFD, as `info --json` does.
  if(json MATCHES "json.exception" OR NOT json MATCHES "\"name\": \"caf[^\"]+\"")
    message(FATAL_ERROR "the JSON report does not name the layer:\n${json}")
  endif()
  expect_exr("${W}/difference.exr")
elseif(CASE STREQUAL "many_layers_sheet_diff_info")
  # Files of many 16x16 layers in one part (10 000 are 13 MB). sheet held the whole sheet as
  # floats (10 000 layers: 4.6 GB, 3 000: over 1 GB); diff --html listed the thumbnail folder
  # once per thumbnail (10 000 layers: 8 minutes); both, and info, searched channels by
  # name per channel. Each run must now end within the timeout, sheet under 1 GB.
  execute_process(COMMAND "${MANY_LAYERS}" "${W}/3000.exr" 3000 RESULT_VARIABLE rc1)
  execute_process(COMMAND "${MANY_LAYERS}" "${W}/10000.exr" 10000 RESULT_VARIABLE rc2)
  if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
    message(FATAL_ERROR "many_layers_exr failed (${rc1}, ${rc2})")
  endif()
  execute_process(COMMAND sh -c "ulimit -v 1000000 && exec \"$0\" sheet \"$1\" -o \"$2\" -q"
                          "${PASSFORGE}" "${W}/3000.exr" "${W}/sheet.png"
                  RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sheet of 3 000 layers under 1 GB of address space: exit ${rc}\n${err}")
  endif()
  file(READ "${W}/sheet.png" magic LIMIT 4 HEX)
  if(NOT magic STREQUAL "89504e47")
    message(FATAL_ERROR "the sheet is not a PNG")
  endif()
  run(0 ".*" diff "${W}/10000.exr" "${W}/10000.exr" --html "${W}/html" --json "${W}/report.json" -q)
  file(READ "${W}/report.json" json)
  if(NOT json MATCHES "\"layer09999\"")
    message(FATAL_ERROR "the diff report lacks the last layer")
  endif()
  execute_process(COMMAND "${PASSFORGE}" info "${W}/10000.exr" OUTPUT_VARIABLE info
                  RESULT_VARIABLE rc TIMEOUT 60)
  if(NOT rc EQUAL 0 OR NOT info MATCHES "layers: 10000")
    message(FATAL_ERROR "info: exit ${rc}")
  endif()
elseif(CASE STREQUAL "render_light_group_name_too_long")
  # Was: the whole frame rendered, then exit 1 "cannot add channel 'diffuse_aaa...'".
  string(REPEAT "a" 300 long)
  write_tiny_scene("${W}/lg.json" ", \"group\": \"${long}\"" "\"beauty\", \"light_groups\"")
  run(2 "lg.json:4:[0-9]+: at /lights/0/group: light 'key': the light group name is 300 bytes long; the channel names made of it take 11 more, and an EXR channel name is at most 255 bytes, so it may have at most 244"
      render "${W}/lg.json" -o "${OUT}" --quiet)
  expect_absent("${OUT}")
  expect_absent("${W}/out.png")
  string(REPEAT "a" 244 longest)  # the longest that fits renders
  write_tiny_scene("${W}/lg244.json" ", \"group\": \"${longest}\"" "\"beauty\", \"light_groups\"")
  run(0 ".*" render "${W}/lg244.json" -o "${OUT}" --preview none --quiet)
  expect_exr("${OUT}")
elseif(CASE STREQUAL "render_light_groups_pass_without_groups")
  # Was: "unknown pass 'light_groups' (valid: ..., light_groups, ...)".
  write_tiny_scene("${W}/ng.json" "" "\"beauty\", \"light_groups\"")
  run(2 "ng.json:7:[0-9]+: at /outputs/passes/1: the pass group \"light_groups\" is empty: the scene has no light groups"
      render "${W}/ng.json" -o "${OUT}" --quiet)
  expect_absent("${OUT}")
elseif(CASE STREQUAL "recipe_shuffle_channel_name_empty")
  # Was: exit 1 "Channel name must not be empty" from OpenEXR, after compositing.
  make_good_exr()
  file(WRITE "${W}/r.json" "{\"operations\": [\n  {\"op\": \"shuffle\", \"in\": \"beauty\", \"channels\": [\"R\"], \"names\": [\"\"], \"out\": \"x\"}]}\n")
  run(2 "r.json:2:[0-9]+: at /operations/0/names/0: the channel name is empty"
      comp "${W}/good.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
  string(REPEAT "n" 256 long)
  file(WRITE "${W}/r.json" "{\"operations\": [\n  {\"op\": \"shuffle\", \"in\": \"beauty\", \"channels\": [\"R\"], \"names\": [\"${long}\"], \"out\": \"x\"}]}\n")
  run(2 "r.json:2:[0-9]+: at /operations/0/names/0: the channel name is 256 bytes long; an EXR channel name is at most 255"
      comp "${W}/good.exr" --recipe "${W}/r.json" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "numeric_options_are_decimal_only")
  # CLI11 converts with strtoll's base 0: --frame 0x10 was frame 16, --threads 010 was 8.
  set(NOT_WHOLE "is not a whole number: expected decimal digits")
  run(2 "--frame: '0x10' ${NOT_WHOLE}" render "${CORNELL}" ${SMALL} --frame 0x10 -o "${OUT}")
  run(2 "--threads: '4x' ${NOT_WHOLE}" render "${CORNELL}" ${SMALL} --threads 4x -o "${OUT}")
  run(2 "--samples: '1e3' ${NOT_WHOLE}" render "${CORNELL}" --samples 1e3 -o "${OUT}")
  run(2 "--samples: '99999999999' is out of range" render "${CORNELL}" --samples 99999999999
      -o "${OUT}")
  run(2 "--region: '0x10' ${NOT_WHOLE}" render "${CORNELL}" ${SMALL} --region 0 0 0x10 8
      -o "${OUT}")
  run(2 "--frames '0x10-0x20' is not a frame range" render "${CORNELL}" ${SMALL}
      --frames 0x10-0x20 -o "${OUT}")
  run(2 "--resolution '0x10x8' is not WIDTHxHEIGHT" render "${CORNELL}" --resolution 0x10x8
      -o "${OUT}")
  run(2 "tile '0x1/2' is not I/N" render "${CORNELL}" ${SMALL} --tile 0x1/2 -o "${OUT}")
  expect_absent("${OUT}")
  run(0 ".*" render "${CORNELL}" ${SMALL} --preview none --frame 010 -o "${W}/f.####.exr")
  expect_exr("${W}/f.0010.exr")  # decimal ten, not octal 8
  run(2 "--resolution: '0x10' ${NOT_WHOLE}" bake "${SOURCE}/examples/bake-bent-normals.json"
      --instance floor --resolution 0x10 -o "${OUT}")
  expect_absent("${OUT}")
  make_good_exr()
  run(2 "--threads: '0x2' ${NOT_WHOLE}" comp "${W}/good.exr" --threads 0x2 -o "${W}/c.exr")
  # Every command's --threads has render's range, 0 to 1024 (comp and sheet took any number).
  run(2 "--threads: Value 100000 not in range 0 to 1024" comp "${W}/good.exr"
      --threads 100000 -o "${W}/c.exr")
  run(2 "--threads: Value 100000 not in range 0 to 1024" sheet "${W}/good.exr"
      --threads 100000 -o "${W}/s.png")
  run(2 "--columns: '\\+2' ${NOT_WHOLE}" sheet "${W}/good.exr" --columns +2 -o "${W}/s.png")
  run(5 "--thumbnail-size: '0x40' ${NOT_WHOLE}" diff "${W}/good.exr" "${W}/good.exr"
      --thumbnail-size 0x40)
  expect_absent("${W}/c.exr")
  expect_absent("${W}/s.png")
elseif(CASE STREQUAL "limit_values_are_decimal_and_limit")
  # 1e-30 GiB rounded to 0 bytes, which was "no limit".
  run(2 "--limit render_memory: '1e-30' is not a number of GiB for the render_memory limit: expected a decimal number \\(0: what is available\\) or one from 9.53674e-07 \\(1 KiB\\)"
      --limit render_memory=1e-30 render "${CORNELL}" ${SMALL} -o "${OUT}")
  run(2 "--limit image_memory: '0x10' is not a number of GiB" info "${CORNELL}"
      --limit image_memory=0x10)
  expect_absent("${OUT}")
elseif(CASE STREQUAL "frame_patterns_that_cannot_be_meant")
  # '%%04d' was written as '%1001'; $F2147483648 as $F21 then the text '47483648'.
  run(2 "'[^']*shot.%%04d.exr': the frame placeholder '%%04d' is not one: '%%' before it is not supported \\(accepted: ####"
      render "${CORNELL}" ${SMALL} --frame 1001 -o "${W}/shot.%%04d.exr")
  run(2 "the frame placeholder '\\$F2147483648' is too wide \\(accepted: ####, one # per digit; %04d or %d; \\$F4 or \\$F; widths 1 to 10\\)"
      render "${CORNELL}" ${SMALL} --frames 1-2 -o "${W}/shot.$F2147483648.exr")
  file(GLOB written "${W}/shot*")
  if(written)
    message(FATAL_ERROR "written: ${written}")
  endif()
elseif(CASE STREQUAL "merge_input_not_an_exr")
  # merge exited 1 here, where info, comp and sheet exit 2.
  file(WRITE "${W}/tile.exr" "not an EXR file\n")
  run(2 "tile.exr" merge "${W}/tile.exr" -o "${OUT}")
  run(2 "missing.exr': no such file" merge "${W}/missing.exr" -o "${OUT}")
  expect_absent("${OUT}")
elseif(CASE STREQUAL "output_folder_cannot_be_created")
  # Was exit 1 for render and merge (and comp, sheet, bake after their work).
  set(NOPE "output '/proc/nope/x[.a-z]*': cannot create its folder '/proc/nope'")
  run(2 "${NOPE}" render "${CORNELL}" ${SMALL} -o /proc/nope/x.exr)
  run(2 "${NOPE}" bake "${SOURCE}/examples/bake-bent-normals.json" --instance floor
      --resolution 8 -o /proc/nope/x.exr)
  make_good_exr()
  run(2 "${NOPE}" comp "${W}/good.exr" -o /proc/nope/x.exr)
  run(2 "${NOPE}" sheet "${W}/good.exr" -o /proc/nope/x.png)
  execute_process(COMMAND "${PASSFORGE}" render "${CORNELL}" ${SMALL} --preview none
                  --tile 0/1 -o "${W}/t0.exr" RESULT_VARIABLE rc)
  run(2 "${NOPE}" merge "${W}/t0.exr" -o /proc/nope/x.exr)
  run(2 "cannot create its folder '/proc/nope/job/logs'" farm submit "${CORNELL}" --frames 1-2
      --job-dir /proc/nope/job)
  file(WRITE "${W}/file" "a file where a folder should be")
  run(2 "cannot create its folder '[^']*file'" render "${CORNELL}" ${SMALL} -o "${W}/file/x.exr")
  # diff (its usage code, 5): before comparing, so no verdict is printed.
  foreach(option --json --diff-exr --html)
    set(target /proc/nope/r.exr)
    if(option STREQUAL "--html")
      set(target /proc/nope/html)
    endif()
    execute_process(COMMAND "${PASSFORGE}" diff "${W}/good.exr" "${W}/good.exr" ${option} ${target}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
    if(NOT rc EQUAL 5 OR NOT err MATCHES "cannot create its folder '/proc/nope" OR out MATCHES "result:")
      message(FATAL_ERROR "diff ${option} ${target}: exit ${rc}\n${out}${err}")
    endif()
  endforeach()
  # Missing folders that can be made still are.
  run(0 ".*" comp "${W}/good.exr" -o "${W}/new/folder/c.exr" -q)
  expect_exr("${W}/new/folder/c.exr")
elseif(CASE STREQUAL "threads_over_the_cores_say_it_once")
  # Was TBB's own "The number of workers is currently limited to 1..." even with -q.
  execute_process(COMMAND "${PASSFORGE}" render "${CORNELL}" ${SMALL} --threads 1024
                  --preview none -o "${OUT}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 0 OR err MATCHES "TBB|number of workers|passforge: note")
    message(FATAL_ERROR "with -q: exit ${rc}, stderr:\n${err}")
  endif()
  execute_process(COMMAND "${PASSFORGE}" render "${CORNELL}" --resolution 16x12 --samples 1
                  --threads 1024 --preview none -o "${OUT}" RESULT_VARIABLE rc
                  ERROR_VARIABLE err OUTPUT_QUIET TIMEOUT 60)
  string(REGEX MATCHALL "passforge: note:" notes "${err}")
  list(LENGTH notes count)
  if(NOT rc EQUAL 0 OR NOT count EQUAL 1 OR err MATCHES "TBB|number of workers" OR
     NOT err MATCHES "note: --threads 1024 is more than the [0-9]+ cores this process may use. using [0-9]+")
    message(FATAL_ERROR "expected one note of ours: exit ${rc}, stderr:\n${err}")
  endif()
elseif(CASE STREQUAL "unknown_command_is_named")
  # Was "A subcommand is required".
  run(2 "passforge: error: unknown command 'bogus' \\(commands: render, merge, farm, bake, info, diff, comp, sheet, shaders, lights, passes"
      bogus)
  run(2 "unknown command 'rendr'; did you mean 'render'\\?" rendr "${CORNELL}")
  run(2 "unknown command 'scene.json'" --limit image_memory=4 scene.json)
elseif(CASE STREQUAL "scene_sequence_missing_frame_file")
  # Was: frames 1-3 rendered, then frame 4 failed.
  foreach(f 1 2 3)
    write_tiny_scene("${W}/shot.000${f}.json" "" "\"beauty\"")
  endforeach()
  run(2 "frame 4: [^\n]*shot.0004.json: cannot read the scene file: No such file or directory"
      render "${W}/shot.####.json" --frames 1-4 -o "${W}/out.####.exr" --quiet)
  file(GLOB written "${W}/out.*")
  if(written)
    message(FATAL_ERROR "frames were rendered before the check: ${written}")
  endif()
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
expect_no_temp_files()
file(REMOVE_RECURSE "${WORK}")
