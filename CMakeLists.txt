# semdp: safe RL in a Safety-Embedded MDP. One build: engine library, UI library, the `semdp`
# program and the GoogleTest suite. Every dependency is a Debian 12 package (see setup.sh).
cmake_minimum_required(VERSION 3.25)
project(semdp VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEMDP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEMDP_BUILD_TESTS "Build the GoogleTest suite" ON)

add_compile_options(-Wall -Wextra)
if(SEMDP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)

# Where the program finds assets/ and shaders/ at run time (overridable with SEMDP_ROOT).
set(SEMDP_SOURCE_ROOT "${CMAKE_SOURCE_DIR}")

# ---- modules: one static library each, in layering order. A module may include only its own
# headers and those of the modules it lists (cmake/check-layers.cmake checks every include at
# build time, so an upward include or a cycle fails the build):
#   core <- env <- planner <- loop <- learn <- cli <- session (the viewer without a window);
#   loop <- render <- panels;  io, headless;
#   then the programs: semdp (app/), semdp-view (ui/viewer) and the Python module (app/python).
# The engine (core .. learn) has no GL, GLFW or ImGui; render and panels call GL but link no GL
# library: each program brings its provider (OSMesa headless, libGL in the window), never both.
set(SEMDP_LAYERS "")
function(semdp_layer name dir)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  string(REPLACE ";" "," deps "${L_DEPS}")
  set(SEMDP_LAYERS "${SEMDP_LAYERS}|${name}:${dir}:${deps}" PARENT_SCOPE)
endfunction()
function(semdp_module name dir)
  cmake_parse_arguments(M "" "" "DEPS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_library(semdp_${name} STATIC ${sources})
  target_include_directories(semdp_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  set(dep_targets "")
  foreach(d IN LISTS M_DEPS)
    list(APPEND dep_targets semdp_${d})
  endforeach()
  target_link_libraries(semdp_${name} PUBLIC ${dep_targets} ${M_LIBS})
  add_dependencies(semdp_${name} semdp_layering)
endfunction()

semdp_layer(core engine/core)
semdp_layer(env engine/env DEPS core)
semdp_layer(planner engine/planner DEPS core env)
semdp_layer(loop engine/loop DEPS core env planner)
semdp_layer(learn engine/learn DEPS core env planner loop)
semdp_layer(cli app/cli DEPS core env planner loop learn)
semdp_layer(render ui/render DEPS core env planner loop)
semdp_layer(io ui/io DEPS core)
semdp_layer(headless ui/headless DEPS core)
semdp_layer(panels ui/panels DEPS core env planner loop render)
semdp_layer(session ui/session DEPS core env planner loop learn cli)
semdp_layer(viewer ui/viewer DEPS core env planner loop learn cli render io panels session)
semdp_layer(python app/python DEPS core env planner loop learn render io headless)
semdp_layer(app app DEPS core env planner loop learn cli render io headless panels)
string(SUBSTRING "${SEMDP_LAYERS}" 1 -1 SEMDP_LAYERS)
add_custom_target(semdp_layering ALL
                  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} "-DLAYERS=${SEMDP_LAYERS}"
                          -P ${CMAKE_SOURCE_DIR}/cmake/check-layers.cmake
                  COMMENT "Checking the module layering" VERBATIM)

find_package(Threads REQUIRED)
semdp_module(core engine/core LIBS Eigen3::Eigen PkgConfig::STB Threads::Threads)
target_compile_definitions(semdp_core PUBLIC SEMDP_SOURCE_ROOT="${SEMDP_SOURCE_ROOT}")
semdp_module(env engine/env DEPS core LIBS mujoco::mujoco)
semdp_module(planner engine/planner DEPS env LIBS PkgConfig::IPOPT)
semdp_module(loop engine/loop DEPS planner)
semdp_module(learn engine/learn DEPS loop LIBS PkgConfig::OPENBLAS)
semdp_module(cli app/cli DEPS learn)
semdp_module(render ui/render DEPS loop)
semdp_module(io ui/io DEPS core LIBS PkgConfig::STB)
semdp_module(headless ui/headless DEPS core LIBS PkgConfig::OSMESA)
semdp_module(panels ui/panels DEPS render LIBS PkgConfig::IMGUI)
semdp_module(session ui/session DEPS cli)

# ---- semdp: the command-line program (headless rendering on OSMesa) ----
file(GLOB SEMDP_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(semdp ${SEMDP_APP_SOURCES})
target_link_libraries(semdp PRIVATE semdp_cli semdp_panels semdp_io semdp_headless)

# ---- python: the `semdp` package (pybind11 module `_semdp` and semdp/__init__.py) for
# Debian's python3, over the engine and the headless renderer (OSMesa, as the CLI) ----
if(NOT SEMDP_SANITIZE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  set_target_properties(semdp_core semdp_env semdp_planner semdp_loop semdp_learn semdp_render
                        semdp_io semdp_headless PROPERTIES POSITION_INDEPENDENT_CODE ON)
  file(GLOB SEMDP_PYTHON_SOURCES CONFIGURE_DEPENDS app/python/*.cpp)
  pybind11_add_module(semdp_python ${SEMDP_PYTHON_SOURCES})
  set_target_properties(semdp_python PROPERTIES OUTPUT_NAME _semdp
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/semdp)
  target_link_libraries(semdp_python PRIVATE semdp_learn semdp_render semdp_io semdp_headless)
  configure_file(app/python/semdp/__init__.py ${CMAKE_BINARY_DIR}/python/semdp/__init__.py
                 COPYONLY)
  add_dependencies(semdp semdp_python)
endif()

# ---- semdp-view: the same renderer and panels in a GLFW window (libGL, never OSMesa) ----
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
file(GLOB SEMDP_VIEWER_SOURCES CONFIGURE_DEPENDS ui/viewer/*.cpp)
add_executable(semdp-view ${SEMDP_VIEWER_SOURCES})
target_link_libraries(semdp-view PRIVATE semdp_session semdp_panels semdp_io glfw OpenGL::GL)
add_dependencies(semdp semdp-view)

if(SEMDP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
