# One static library per room (a folder of src/, and passes/ and shaders/), linked in one
# direction:
#   core <- passes <- io <- shading <- scene <- render <- shaders
#                          io <- merge <- render;  io <- comp;  io <- diff;  core <- farm
#   everything <- cmd
# pf_add_room(ROOM SOURCES... [ROOMS lower rooms it links]) defines pf_<ROOM>. At configure
# time it reads the #include lines of the room's library sources and refuses (FATAL_ERROR) a
# header from a room the library does not link, so an include that climbs back up fails
# before anything compiles, naming the file and the line. Tests (*_test*, testing/) may
# reach further: they are checked by linking, not here.
set(PF_ROOM_NAMES core passes io shading scene merge render shaders comp diff farm cmd)

function(pf_room_dir room out)
  if(room STREQUAL "passes" OR room STREQUAL "shaders")
    set(${out} ${CMAKE_SOURCE_DIR}/${room} PARENT_SCOPE)
  else()
    set(${out} ${CMAKE_SOURCE_DIR}/src/${room} PARENT_SCOPE)
  endif()
endfunction()

# Fails the configure step when a library source of `room` includes a room outside `reach`.
function(pf_check_room_includes room reach)
  pf_room_dir(${room} dir)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*.h ${dir}/*.cpp)
  foreach(file ${files})
    if(file MATCHES "_test[^/]*$|/testing/")
      continue()
    endif()
    file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" included "${line}")
      if(included IN_LIST PF_ROOM_NAMES AND NOT included STREQUAL room
         AND NOT included IN_LIST reach)
        file(RELATIVE_PATH shown ${CMAKE_SOURCE_DIR} ${file})
        message(FATAL_ERROR "${shown}: `${line}` climbs from room '${room}' to room "
                            "'${included}', which '${room}' does not link (cmake/Rooms.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()

# pf_add_room(ROOM SOURCES... [ROOMS lower rooms] [LIBS third-party targets it calls or includes])
function(pf_add_room room)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;ROOMS;LIBS")
  set(reach ${arg_ROOMS})
  foreach(lower ${arg_ROOMS})
    get_property(lower_reach GLOBAL PROPERTY PF_ROOM_REACH_${lower})
    list(APPEND reach ${lower_reach})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set_property(GLOBAL PROPERTY PF_ROOM_REACH_${room} ${reach})
  pf_check_room_includes(${room} "${reach}")

  add_library(pf_${room} STATIC ${arg_SOURCES})
  target_include_directories(pf_${room} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  foreach(lower ${arg_ROOMS})
    target_link_libraries(pf_${room} PUBLIC pf_${lower})
  endforeach()
  target_link_libraries(pf_${room} PUBLIC ${arg_LIBS})
  target_compile_definitions(pf_${room} PUBLIC PASSFORGE_VERSION="${PROJECT_VERSION}")
  pf_add_room_link_check(${room})
endfunction()

# The include check above sees only #include lines; a call into a room that is not linked
# (a function declared in a lower room's header but defined in a higher one) passes it. So
# every room is also linked alone, at build time: all of its objects into a shared library
# with --no-undefined, against only the rooms and libraries it declares. A symbol defined
# anywhere else is an undefined reference that names the object and the function.
option(PASSFORGE_ROOM_LINK_CHECK "Link each room alone to catch calls into rooms it does not link" ON)
function(pf_add_room_link_check room)
  if(NOT PASSFORGE_ROOM_LINK_CHECK OR PASSFORGE_SANITIZE OR PASSFORGE_FUZZ)
    return()  # sanitizer and fuzzer runtimes define their symbols only in executables
  endif()
  add_library(pf_${room}_links_alone SHARED ${CMAKE_SOURCE_DIR}/cmake/empty.cpp)
  target_link_libraries(pf_${room}_links_alone PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,pf_${room}>")
  target_link_options(pf_${room}_links_alone PRIVATE -Wl,--no-undefined)
  set_target_properties(pf_${room}_links_alone PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/room-link-check)
endfunction()
