# The flying boom: one include root (include/aar/boom/<part>/), one source folder per part.
#   aar::boom            (aar_boom, static)        model/: the analytical boom, its geometry and the
#                                                  C API; Eigen and aar::core only, so a host
#                                                  simulator can link it alone
#   aar::boom_constraint (static)                  constraint/: the boom as Bullet bodies and joints
#   aar::boom_host       (static)                  host/: the boom in boomsim's engine: the scenario's
#                                                  boom section, the engine action, strike detection
#   aar::boom_rig        (static)                  rig/: a latched constraint-boom rig for the tests,
#                                                  the benchmark and constraint_convergence (not in
#                                                  the plugin)
#   aar_plugin_boom      (MODULE, build/aar_plugin_boom.so) plugin/: the plugin boomsim loads
file(GLOB AAR_BOOM_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cpp)
add_library(aar_boom STATIC ${AAR_BOOM_MODEL_SOURCES})
add_library(aar::boom ALIAS aar_boom)
target_include_directories(aar_boom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aar_boom PUBLIC aar::core Eigen3::Eigen)
# boom.h's AAR_BOOM_VERSION_* must be this version: boom_c.cpp checks it at compile time.
target_compile_definitions(aar_boom PRIVATE AAR_PROJECT_VERSION="${PROJECT_VERSION}")
aar_warnings(aar_boom)

file(GLOB AAR_BOOM_CONSTRAINT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/constraint/*.cpp)
add_library(aar_boom_constraint STATIC ${AAR_BOOM_CONSTRAINT_SOURCES})
add_library(aar::boom_constraint ALIAS aar_boom_constraint)
target_link_libraries(aar_boom_constraint PUBLIC aar::engine aar::boom)
aar_warnings(aar_boom_constraint)

add_library(aar_boom_rig STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/rig/constraint_rig.cpp)
add_library(aar::boom_rig ALIAS aar_boom_rig)
target_link_libraries(aar_boom_rig PUBLIC aar::boom_constraint)
aar_warnings(aar_boom_rig)

file(GLOB AAR_BOOM_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/host/*.cpp)
add_library(aar_boom_host STATIC ${AAR_BOOM_HOST_SOURCES})
add_library(aar::boom_host ALIAS aar_boom_host)
target_link_libraries(aar_boom_host PUBLIC aar::boom aar::engine)
aar_warnings(aar_boom_host)

file(GLOB AAR_BOOM_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/plugin/*.cpp)
add_library(aar_plugin_boom MODULE ${AAR_BOOM_PLUGIN_SOURCES})
# build/aar_plugin_boom.so: the loader maps plugin name "boom" to file "aar_plugin_boom.so".
set_target_properties(aar_plugin_boom PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
target_link_libraries(aar_plugin_boom PRIVATE aar::boom_host aar::boom_constraint)
aar_warnings(aar_plugin_boom)

# The convergence table of docs/constraint-boom.md: build/constraint_convergence
add_executable(constraint_convergence ${CMAKE_CURRENT_SOURCE_DIR}/tools/constraint_convergence.cpp)
target_link_libraries(constraint_convergence PRIVATE aar::boom_rig)
aar_warnings(constraint_convergence)
