# cellrt_add_spu_program(<name> SOURCES <files...> [INCLUDES <dirs...>] [DEFINES <defs...>]
#                        [OPTIONS <flags...>] [CXX_FORCE_INCLUDES <headers...>]
#                        [UNTIMED_SOURCES <files...>])
#
# SOURCES are C++ or C (gnu11), one language per program. DEFINES and OPTIONS apply to every
# source of both builds; CXX_FORCE_INCLUDES to the C++ ones (-include). UNTIMED_SOURCES are
# start-up glue (e.g. the SDK's crt0-like entry, spe_runtime/sdk/cellrt_sdk_spu_entry.c): they
# are part of both builds but the timing pass does not instrument them, so the timed module
# keeps exactly one instrumented translation unit (the pass gives each module one block table).
#
# Builds an SPU program three times, as shared objects that every SPE maps a private copy of:
#   lib<name>.so        the native build (the project's compiler, g++): what the threads
#                       backend runs by default, at full host speed;
#   lib<name>.timed.so  the timed build: clang++-16 with the SPU timing pass
#                       (tools/spu_timing_pass, docs/spu-timing.md), which adds each basic
#                       block's estimated SPU cycles to the module's `cellrt_spu_cycles`. The sim
#                       backend loads it by default; the threads backend on request.
#   lib<name>.checked.so  the checked build: the timed build plus the LS access check pass
#                       (every load and store checked against the DMAs in flight), which the
#                       backends load for the DMA race checker (--check races, docs/debugging.md).
# Both follow the same SPU rules, enforced at build time:
#   - no exceptions, no RTTI (-fno-exceptions -fno-rtti);
#   - references to the program's own globals bind inside the object (-Bsymbolic), so each
#     SPE's copy uses its own globals;
#   - after linking, check_spu_imports.cmake allows only the C memory primitives, libm and
#     compiler/sanitizer helpers as imports: the heap, exceptions, iostreams, the C++ library,
#     stdio, host time, threads and SystemC all fail the build.
# The timed build is compiled with -O2 -fno-vectorize -fno-slp-vectorize (only the program's
# explicit vectors are vectors, as spu-gcc would see them) and -gline-tables-only (the pass
# records each block's source line for --spu-profile). A program of several sources is compiled
# for the timed build as one translation unit (a generated file including them all), because
# the pass gives each module one block table.

# Where cellrt's headers (spe_runtime/, host/, ...) and these scripts are: the source tree, or
# an installed prefix, whose cellrtConfig.cmake sets CELLRT_INCLUDE_DIR before including this.
if(NOT DEFINED CELLRT_INCLUDE_DIR)
  get_filename_component(CELLRT_INCLUDE_DIR ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
endif()
set(CELLRT_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})

# Flags both builds share: the SPU rules.
set(CELLRT_SPU_COMPILE_FLAGS -fno-exceptions -funwind-tables -fvisibility=hidden)
set(CELLRT_SPU_CXX_COMPILE_FLAGS -fno-rtti -fvisibility-inlines-hidden)

# The compiler of the timed builds: the pass is an LLVM 16 plugin, so clang++-16 exactly.
# A build without LLVM (CELLRT_WITH_LLVM=OFF, e.g. the ppc64 cross build) has the native build
# only: what the threads backend runs by default.
if(NOT DEFINED CELLRT_SPU_TIMED_BUILDS)
  if((DEFINED CELLRT_WITH_LLVM AND NOT CELLRT_WITH_LLVM) OR CELLRT_SPU_CXX)
    set(CELLRT_SPU_TIMED_BUILDS OFF)
  else()
    set(CELLRT_SPU_TIMED_BUILDS ON)
  endif()
endif()
if(CELLRT_SPU_TIMED_BUILDS)
  find_program(CELLRT_SPU_CLANGXX NAMES clang++-16 DOC "clang++ that loads the SPU timing pass")
  find_program(CELLRT_SPU_CLANG NAMES clang-16 DOC "clang that loads the SPU timing pass (C sources)")
endif()
if(CELLRT_SPU_TIMED_BUILDS AND NOT CELLRT_SPU_CLANGXX)
  message(FATAL_ERROR "clang++-16 not found: SPU programs are timed by an LLVM 16 pass "
                      "(bash scripts/install-deps.sh installs clang-16 and llvm-16-dev)")
endif()
# Sanitizer flags of the timed builds in the CELLRT_SANITIZE configuration (see
# docs/architecture.md, "The sanitizer configuration"): AddressSanitizer only. clang's UBSan
# adds so much static data (a type descriptor and source location per check) that the render
# program's timed image grows from 140 KB (ASan) to 254 KB, more than the 256 KB local store
# holds with a stack and a scene; UBSan checks the same sources in the native (g++) build.
set(CELLRT_SPU_TIMED_SANITIZE_FLAGS -fsanitize=address -fno-omit-frame-pointer)
# Compile-only, for the timed and the checked builds alike: ASan's checks as calls
# (__asan_loadN/__asan_storeN) instead of inline shadow tests. With them inline the render
# program's timed image reached 225 KB (4 KB of LS left for a scene) once the tracer gained
# triangles, the software cache and supersampling. It does not change the IR the timing pass
# sees (its per-block dump is identical), so the simulated cycles are the same. A program may
# add more in CELLRT_SPU_PROGRAM_SANITIZE_FLAGS, set around its cellrt_add_spu_program call
# (render_spu drops its global redzones: tracer/CMakeLists.txt).
set(CELLRT_SPU_SANITIZE_COMPILE_FLAGS -mllvm -asan-instrumentation-with-call-threshold=0)
# The checked build's (the DMA race checker's) in the same configuration: still ASan, so that
# clang optimises the code exactly as in the timed build (functions marked sanitize_address are
# optimised differently before the timing pass runs, and the race tests assert the same
# simulated cycles with and without the checker), but with none of ASan's load, store and stack
# instrumentation and without its global redzones and registration: the checked build is the
# race checker's, and ASan checks the same sources in the timed and native builds. With ASan's
# checks (as calls) the render program's checked image was 245,608 bytes once its ray packets
# were on, more than the 256 KB LS less the 32 KB stack holds with a scene; without them
# 200,424 (docs/architecture.md, "The sanitizer configuration").
set(CELLRT_SPU_CHECKED_SANITIZE_FLAGS ${CELLRT_SPU_TIMED_SANITIZE_FLAGS} ${CELLRT_SPU_SANITIZE_COMPILE_FLAGS}
    -mllvm -asan-globals=0 -mllvm -asan-instrument-reads=0 -mllvm -asan-instrument-writes=0 -mllvm -asan-stack=0)

function(cellrt_add_spu_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;DEFINES;OPTIONS;CXX_FORCE_INCLUDES;UNTIMED_SOURCES" ${ARGN})
  if(CELLRT_SPU_CXX)  # a real SPU toolchain (cmake/toolchains/ibm-sdk-3.1.cmake, ps3-linux-cross.cmake)
    cellrt_add_native_spu_program(${name} ${ARGN})
    return()
  endif()
  # --- The native build ---
  add_library(${name} MODULE ${ARG_SOURCES} ${ARG_UNTIMED_SOURCES})
  target_include_directories(${name} PRIVATE ${CELLRT_INCLUDE_DIR} ${ARG_INCLUDES})
  # -g: line tables with inlining (as the timed build's -gline-tables-only), so reports can name a
  # source line and gdb can break on one (docs/debugging.md).
  target_compile_options(${name} PRIVATE ${CELLRT_SPU_COMPILE_FLAGS} -g
                         "$<$<COMPILE_LANGUAGE:CXX>:${CELLRT_SPU_CXX_COMPILE_FLAGS}>" ${ARG_OPTIONS})
  foreach(header ${ARG_CXX_FORCE_INCLUDES})
    target_compile_options(${name} PRIVATE "SHELL:$<$<COMPILE_LANGUAGE:CXX>:-include ${header}>")
  endforeach()
  if(ARG_DEFINES)
    target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  endif()
  set_target_properties(${name} PROPERTIES C_STANDARD 11 C_EXTENSIONS ON C_STANDARD_REQUIRED ON)
  target_link_options(${name} PRIVATE -Wl,-Bsymbolic)
  if(NOT CELLRT_SANITIZE)
    # Every symbol must resolve now (against libc/libm only); sanitizer runtimes come from the
    # executable, so this check is left to the import scan in those builds.
    target_link_options(${name} PRIVATE -Wl,-z,defs)
  endif()
  target_link_libraries(${name} PRIVATE m)
  set_target_properties(${name} PROPERTIES PREFIX "lib" SUFFIX ".so")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DSPU_PROGRAM=$<TARGET_FILE:${name}> -DNM=${CMAKE_NM}
            -P ${CELLRT_CMAKE_DIR}/check_spu_imports.cmake
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY CELLRT_SPU_PROGRAMS ${name})

  if(NOT CELLRT_SPU_TIMED_BUILDS)
    return()
  endif()
  # --- The timed build ---
  cellrt_add_timed_spu_module(${name} SOURCES ${ARG_SOURCES} INCLUDES ${ARG_INCLUDES} DEFINES ${ARG_DEFINES}
                              OPTIONS ${ARG_OPTIONS} CXX_FORCE_INCLUDES ${ARG_CXX_FORCE_INCLUDES}
                              UNTIMED_SOURCES ${ARG_UNTIMED_SOURCES})
  # --- The checked build (the DMA race checker's: timed, plus every LS access checked) ---
  cellrt_add_timed_spu_module(${name} CHECKED SOURCES ${ARG_SOURCES} INCLUDES ${ARG_INCLUDES} DEFINES ${ARG_DEFINES}
                              OPTIONS ${ARG_OPTIONS} CXX_FORCE_INCLUDES ${ARG_CXX_FORCE_INCLUDES}
                              UNTIMED_SOURCES ${ARG_UNTIMED_SOURCES})
  # Whoever depends on the program (the tests, the tracer, `cellrt`) gets all three builds.
  add_dependencies(${name} ${name}_timed ${name}_checked)
endfunction()

# The timed build of SPU program <name>: a custom command, because CMake has one C++ compiler
# per project and the rest of the project stays on g++.
# With CHECKED, the checked build instead: lib<name>.checked.so, the same timed code with the
# LS access check pass run after the timing pass (tools/spu_timing_pass/LsAccessCheckPass.h,
# -mllvm -cellrt-ls-access-check, which needs the plugin loaded early with -fplugin=), what
# the DMA race checker loads (docs/debugging.md, "DMA races").
function(cellrt_add_timed_spu_module name)
  cmake_parse_arguments(ARG "CHECKED" "" "SOURCES;INCLUDES;DEFINES;OPTIONS;CXX_FORCE_INCLUDES;UNTIMED_SOURCES" ${ARGN})
  if(NOT CELLRT_SPU_CLANGXX OR NOT CELLRT_SPU_TIMING_PASS)
    message(FATAL_ERROR "cellrt_add_spu_program(${name}): the SPU timing pass is not configured "
                        "(tools/spu_timing_pass must be added before any SPU program)")
  endif()
  set(build timed)
  set(pass_flags -fpass-plugin=${CELLRT_SPU_TIMING_PASS})
  if(ARG_CHECKED)
    set(build checked)
    list(APPEND pass_flags -fplugin=${CELLRT_SPU_TIMING_PASS} -mllvm -cellrt-ls-access-check)
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name}.${build})
  # Next to the native build (whose default is the current binary directory).
  set(output_dir ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
  if(NOT output_dir)
    set(output_dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set(output ${output_dir}/lib${name}.${build}.so)

  set(sources "")
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${abs})
  endforeach()
  # One language per program: the instrumented sources become one translation unit.
  set(language "")
  foreach(src ${sources})
    if(src MATCHES "\\.c$")
      set(this C)
    else()
      set(this CXX)
    endif()
    if(language AND NOT language STREQUAL this)
      message(FATAL_ERROR "cellrt_add_spu_program(${name}): SOURCES mix C and C++; the timed build "
                          "compiles them as one translation unit, so give a program sources of one "
                          "language (start-up glue may go in UNTIMED_SOURCES)")
    endif()
    set(language ${this})
  endforeach()
  list(LENGTH sources n_sources)
  if(n_sources EQUAL 1)
    set(tu ${sources})
  else()
    if(language STREQUAL "C")
      set(tu ${dir}/${name}_unity.c)
    else()
      set(tu ${dir}/${name}_unity.cpp)
    endif()
    set(text "// Generated by cellrt_add_spu_program: the timed build is one translation unit.\n")
    foreach(src ${sources})
      string(APPEND text "#include \"${src}\"\n")
    endforeach()
    file(MAKE_DIRECTORY ${dir})
    file(CONFIGURE OUTPUT ${tu} CONTENT "${text}")
  endif()

  set(includes -I${CELLRT_INCLUDE_DIR})
  foreach(inc ${ARG_INCLUDES})
    get_filename_component(abs ${inc} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND includes -I${abs})
  endforeach()
  set(warnings -Wall -Wextra -Wpedantic -Wshadow)
  if(CELLRT_WERROR)
    list(APPEND warnings -Werror)
  endif()
  set(sanitize "")
  set(link_sanitize "")
  if(CELLRT_SANITIZE)
    set(link_sanitize ${CELLRT_SPU_TIMED_SANITIZE_FLAGS})
    # The timed module is sanitized too, by clang; its runtime calls resolve against the
    # executable's (g++'s) libasan/libubsan, which the loader finds already mapped. See
    # docs/architecture.md ("The sanitizer configuration").
    set(sanitize ${CELLRT_SPU_TIMED_SANITIZE_FLAGS} ${CELLRT_SPU_SANITIZE_COMPILE_FLAGS})
    if(ARG_CHECKED)
      set(sanitize ${CELLRT_SPU_CHECKED_SANITIZE_FLAGS})
    endif()
    list(APPEND sanitize ${CELLRT_SPU_PROGRAM_SANITIZE_FLAGS})
  endif()
  set(defines "")
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    set(defines -DNDEBUG)  # as the native build
  endif()
  foreach(def ${ARG_DEFINES})
    list(APPEND defines -D${def})
  endforeach()
  set(cxx_includes "")
  foreach(header ${ARG_CXX_FORCE_INCLUDES})
    list(APPEND cxx_includes -include ${header})
  endforeach()
  # The compiler and flags of each language.
  set(c_command ${CELLRT_SPU_CLANG} -std=gnu11)
  set(cxx_command ${CELLRT_SPU_CLANGXX} -std=c++17 -Wnon-virtual-dtor ${CELLRT_SPU_CXX_COMPILE_FLAGS} ${cxx_includes})
  set(common -O2 -fno-vectorize -fno-slp-vectorize -gline-tables-only -fPIC ${CELLRT_SPU_COMPILE_FLAGS}
      ${warnings} ${defines} ${ARG_OPTIONS} ${sanitize} ${includes})
  if(language STREQUAL "C")
    if(NOT CELLRT_SPU_CLANG)
      message(FATAL_ERROR "cellrt_add_spu_program(${name}): clang-16 not found for its C sources")
    endif()
    set(compile ${c_command})
  else()
    set(compile ${cxx_command})
  endif()
  set(object ${dir}/${name}.o)
  set(pass_target "")
  if(TARGET cellrt_spu_timing_pass)  # in the source tree: rebuild when the pass changes
    set(pass_target cellrt_spu_timing_pass)
  endif()
  add_custom_command(
    OUTPUT ${object}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${compile} ${common} ${pass_flags} -MD -MF ${object}.d -c ${tu} -o ${object}
    DEPENDS ${tu} ${sources} ${CELLRT_SPU_TIMING_PASS} ${pass_target}
    DEPFILE ${object}.d
    COMMENT "Building the ${build} SPU module ${name} (clang-16 + SPU timing pass)"
    VERBATIM)
  # Start-up glue: the same compiler and flags, without the pass.
  set(objects ${object})
  set(index 0)
  foreach(src ${ARG_UNTIMED_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    if(abs MATCHES "\\.c$")
      set(glue_compile ${c_command})
    else()
      set(glue_compile ${cxx_command})
    endif()
    set(glue ${dir}/${name}.untimed${index}.o)
    math(EXPR index "${index} + 1")
    add_custom_command(
      OUTPUT ${glue}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
      COMMAND ${glue_compile} ${common} -MD -MF ${glue}.d -c ${abs} -o ${glue}
      DEPENDS ${abs}
      DEPFILE ${glue}.d
      COMMENT "Building the untimed start-up code of SPU module ${name}"
      VERBATIM)
    list(APPEND objects ${glue})
  endforeach()
  set(link_defs -Wl,-z,defs)
  if(CELLRT_SANITIZE)
    set(link_defs "")
  endif()
  # Relative relocations packed (DT_RELR, glibc 2.36), in the timed and the checked build, as
  # render_spu's native build does: each of the timing pass's and the checker's site records
  # points at its file and function names, one .rela.dyn entry (24 B) each unpacked — 49 KB of
  # render_spu's timed image, which the LS budget counts as image and which left no LS for a
  # scene. The relocations are the host loader's bookkeeping, not SPU code.
  set(link_relr -Wl,-z,pack-relative-relocs)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CELLRT_SPU_CLANGXX} -shared -fPIC ${link_sanitize} -Wl,-Bsymbolic ${link_defs} ${link_relr}
            ${objects} -o ${output} -lm
    COMMAND ${CMAKE_COMMAND} -DSPU_PROGRAM=${output} -DNM=${CMAKE_NM} -DREQUIRE_TIMING=ON
            -P ${CELLRT_CMAKE_DIR}/check_spu_imports.cmake
    DEPENDS ${objects} ${CELLRT_CMAKE_DIR}/check_spu_imports.cmake
    COMMENT "Linking the ${build} SPU module lib${name}.${build}.so"
    VERBATIM)
  add_custom_target(${name}_${build} DEPENDS ${output})
endfunction()

# The native branch: with a real SPU toolchain (CELLRT_SPU_CC / CELLRT_SPU_CXX and
# CELLRT_PPU_EMBEDSPU, set by cmake/toolchains/ibm-sdk-3.1.cmake or ps3-linux-cross.cmake),
# cellrt_add_spu_program(<name> ...) builds the SPU program as a real SPU ELF, <name>.elf next to
# the PPE executables (what spe_image_open loads), and embeds it with ppu-embedspu as the object
# <name>.embed.o defining `spe_program_handle_t <name>` (what cellrt_add_sdk_program's EMBED links).
# Target <name> builds both. The same sources as the other builds: under __SPU__ (spu-gcc defines
# it) the runtime headers are the SDK's spu_mfcio.h and spu_intrinsics.h; no timing pass, no
# shared object, no import check (spu-gcc links against newlib and the SPU's own crt0).
function(cellrt_add_native_spu_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;DEFINES;OPTIONS;CXX_FORCE_INCLUDES;UNTIMED_SOURCES" ${ARGN})
  if(NOT CELLRT_SPU_CC OR NOT CELLRT_PPU_EMBEDSPU)
    message(FATAL_ERROR "cellrt_add_spu_program(${name}): a native SPU build needs CELLRT_SPU_CC, CELLRT_SPU_CXX "
                        "and CELLRT_PPU_EMBEDSPU (cmake/toolchains/ibm-sdk-3.1.cmake sets them)")
  endif()
  set(output_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  if(NOT output_dir)
    set(output_dir ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  set(elf ${output_dir}/${name}.elf)
  set(embed ${CMAKE_CURRENT_BINARY_DIR}/${name}.embed.o)
  set(sources "")
  set(compiler ${CELLRT_SPU_CC})
  set(language_flags -std=gnu11)
  foreach(src ${ARG_SOURCES} ${ARG_UNTIMED_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND sources ${abs})
    if(NOT abs MATCHES "\\.c$")
      set(compiler ${CELLRT_SPU_CXX})
      set(language_flags -std=gnu++17 -fno-exceptions -fno-rtti)
    endif()
  endforeach()
  set(flags -O3 -Wall -Wextra -I${CELLRT_INCLUDE_DIR})
  if(CELLRT_WERROR)
    list(APPEND flags -Werror)
  endif()
  foreach(inc ${ARG_INCLUDES})
    get_filename_component(abs ${inc} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND flags -I${abs})
  endforeach()
  foreach(def ${ARG_DEFINES})
    list(APPEND flags -D${def})
  endforeach()
  if(compiler STREQUAL "${CELLRT_SPU_CXX}")
    foreach(header ${ARG_CXX_FORCE_INCLUDES})
      list(APPEND flags -include ${header})
    endforeach()
  endif()
  add_custom_command(
    OUTPUT ${elf}
    COMMAND ${compiler} ${language_flags} ${flags} ${ARG_OPTIONS} ${sources} -o ${elf} -lm
    DEPENDS ${sources}
    COMMENT "Building the SPU program ${name}.elf (${compiler})"
    VERBATIM)
  add_custom_command(
    OUTPUT ${embed}
    COMMAND ${CELLRT_PPU_EMBEDSPU} ${CELLRT_EMBEDSPU_FLAGS} ${name} ${elf} ${embed}
    DEPENDS ${elf}
    COMMENT "Embedding ${name}.elf as spe_program_handle_t ${name} (${CELLRT_PPU_EMBEDSPU})"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${elf} ${embed})
  set_property(GLOBAL PROPERTY CELLRT_SPU_EMBED_OBJECT_${name} ${embed})
  set_property(GLOBAL APPEND PROPERTY CELLRT_SPU_PROGRAMS ${name})
endfunction()
