# The Python module `passforge` (docs/python.md): pybind11 bindings over the library rooms,
# built for PASSFORGE_PYTHON (the system interpreter, which has numpy; a pyenv `python3`
# on PATH may not). Skipped with a message when pybind11 or the interpreter is missing.
set(PASSFORGE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the module is built for and tested with")
set(Python_EXECUTABLE ${PASSFORGE_PYTHON})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found (Debian: pybind11-dev python3-dev): the Python module "
                 "passforge is not built")
  return()
endif()
message(STATUS "Python module passforge: pybind11 ${pybind11_VERSION} for ${Python_EXECUTABLE} "
               "(Python ${Python_VERSION})")

# NO_EXTRAS: no LTO and no stripping (the static rooms are not built for LTO).
pybind11_add_module(passforge_python MODULE NO_EXTRAS
  module.cpp
  errors.cpp
  convert.cpp
  arguments.cpp
  results.cpp
  progress.cpp
  render_binding.cpp
  exr_binding.cpp
  comp_binding.cpp
  diff_binding.cpp
)
target_link_libraries(passforge_python PRIVATE pf_shaders pf_comp pf_diff)
set_target_properties(passforge_python PROPERTIES
  OUTPUT_NAME passforge
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

if(PASSFORGE_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE pf_numpy_missing OUTPUT_QUIET ERROR_QUIET)
  if(pf_numpy_missing)
    message(STATUS "numpy is missing for ${Python_EXECUTABLE} (Debian: python3-numpy): the "
                   "Python tests are not registered")
    return()
  endif()
  set(pf_python_env
    PYTHONPATH=${CMAKE_BINARY_DIR}/python
    PASSFORGE_BIN=$<TARGET_FILE:passforge>
    PASSFORGE_SHARED_DIR=${PASSFORGE_SHARED_DIR}
    PASSFORGE_TEST_OUT=${CMAKE_BINARY_DIR}/test-out/python)
  add_test(NAME python_api
    COMMAND ${Python_EXECUTABLE} -m unittest -v test_passforge
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/python)
  # The script docs/python.md shows, run as it is written.
  add_test(NAME python_example_regrade
    COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/regrade.py
            ${CMAKE_BINARY_DIR}/test-out/python/regrade
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_api python_example_regrade PROPERTIES
    ENVIRONMENT "${pf_python_env}" TIMEOUT 900)
  # 8 threads rendering, reading and diffing for 60 s: no deadlock, no exception, VmRSS flat.
  add_test(NAME python_threads_soak
    COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/python/threads_soak.py 60 8
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # RUN_SERIAL: its 8 threads take every core, which would make other tests' time bounds
  # (python_api's many-layer read) flaky, and theirs would blur its RSS figures.
  set_tests_properties(python_threads_soak PROPERTIES
    ENVIRONMENT "${pf_python_env}" TIMEOUT 180 LABELS python-soak RUN_SERIAL TRUE)
endif()
