add_subdirectory(pic3d)
add_subdirectory(lbm3d)
add_subdirectory(vortex3d)
