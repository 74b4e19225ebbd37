# The DMA race checker's misuse suite (issue 9, items 1, 2 and 6; docs/debugging.md, "DMA
# races"): SPU programs that commit each race, run with the checker on (the exact report) and
# off (what a user would otherwise see).
cellrt_add_spu_program(race_kinds_spu SOURCES race_kinds_spu.cpp)
cellrt_add_spu_program(saxpy_races_spu SOURCES saxpy_races_spu.cpp)
# The render program with its output-buffer wait skipped (tracer/spu/render_spu.cpp,
# CELLRT_TEST_SKIP_OUTPUT_WAIT): a test-only variant that must be reported as a race.
# (Its ASan builds as render_spu's: tracer/CMakeLists.txt.)
set(CELLRT_SPU_PROGRAM_SANITIZE_FLAGS -mllvm -asan-globals=0)
cellrt_add_spu_program(render_spu_no_output_wait SOURCES ${CMAKE_SOURCE_DIR}/tracer/spu/render_spu.cpp
                       DEFINES CELLRT_TEST_SKIP_OUTPUT_WAIT=1)
unset(CELLRT_SPU_PROGRAM_SANITIZE_FLAGS)

add_executable(cellrt_race_tests ${CMAKE_SOURCE_DIR}/tests/test_main.cpp
               dma_race_checker_test.cpp race_check_test.cpp saxpy_race_test.cpp render_race_test.cpp race_cli_test.cpp
               ${CMAKE_SOURCE_DIR}/tests/cli/cli_runner.cpp)
target_include_directories(cellrt_race_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(cellrt_race_tests PRIVATE CELLRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(cellrt_race_tests PRIVATE cellrt_tracer cellrt_host GTest::gtest GTest::gmock ${CMAKE_DL_LIBS})
add_dependencies(cellrt_race_tests race_kinds_spu saxpy_races_spu render_spu_no_output_wait render_spu cellrt)
gtest_discover_tests(cellrt_race_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
