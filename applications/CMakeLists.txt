# Each solver's case rules (its dictionary's schema, its part of the start state) in a small
# library, and the one explicit list of them (Registry.cpp), linked by every binary that reads a
# case: the solvers for controlDict.application's choices and their own dictionary, setFields
# and fieldDiagnostics for what the case's application needs. Nothing here includes a solver's
# main or steps.
add_library(pic3d_case STATIC pic3d/Pic3dDict.cpp pic3d/Pic3dStart.cpp)
add_library(lbm3d_case STATIC lbm3d/Lbm3dDict.cpp lbm3d/Lbm3dStart.cpp)
add_library(vortex3d_case STATIC vortex3d/Vortex3dDict.cpp vortex3d/Vortex3dStart.cpp)
add_library(applications STATIC Registry.cpp)
foreach(lib pic3d_case lbm3d_case vortex3d_case applications)
  target_link_libraries(${lib} PUBLIC field)
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR})
endforeach()
target_link_libraries(applications PUBLIC pic3d_case lbm3d_case vortex3d_case)
