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

# ---- engine: simulation, LiDAR, planner, learning. No GL, GLFW or ImGui here. ----
file(GLOB_RECURSE SEMDP_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(semdp_engine STATIC ${SEMDP_ENGINE_SOURCES})
target_include_directories(semdp_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(semdp_engine PUBLIC SEMDP_SOURCE_ROOT="${SEMDP_SOURCE_ROOT}")
target_link_libraries(semdp_engine PUBLIC mujoco::mujoco Eigen3::Eigen PkgConfig::IPOPT
                      PkgConfig::OPENBLAS PkgConfig::STB)

# ---- ui: scene, overlays, heat map and panels. Calls GL but links no GL library: the
# executable brings the provider (OSMesa headless, libGL in the window), never both. ----
file(GLOB SEMDP_UI_SOURCES CONFIGURE_DEPENDS ui/render/*.cpp ui/panels/*.cpp ui/io/*.cpp)
add_library(semdp_ui STATIC ${SEMDP_UI_SOURCES})
target_link_libraries(semdp_ui PUBLIC semdp_engine PkgConfig::IMGUI PkgConfig::STB)

# ---- headless: OSMesa context, PNG and video output ----
file(GLOB SEMDP_HEADLESS_SOURCES CONFIGURE_DEPENDS ui/headless/*.cpp)
add_library(semdp_headless STATIC ${SEMDP_HEADLESS_SOURCES})
target_link_libraries(semdp_headless PUBLIC semdp_ui PkgConfig::OSMESA)

# ---- app: the command-line program (headless rendering on OSMesa) ----
file(GLOB SEMDP_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(semdp ${SEMDP_APP_SOURCES})
target_link_libraries(semdp PRIVATE semdp_headless)

# ---- python: the `semdp` package (pybind11 module `_semdp` and semdp/__init__.py) for
# Debian's python3, over the engine and the headless renderer (OSMesa, as the CLI) ----
if(NOT SEMDP_SANITIZE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  set_target_properties(semdp_engine semdp_ui semdp_headless PROPERTIES
                        POSITION_INDEPENDENT_CODE ON)
  file(GLOB SEMDP_PYTHON_SOURCES CONFIGURE_DEPENDS app/python/*.cpp)
  pybind11_add_module(semdp_python ${SEMDP_PYTHON_SOURCES})
  set_target_properties(semdp_python PROPERTIES OUTPUT_NAME _semdp
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/semdp)
  target_link_libraries(semdp_python PRIVATE semdp_headless)
  configure_file(app/python/semdp/__init__.py ${CMAKE_BINARY_DIR}/python/semdp/__init__.py
                 COPYONLY)
  add_dependencies(semdp semdp_python)
endif()

# ---- viewer: the same renderer and panels in a GLFW window (libGL, never OSMesa) ----
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
file(GLOB SEMDP_VIEWER_SOURCES CONFIGURE_DEPENDS ui/viewer/*.cpp)
add_executable(semdp-view ${SEMDP_VIEWER_SOURCES} app/cli.cpp app/plan_options.cpp)
target_link_libraries(semdp-view PRIVATE semdp_ui glfw OpenGL::GL)
add_dependencies(semdp semdp-view)

if(SEMDP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
