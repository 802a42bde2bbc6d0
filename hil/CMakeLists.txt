# Harness: the only place that links the simulator and the flight software together.
find_package(nlohmann_json 3 REQUIRED)
add_library(pil_harness STATIC lockstep.cpp runner_args.cpp)
target_include_directories(pil_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pil_harness PUBLIC sim fsw_hal)
target_compile_options(pil_harness PRIVATE ${SIM_CXX_WARNINGS})

add_executable(pil_hessi main_hessi.cpp)
target_link_libraries(pil_hessi PRIVATE pil_harness fsw_hessi sim nlohmann_json::nlohmann_json)
target_compile_options(pil_hessi PRIVATE ${SIM_CXX_WARNINGS})

# GRO runner: the GRO simulator on the gro.dbc bus with the OBC flight node (issue 5; the ACE comes later).
add_executable(pil_gro main_gro.cpp)
target_link_libraries(pil_gro PRIVATE pil_harness fsw_gro_obc sim nlohmann_json::nlohmann_json)
target_compile_options(pil_gro PRIVATE ${SIM_CXX_WARNINGS})
# Optional --dds (truth out, PAUSE/RESUME/STOP/FAULT in) with dds/truth_bridge.hpp when the top level built dds/.
if(PIL_DDS)
  target_link_libraries(pil_gro PRIVATE pil_dds)
  target_compile_definitions(pil_gro PRIVATE PIL_GRO_DDS=1)
endif()
