cmake_minimum_required(VERSION 3.20)
project(cgem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGEM_BUILD_TESTS "Build the unit tests" ON)
option(CGEM_WERROR "Treat warnings as errors" OFF)
option(CGEM_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# pkg-config rather than the CMake packages: Debian's OpenImageIOConfig.cmake
# names /usr/include/opencv4 (absent without libopencv-dev), and yaml-cpp's
# target name differs between versions.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm CONFIG QUIET)
if(NOT TARGET glm::glm)
  # Debian's libglm-dev ships glmConfig.cmake under share/; fall back to the header path.
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE ${GLM_INCLUDE_DIR})
endif()

function(cgem_warnings target)
  # Draw-list primitives are plain aggregates whose trailing members have
  # defaults on purpose (an arrow's end-on mark, a label's placement), so a
  # brace list that stops early is intended, not a slip.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
  # Implicit narrowing and sign changes, and a name hiding another, are where
  # index and pixel arithmetic goes quietly wrong: each is spelled out instead.
  target_compile_options(${target} PRIVATE -Wshadow -Wconversion -Wsign-conversion)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
    # GCC 12's -Wrestrict misfires inside libstdc++'s std::string operator+ at -O2
    # (GCC bug 105329); it flags correct code, so it is off for GCC 12 and later.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(CGEM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One static library per layer, so the dependency rules of the architecture are
# enforced by the linker: math knows nothing of GL or FFmpeg, the renderer nothing
# of files, the encoder nothing of scenes.
function(cgem_module name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  cgem_library(${name} ${sources})
endfunction()

# A layer's library from the files given (a folder split in two by what it links).
function(cgem_library name)
  add_library(cgem_${name} STATIC ${ARGN})
  target_include_directories(cgem_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(cgem_${name} PUBLIC GLM_FORCE_XYZW_ONLY)
  cgem_warnings(cgem_${name})
endfunction()

cgem_module(core)
target_link_libraries(cgem_core PUBLIC glm::glm)

cgem_module(math)
target_link_libraries(cgem_math PUBLIC cgem_core glm::glm)

cgem_module(text)
target_link_libraries(cgem_text PUBLIC cgem_core PRIVATE PkgConfig::FREETYPE)

cgem_module(scene)
target_link_libraries(cgem_scene PUBLIC cgem_core cgem_math PRIVATE cgem_text PkgConfig::YAMLCPP)
# Object kinds register by file: src/scene/objects/kinds/NAME.cpp defines
# kind_NAME(), and the list of them is generated here, so a new kind is one file.
file(GLOB cgem_kind_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/scene/objects/kinds/*.cpp)
list(SORT cgem_kind_files)
set(cgem_kind_decl "")
set(cgem_kind_list "")
foreach(kind_file ${cgem_kind_files})
  get_filename_component(kind_name ${kind_file} NAME_WE)
  string(APPEND cgem_kind_decl "const KindSpec& kind_${kind_name}();\n")
  string(APPEND cgem_kind_list "&kind_${kind_name}(),\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/scene/registered_kinds_decl.inc CONTENT "${cgem_kind_decl}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/scene/registered_kinds_list.inc CONTENT "${cgem_kind_list}")
target_include_directories(cgem_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The render layer's CPU half (overlays, label placement, marks, projection,
# tessellation, the work budget), which check and lint use without GL.
cgem_module(render)
target_link_libraries(cgem_render PUBLIC cgem_core cgem_math cgem_text)
# The GL renderer, the only library that links OSMesa.
cgem_module(gl)
target_link_libraries(cgem_gl PUBLIC cgem_render PRIVATE PkgConfig::OSMESA)

cgem_module(encode)
target_link_libraries(cgem_encode PUBLIC cgem_core PRIVATE PkgConfig::FFMPEG)

# Still images: src/imageio/ is what the rest calls, loading the plugin
# (src/imageio_plugin/, cgem-imageio.so) on first use. OpenImageIO brings ~120
# shared libraries, whose loading was most of a render's start (0.5 s): only
# the plugin links it, so cgem-media loads it when a still or sheet is first
# written, never at start.
cgem_module(imageio)
target_link_libraries(cgem_imageio PUBLIC cgem_core PRIVATE ${CMAKE_DL_LIBS})
file(GLOB cgem_imageio_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/imageio_plugin/*.cpp)
add_library(cgem-imageio MODULE ${cgem_imageio_plugin_sources})
set_target_properties(cgem-imageio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(cgem-imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cgem-imageio PRIVATE cgem_core PkgConfig::OIIO)
set_target_properties(cgem_core PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the plugin
cgem_warnings(cgem-imageio)

# cgem build's parts: SHA-256 (Nettle), the manifest (nlohmann/json, which
# reports where a malformed file goes wrong), fingerprints, child processes.
cgem_module(build)
target_link_libraries(cgem_build PUBLIC cgem_core PRIVATE PkgConfig::NETTLE nlohmann_json::nlohmann_json)

cgem_module(sheet)
target_link_libraries(cgem_sheet PUBLIC cgem_core cgem_text)

cgem_module(lint)
target_link_libraries(cgem_lint PUBLIC cgem_core cgem_render cgem_text)

# The application: what every front end needs between the command line and
# the libraries (the frame options, the frames of a scene as drawn, what a
# render's frames are of, a video render's session, cgem build's plan and
# its run). The light binary uses its light parts alone (see --as-needed below).
cgem_module(app)
target_link_libraries(cgem_app PUBLIC cgem_core cgem_scene cgem_render cgem_text cgem_build cgem_encode PRIVATE cgem_gl)

# The command line: src/cli/ the light commands, src/cli_media/ the media
# ones that need GL, FFmpeg and OpenImageIO (which is which:
# src/cli/command_table.cpp).
cgem_module(cli)
target_link_libraries(cgem_cli PUBLIC cgem_app cgem_core cgem_math cgem_scene cgem_render cgem_lint)
cgem_module(cli_media)
target_link_libraries(cgem_cli_media PUBLIC cgem_cli cgem_gl cgem_encode cgem_imageio cgem_sheet cgem_build)

if(CGEM_FUZZ)
  add_executable(fuzz_scene tests/fuzz/scene_fuzzer.cpp)
  target_link_libraries(fuzz_scene PRIVATE cgem_scene cgem_render)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_markup tests/fuzz/markup_fuzzer.cpp)
  target_link_libraries(fuzz_markup PRIVATE cgem_scene cgem_text)
  target_link_options(fuzz_markup PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_math tests/fuzz/math_fuzzer.cpp)
  target_link_libraries(fuzz_math PRIVATE cgem_text)
  target_link_options(fuzz_math PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_manifest tests/fuzz/manifest_fuzzer.cpp)
  target_link_libraries(fuzz_manifest PRIVATE cgem_build)
  target_link_options(fuzz_manifest PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_concat tests/fuzz/concat_fuzzer.cpp)
  target_link_libraries(fuzz_concat PRIVATE cgem_encode)
  target_link_options(fuzz_concat PRIVATE -fsanitize=fuzzer)
endif()

# `cgem` is light: it runs the light commands of src/cli/command_table.cpp
# itself, loading no GL, codec or image library, and hands the media ones
# and the full help to `cgem-media` beside it (the same command line, exec'd).
add_executable(cgem src/main.cpp)
target_link_libraries(cgem PRIVATE cgem_cli)
# cgem_app's media parts (cgem build) link FFmpeg; the light commands use
# none of them, so none of FFmpeg may be loaded for them (the light binary's
# ldd is tested: cli.CliBinary.TheLightBinaryLoadsNoGlCodecOrImageLibrary).
target_link_options(cgem PRIVATE -Wl,--as-needed)
cgem_warnings(cgem)
add_executable(cgem-media src/media_main.cpp)
target_link_libraries(cgem-media PRIVATE cgem_cli_media)
cgem_warnings(cgem-media)
add_dependencies(cgem cgem-media)  # one is no use without the other
add_dependencies(cgem-media cgem-imageio)  # nor stills without their plugin

if(CGEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # tests/support/: the helpers the tests of every layer share (a scratch
  # folder, whole-file reads and writes, a shell command run), linked by each
  # test binary; and cgem's command line run in process, for tests/cli/.
  add_library(cgem_test_support STATIC tests/support/temp_dir.cpp tests/support/files.cpp
              tests/support/process_run.cpp)
  target_include_directories(cgem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(cgem_test_support PUBLIC GTest::gtest)
  cgem_warnings(cgem_test_support)
  add_library(cgem_test_cli_run STATIC tests/support/cli_run.cpp)
  target_link_libraries(cgem_test_cli_run PUBLIC cgem_test_support cgem_cli_media)
  cgem_warnings(cgem_test_cli_run)
  # One test binary per layer. Labels: "unit" (in process, the quick lane:
  # scripts/test-quick.sh), "cli" (the command line, each test running cgem),
  # "slow" (whole-lesson scripts), "system" (daemons started as root:
  # scripts/test-system.sh).
  function(cgem_tests name)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${name}/*.cpp)
    if(NOT sources)
      message(WARNING "no tests in tests/${name}")
      return()
    endif()
    add_executable(test_${name} ${sources})
    target_link_libraries(test_${name} PRIVATE ${ARGN} cgem_test_support GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE
      CGEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      CGEM_BINARY="$<TARGET_FILE:cgem>")
    cgem_warnings(test_${name})
    if("cgem_imageio" IN_LIST ARGN)
      add_dependencies(test_${name} cgem-imageio)  # image files go through the plugin
    endif()
    if(name STREQUAL "cli")
      set(label cli)
    else()
      set(label unit)
    endif()
    gtest_discover_tests(test_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  endfunction()
  cgem_tests(core cgem_core)
  cgem_tests(math cgem_math)
  cgem_tests(scene cgem_scene)
  cgem_tests(text cgem_text cgem_imageio)
  cgem_tests(render cgem_gl cgem_scene cgem_imageio)
  cgem_tests(encode cgem_encode PkgConfig::FFMPEG)
  cgem_tests(lint cgem_lint cgem_scene)
  cgem_tests(app cgem_app)
  # OpenImageIO too: its own resize is the reference the sheet's resample is held to.
  cgem_tests(sheet cgem_sheet cgem_imageio PkgConfig::OIIO)
  cgem_tests(cli cgem_cli_media cgem_test_cli_run cgem_imageio PkgConfig::FFMPEG)
  # The CLI tests decode what a render wrote with the encode tests' decoder.
  target_sources(test_cli PRIVATE tests/encode/video_test_support.cpp)
  target_include_directories(test_cli PRIVATE tests/encode)
  add_dependencies(test_cli cgem)
  # Every scene in scenes/ is projectable unedited: a clean layout lint at 16:9
  # and at 4:3 (the AVI sets render at 640x480).
  file(GLOB cgem_lesson_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.yaml)
  foreach(scene ${cgem_lesson_scenes})
    get_filename_component(scene_name ${scene} NAME_WE)
    add_test(NAME lint.scene.${scene_name} COMMAND cgem lint ${scene} --size 1280x720 --size 640x480)
    set_tests_properties(lint.scene.${scene_name} PROPERTIES LABELS cli)
  endforeach()
  # The layering at the include level: a library includes only what it
  # links, and no header reaches a library's private third-party headers.
  add_test(NAME layers.includes COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/layers/check_layers.py
           ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(layers.includes PROPERTIES LABELS unit)
  # Golden frame hashes of the lesson (FFmpeg's FATE habit): any changed
  # pixel fails, naming the frames; scripts/frame-hashes.sh --update when
  # pictures are meant to change. Skipped (77) on another Mesa/CPU.
  add_test(NAME golden.frames COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/golden/golden_frames_test.sh
           ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(golden.frames PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
  # The installed layout and the .deb (no system changes; scripts/test-package.sh installs it with apt).
  add_test(NAME install.prefix_and_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_test.sh ${CMAKE_BINARY_DIR})
  # Every lesson animation in 3 parts through render-parallel.sh and concat = the single render.
  add_test(NAME chunks.lesson COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/chunks/chunks_test.sh $<TARGET_FILE:cgem> ${CMAKE_CURRENT_SOURCE_DIR})
  # The gallery page in headless Chromium, served from a scratch cgem build.
  add_test(NAME gallery.chromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/gallery/gallery_test.sh $<TARGET_FILE:cgem>)
  set_tests_properties(install.prefix_and_deb chunks.lesson gallery.chromium PROPERTIES LABELS slow)
  # The real distributed engines: a one-node Slurm and an sshd, started by
  # the tests (root; scripts/test-system.sh installs them and runs these).
  # Label "system": not in the normal lanes (ctest -LE system).
  foreach(engine slurm ssh)
    add_test(NAME system.${engine} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/system/${engine}_test.sh
             ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(system.${engine} PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 600)
  endforeach()
endif()

# ---- install and package ---------------------------------------------------
# bin/cgem, and beside it in libexec/cgem/ what it hands media commands to
# (cgem-media) and the image plugin: where core/helper_paths looks from an
# installed bin/. The lesson's scenes and the scene language's page go to
# share/cgem/scenes/. Label fonts are Debian's fonts-stix (a dependency).
include(GNUInstallDirs)
install(TARGETS cgem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cgem-media RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/cgem)
install(TARGETS cgem-imageio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/cgem)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgem/scenes
        FILES_MATCHING PATTERN "*.yaml" PATTERN "README.md")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md")

# `cpack -G DEB` in the build directory: a .deb whose Depends dpkg-shlibdeps
# computes from the binaries (so apt installs FFmpeg, Mesa, OpenImageIO, ...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME cgem)
set(CPACK_PACKAGE_VENDOR "cgem")
set(CPACK_PACKAGE_CONTACT "cgem maintainers <cgem@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "headless renderer for math-lesson animations and figures")
set(CPACK_PACKAGE_DESCRIPTION "cgem renders keyframed YAML scenes to video (H.264, VP9, Cinepak, ...) and stills with offscreen OpenGL (Mesa llvmpipe), no GPU or display needed; it ships the lesson Rotation About an Arbitrary Axis.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-stix")
include(CPack)
