# Hardening and packaging tests: the bad-input catalogue (core parser and CLI), the
# replay of the fuzz corpus and past crashes, the desktop/AppStream validators and an install
# into a staging prefix.

add_executable(hardening_parser_catalogue parser_catalogue_test.cpp)
target_link_libraries(hardening_parser_catalogue PRIVATE chainlab::core GTest::gtest_main)
target_compile_options(hardening_parser_catalogue PRIVATE ${CHAINLAB_WARNINGS})
# Label "hardening": the parser's catalogue and the corpus replay run again under ASan + UBSan.
gtest_discover_tests(hardening_parser_catalogue TEST_PREFIX "hardening." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hardening)

add_executable(hardening_corpus_replay corpus_replay_test.cpp)
target_include_directories(hardening_corpus_replay PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(hardening_corpus_replay PRIVATE chainlab::core GTest::gtest_main)
target_compile_options(hardening_corpus_replay PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(hardening_corpus_replay PRIVATE
  CHAINLAB_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus"
  CHAINLAB_CRASHES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/crashes"
  CHAINLAB_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
gtest_discover_tests(hardening_corpus_replay TEST_PREFIX "hardening." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hardening)

# The same catalogue inside session files, through the GUI's loader (also used by recovery).
if(TARGET chainlab_ui)
  add_executable(hardening_session_catalogue session_catalogue_test.cpp)
  target_link_libraries(hardening_session_catalogue PRIVATE chainlab::ui GTest::gtest_main)
  target_compile_options(hardening_session_catalogue PRIVATE ${CHAINLAB_WARNINGS})
  chainlab_use_qt_pch(hardening_session_catalogue)
  gtest_discover_tests(hardening_session_catalogue TEST_PREFIX "hardening." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()

# Runs the built chainlab-cli in scratch directories.
add_executable(hardening_cli_catalogue cli_catalogue_test.cpp)
target_link_libraries(hardening_cli_catalogue PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(hardening_cli_catalogue PRIVATE ${CHAINLAB_WARNINGS})
target_compile_definitions(hardening_cli_catalogue PRIVATE
  CHAINLAB_EXPECTED_VERSION="${PROJECT_VERSION}")
chainlab_needs_program(hardening_cli_catalogue chainlab-cli)
chainlab_program_path(chainlab-cli cli_path)
gtest_discover_tests(hardening_cli_catalogue TEST_PREFIX "hardening." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "CHAINLAB_CLI=${cli_path};ASAN_OPTIONS=detect_leaks=0"
             TIMEOUT 300)

# Desktop entry and AppStream metadata, as shipped (both validators are Debian packages
# installed by packaging/setup-debian.sh).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
set(packaging ${PROJECT_SOURCE_DIR}/packaging)
if(DESKTOP_FILE_VALIDATE)
  # Hints (e.g. about categories) are printed but do not fail validation: make them fail too.
  add_test(NAME hardening.desktop_file_validate
           COMMAND sh -c [[out=$("$0" "$1") || { echo "$out"; exit 1; }; echo "$out"; test -z "$out"]]
                   ${DESKTOP_FILE_VALIDATE} ${packaging}/io.github.chainlab.ChainLab.desktop)
endif()
if(APPSTREAMCLI)
  # --no-net: the screenshot and homepage URLs are not fetched (CI has no network).
  add_test(NAME hardening.appstream_validate
           COMMAND ${APPSTREAMCLI} validate --no-net --explain
                   ${packaging}/io.github.chainlab.ChainLab.metainfo.xml)
endif()

# cmake --install into a staging prefix; the installed CLI then finds its installed presets.
set(gui OFF)
if(TARGET chainlab)
  set(gui ON)
endif()
find_program(HARDENING_HELP2MAN help2man)
set(manpage OFF)
if(HARDENING_HELP2MAN)
  set(manpage ON)
endif()
add_test(NAME hardening.install_to_staging_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/staging -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DGUI=${gui} -DMANPAGE=${manpage} -DHDF5=${CHAINLAB_HDF5}
                 -DAPPSTREAMCLI=${APPSTREAMCLI}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(hardening.install_to_staging_prefix PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
