# Fuzz targets (docs/reliability.md): the scene loader, --set, the checkpoint
# decoder, the sweep file. In every build each target is also linked with
# replay_main.cpp and run by CTest over its seed corpus and its regressions
# (inputs a fuzz run once crashed on), so those stay fixed with any compiler.
# With IMPACTDEM_FUZZ=ON (clang) each is also a libFuzzer binary, and CTest
# (label fuzz) runs it for IMPACTDEM_FUZZ_SECONDS from the seed corpus.
set(IMPACTDEM_FUZZ_TARGETS scene set checkpoint sweep_spec)
foreach(t IN LISTS IMPACTDEM_FUZZ_TARGETS)
  add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE impactdem_core)
  add_test(NAME fuzz_replay_${t}
    COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS unit TIMEOUT 120)
  if(IMPACTDEM_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE impactdem_core)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work_${t})
    file(MAKE_DIRECTORY ${work})
    # new inputs go to the build tree; a crash leaves work_<t>/crash-* (copy it
    # to regressions/<t>/ once fixed)
    add_test(NAME fuzz_${t}
      COMMAND fuzz_${t} -max_total_time=${IMPACTDEM_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
              -artifact_prefix=${work}/ -print_final_stats=1 ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 600)
  endif()
endforeach()
