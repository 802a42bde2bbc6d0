# Harness: the only place that links the simulator and the flight software together.
find_package(nlohmann_json 3 REQUIRED)
# valijson (JSON Schema validator, header-only; Debian's libvalijson-dev unpacked into .cache/valijson by ./pil,
# tools/pil/setup_env.py, without its ~70 package Depends) for the scenario schema check of the runners.
set(PIL_VALIJSON_INCLUDE_DIR "${PROJECT_SOURCE_DIR}/.cache/valijson/usr/include" CACHE PATH
    "folder holding valijson/validator.hpp (./pil fetches it)")
if(NOT EXISTS "${PIL_VALIJSON_INCLUDE_DIR}/valijson/validator.hpp")
  message(FATAL_ERROR "valijson headers not found in ${PIL_VALIJSON_INCLUDE_DIR}: run ./pil build, which fetches "
                      "Debian's libvalijson-dev into .cache/valijson (apt-get download + dpkg -x, not installed), "
                      "or set PIL_VALIJSON_INCLUDE_DIR")
endif()

# Lockstep runner, transports and their factory, the runner command line, the run record (run.json), the scenario
# schema check (hil/scenarios/schema/, read from the source tree).
add_library(pil_harness STATIC lockstep.cpp runner_args.cpp transport_factory.cpp run_record.cpp scenario_schema.cpp)
target_include_directories(pil_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(pil_harness SYSTEM PRIVATE ${PIL_VALIJSON_INCLUDE_DIR})
target_link_libraries(pil_harness PUBLIC sim fsw_hal nlohmann_json::nlohmann_json)
target_compile_options(pil_harness PRIVATE ${SIM_CXX_WARNINGS})
# -Wno-maybe-uninitialized: GCC 12's false positive inside std::regex (valijson's pattern keyword) at -O1 with
# -fsanitize (the sanitizer build); unit_tests/CMakeLists.txt waives the same warning for the same reason.
set_source_files_properties(scenario_schema.cpp PROPERTIES COMPILE_DEFINITIONS
                            "PIL_SCHEMA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/scenarios/schema\""
                            COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# Scenario -> run setup, one pure function per spacecraft (unit-tested in unit_tests/hil/).
add_library(pil_hessi_setup STATIC hessi_scenario.cpp hessi_operator.cpp hessi_balance.cpp)
target_link_libraries(pil_hessi_setup PUBLIC pil_harness fsw_hessi sim)
target_compile_options(pil_hessi_setup PRIVATE ${SIM_CXX_WARNINGS})
add_library(pil_gro_setup STATIC gro_scenario.cpp)
target_link_libraries(pil_gro_setup PUBLIC pil_harness fsw_icd sim)
target_compile_options(pil_gro_setup PRIVATE ${SIM_CXX_WARNINGS})

add_executable(pil_hessi main_hessi.cpp)
target_link_libraries(pil_hessi PRIVATE pil_hessi_setup pil_harness fsw_hessi sim)
target_compile_options(pil_hessi PRIVATE ${SIM_CXX_WARNINGS})

# GRO runner: the GRO simulator on the gro.dbc bus with the OBC flight node (issue 5; the ACE comes later).
add_executable(pil_gro main_gro.cpp)
target_link_libraries(pil_gro PRIVATE pil_gro_setup pil_harness fsw_gro_obc sim)
target_compile_options(pil_gro PRIVATE ${SIM_CXX_WARNINGS})
# Optional --dds (truth out, PAUSE/RESUME/STOP/FAULT in; hil/gro_dds_control.cpp on dds/truth_bridge.hpp) when the
# top level built dds/.
if(PIL_DDS)
  target_sources(pil_gro PRIVATE gro_dds_control.cpp)
  target_link_libraries(pil_gro PRIVATE pil_dds)
  target_compile_definitions(pil_gro PRIVATE PIL_GRO_DDS=1)
endif()
