target_sources(field PRIVATE Case.cpp CommandLine.cpp Dictionary.cpp Pic3dDict.cpp)
# Added by the work on each solver and utility, once they exist.
foreach(source Lbm3dDict.cpp Vortex3dDict.cpp TimeSelection.cpp SetFieldsDict.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    target_sources(field PRIVATE ${source})
  endif()
endforeach()
