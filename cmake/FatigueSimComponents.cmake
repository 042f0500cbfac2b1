# Which layers this build configures (FATIGUESIM_COMPONENTS), and what each one needs.
#
# FATIGUESIM_COMPONENTS is a ;-list of layers, or `all` (the default). Each named layer brings the
# layers it depends on (FSIM_LAYER_NEEDS_<layer> below), so -DFATIGUESIM_COMPONENTS=plugin
# configures muscle, wrap and plugin and needs only Simbody and Eigen (and GoogleTest when
# FSIM_BUILD_TESTS is on).
# A layer that a configured one needs but FSIM_SKIP_LAYERS leaves out is an error naming both.

# Layers, lowest first, and what each needs: read from cmake/layers.txt, the one table of layers
# (the architecture test checks every #include against the same table). A layer needs the project
# layers it may include; a sub-folder layer's (formulations/simbody) needs are its parent's; `*`
# (bench) needs every layer before it. FSIM_LAYER_RUNS_<layer> adds what a layer's own tests run.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/layers.txt _fsim_layer_lines REGEX "^[a-z_/]+:")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/layers.txt)
set(FSIM_ALL_LAYERS "")
foreach(_line ${_fsim_layer_lines})
  string(REGEX REPLACE ":.*" "" _name "${_line}")
  string(REGEX REPLACE "^[^:]*:([^|]*).*" "\\1" _deps "${_line}")
  string(STRIP "${_deps}" _deps)
  string(REGEX REPLACE "[ \t]+" ";" _deps "${_deps}")
  string(REGEX REPLACE "/.*" "" _top "${_name}")
  if(_name STREQUAL _top)
    list(APPEND FSIM_ALL_LAYERS ${_name})
    set(FSIM_LAYER_NEEDS_${_name} "")
  endif()
  foreach(_dep ${_deps})
    if(_dep STREQUAL "*")
      list(APPEND FSIM_LAYER_NEEDS_${_top} ${FSIM_ALL_LAYERS})
      list(REMOVE_ITEM FSIM_LAYER_NEEDS_${_top} ${_top})
    else()
      string(REGEX REPLACE "/.*" "" _dep "${_dep}")
      if(NOT _dep STREQUAL _top)
        list(APPEND FSIM_LAYER_NEEDS_${_top} ${_dep})
      endif()
    endif()
  endforeach()
endforeach()
# The examples' tests run the `fatiguesim elbow` command.
list(APPEND FSIM_LAYER_NEEDS_examples cli)

# The test folders tests/<name> and the layers their programs use (the muscle tests run the
# `fatiguesim xia` command, the hardening tests the whole tool, the package test installs the plugin).
set(FSIM_TESTS_NEED_core core)
set(FSIM_TESTS_NEED_muscle muscle cli)
set(FSIM_TESTS_NEED_io io)
set(FSIM_TESTS_NEED_plugin plugin)
set(FSIM_TESTS_NEED_natural_coords natural_coords)
set(FSIM_TESTS_NEED_ida ida)
set(FSIM_TESTS_NEED_model model)
set(FSIM_TESTS_NEED_formulations formulations)
set(FSIM_TESTS_NEED_validation validation)
set(FSIM_TESTS_NEED_osim_formulations opensim formulations)
set(FSIM_TESTS_NEED_hardening cli)
set(FSIM_TESTS_NEED_package plugin)
set(FSIM_TESTS_NEED_python python)
set(FSIM_TESTS_NEED_sweep sweep cli)
set(FSIM_TESTS_NEED_viewer viewer cli)
set(FSIM_TESTS_NEED_architecture "")   # reads the source tree only

set(FATIGUESIM_COMPONENTS all CACHE STRING
    "Layers to configure (a ;-list, e.g. plugin), each with the layers it needs; `all` for everything")

# fsim_resolve_layers(<out>): the ordered list of layers to configure. Layers in FSIM_SKIP_LAYERS
# are left out; FATAL_ERROR when a configured layer needs one of them or an unknown name is asked for.
function(fsim_resolve_layers out)
  set(wanted ${FATIGUESIM_COMPONENTS})
  if(wanted STREQUAL "all" OR wanted STREQUAL "")
    set(wanted "")
    foreach(layer ${FSIM_ALL_LAYERS})
      if(NOT layer IN_LIST FSIM_SKIP_LAYERS)
        list(APPEND wanted ${layer})
      endif()
    endforeach()
  endif()
  foreach(c ${wanted})
    if(NOT c IN_LIST FSIM_ALL_LAYERS)
      string(REPLACE ";" ", " known "${FSIM_ALL_LAYERS}")
      message(FATAL_ERROR "FatigueSim: FATIGUESIM_COMPONENTS names '${c}', which is not a layer "
                          "(layers: ${known})")
    endif()
    if(c IN_LIST FSIM_SKIP_LAYERS)
      message(FATAL_ERROR "FatigueSim: component '${c}' is asked for in FATIGUESIM_COMPONENTS and "
                          "left out by FSIM_SKIP_LAYERS")
    endif()
  endforeach()
  # Close over the dependencies (a worklist: the examples need the cli above them).
  set(closure ${wanted})
  set(todo ${wanted})
  while(todo)
    list(POP_FRONT todo layer)
    foreach(dep ${FSIM_LAYER_NEEDS_${layer}})
      if(dep IN_LIST FSIM_SKIP_LAYERS)
        message(FATAL_ERROR "FatigueSim: component '${layer}' needs layer '${dep}', which "
                            "FSIM_SKIP_LAYERS leaves out; configure '${dep}' too, or leave "
                            "'${layer}' out of FATIGUESIM_COMPONENTS")
      endif()
      if(NOT dep IN_LIST closure)
        list(APPEND closure ${dep})
        list(APPEND todo ${dep})
      endif()
    endforeach()
  endwhile()
  set(ordered "")
  foreach(layer ${FSIM_ALL_LAYERS})
    if(layer IN_LIST closure)
      list(APPEND ordered ${layer})
    endif()
  endforeach()
  set(${out} ${ordered} PARENT_SCOPE)
endfunction()
