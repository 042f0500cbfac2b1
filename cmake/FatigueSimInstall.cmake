# The installed package: libraries and headers per component, the CMake package
# (FatigueSimConfig.cmake + version file, one export per component, also exported from the build
# tree), fatiguesim.pc, and the Debian package (CPack DEB, scripts/package).
#
# Installed layout under the prefix:
#   include/fatiguesim/<layer>/*.h, include/fatiguesim/Version.h
#   lib/libfsim_<layer>.a, lib/cmake/FatigueSim/, lib/pkgconfig/fatiguesim.pc
#   bin/fatiguesim, share/fatiguesim/{models,examples}/
# A consumer includes <fatiguesim/plugin/FatigueMuscleSubsystem.h>; the headers include one another
# as "muscle/FatigueModel.h", so include/fatiguesim is on the include path too.
include(GNUInstallDirs)
set(FSIM_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
include(CMakePackageConfigHelpers)
if(NOT DEFINED CACHE{FSIM_INSTALL_LIBDIR})
  set(FSIM_INSTALL_LIBDIR lib CACHE STRING "Library folder under the install prefix")
endif()
set(FSIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
set(FSIM_INSTALL_CMAKEDIR ${FSIM_INSTALL_LIBDIR}/cmake/FatigueSim)
# `cmake --install` and cpack install what is built; they never build (the package test runs them
# on the tree ctest is testing, so they must not rebuild it under the running tests).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# The include directories of a layer library (target_include_directories(t PUBLIC ${FSIM_LAYER_INCLUDES})):
# the source tree and build/include (for <fatiguesim/...>) when built here; include/ and
# include/fatiguesim/ when installed.
set(FSIM_LAYER_INCLUDES
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${FSIM_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${FSIM_INSTALL_INCLUDEDIR}/fatiguesim>)

# <fatiguesim/Version.h>: the project version as macros (FSIM_VERSION "0.1.0", major, minor, patch).
configure_file(${CMAKE_CURRENT_LIST_DIR}/Version.h.in ${PROJECT_BINARY_DIR}/include/fatiguesim/Version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/include/fatiguesim/Version.h DESTINATION ${FSIM_INSTALL_INCLUDEDIR}/fatiguesim)

# fsim_install_layer(<target> <component> [EXTERNAL <what the config must find> ...])
# Installs the layer library as FatigueSim::<component> (export set FatigueSim_<component>) with
# its headers under include/fatiguesim/<component>/, and makes the same name usable in this tree.
# Every layer library needs C++17 from its consumers.
function(fsim_install_layer target component)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  add_library(FatigueSim::${component} ALIAS ${target})
  install(TARGETS ${target} EXPORT FatigueSim_${component}
          ARCHIVE DESTINATION ${FSIM_INSTALL_LIBDIR} LIBRARY DESTINATION ${FSIM_INSTALL_LIBDIR})
  install(EXPORT FatigueSim_${component} NAMESPACE FatigueSim:: DESTINATION ${FSIM_INSTALL_CMAKEDIR}
          FILE FatigueSim_${component}Targets.cmake)
  export(EXPORT FatigueSim_${component} NAMESPACE FatigueSim::
         FILE ${PROJECT_BINARY_DIR}/FatigueSim_${component}Targets.cmake)
  file(GLOB headers ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  install(FILES ${headers} DESTINATION ${FSIM_INSTALL_INCLUDEDIR}/fatiguesim/${component})
  # Build tree: build/include/fatiguesim/<component> -> the source folder.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/fatiguesim)
  if(NOT EXISTS ${PROJECT_BINARY_DIR}/include/fatiguesim/${component})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/fatiguesim/${component} SYMBOLIC)
  endif()
  get_property(installed GLOBAL PROPERTY FSIM_INSTALLED_COMPONENTS)
  list(APPEND installed ${component})
  set_property(GLOBAL PROPERTY FSIM_INSTALLED_COMPONENTS "${installed}")
  get_property(libs GLOBAL PROPERTY FSIM_PC_LIBS)
  list(PREPEND libs -l${target})  # higher layers first on the link line
  set_property(GLOBAL PROPERTY FSIM_PC_LIBS "${libs}")
endfunction()

# fsim_install_package(): after all layers. Writes the config, version and pkg-config files and the
# CPack settings for the components this build installs.
function(fsim_install_package)
  get_property(FSIM_COMPONENTS_INSTALLED GLOBAL PROPERTY FSIM_INSTALLED_COMPONENTS)
  configure_package_config_file(${FSIM_CMAKE_DIR}/FatigueSimConfig.cmake.in
    ${PROJECT_BINARY_DIR}/FatigueSimConfig.cmake INSTALL_DESTINATION ${FSIM_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/FatigueSimConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/FatigueSimConfig.cmake ${PROJECT_BINARY_DIR}/FatigueSimConfigVersion.cmake
          DESTINATION ${FSIM_INSTALL_CMAKEDIR})

  # pkg-config: one fatiguesim.pc for every installed library (static: a consumer's link pulls only
  # what it uses). Simbody's flags are written out rather than `Requires: simbody`, whose Cflags
  # carry -std=c++11 and would undo the consumer's -std=c++17.
  get_property(pc_libs GLOBAL PROPERTY FSIM_PC_LIBS)
  set(pc_requires "")
  set(pc_cflags "")
  set(pc_extra_libs "")
  if(plugin IN_LIST FSIM_COMPONENTS_INSTALLED)
    find_package(Simbody REQUIRED)
    string(APPEND pc_cflags " -I${Simbody_INCLUDE_DIR}")
    string(APPEND pc_extra_libs " -L${Simbody_LIB_DIR} -lSimTKsimbody -lSimTKmath -lSimTKcommon")
  endif()
  if(ida IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND pc_requires ipopt)
    string(APPEND pc_extra_libs " ${KLU_LIBRARY}")
  endif()
  if(wrap IN_LIST FSIM_COMPONENTS_INSTALLED OR natural_coords IN_LIST FSIM_COMPONENTS_INSTALLED OR
     ida IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND pc_requires eigen3)
  endif()
  if(model IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND pc_requires yaml-cpp)
  endif()
  list(REMOVE_DUPLICATES pc_requires)
  string(REPLACE ";" ", " FSIM_PC_REQUIRES "${pc_requires}")
  string(REPLACE ";" " " FSIM_PC_LIBS "${pc_libs}")
  set(FSIM_PC_LIBS "${FSIM_PC_LIBS}${pc_extra_libs}")
  set(FSIM_PC_CFLAGS "${pc_cflags}")
  configure_file(${FSIM_CMAKE_DIR}/fatiguesim.pc.in ${PROJECT_BINARY_DIR}/fatiguesim.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/fatiguesim.pc DESTINATION ${FSIM_INSTALL_LIBDIR}/pkgconfig)

  # Debian package (scripts/package): build/fatiguesim_<version>_amd64.deb, installing to /usr.
  # Depends: the run-time libraries of bin/fatiguesim (dpkg-shlibdeps) and the -dev packages a
  # consumer of the installed libraries and headers compiles and links against.
  set(dev_depends "")
  if(plugin IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND dev_depends libsimbody-dev)
  endif()
  if(wrap IN_LIST FSIM_COMPONENTS_INSTALLED OR natural_coords IN_LIST FSIM_COMPONENTS_INSTALLED OR
     ida IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND dev_depends libeigen3-dev)
  endif()
  if(ida IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND dev_depends coinor-libipopt-dev libsuitesparse-dev pkg-config)
  endif()
  if(model IN_LIST FSIM_COMPONENTS_INSTALLED)
    list(APPEND dev_depends libyaml-cpp-dev)
  endif()
  if(TARGET fsim_python)
    list(APPEND dev_depends python3 python3-numpy)
  endif()
  list(REMOVE_DUPLICATES dev_depends)
  string(REPLACE ";" ", " dev_depends "${dev_depends}")
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME fatiguesim)
  set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
  set(CPACK_PACKAGE_VENDOR "FatigueSim")
  set(CPACK_PACKAGE_CONTACT "FatigueSim maintainers <fatiguesim@localhost>")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
      "Hill-type muscles with three-compartment fatigue: Simbody plugin, natural coordinates, static optimizer")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${dev_depends}")
  set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR})
  set(CPACK_OUTPUT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackConfig.cmake)
  set(CPACK_SOURCE_OUTPUT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackSourceConfig.cmake)
  include(CPack)
endfunction()
