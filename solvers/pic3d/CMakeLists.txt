add_executable(pic3d main.cpp PicFiles.cpp PicSettings.cpp PicSteps.cpp)
target_link_libraries(pic3d PRIVATE field)
