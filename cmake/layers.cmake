# The layers of src/ (docs/architecture.md): one folder = one library target,
# and a folder may include only its own headers and those of the layers listed
# after it (and, transitively, theirs). This table is the one home of the
# layering: src/CMakeLists.txt builds the targets from it, and
# cmake/check_layers.cmake (run by every build and by the CTest test
# `layering`) fails when a source includes a header of a layer it may not use.
set(IMPACTDEM_LAYERS simd physics guards schemes scene engine provenance io checkpoint bed fewbody runs bench
    validation integrators study cli)
set(IMPACTDEM_LAYER_DEPS_simd "")
set(IMPACTDEM_LAYER_DEPS_physics simd)
set(IMPACTDEM_LAYER_DEPS_guards physics)
set(IMPACTDEM_LAYER_DEPS_schemes "")
set(IMPACTDEM_LAYER_DEPS_scene physics schemes provenance)
set(IMPACTDEM_LAYER_DEPS_engine physics guards)
set(IMPACTDEM_LAYER_DEPS_provenance "")
set(IMPACTDEM_LAYER_DEPS_io engine scene provenance)
set(IMPACTDEM_LAYER_DEPS_checkpoint engine io provenance)
set(IMPACTDEM_LAYER_DEPS_bed engine scene io)
set(IMPACTDEM_LAYER_DEPS_fewbody physics guards scene schemes)
set(IMPACTDEM_LAYER_DEPS_runs bed fewbody checkpoint)
set(IMPACTDEM_LAYER_DEPS_bench runs)
set(IMPACTDEM_LAYER_DEPS_validation fewbody io)
set(IMPACTDEM_LAYER_DEPS_integrators validation)
set(IMPACTDEM_LAYER_DEPS_study runs)
set(IMPACTDEM_LAYER_DEPS_cli study bench integrators)

foreach(layer IN LISTS IMPACTDEM_LAYERS)
  set(closure ${layer})
  set(todo ${IMPACTDEM_LAYER_DEPS_${layer}})
  while(todo)
    list(POP_FRONT todo dep)
    if(NOT dep IN_LIST closure)
      list(APPEND closure ${dep})
      list(APPEND todo ${IMPACTDEM_LAYER_DEPS_${dep}})
    endif()
  endwhile()
  set(IMPACTDEM_LAYER_CLOSURE_${layer} ${closure})
endforeach()
