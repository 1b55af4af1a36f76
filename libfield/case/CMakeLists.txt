target_sources(field PRIVATE Case.cpp CommandLine.cpp Dictionary.cpp Lbm3dDict.cpp Pic3dDict.cpp
                             TimeSelection.cpp Vortex3dDict.cpp)
