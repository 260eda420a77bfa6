# Fuzz harnesses of the case readers and the run-CSV reader of `drogue view` (docs/reliability.md). Each harness is built twice:
#  - <name>_replay, always: the harness with a deterministic driver (replay_main.cc) that
#    runs the seed corpus (data/ and corpus/) and a few thousand mutated inputs; a CTest test,
#    so the normal gcc build checks the harness properties without clang;
#  - <name>, with -DDROGUE_FUZZ=ON and clang: a libFuzzer binary under ASan/UBSan, with a
#    short smoke run as a CTest test; scripts/fuzz.sh does long runs.
set(_fuzz_table_dir "${DROGUE_DATA_DIR}/sample")
set(_deck_seeds ${DROGUE_DATA_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/deck)
set(_toml_seeds ${DROGUE_DATA_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/toml)
set(_sequence_seeds ${DROGUE_DATA_DIR}/sequences ${CMAKE_CURRENT_SOURCE_DIR}/corpus/toml)
set(_sweep_seeds ${DROGUE_DATA_DIR}/sweeps ${PROJECT_SOURCE_DIR}/python/tests/data
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/sweep)
set(_run_csv_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_csv)
set(DROGUE_FUZZ_REPLAY_MUTATIONS 3000 CACHE STRING "Mutated inputs per harness in the replay tests")

# drogue_add_fuzzer(NAME EXT LIBS lib... SEEDS path...)
function(drogue_add_fuzzer name ext)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBS;SEEDS")
  set(seeds ${arg_SEEDS})
  add_executable(${name}_replay ${name}.cc replay_main.cc)
  target_link_libraries(${name}_replay PRIVATE ${arg_LIBS})
  target_compile_definitions(${name}_replay PRIVATE DROGUE_FUZZ_TABLE_DIR="${_fuzz_table_dir}")
  target_compile_options(${name}_replay PRIVATE ${DROGUE_WARNINGS})
  add_test(NAME ${name}_replay
           COMMAND ${name}_replay --mutations ${DROGUE_FUZZ_REPLAY_MUTATIONS} --ext ${ext} ${seeds})
  if(DROGUE_FUZZ)
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} PRIVATE ${arg_LIBS})
    target_compile_definitions(${name} PRIVATE DROGUE_FUZZ_TABLE_DIR="${_fuzz_table_dir}")
    target_compile_options(${name} PRIVATE ${DROGUE_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # libFuzzer writes new inputs into the first folder: a scratch one in the build tree.
    set(scratch "${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus")
    file(MAKE_DIRECTORY "${scratch}")
    add_test(NAME ${name}_smoke COMMAND ${name} -runs=2000 -seed=1 ${scratch} ${seeds})
  endif()
endfunction()

drogue_add_fuzzer(deck_fuzzer .deck LIBS drogue::io SEEDS ${_deck_seeds})
drogue_add_fuzzer(toml_case_fuzzer .toml LIBS drogue::io SEEDS ${_toml_seeds})
drogue_add_fuzzer(sequence_case_fuzzer .toml LIBS drogue::io drogue::sequence SEEDS ${_sequence_seeds})
drogue_add_fuzzer(sequence_run_fuzzer .toml LIBS drogue::io drogue::sequence drogue::sweep
                  SEEDS ${DROGUE_DATA_DIR}/sequences ${CMAKE_CURRENT_SOURCE_DIR}/corpus/sequence_run)
drogue_add_fuzzer(sweep_spec_fuzzer .toml LIBS drogue::sweep SEEDS ${_sweep_seeds})
drogue_add_fuzzer(run_csv_fuzzer .run LIBS drogue::tools nlohmann_json::nlohmann_json SEEDS ${_run_csv_seeds})
