# The bed-scale cross-run against LAMMPS (docs/validation.md, "Same law, two
# engines"): the spring_dashpot quick bed and projectile from one data file in
# both engines. Reported skipped (exit 77) only if LAMMPS or python3 is not
# installed; scripts/setup-ci-deps.sh installs both, so CI runs it.
add_test(NAME lammps_crossrun
  COMMAND sh -c "if ! command -v lmp >/dev/null || [ ! -x /usr/bin/python3 ]; then echo 'SKIP: needs lmp (Debian lammps) and python3'; exit 77; fi; exec /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/lammps_crossrun.py' '$<TARGET_FILE:impactdem>' lmp '${PROJECT_SOURCE_DIR}' '${CMAKE_CURRENT_BINARY_DIR}/work'")
set_tests_properties(lammps_crossrun PROPERTIES SKIP_RETURN_CODE 77 LABELS validation TIMEOUT 900)
