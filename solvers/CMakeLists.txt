add_subdirectory(pic3d)
