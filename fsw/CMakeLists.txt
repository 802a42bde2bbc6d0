# Flight software. C99 only, nothing outside fsw/ is included or linked.
set(FSW_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Generated ICD pack/unpack (cantools generate_c_source output, checked for drift by the icd-drift test).
file(GLOB ICD_SOURCES CONFIGURE_DEPENDS ${FSW_DIR}/icd/gen/*.c)
add_library(fsw_icd STATIC ${ICD_SOURCES})
target_include_directories(fsw_icd PUBLIC ${FSW_DIR}/icd/gen)
target_compile_options(fsw_icd PRIVATE ${FSW_C_WARNINGS})

# Helpers shared by every flight node (header-only: vectors, saturation, the counts encoder).
add_library(fsw_lib INTERFACE)
target_include_directories(fsw_lib INTERFACE ${FSW_DIR}/lib)

# HESSI ACS (HESSI spec Sec 4-7): no OS, no heap, no stdio.
# One folder per spec section (docs/architecture.md): exec the node (P-19 cycle, receive, telemetry),
# sense Sec 4 (MAG, CSS, FSS, SAS), modes Sec 5 and 6.6 (Table 6-1), control Sec 6.1-6.5 (the laws),
# cmd Sec 7.1-7.2 (Table 7-1 parameters, ground commands), support the discrete operators (digest H Sec 2).
set(HESSI_DIRS exec sense modes control cmd support)
set(HESSI_SOURCES)
set(HESSI_INCLUDES)
foreach(d ${HESSI_DIRS})
  file(GLOB s CONFIGURE_DEPENDS ${FSW_DIR}/hessi/${d}/*.c)
  list(APPEND HESSI_SOURCES ${s})
  list(APPEND HESSI_INCLUDES ${FSW_DIR}/hessi/${d})
endforeach()
add_library(fsw_hessi STATIC ${HESSI_SOURCES})
target_include_directories(fsw_hessi PUBLIC ${HESSI_INCLUDES} ${FSW_DIR}/hal/include)
target_link_libraries(fsw_hessi PUBLIC fsw_icd fsw_lib m)
target_compile_options(fsw_hessi PRIVATE ${FSW_C_WARNINGS})

# GRO OBC (GRO seed Sec 5.1-5.2, App. C, App. D): no OS, no heap, no stdio.
# One folder per seed section (docs/architecture.md): exec 5.1 and Table 5-5, sense 5.2.1, support 5.2.2
# and App. C, attdet 5.2.3, control 5.2.4-5.2.5, cmd App. D; gen holds the generated tables.
set(GRO_OBC_DIRS exec sense support attdet control cmd gen)
set(GRO_OBC_SOURCES)
set(GRO_OBC_INCLUDES)
foreach(d ${GRO_OBC_DIRS})
  file(GLOB s CONFIGURE_DEPENDS ${FSW_DIR}/gro/obc/${d}/*.c)
  list(APPEND GRO_OBC_SOURCES ${s})
  list(APPEND GRO_OBC_INCLUDES ${FSW_DIR}/gro/obc/${d})
endforeach()
add_library(fsw_gro_obc STATIC ${GRO_OBC_SOURCES})
target_include_directories(fsw_gro_obc PUBLIC ${GRO_OBC_INCLUDES} ${FSW_DIR}/hal/include)
target_link_libraries(fsw_gro_obc PUBLIC fsw_icd fsw_lib m)
target_compile_options(fsw_gro_obc PRIVATE ${FSW_C_WARNINGS})

# HAL: the only flight code that touches the OS (SocketCAN, process main loop).
file(GLOB HAL_SOURCES CONFIGURE_DEPENDS ${FSW_DIR}/hal/*.c)
list(FILTER HAL_SOURCES EXCLUDE REGEX ".*/main_[a-z_]*\\.c$")
add_library(fsw_hal STATIC ${HAL_SOURCES})
target_include_directories(fsw_hal PUBLIC ${FSW_DIR}/hal/include)
target_compile_options(fsw_hal PRIVATE ${FSW_C_WARNINGS})
target_compile_definitions(fsw_hal PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)

# The HESSI flight node as its own process (socketcan transport).
add_executable(hessi_fsw ${FSW_DIR}/hal/main_hessi.c)
target_link_libraries(hessi_fsw PRIVATE fsw_hessi fsw_hal)
target_compile_options(hessi_fsw PRIVATE ${FSW_C_WARNINGS})

# The GRO OBC flight node as its own process (socketcan transport).
add_executable(gro_obc_fsw ${FSW_DIR}/hal/main_gro_obc.c)
target_link_libraries(gro_obc_fsw PRIVATE fsw_gro_obc fsw_hal)
target_compile_options(gro_obc_fsw PRIVATE ${FSW_C_WARNINGS})

# Flight-code rule check: no fsw/ object may reference the malloc family, and only hal/ may
# reference stdio or clocks. Runs on every build of the libraries; the build fails on a hit.
foreach(lib fsw_icd fsw_hessi fsw_gro_obc)
  add_custom_command(TARGET ${lib} POST_BUILD
    COMMAND sh ${PROJECT_SOURCE_DIR}/cmake/check_fsw_symbols.sh $<TARGET_FILE:${lib}> strict
    VERBATIM)
endforeach()
add_custom_command(TARGET fsw_hal POST_BUILD
  COMMAND sh ${PROJECT_SOURCE_DIR}/cmake/check_fsw_symbols.sh $<TARGET_FILE:fsw_hal> hal
  VERBATIM)
