# CTest driver: `passforge comp` and `passforge sheet` exit with 2 on bad input and leave
# no output file behind. cmake -DPASSFORGE=<bin> -DWORK=<dir> -P comp_cli_errors.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/text.exr" "not an EXR file\n")
file(WRITE "${WORK}/syntax.json" "{\"operations\": [\n")
file(WRITE "${WORK}/unknown_op.json"
     "{\"operations\": [{\"op\": \"screen\", \"a\": \"diffuse\", \"b\": \"specular\"}]}")

execute_process(COMMAND "${PASSFORGE}" render "${CMAKE_CURRENT_LIST_DIR}/../examples/cornell.json"
                -o "${WORK}/good.exr" --preview none --resolution 32x24 --samples 1 --quiet
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render failed (${rc})")
endif()

function(expect_bad_input output)
  execute_process(COMMAND "${PASSFORGE}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_QUIET)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "expected exit 2, got ${rc}: ${ARGN}\n${err}")
  endif()
  if(NOT err MATCHES "passforge: error: ")
    message(FATAL_ERROR "no error message: ${ARGN}\n${err}")
  endif()
  if(EXISTS "${output}")
    message(FATAL_ERROR "output left behind: ${output}")
  endif()
endfunction()

expect_bad_input("${WORK}/out.exr" comp "${WORK}/text.exr" -o "${WORK}/out.exr")
expect_bad_input("${WORK}/out.exr" comp "${WORK}/missing.exr" -o "${WORK}/out.exr")
expect_bad_input("${WORK}/out.exr" comp "${WORK}/good.exr" -o "${WORK}/out.exr"
                 --recipe "${WORK}/syntax.json")
expect_bad_input("${WORK}/out.exr" comp "${WORK}/good.exr" -o "${WORK}/out.exr"
                 --recipe "${WORK}/unknown_op.json")
expect_bad_input("${WORK}/out.exr" comp "${WORK}/good.exr" -o "${WORK}/out.exr" --gain sss=1)
expect_bad_input("${WORK}/out.png" comp "${WORK}/good.exr" -o "${WORK}/out.png" --view Nope)
expect_bad_input("${WORK}/sheet.png" sheet "${WORK}/text.exr" -o "${WORK}/sheet.png")
file(GLOB leftovers "${WORK}/.*tmp*")
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()
file(REMOVE_RECURSE "${WORK}")
