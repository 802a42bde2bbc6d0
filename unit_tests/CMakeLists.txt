# One GoogleTest executable covering fsw, sim and hil units, run by ctest. Tests sit in the folder that
# mirrors their module's (unit_tests/fsw/gro/obc/sense/test_gro_gyro.cpp tests fsw/gro/obc/sense/gro_gyro.c;
# unit_tests/sim/<folder>/test_<module>.cpp tests sim/<folder>/<module>, e.g. unit_tests/sim/devices/test_gro_iru.cpp
# tests sim/devices/gro_iru.cpp); helpers shared by the tests of one folder sit beside them (*_testutil.hpp),
# those shared more widely (test_rng.hpp, ...) stay at the top.
find_package(GTest REQUIRED)
file(GLOB_RECURSE UT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(unit_tests ${UT_SOURCES})
target_link_libraries(unit_tests PRIVATE fsw_hessi fsw_gro_obc sim pil_harness pil_hessi_setup pil_gro_setup
                      GTest::gtest GTest::gtest_main)
# -Wno-maybe-uninitialized: GCC 12 false positive inside std::regex under -O2 -fsanitize
target_compile_options(unit_tests PRIVATE -Wall -Wextra -Werror -Wno-missing-field-initializers -Wno-maybe-uninitialized)
target_compile_definitions(unit_tests PRIVATE PIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
