# The installed package runs: installs the project into a temporary prefix,
# builds a consumer project against every exported target through
# find_package(marlo) and runs it, runs every installed program's --help, and
# runs a shipped scenario with the installed marlo-sim from a copy of the
# prefix elsewhere, with the source tree hidden. Nothing runs with
# LD_LIBRARY_PATH: the installed files find their libraries through RUNPATH.
#
# -D: MARLO_BUILD_DIR, MARLO_SOURCE_DIR, CONSUMER_SOURCE_DIR, WORK_DIR,
# GENERATOR, EXPECTED_TARGETS (the number of installed libraries),
# CONSUMER_CXX_FLAGS and CONSUMER_LINKER_FLAGS (the project's: a sanitized
# build's libraries need a sanitized program).
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(no_library_path ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH --unset=MARLO_MODELS_DIR)

execute_process(COMMAND ${CMAKE_COMMAND} --install "${MARLO_BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()

# The consumer: every exported target, linked and loaded.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
  -G "${GENERATOR}" -DCMAKE_PREFIX_PATH=${prefix} "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed: ${rc}")
endif()
execute_process(COMMAND ${no_library_path} "${WORK_DIR}/build/consumer"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "y = 6")
  message(FATAL_ERROR "the consumer program failed (${rc}): ${out}${err}")
endif()
if(NOT out MATCHES "targets = ${EXPECTED_TARGETS}\n")
  message(FATAL_ERROR "the consumer did not link all ${EXPECTED_TARGETS} installed libraries: ${out}")
endif()
file(REAL_PATH "${prefix}/share/marlo/models" installed_models)
if(NOT out MATCHES "models = ${installed_models}\n")
  message(FATAL_ERROR "the consumer did not find the installed models (${installed_models}): ${out}")
endif()
message(STATUS "consumer output: ${out}")

# Every installed program loads and answers --help.
file(GLOB programs "${prefix}/bin/*")
list(LENGTH programs program_count)
if(program_count EQUAL 0)
  message(FATAL_ERROR "nothing installed in ${prefix}/bin")
endif()
foreach(program ${programs})
  execute_process(COMMAND ${no_library_path} "${program}" --help
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${program} --help failed (${rc}): ${out}${err}")
  endif()
endforeach()
message(STATUS "${program_count} installed programs answer --help")

# A shipped scenario from a copy of the prefix outside the source and build
# trees, with the source tree hidden (an empty tmpfs over it in a private
# mount namespace), so the models can only come from the prefix.
string(RANDOM LENGTH 8 tag)
if(DEFINED ENV{TMPDIR})
  set(outside "$ENV{TMPDIR}/marlo-install-${tag}")
else()
  set(outside "/tmp/marlo-install-${tag}")
endif()
file(COPY "${prefix}/" DESTINATION "${outside}/prefix")
set(run_out "${outside}/run")
set(sim "${outside}/prefix/bin/marlo-sim")
set(scenario "${outside}/prefix/share/marlo/models/scenarios/planar_walk_0.8.yaml")
execute_process(COMMAND unshare -m true RESULT_VARIABLE can_hide OUTPUT_QUIET ERROR_QUIET)
if(can_hide EQUAL 0)
  execute_process(COMMAND ${no_library_path} unshare -m sh -c
      "mount -t tmpfs none \"$0\" && test ! -e \"$0/CMakeLists.txt\" && exec \"$@\""
      "${MARLO_SOURCE_DIR}" "${sim}" --scenario "${scenario}" --out "${run_out}" --duration 1
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(how "with ${MARLO_SOURCE_DIR} hidden")
else()
  # Without the right to mount (an unprivileged container) the source tree
  # stays visible; the run still proves the relocated prefix runs.
  execute_process(COMMAND ${no_library_path} "${sim}" --scenario "${scenario}"
      --out "${run_out}" --duration 1
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(how "with the source tree visible (unshare -m is not permitted here)")
endif()
if(NOT rc EQUAL 0 OR NOT EXISTS "${run_out}/summary.json")
  file(REMOVE_RECURSE "${outside}")
  message(FATAL_ERROR "the installed marlo-sim failed on ${scenario} ${how} (${rc}): ${out}${err}")
endif()
file(REMOVE_RECURSE "${outside}")
message(STATUS "the installed marlo-sim ran ${scenario} ${how}")
