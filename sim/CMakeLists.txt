# Host-side tools. Only sim/ and hal/host/ may include nlohmann/json, <fstream>, <thread>.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB DZ_SIM_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
# Closed-loop simulator models (docs/simulator.md).
file(GLOB DZ_SIM_LOOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plant/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/human/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/perception/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/referee/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/loop/*.cpp)
# Baselines, campaign framework and studies of `dz sim` (docs/sim-output.md).
file(GLOB DZ_SIM_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/campaign/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studies/*.cpp)
add_library(dz_sim STATIC ${DZ_SIM_LIB_SOURCES} ${DZ_SIM_LOOP_SOURCES} ${DZ_SIM_STUDY_SOURCES})
target_include_directories(dz_sim PUBLIC ${PROJECT_SOURCE_DIR})
# Unity batches (CMake UNITY_BUILD): the sim sources instantiate the same core templates, so
# compiling them six at a time cut dz_sim's compile time 209 s -> 124 s (host-asan, CPU seconds
# summed over its objects). Sources with their own compile definitions stay apart (CMake rule).
set_target_properties(dz_sim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_link_libraries(dz_sim PUBLIC dz_safety nlohmann_json::nlohmann_json PkgConfig::CCD)
# FCL (Debian libfcl-dev) for `dz sim table2` only.
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
target_link_libraries(dz_sim PRIVATE PkgConfig::FCL)
target_compile_options(dz_sim PRIVATE ${DZ_WARNINGS})
file(GLOB DZ_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dz/*.cpp)
add_executable(dz ${DZ_CLI_SOURCES})
set_target_properties(dz PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_link_libraries(dz PRIVATE dz_sim)
target_compile_options(dz PRIVATE ${DZ_WARNINGS})
# `dz demo` finds its default mocap clip and plot scripts in the source tree.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/dz/demo_cmd.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DZ_MOCAP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/mocap"
             DZ_LOOP_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")
# Plot scripts of the studies (DZ_PLOTS_DIR in the environment overrides it at run time).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/campaign/campaign.cpp APPEND PROPERTY
             COMPILE_DEFINITIONS DZ_PLOTS_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/plots")
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/studies/part3.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DZ_PART3_MOCAP="${CMAKE_CURRENT_SOURCE_DIR}/data/mocap/cmu_131_01_start_walk_stop.bvh")
# dzfw: the firmware as a host process, and the emulators' link layer (docs/firmware.md "dzfw").
# dz_fwhost: dzfw's link side (fw_host) and configuration file, shared with `dz fw-sim`.
add_library(dz_fwhost STATIC ${CMAKE_CURRENT_SOURCE_DIR}/dzfw/fw_host.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dzfw/config_file.cpp)
target_link_libraries(dz_fwhost PUBLIC dz_firmware dz_hal_host)
target_compile_options(dz_fwhost PRIVATE ${DZ_WARNINGS})
add_executable(dzfw ${CMAKE_CURRENT_SOURCE_DIR}/dzfw/main.cpp)
target_link_libraries(dzfw PRIVATE dz_fwhost)
target_compile_options(dzfw PRIVATE ${DZ_WARNINGS})
# dz_fwsim: the emulators' models (sim/emu) and `dz fw-sim`'s closed loop (docs/firmware.md "fw-sim").
add_library(dz_fwsim STATIC ${CMAKE_CURRENT_SOURCE_DIR}/emu/faults.cpp ${CMAKE_CURRENT_SOURCE_DIR}/emu/diag_monitor.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/emu/robot_model.cpp ${CMAKE_CURRENT_SOURCE_DIR}/emu/referee_worker.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/emu/vision_model.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fwsim/fw_sim.cpp)
find_package(Threads REQUIRED)
target_link_libraries(dz_fwsim PUBLIC dz_sim dz_fwhost Threads::Threads)
set_target_properties(dz_fwsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_compile_options(dz_fwsim PRIVATE ${DZ_WARNINGS})
target_sources(dz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/emu/emu_common.cpp)
target_link_libraries(dz PRIVATE dz_fwsim)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/dz/fwsim_cmd.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DZ_MOCAP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/mocap")
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/emu/emu_common.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             DZ_MOCAP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/mocap")
# dzfw-replay: firmware replays on the host (docs/firmware-replay.md): generate from the
# firmware tests' closed loop, replay through the host float build, compare the target's outputs.
add_executable(dzfw-replay ${CMAKE_CURRENT_SOURCE_DIR}/dzfw/replay_main.cpp)
target_link_libraries(dzfw-replay PRIVATE dz_firmware)
target_include_directories(dzfw-replay PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(dzfw-replay PRIVATE ${DZ_WARNINGS})
