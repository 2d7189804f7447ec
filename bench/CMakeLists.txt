find_package(benchmark REQUIRED)
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(f ${files})
  get_filename_component(stem ${f} NAME_WE)
  add_executable(${stem} ${f})
  target_link_libraries(${stem} PRIVATE aar::engine aar::boom_host benchmark::benchmark_main)
  aar_warnings(${stem})
endforeach()

# The constraint boom's benchmark needs its rig.
if(TARGET aar_boom_rig AND TARGET constraint_boom_bench)
  target_link_libraries(constraint_boom_bench PRIVATE aar::boom_rig)
endif()
