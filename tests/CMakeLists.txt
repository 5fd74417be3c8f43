include(GoogleTest)
file(GLOB_RECURSE SPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${SPH_UNIT_TESTS})
target_link_libraries(unitTests PRIVATE sph GTest::gmock GTest::gtest GTest::gtest_main)
target_compile_definitions(unitTests PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(unitTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/golden ${CMAKE_CURRENT_SOURCE_DIR}/unit)
gtest_discover_tests(unitTests PROPERTIES ENVIRONMENT "SPH_ETC=${PROJECT_SOURCE_DIR}/etc")

# The golden files (tests/golden/*.yaml) are written only by updateGolden, never by a test:
#   cmake --build build --target regenerateGolden
add_executable(updateGolden EXCLUDE_FROM_ALL golden/updateGolden.cpp)
target_link_libraries(updateGolden PRIVATE sph)
target_compile_definitions(updateGolden PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(updateGolden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/golden ${CMAKE_CURRENT_SOURCE_DIR}/unit)
add_custom_target(regenerateGolden COMMAND ${CMAKE_COMMAND} -E env SPH_ETC=${PROJECT_SOURCE_DIR}/etc $<TARGET_FILE:updateGolden>
                  DEPENDS updateGolden COMMENT "Writing the golden files of tests/golden/")

# The contributor's guide's worked examples (etc/doc/contributing.md, its cpp blocks), each
# compiled as a file of its own so that the guide stays true to the library; not linked into it
set(SPH_GUIDE ${PROJECT_SOURCE_DIR}/etc/doc/contributing.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPH_GUIDE})
file(READ ${SPH_GUIDE} guide)
string(REPLACE ";" "<semicolon>" guide "${guide}")  # (a CMake list separates at semicolons)
string(REGEX MATCHALL "```cpp\n[^`]*```" blocks "${guide}")
set(SPH_GUIDE_EXAMPLES "")
set(n 0)
foreach(block IN LISTS blocks)
  math(EXPR n "${n} + 1")
  string(REGEX REPLACE "^```cpp\n" "" code "${block}")
  string(REGEX REPLACE "```$" "" code "${code}")
  string(REPLACE "<semicolon>" ";" code "${code}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/contributingExamples/example${n}.cpp "${code}")
  list(APPEND SPH_GUIDE_EXAMPLES ${CMAKE_CURRENT_BINARY_DIR}/contributingExamples/example${n}.cpp)
endforeach()
if(n EQUAL 0)
  message(FATAL_ERROR "${SPH_GUIDE}: no cpp examples found")
endif()
add_library(contributingExamples OBJECT ${SPH_GUIDE_EXAMPLES})
target_link_libraries(contributingExamples PRIVATE sph)
target_compile_options(contributingExamples PRIVATE -Wall -Wextra -Werror)

# Command-line behaviour of sphGenerate, Allrun and Allclean
add_test(NAME sphGenerateCommandLine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphGenerateCli.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# The README's path on a scratch clone: a tutorial run in run/ and in the source tree, then
# the tests still read only their own results and the tracked tree is unchanged
add_test(NAME newcomerPath
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/newcomerPath.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(newcomerPath PROPERTIES SKIP_RETURN_CODE 77)

# Mutated dictionaries of every tutorial through sphGenerate, sphSolve -dryRun and
# sphSlamLoads: no crash, no hang, every refusal naming the file, nothing written changed
add_test(NAME badInputCorpus
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/badInput/badInputCorpus.py ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} --count 600)

# Our .vtp/.pvd output read with VTK's own Python readers (Debian python3-vtk9)
add_test(NAME readOutputWithVtkPython
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/readWithVtk.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# sphStudy on a coarse wedgeEntry: its runs' own figures, the settings applied, a stopped
# run reported, resuming, and the refusals of bad study dictionaries
add_test(NAME sphStudy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphStudyTest.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# Known failures reproduced by sphStudy stability maps (the predictor-corrector's Courant
# limit on the dam break, the wedge without shifting, a step far too long), the defaults surviving
add_test(NAME knownFailures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/knownFailures.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# sphSolve's start-up report (what the scene needs) on the wedge entry and the still tank
add_test(NAME sceneReport
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/sceneReport.py ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})

# The wedgeEntry tutorial's ParaView script, headless (skipped without ParaView)
add_test(NAME paraviewSnapshot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/paraviewSnapshot.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(paraviewSnapshot PROPERTIES SKIP_RETURN_CODE 77)

# The C++ sources are as .clang-format lays them out (skipped where clang-format is absent)
add_test(NAME codeFormatted
         COMMAND sh -c "command -v clang-format > /dev/null || exit 77; cd '${PROJECT_SOURCE_DIR}' && git ls-files 'libsph/*.hpp' 'libsph/*.cpp' 'applications/*.cpp' 'tests/*.cpp' 'tests/*.hpp' | xargs clang-format --dry-run -Werror && echo formatted")
set_tests_properties(codeFormatted PROPERTIES SKIP_RETURN_CODE 77)

# etc/doc/dictionaries.md is exactly what sphDictionaryDoc prints from the schemas
add_test(NAME dictionaryReferenceUpToDate
         COMMAND sh -c "SPH_ETC='${PROJECT_SOURCE_DIR}/etc' '${CMAKE_BINARY_DIR}/bin/sphDictionaryDoc' | diff -u '${PROJECT_SOURCE_DIR}/etc/doc/dictionaries.md' - && echo up to date")

# Every tutorial's dictionaries are valid, its particles generate and the solver sets it up
# (sphSolve -dryRun), in a copy of the case (a tutorial's makeGeometry.py, where it has one,
# writes its surface meshes first, as its Allrun does)
file(GLOB SPH_TUTORIALS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tutorials/*)
foreach(tutorial ${SPH_TUTORIALS})
  if(EXISTS ${tutorial}/system/sphGenerateDict)
    get_filename_component(name ${tutorial} NAME)
    add_test(NAME tutorial_${name}_setup
             COMMAND sh -c "d=$(mktemp -d) && cp -r '${tutorial}/system' '${tutorial}/constant' \"$d\" && { [ ! -f '${tutorial}/makeGeometry.py' ] || { cp '${tutorial}/makeGeometry.py' \"$d\" && /usr/bin/python3 \"$d/makeGeometry.py\" > /dev/null; }; } && SPH_ETC='${PROJECT_SOURCE_DIR}/etc' '${CMAKE_BINARY_DIR}/bin/sphGenerate' -case \"$d\" && SPH_ETC='${PROJECT_SOURCE_DIR}/etc' '${CMAKE_BINARY_DIR}/bin/sphSolve' -case \"$d\" -dryRun; s=$?; rm -rf \"$d\"; exit $s")
  endif()
endforeach()

# The single-precision variant (SPH_PRECISION=single) built beside this one, in
# <build>/singlePrecision, as part of the build (so before etc/installParaView takes the
# VTK development package away; its own make, on all cores), and tested:
# it passes the physical checks
option(SPH_TEST_SINGLE_PRECISION "Also build the single-precision variant in <build>/singlePrecision and test it" OFF)
if(SPH_TEST_SINGLE_PRECISION)
  cmake_host_system_information(RESULT SPH_CORES QUERY NUMBER_OF_LOGICAL_CORES)
  add_custom_target(singlePrecisionBuild ALL
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_BINARY_DIR}/singlePrecision
            -DSPH_PRECISION=single -DCMAKE_BUILD_TYPE=Release > ${CMAKE_BINARY_DIR}/singlePrecision.log
    COMMAND ${CMAKE_COMMAND} -E env --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL
            ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}/singlePrecision -j ${SPH_CORES}
            --target sphGenerate sphSolve sphSlamLoads >> ${CMAKE_BINARY_DIR}/singlePrecision.log
    COMMENT "Building the single-precision variant in ${CMAKE_BINARY_DIR}/singlePrecision")
  add_test(NAME singlePrecision
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/singlePrecision.sh ${CMAKE_BINARY_DIR}/singlePrecision/bin
                   ${PROJECT_SOURCE_DIR})
endif()

# The sanitizer variant (SPH_SANITIZE) built beside this one in <build>/sanitize, as the
# single-precision one is, and tested (label sanitize): the unit tests, the command-line
# test (every error path) and two short solver cases run clean under ASan and UBSan
option(SPH_TEST_SANITIZE "Also build the sanitizer variant in <build>/sanitize and test it" OFF)
if(SPH_TEST_SANITIZE)
  cmake_host_system_information(RESULT SPH_CORES QUERY NUMBER_OF_LOGICAL_CORES)
  add_custom_target(sanitizeBuild ALL
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_BINARY_DIR}/sanitize
            -DSPH_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
            > ${CMAKE_BINARY_DIR}/sanitize.log
    COMMAND ${CMAKE_COMMAND} -E env --unset=MAKEFLAGS --unset=MFLAGS --unset=MAKELEVEL
            ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}/sanitize -j ${SPH_CORES}
            --target sphGenerate sphSolve sphSlamLoads unitTests >> ${CMAKE_BINARY_DIR}/sanitize.log
    COMMENT "Building the sanitizer variant in ${CMAKE_BINARY_DIR}/sanitize")
  if(SPH_TEST_SINGLE_PRECISION)
    add_dependencies(sanitizeBuild singlePrecisionBuild)  # one nested build at a time
  endif()
  # fails on any report; {bin}: the variant's applications, their stderr logged
  set(SPH_SANITIZED bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sanitized.sh ${CMAKE_BINARY_DIR}/sanitize/bin)
  add_test(NAME sanitize_unitTests COMMAND ${SPH_SANITIZED} ${CMAKE_BINARY_DIR}/sanitize/tests/unitTests)
  add_test(NAME sanitize_commandLine
           COMMAND ${SPH_SANITIZED} bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphGenerateCli.sh {bin} ${PROJECT_SOURCE_DIR})
  foreach(case restart blowUp)
    add_test(NAME sanitize_${case}
             COMMAND ${SPH_SANITIZED} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/solverRegression.py
                     {bin} ${PROJECT_SOURCE_DIR} ${case})
  endforeach()
  set_tests_properties(sanitize_unitTests sanitize_commandLine sanitize_restart sanitize_blowUp
                       PROPERTIES LABELS sanitize ENVIRONMENT "SPH_ETC=${PROJECT_SOURCE_DIR}/etc")
endif()

# sphSolve on coarse versions of the tutorials (tests/regression/solverRegression.py), the
# cases listed in tests/regression/cases.txt (which the script checks against its own)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/regression/cases.txt SPH_REGRESSION_CASES REGEX "^[A-Za-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/cases.txt)
foreach(case ${SPH_REGRESSION_CASES})
  add_test(NAME solver_${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/solverRegression.py
                   ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${case})
endforeach()

