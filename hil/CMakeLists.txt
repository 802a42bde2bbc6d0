# Harness: the only place that links the simulator and the flight software together.
find_package(nlohmann_json 3 REQUIRED)
add_library(pil_harness STATIC lockstep.cpp)
target_include_directories(pil_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pil_harness PUBLIC sim fsw_hal)
target_compile_options(pil_harness PRIVATE ${SIM_CXX_WARNINGS})

add_executable(pil_hessi main_hessi.cpp)
target_link_libraries(pil_hessi PRIVATE pil_harness fsw_hessi sim nlohmann_json::nlohmann_json)
target_compile_options(pil_hessi PRIVATE ${SIM_CXX_WARNINGS})
