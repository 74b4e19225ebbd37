# The ray tracer: PPE-side scene model, KD-tree build, scene blob, reference renderer, image
# output and the render job (library cellrt_tracer), and the SPU render program (render_spu),
# whose shared code lives in tracer/shared/ and is used by both.

add_library(cellrt_tracer STATIC
  bounded_file.cpp
  builtin_scenes.cpp
  cli_options.cpp
  image.cpp
  image_metrics.cpp
  kdtree_build.cpp
  kdtree_events.cpp
  kdtree_stats.cpp
  mailbox_dispatch.cpp
  mesh_obj.cpp
  ppe_render.cpp
  reference_renderer.cpp
  render_job.cpp
  scene_analysis.cpp
  screen_coverage.cpp
  render_report.cpp
  scene.cpp
  scene_blob.cpp
  scene_file.cpp)
target_include_directories(cellrt_tracer PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(cellrt_tracer PUBLIC cellrt_host)
if(CELLRT_WITH_PNG)  # off in the ppc64 cross build (tracer/image.cpp: PFM only)
  target_link_libraries(cellrt_tracer PUBLIC PNG::PNG)
endif()
target_compile_definitions(cellrt_tracer PRIVATE CELLRT_WITH_PNG=$<BOOL:${CELLRT_WITH_PNG}>)
# OBJ meshes: Debian's libtinyobjloader-dev (scripts/install-deps.sh), the float build.
find_package(tinyobjloader QUIET)
if(TARGET tinyobjloader::tinyobjloader)
  target_link_libraries(cellrt_tracer PRIVATE tinyobjloader::tinyobjloader)
elseif(CMAKE_CROSSCOMPILING AND EXISTS /usr/include/tiny_obj_loader.h)
  # The ppc64 cross build: Debian ships tinyobjloader's compiled library for the host only, but
  # its header is the whole library (single-header form), so the same package's source is
  # compiled here for the target (float build, as Debian's library).
  file(COPY /usr/include/tiny_obj_loader.h DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/tinyobjloader)
  target_include_directories(cellrt_tracer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/tinyobjloader)
  target_sources(cellrt_tracer PRIVATE tinyobjloader_implementation.cpp)
  set_source_files_properties(tinyobjloader_implementation.cpp PROPERTIES COMPILE_OPTIONS "-w")
else()
  message(FATAL_ERROR "tinyobjloader not found: install libtinyobjloader-dev (scripts/install-deps.sh)")
endif()

# The SPU render program: a shared object loaded once per SPE (see cmake/CellrtSpuProgram.cmake).
# Under ASan its timed and checked builds also go without global redzones (the timed image
# with them: 197 KB; without: 173 KB), so that a scene fits beside it; global overflows in it
# are left to its native build's UBSan object-size checks (cmake/CellrtSpuProgram.cmake).
set(CELLRT_SPU_PROGRAM_SANITIZE_FLAGS -mllvm -asan-globals=0)
cellrt_add_spu_program(render_spu SOURCES spu/render_spu.cpp)
unset(CELLRT_SPU_PROGRAM_SANITIZE_FLAGS)
# The native build's relative relocations packed (DT_RELR, glibc 2.36): what the loader maps
# counts against the 256 KB LS, and under -fsanitize=undefined every check site's descriptor
# needs one (53 KB of .rela.dyn for this program), which left no LS for a scene.
target_link_options(render_spu PRIVATE LINKER:-z,pack-relative-relocs)
if(CELLRT_SANITIZE)
  # Under ASan+UBSan the native (g++) build of the render program outgrew the 256 KB LS
  # (300 KB): ASan's checks as calls instead of inline shadow tests, and no global redzones,
  # as the timed and checked builds do (cmake/CellrtSpuProgram.cmake). UBSan stays.
  # With the ray packets on (256,960 bytes) also no use-after-scope poisoning (stack redzones
  # stay; the packet functions' many small stack arrays: 203,840 without it) and no UBSan null
  # and alignment checks (one per reference bound and pointer used; 175,424 without both, 200,000
  # without one of them), so the 48 KB brute-force blob of tests/tracer/machine_render_test.cpp
  # still fits beside it. The same tracer/shared code keeps every UBSan check in the host test
  # binaries (packet_test, the PPE render), and a null dereference still stops the run (ASan's
  # SEGV report).
  target_compile_options(render_spu PRIVATE --param=asan-instrumentation-with-call-threshold=0 --param=asan-globals=0
                         -fno-sanitize-address-use-after-scope -fno-sanitize=alignment,null)
endif()
# Whatever links the tracer runs the render program: build it alongside.
add_dependencies(cellrt_tracer render_spu)
