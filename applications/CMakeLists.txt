# Thin mains over libsph; each installs into <prefix>/bin.
function(sph_application name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sph)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

sph_application(sphGenerate preProcessing/sphGenerate/sphGenerate.cpp)
sph_application(sphDictionaryDoc utilities/sphDictionaryDoc/sphDictionaryDoc.cpp)
sph_application(sphSolve solvers/sphSolve/sphSolve.cpp)
sph_application(sphSlamLoads postProcessing/sphSlamLoads/sphSlamLoads.cpp)
sph_application(sphStudy utilities/sphStudy/sphStudy.cpp)

# Scripts, copied into the build's bin/ (the tests use them there) and installed beside the programs
function(sph_script path)
  get_filename_component(name ${path} NAME)
  configure_file(${path} ${CMAKE_BINARY_DIR}/bin/${name} COPYONLY)
  install(PROGRAMS ${path} DESTINATION bin)
endfunction()

sph_script(utilities/sphCloneCase/sphCloneCase)
sph_script(utilities/sphView/sphView)
