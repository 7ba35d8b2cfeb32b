# SPDX-License-Identifier: Apache-2.0
# Case tests: the applications run on real case directories, label "case".
# Each runs with the freshly built executables first on PATH, on SLUICE_TEST_THREADS OpenMP
# threads (tests/CMakeLists.txt), in a scratch directory of its own.
set(SLUICE_TEST_ENV "PATH=${PROJECT_BINARY_DIR}/bin:$ENV{PATH}" "SLUICE_DIR=${PROJECT_SOURCE_DIR}"
    ${SLUICE_TEST_OPENMP_ENV})

add_test(NAME case.brokenInputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/brokenInputs/run.sh)
add_test(NAME case.damBreak2D.particleGenInParaView
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/damBreak2D/run.sh)
add_test(NAME case.runFunctions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runFunctions/run.sh)
add_test(NAME case.checkCase COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkCase/run.sh)
add_test(NAME case.runWarnings COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runWarnings/run.sh)
add_test(NAME case.licenceAndVersion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/licenceAndVersion/run.sh)
add_test(NAME case.geometryTutorials COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/geometry/run.sh)
add_test(NAME case.splashIsRemovedNotABlowUp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outflow/run.sh)
add_test(NAME case.killsAndFullDisksLoseNothing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/killSafety/run.sh)
add_test(NAME case.logReadsAsOpenFoams COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/log/run.sh)
add_test(NAME case.postProcessOnSavedTimes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/postProcess/run.sh)
add_test(NAME case.tutorialsOpenInParaView COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraviewView/run.sh)
add_test(NAME case.installedPrefixAndConsumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR})
set_tests_properties(case.brokenInputs case.damBreak2D.particleGenInParaView case.runFunctions
                     case.checkCase case.runWarnings case.licenceAndVersion case.geometryTutorials
                     case.splashIsRemovedNotABlowUp case.killsAndFullDisksLoseNothing
                     case.logReadsAsOpenFoams case.postProcessOnSavedTimes
                     case.installedPrefixAndConsumer case.tutorialsOpenInParaView
                     PROPERTIES LABELS case ENVIRONMENT "${SLUICE_TEST_ENV}" TIMEOUT 600
                     PROCESSORS ${SLUICE_TEST_THREADS})

add_test(NAME case.restartIsBitwise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart/run.sh)
add_test(NAME case.signalsAndBlowUp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals/run.sh)
add_test(NAME case.functionObjectsAcrossARestart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/functionObjectsRestart/run.sh)
set_tests_properties(case.restartIsBitwise case.signalsAndBlowUp case.functionObjectsAcrossARestart
                     PROPERTIES LABELS case ENVIRONMENT "${SLUICE_TEST_ENV}" TIMEOUT 600
                     PROCESSORS ${SLUICE_TEST_THREADS})

# Runs on one thread and on two, and so claims two processors.
add_test(NAME case.threadsChangeNothing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads/run.sh)
set_tests_properties(case.threadsChangeNothing PROPERTIES LABELS case ENVIRONMENT "${SLUICE_TEST_ENV}"
                     TIMEOUT 600 PROCESSORS 2)

# Tests that start an X server (Xvfb, for ParaView) take turns: xvfb-run -a picks a free display
# number and then starts the server, so two doing so at once can meet at one number; and
# case.tutorialsOpenInParaView counts the Xvfb servers its runs leave behind, which it can only
# do while no other test starts one. (The 'bad X server connection' once put down to the first
# was, where traced, Xvfb's reset: see the paraview label below.)
set_tests_properties(case.damBreak2D.particleGenInParaView case.geometryTutorials
                     case.installedPrefixAndConsumer case.tutorialsOpenInParaView
                     PROPERTIES RESOURCE_LOCK xvfb)
# The tests of what ParaView (Debian's, not built here) makes of the cases carry the label
# paraview too; they run in the release build only (etc/sanitize leaves them out). Their
# intermittent 'bad X server connection' came from Xvfb resetting when its last client left:
# ParaView's second connection, opened just after it closed its first, met the reset under
# load. etc/paraview/pvpython and paraviewView/run.sh start Xvfb with -noreset.
set_tests_properties(case.damBreak2D.particleGenInParaView case.geometryTutorials
                     case.tutorialsOpenInParaView PROPERTIES LABELS "case;paraview")

# Parallel runs on MPI ranks (label parallel): up to 4 ranks of one thread on the cores there
# are (--oversubscribe), so the test claims two processors.
add_test(NAME parallel.wcsphAgainstSerial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel/run.sh)
add_test(NAME parallel.iisphAgainstSerial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel/iisph.sh)
set_tests_properties(parallel.iisphAgainstSerial PROPERTIES LABELS parallel
                     ENVIRONMENT "${SLUICE_TEST_ENV}" TIMEOUT 600 PROCESSORS 2)
set_tests_properties(parallel.wcsphAgainstSerial PROPERTIES LABELS parallel
                     ENVIRONMENT "${SLUICE_TEST_ENV}" TIMEOUT 600 PROCESSORS 2
                     RESOURCE_LOCK xvfb)
