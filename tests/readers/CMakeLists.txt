# Outputs read by real readers (docs/reliability.md): one tiny bed + impact run
# (scene.toml), then its .vtp/.pvd files through VTK (check_vtk.py) and its bed
# as a LAMMPS data file through LAMMPS (check_lammps.sh). Either reader test
# is reported skipped (exit 77) only if its reader is not installed;
# scripts/setup-deps.sh installs both, so CI runs them.
set(run ${CMAKE_CURRENT_BINARY_DIR}/run)
add_test(NAME readers_prepare_run
  COMMAND sh -c "rm -rf '${run}' && OMP_WAIT_POLICY=passive '$<TARGET_FILE:impactdem>' run '${CMAKE_CURRENT_SOURCE_DIR}/scene.toml' -o '${run}' --threads 1 -q && '$<TARGET_FILE:impactdem>' export-lammps '${run}/bed' -o '${run}/bed.lammps.data'")
set_tests_properties(readers_prepare_run PROPERTIES FIXTURES_SETUP readers_run LABELS unit TIMEOUT 300)
# 1100 grains, Δt = 5 µs (the default), box 0.015 × 0.015 m: scene.toml's values
add_test(NAME readers_vtk
  COMMAND sh -c "if [ ! -x /usr/bin/python3 ]; then echo 'SKIP: no /usr/bin/python3'; exit 77; fi; exec /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/check_vtk.py' '${run}' 1100 5e-6")
add_test(NAME readers_lammps
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.sh ${run}/bed.lammps.data 1100 0.015 0.015)
set_tests_properties(readers_vtk readers_lammps PROPERTIES
  FIXTURES_REQUIRED readers_run SKIP_RETURN_CODE 77 LABELS unit TIMEOUT 300)
