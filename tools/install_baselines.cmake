# Installs the regression baselines (tests/baselines/*.json) into share/ltsim/baselines. Their
# scenario paths are relative to the baseline file's folder: ../../scenarios/ in the source tree,
# ../scenarios/ beside the installed scenarios.
file(GLOB baselines "${LTSIM_BASELINES_SOURCE_DIR}/*.json")
set(destination "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/share/ltsim/baselines")
file(MAKE_DIRECTORY "${destination}")
foreach(baseline ${baselines})
  file(READ "${baseline}" text)
  string(REPLACE "\"scenario\": \"../../scenarios/" "\"scenario\": \"../scenarios/" text "${text}")
  get_filename_component(name "${baseline}" NAME)
  message(STATUS "Installing: ${destination}/${name}")
  file(WRITE "${destination}/${name}" "${text}")
endforeach()
