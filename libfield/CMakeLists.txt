# libfield: the shared field/mesh library every solver and utility links.
# Each module folder adds its own sources to the one target, every file listed by name (a
# missing file fails the configure step).
add_library(field SHARED)
target_include_directories(field PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(field
  PUBLIC OpenMP::OpenMP_CXX MPI::MPI_CXX Eigen3::Eigen
  PUBLIC Boost::program_options PRIVATE PkgConfig::FFTW3 ${FFTW3_THREADS_LIB} ${FFTW3_MPI_LIB}
          HDF5::HDF5 ${VTK_LIBRARIES} ${HYPRE_LIBRARY})
target_include_directories(field PRIVATE ${HYPRE_INCLUDE_DIR})
set_target_properties(field PROPERTIES OUTPUT_NAME field LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(spectral)
add_subdirectory(diagnostics)
add_subdirectory(particles)
add_subdirectory(case)
add_subdirectory(run)
add_subdirectory(output)
add_subdirectory(initial)
add_subdirectory(lbm)
add_subdirectory(vortex)
add_subdirectory(parallel)
add_subdirectory(pressure)
add_subdirectory(functions)
