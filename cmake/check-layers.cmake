# The layering check: every module's sources may include only their own headers and those of
# the modules it declares, and a module may declare only modules listed before it, so neither
# an upward include nor a cycle can build. Run by the build (target semdp_layering, which every
# library waits for) and by its own test.
#
#   cmake -DROOT=<source dir> -DLAYERS="name:dir:dep,dep|name:dir:...|..." -P check-layers.cmake
#
# Modules in LAYERS are in layering order. Exits with an error naming every offending include.
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED ROOT OR NOT DEFINED LAYERS)
  message(FATAL_ERROR "check-layers: pass -DROOT=... and -DLAYERS=...")
endif()
string(REPLACE "|" ";" modules "${LAYERS}")

set(seen "")
set(problems "")
foreach(entry IN LISTS modules)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 dir)
  list(LENGTH parts n)
  set(deps "")
  if(n GREATER 2)
    list(GET parts 2 dep_text)
    string(REPLACE "," ";" deps "${dep_text}")
  endif()
  foreach(d IN LISTS deps)
    if(NOT d IN_LIST seen)
      string(APPEND problems "\n  module ${name} declares ${d}, which is not a module below it")
    endif()
  endforeach()
  list(APPEND seen ${name})
  set(dir_of_${name} "${dir}")
  set(module_at_${dir} "${name}")
  set(deps_of_${name} "${deps}")
endforeach()

foreach(name IN LISTS seen)
  set(dir "${dir_of_${name}}")
  file(GLOB files "${ROOT}/${dir}/*.h" "${ROOT}/${dir}/*.cpp")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^#include \"[^\"]+\"")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      get_filename_component(header_dir "${header}" DIRECTORY)
      if(NOT DEFINED module_at_${header_dir})
        continue()  # not a module's header (a test helper, a system-style path)
      endif()
      set(target "${module_at_${header_dir}}")
      if(target STREQUAL name OR target IN_LIST deps_of_${name})
        continue()
      endif()
      file(RELATIVE_PATH rel "${ROOT}" "${file}")
      string(REPLACE ";" " " allowed "${deps_of_${name}}")
      string(APPEND problems
             "\n  ${rel} includes ${header}: module ${name} may use only: ${allowed}")
    endforeach()
  endforeach()
endforeach()

if(problems)
  message(FATAL_ERROR "layering violated:${problems}")
endif()
