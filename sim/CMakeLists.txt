# Environment and hardware simulator (C++17, Eigen). Knows the flight side only through fsw/icd/gen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sim STATIC ${SIM_SOURCES})
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim PUBLIC Eigen3::Eigen fsw_icd)
target_compile_options(sim PRIVATE ${SIM_CXX_WARNINGS})
