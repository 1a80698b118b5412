find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SEMDP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(semdp_tests ${SEMDP_TEST_SOURCES})
target_link_libraries(semdp_tests PRIVATE semdp_session GTest::gtest GTest::gtest_main)
target_compile_definitions(semdp_tests PRIVATE SEMDP_BINARY="$<TARGET_FILE:semdp>"
                           SEMDP_FIDELITY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fidelity")
add_dependencies(semdp_tests semdp)
gtest_discover_tests(semdp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Rendering tests: headless (OSMesa), so they need no display and no GPU.
file(GLOB SEMDP_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
add_executable(semdp_render_tests ${SEMDP_RENDER_TEST_SOURCES})
target_include_directories(semdp_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(semdp_render_tests PRIVATE semdp_panels semdp_io semdp_headless semdp_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(semdp_render_tests PRIVATE SEMDP_BINARY="$<TARGET_FILE:semdp>"
                           SEMDP_VIEWER="$<TARGET_FILE:semdp-view>")
add_dependencies(semdp_render_tests semdp semdp-view)
gtest_discover_tests(semdp_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The code follows .clang-format: checked by the same test command.
add_test(NAME clang_format
         COMMAND ${CMAKE_SOURCE_DIR}/tests/check-format.sh
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The Python module (pytest): against the command line and against itself.
if(TARGET semdp_python)
  add_test(NAME python_module
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEMDP_BINARY=$<TARGET_FILE:semdp>"
                       TIMEOUT 600)
endif()

# The layering check itself: an upward include or a declared cycle fails it.
add_test(NAME layering_check
         COMMAND sh ${CMAKE_SOURCE_DIR}/tests/check-layers-test.sh ${CMAKE_SOURCE_DIR})

# The evaluation numbers written by hand in the READMEs and results/table4.csv against their
# JSON, and both checks on copies with one number changed.
add_test(NAME results_numbers
         COMMAND sh ${CMAKE_SOURCE_DIR}/tests/results-numbers-test.sh ${CMAKE_SOURCE_DIR})
