# The bed-scale cross-run against LAMMPS (docs/validation.md, "Same law, two
# engines"): the spring_dashpot quick bed and projectile from one data file in
# both engines. Reported skipped (exit 77) only if LAMMPS or python3 is not
# installed; scripts/setup-ci-deps.sh installs both, so CI runs it.
add_test(NAME lammps_crossrun
  COMMAND sh -c "if ! command -v lmp >/dev/null || [ ! -x /usr/bin/python3 ]; then echo 'SKIP: needs lmp (Debian lammps) and python3'; exit 77; fi; exec /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/lammps_crossrun.py' '$<TARGET_FILE:impactdem>' lmp '${PROJECT_SOURCE_DIR}' '${CMAKE_CURRENT_BINARY_DIR}/work'")
set_tests_properties(lammps_crossrun PROPERTIES SKIP_RETURN_CODE 77 LABELS validation TIMEOUT 900)

# The paper law in LAMMPS (docs/lammps.md): the project's styles in a LAMMPS
# built by scripts/lammps/build-lammps.sh, named by IMPACTDEM_LAMMPS_LMP at
# test time (.ci/run builds it and runs `ctest -L lammps`); reported skipped
# (exit 77) without it. On one and on two ranks: positions after 200 steps,
# the depth to 20 ms, then on to rest (at most 40,000 steps) and the final depth.
foreach(ranks 1 2)
  set(rest 40000)
  add_test(NAME lammps_crossrun_paper_${ranks}rank
    COMMAND sh -c "if [ ! -x \"\${IMPACTDEM_LAMMPS_LMP:-}\" ] || [ ! -x /usr/bin/python3 ]; then echo 'SKIP: needs IMPACTDEM_LAMMPS_LMP (scripts/lammps/build-lammps.sh) and python3'; exit 77; fi; exec /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/lammps_crossrun.py' '$<TARGET_FILE:impactdem>' \"\$IMPACTDEM_LAMMPS_LMP\" '${PROJECT_SOURCE_DIR}' '${CMAKE_CURRENT_BINARY_DIR}/work-paper-${ranks}' paper ${ranks} ${rest}")
  set_tests_properties(lammps_crossrun_paper_${ranks}rank PROPERTIES SKIP_RETURN_CODE 77 LABELS lammps TIMEOUT 900)
endforeach()
