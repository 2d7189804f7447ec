# The tests mirror the source tree: tests/core, tests/engine/<subsystem>, tests/boom/<part>,
# tests/apps/boomsim, and tests/e2e (build/boomsim run as a user runs it). tests/support holds the
# fixtures they share.
find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/AarTesting.cmake)

file(GLOB AAR_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(aar_test_support STATIC ${AAR_TEST_SUPPORT})
target_include_directories(aar_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aar_test_support PUBLIC aar::engine GTest::gtest)
# Tests that run Python scripts (the mesh generator) use Debian's interpreter, not whatever python3
# comes first on PATH; -DPython3_EXECUTABLE=... chooses another.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the tests")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
target_compile_definitions(aar_test_support PUBLIC
  AAR_BOOMSIM_EXE="$<TARGET_FILE:boomsim>" AAR_BUILD_DIR="${CMAKE_BINARY_DIR}"
  AAR_PYTHON3="${Python3_EXECUTABLE}")
aar_warnings(aar_test_support)

aar_add_gtest_dir(core LABEL core LIBS aar::core)
foreach(subsystem io dynamics aircraft tanker wake assets scenario output sim)
  # The wake tests place the ownship at the boom's nominal contact (aar/boom/model).
  aar_add_gtest_dir(engine/${subsystem} LABEL engine LIBS aar::boom)
endforeach()
# assimp: the replay test re-imports the exported glTF with assimp itself, not with our loader.
aar_add_gtest_dir(apps/boomsim LABEL apps LIBS boomsim_tools assimp::assimp)

# The boom model's C API is also exercised by a client compiled as C.
add_library(aar_test_boom_c_client STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/boom/model/c_client/boom_c_client.c)
target_link_libraries(aar_test_boom_c_client PUBLIC aar::boom)
target_compile_options(aar_test_boom_c_client PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
set_target_properties(aar_test_boom_c_client PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
aar_add_gtest_dir(boom/model LABEL boom LIBS aar::boom aar_test_boom_c_client)
# boom.h is C89: a host's translation unit compiled with -std=c89 -pedantic-errors (a build
# failure otherwise), then built with the C compiler and the documented link line and run.
add_library(aar_test_boom_c89_host OBJECT
  ${CMAKE_CURRENT_SOURCE_DIR}/boom/model/c_client/boom_c89_host.c)
target_include_directories(aar_test_boom_c89_host PRIVATE ${PROJECT_SOURCE_DIR}/boom/include)
target_compile_options(aar_test_boom_c89_host PRIVATE -pedantic-errors -Wall -Wextra -Werror)
set_target_properties(aar_test_boom_c89_host PROPERTIES C_STANDARD 90 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
set(AAR_C89_HOST_EXTRA "")
if(AAR_SANITIZE)
  set(AAR_C89_HOST_EXTRA "-fsanitize=address,undefined")
endif()
add_test(NAME BoomCApi.C89HostLinksWithTheDocumentedLine
  COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER}
    -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/boom/model/c_client/boom_c89_host.c
    -DINCLUDE=${PROJECT_SOURCE_DIR}/boom/include -DLIB=$<TARGET_FILE:aar_boom>
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/boom_c89_host -DEXTRA=${AAR_C89_HOST_EXTRA}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/boom/model/c_client/check_c89_host.cmake)
set_tests_properties(BoomCApi.C89HostLinksWithTheDocumentedLine PROPERTIES LABELS boom)

aar_add_gtest_dir(boom/constraint LABEL boom LIBS aar::boom_rig)
aar_add_gtest_dir(boom/host LABEL boom LIBS aar::boom_host)
# tests/boom/plugin: loads build/aar_plugin_boom.so exactly as boomsim does, so these link the
# engine and the boom's pure geometry (aar::boom) only, never the plugin's code.
aar_add_gtest_dir(boom/plugin LABEL boom LIBS aar::boom DEPENDS aar_plugin_boom)

# End to end: build/boomsim run as a user runs it.
aar_add_gtest_dir(e2e LABEL e2e DEPENDS boomsim)
