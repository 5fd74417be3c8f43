# libsph: the one shared library behind every application. Physics is written once as
# templates over the spatial dimension and instantiated for 1D, 2D and 3D inside this library.
file(GLOB_RECURSE SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sph SHARED ${SPH_SOURCES})
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sph PRIVATE SPH_SOURCE_ETC_DIR="${PROJECT_SOURCE_DIR}/etc")
target_compile_options(sph PRIVATE -Wall -Wextra)
target_link_libraries(sph
  PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::FiltersCore
          SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
install(TARGETS sph LIBRARY DESTINATION lib)
